/*
 * gyro_integration.h - angles from the gyro alone (course §9): relative to the start, they drift with the gyro's bias.
 *
 * GyroNaive (§9.3): each axis integrated on its own, roll += wx dt, pitch += wy dt, yaw += wz dt: right only while the
 * other two angles stay near zero.
 * GyroEuler (§9.5.3): the Euler-angle rates of the course convention, integrated and wrapped to +-180 deg (§10.4):
 *   roll'  = wx cos(pitch) + wz sin(pitch)
 *   pitch' = wy + (wx sin(pitch) - wz cos(pitch)) tan(roll)
 *   yaw'   = (-wx sin(pitch) + wz cos(pitch)) / cos(roll)
 * Near roll = +-90 deg (gimbal lock, §13) tan and 1/cos blow up; |cos(roll)| is kept >= 1e-3 so the outputs stay finite.
 * By default the rates use the accelerometer's angles, as the course's sketch does (§9.5.4); useAccelAngles = false
 * uses the integrated angles instead.
 */
#ifndef IMUBENCH_GYRO_INTEGRATION_H
#define IMUBENCH_GYRO_INTEGRATION_H

#include <stdbool.h>

#include "imu_math.h"

/* The Euler rates (deg/s) of a body rate (deg/s) at roll and pitch (deg). */
ImuEuler imuEulerRates(float rollDeg, float pitchDeg, ImuVector gyroDps);

typedef struct GyroNaive {
    float roll, pitch, yaw; /* degrees */
} GyroNaive;

void gyroNaiveInit(GyroNaive *filter);
void gyroNaiveUpdate(GyroNaive *filter, ImuVector gyroDps, float dt);
ImuQuaternion gyroNaiveQuaternion(const GyroNaive *filter);

typedef struct GyroEulerSettings {
    bool useAccelAngles; /* true: the rates use the accelerometer's roll/pitch (course sketch); default true */
} GyroEulerSettings;

extern const GyroEulerSettings gyroEulerDefaultSettings;

typedef struct GyroEuler {
    GyroEulerSettings settings;
    float roll, pitch, yaw; /* degrees, wrapped */
} GyroEuler;

void gyroEulerInit(GyroEuler *filter, const GyroEulerSettings *settings);
void gyroEulerUpdate(GyroEuler *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion gyroEulerQuaternion(const GyroEuler *filter);

#endif
