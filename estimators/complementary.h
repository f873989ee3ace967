/*
 * complementary.h - the course's complementary filter (§11.3), recursive:
 *   angle = alpha * (angle + rate * dt) + (1 - alpha) * accelAngle,   alpha = tau / (tau + dt),  tau = 1 / (2 pi fc)
 * (§11.3.1: at 250 Hz and fc = 0.5 Hz, alpha = 0.987). Rates are the Euler rates of §9.5.3 at the fused angles; the
 * accelerometer angles are choice 1 (§8.1). Yaw has no reference: it is the integrated yaw rate. The blend is done on the
 * wrapped difference, so it stays right across +-180 deg.
 *
 * RigBlend - the rig sketch's "complementary" output, kept to show why it drifts: not recursive,
 *   angle = gyroWeight * (pure per-axis gyro integral) + (1 - gyroWeight) * accelAngle   (gyroWeight 0.9).
 */
#ifndef IMUBENCH_COMPLEMENTARY_H
#define IMUBENCH_COMPLEMENTARY_H

#include "gyro_integration.h"
#include "imu_math.h"
#include "own_angles.h"

typedef struct ComplementarySettings {
    float cutoffHz; /* fc: 0.5 Hz */
    float alpha;    /* 0: from fc and each update's dt; else this fixed alpha (e.g. 0.98) */
} ComplementarySettings;

extern const ComplementarySettings complementaryDefaultSettings;

typedef struct Complementary {
    ComplementarySettings settings;
    float roll, pitch, yaw; /* degrees */
    bool started;           /* the first update starts from the accelerometer */
} Complementary;

void complementaryInit(Complementary *filter, const ComplementarySettings *settings);
void complementaryUpdate(Complementary *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion complementaryQuaternion(const Complementary *filter);
/* Its Euler state as it prints it (course convention; singular at |roll| > 85 deg, where tan roll blows up). */
ImuOwnAngles complementaryOwnAngles(const Complementary *filter);
/* alpha for a sample period and cut-off: tau / (tau + dt). */
float complementaryAlpha(float cutoffHz, float dt);

typedef struct RigBlendSettings {
    float gyroWeight; /* 0.9 */
} RigBlendSettings;

extern const RigBlendSettings rigBlendDefaultSettings;

typedef struct RigBlend {
    RigBlendSettings settings;
    GyroNaive gyro;         /* the sketch's pure gyro integral */
    float roll, pitch, yaw; /* degrees */
} RigBlend;

void rigBlendInit(RigBlend *filter, const RigBlendSettings *settings);
void rigBlendUpdate(RigBlend *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion rigBlendQuaternion(const RigBlend *filter);
/* Its blend as the rig's LCD shows it (the yaw: the unwrapped gyro sum); singular at |roll| > 85 deg, where the
   accelerometer's choice-1 pitch is undefined. */
ImuOwnAngles rigBlendOwnAngles(const RigBlend *filter);

#endif
