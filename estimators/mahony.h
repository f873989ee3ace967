/*
 * mahony.h - Mahony's explicit complementary filter on SO(3), IMU form (R. Mahony, T. Hamel, J.-M. Pflimlin, "Nonlinear
 * complementary filters on the special orthogonal group", IEEE TAC 2008): the cross product of the measured and the
 * predicted gravity directions is fed back to the gyro through a proportional gain Kp and an integral gain Ki (which
 * learns the gyro bias).
 */
#ifndef IMUBENCH_MAHONY_H
#define IMUBENCH_MAHONY_H

#include "imu_math.h"
#include "own_angles.h"

typedef struct MahonySettings {
    float kp; /* proportional gain [1/s]: 0.5 (the usual twoKp = 1) */
    float ki; /* integral gain [1/s^2]: 0 (off) */
} MahonySettings;

extern const MahonySettings mahonyDefaultSettings;

typedef struct Mahony {
    MahonySettings settings;
    ImuQuaternion q;
    ImuVector integral; /* rad/s: the learnt bias correction */
} Mahony;

void mahonyInit(Mahony *filter, const MahonySettings *settings);
void mahonyUpdate(Mahony *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion mahonyQuaternion(const Mahony *filter);
/* No conversion of its own in the course: the course convention of its quaternion (own_angles.h). */
ImuOwnAngles mahonyOwnAngles(const Mahony *filter);

#endif
