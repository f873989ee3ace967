/*
 * gyro_integration.h - angles from the gyro alone (course §9): relative to the start, they drift with the gyro's bias.
 *
 * GyroNaive (§9.3): each axis integrated on its own, roll += wx dt, pitch += wy dt, yaw += wz dt: right only while the
 * other two angles stay near zero. Not wrapped by default, as the §9.4 sketch: past half a turn its angles grow beyond
 * 180 deg (§10.4's lesson); wrap = true adds §10.4's modulation.
 * GyroEuler (§9.5.3): the Euler-angle rates of the course convention, integrated and wrapped to +-180 deg (§10.4; wrap =
 * false leaves the sums unwrapped, the failure §10.4 shows):
 *   roll'  = wx cos(pitch) + wz sin(pitch)
 *   pitch' = wy + (wx sin(pitch) - wz cos(pitch)) tan(roll)
 *   yaw'   = (-wx sin(pitch) + wz cos(pitch)) / cos(roll)
 * Near roll = +-90 deg (gimbal lock, §13) tan and 1/cos blow up; |cos(roll)| is kept >= 1e-3 so the outputs stay finite.
 * By default the rates use the accelerometer's angles, as the course's sketch does (§9.5.4); useAccelAngles = false
 * uses the integrated angles instead.
 * Own angles (own_angles.h): the sums as they are, wrapped or not; GyroNaive is no rotation sequence (never singular,
 * never right when two axes turn), GyroEuler is singular at |roll| > 85 deg (tan roll, 1 / cos roll).
 */
#ifndef IMUBENCH_GYRO_INTEGRATION_H
#define IMUBENCH_GYRO_INTEGRATION_H

#include <stdbool.h>

#include "imu_math.h"
#include "own_angles.h"

/* The Euler rates (deg/s) of a body rate (deg/s) at roll and pitch (deg). */
ImuEuler imuEulerRates(float rollDeg, float pitchDeg, ImuVector gyroDps);

typedef struct GyroNaiveSettings {
    bool wrap; /* false (the §9.4 sketch): the sums grow past +-180 deg; true: wrapped into (-180, 180] (§10.4) */
} GyroNaiveSettings;

extern const GyroNaiveSettings gyroNaiveDefaultSettings;

typedef struct GyroNaive {
    GyroNaiveSettings settings;
    float roll, pitch, yaw; /* degrees */
} GyroNaive;

/* With the default settings. */
void gyroNaiveInit(GyroNaive *filter);
void gyroNaiveInitWith(GyroNaive *filter, const GyroNaiveSettings *settings);
void gyroNaiveUpdate(GyroNaive *filter, ImuVector gyroDps, float dt);
ImuQuaternion gyroNaiveQuaternion(const GyroNaive *filter);
ImuOwnAngles gyroNaiveOwnAngles(const GyroNaive *filter);

typedef struct GyroEulerSettings {
    bool useAccelAngles; /* true: the rates use the accelerometer's roll/pitch (course sketch); default true */
    bool wrap;           /* true (§10.4): angles wrapped into (-180, 180]; false: the sums grow past +-180 deg */
} GyroEulerSettings;

extern const GyroEulerSettings gyroEulerDefaultSettings;

typedef struct GyroEuler {
    GyroEulerSettings settings;
    float roll, pitch, yaw; /* degrees, wrapped unless settings.wrap is false */
} GyroEuler;

void gyroEulerInit(GyroEuler *filter, const GyroEulerSettings *settings);
void gyroEulerUpdate(GyroEuler *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion gyroEulerQuaternion(const GyroEuler *filter);
ImuOwnAngles gyroEulerOwnAngles(const GyroEuler *filter);

#endif
