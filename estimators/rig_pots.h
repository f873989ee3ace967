/*
 * rig_pots.h - the rig sketch's conversion of its potentiometers' ADC counts (Grove rotary sensor on A0 / A1, 10-bit)
 * into its "real" roll and pitch (course §10.2): one straight line through the sketch's two calibration points, roll
 * -90 / +90 deg at 876 / 158 counts and pitch -90 / +90 deg at 161 / 885 (the rig's sketch, GBldN/IMU_Gyroscope
 * platine_IMU.ino). The pots themselves are offset and non-linear (level reads about 520 / 530 counts, FACTS): the error
 * of this line against the gimbals' true angles is part of what the rig measures. The sketch prints it with print(x, 0).
 */
#ifndef IMUBENCH_RIG_POTS_H
#define IMUBENCH_RIG_POTS_H

/* The sketch's calibration points: the ADC counts it reads at -90 and +90 deg. */
enum {
    RIG_POT_ROLL_AT_MINUS_90 = 876,
    RIG_POT_ROLL_AT_PLUS_90 = 158,
    RIG_POT_PITCH_AT_MINUS_90 = 161,
    RIG_POT_PITCH_AT_PLUS_90 = 885
};

/* The line through (at_minus_90, -90 deg) and (at_plus_90, +90 deg). */
static inline float rigPotLineDeg(int counts, int at_minus_90, int at_plus_90) {
    return 90.0f * (2.0f * (float)counts - (float)(at_plus_90 + at_minus_90)) / (float)(at_plus_90 - at_minus_90);
}

static inline float rigPotRollDeg(int counts) {
    return rigPotLineDeg(counts, RIG_POT_ROLL_AT_MINUS_90, RIG_POT_ROLL_AT_PLUS_90);
}

static inline float rigPotPitchDeg(int counts) {
    return rigPotLineDeg(counts, RIG_POT_PITCH_AT_MINUS_90, RIG_POT_PITCH_AT_PLUS_90);
}

#endif
