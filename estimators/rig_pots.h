/*
 * rig_pots.h - the rig sketch's conversion of its potentiometers' ADC counts (Grove rotary sensor on A0 / A1, 10-bit)
 * into its "real" roll and pitch (course §10.2): two straight lines through the points measured at -90, 0 and +90 deg,
 * 875 / 520 / 157 counts for roll, 153 / 530 / 880 for pitch. The pots themselves are offset and non-linear: the
 * error of this conversion against the gimbals' true angles is part of what the rig measures.
 */
#ifndef IMUBENCH_RIG_POTS_H
#define IMUBENCH_RIG_POTS_H

static inline float rigPotRollDeg(int counts) {
    return counts > 520 ? (float)(counts - 520) * (-90.0f / 355.0f) : (float)(520 - counts) * (90.0f / 363.0f);
}

static inline float rigPotPitchDeg(int counts) {
    return counts < 530 ? (float)(counts - 530) * (90.0f / 377.0f) : (float)(counts - 530) * (90.0f / 350.0f);
}

#endif
