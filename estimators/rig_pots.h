/*
 * rig_pots.h - the rig sketch's conversion of its potentiometers' ADC counts (Grove rotary sensor on A0 / A1, 10-bit)
 * into its "real" roll and pitch (course §10.2): one straight line through the sketch's two calibration points, roll
 * -90 / +90 deg at 876 / 158 counts and pitch -90 / +90 deg at 161 / 885 (the rig's sketch, GBldN/IMU_Gyroscope
 * platine_IMU.ino). The pots themselves are offset and non-linear (level reads about 520 / 530 counts, FACTS): the error
 * of this line against the gimbals' true angles is part of what the rig measures. The sketch prints it with print(x, 0).
 */
#ifndef IMUBENCH_RIG_POTS_H
#define IMUBENCH_RIG_POTS_H

static inline float rigPotRollDeg(int counts) {
    return 90.0f * (2.0f * (float)counts - (float)(158 + 876)) / (float)(158 - 876);
}

static inline float rigPotPitchDeg(int counts) {
    return 90.0f * (2.0f * (float)counts - (float)(161 + 885)) / (float)(885 - 161);
}

#endif
