/*
 * quaternion_filters.h - the course's two quaternion building blocks (§13.1.5, §13.1.6).
 *
 * QuatGyro: strapdown integration of the gyro, Q = Q + 0.5 Q (x) (0, w) dt, renormalised. No gimbal lock; drifts like
 * the gyro. Starts at the identity, or at the first accelerometer quaternion (startFromAccel).
 *
 * QuatAcc: the attitude quaternion of one accelerometer reading (Valenti, Dryanovski, Xiao, "Keeping a good attitude",
 * Sensors 2015): the rotation with no yaw component that takes the measured up direction a/|a| onto world Z,
 *   az >= 0:  q = ( sqrt((1 + az)/2),  ay / sqrt(2 (1 + az)),  -ax / sqrt(2 (1 + az)),  0 )
 *   az <  0:  q = ( ay / sqrt(2 (1 - az)),  sqrt((1 - az)/2),  0,  ax / sqrt(2 (1 - az)) )
 * These are the conjugates of Valenti's equation (25), whose quaternion maps the world into the body; the course's
 * transcription (§13.1.6) lists the second branch for az >= 0. The az < 0 branch adds a 180 deg yaw, so it is continuous
 * with the first only up to yaw, never singular.
 */
#ifndef IMUBENCH_QUATERNION_FILTERS_H
#define IMUBENCH_QUATERNION_FILTERS_H

#include <stdbool.h>

#include "imu_math.h"
#include "own_angles.h"

typedef struct QuatGyroSettings {
    bool startFromAccel; /* false: identity start */
} QuatGyroSettings;

extern const QuatGyroSettings quatGyroDefaultSettings;

typedef struct QuatGyro {
    QuatGyroSettings settings;
    ImuQuaternion q;
    bool started;
} QuatGyro;

void quatGyroInit(QuatGyro *filter, const QuatGyroSettings *settings);
void quatGyroUpdate(QuatGyro *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion quatGyroQuaternion(const QuatGyro *filter);
/* No conversion of its own in the course: the course convention of its quaternion (own_angles.h). */
ImuOwnAngles quatGyroOwnAngles(const QuatGyro *filter);

/* The accelerometer quaternion of one reading; the identity for a zero vector. */
ImuQuaternion quatFromAccel(ImuVector accel);

/* One step of strapdown integration: q + 0.5 q (x) (0, w dt), normalised (w in rad/s). */
ImuQuaternion quatIntegrate(ImuQuaternion q, ImuVector rateRad, float dt);

typedef struct QuatAcc {
    ImuQuaternion q;
} QuatAcc;

void quatAccInit(QuatAcc *filter);
void quatAccUpdate(QuatAcc *filter, ImuVector accelG);
ImuQuaternion quatAccQuaternion(const QuatAcc *filter);
/* No conversion of its own in the course: the course convention of its quaternion (own_angles.h), no heading. */
ImuOwnAngles quatAccOwnAngles(const QuatAcc *filter);

#endif
