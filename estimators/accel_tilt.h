/*
 * accel_tilt.h - roll and pitch from the accelerometer alone (course §8), static only: it reads gravity, so any other
 * acceleration (shaking, translation) goes straight into the angles.
 *
 *   choice 1 (roll then pitch, §8.1):  roll = atan2(ay, sqrt(ax^2 + az^2)),    pitch = atan2(-ax, az)
 *   choice 2 (pitch then roll, §8.2):  roll = atan2(ay, az),                   pitch = atan2(-ax, sqrt(ay^2 + az^2))
 *   choice 3 (independent, §8.3):      roll = atan2(ay, +-sqrt(ax^2 + az^2)),  pitch = atan2(-ax, +-sqrt(ay^2 + az^2))
 * Choice 1 is exactly the course convention R = Rz Rx Ry without yaw (roll in [-90, 90], pitch in (-180, 180]); choice 2
 * is R = Ry(pitch) Rx(roll). In both the middle angle's square root is positive: the course's "sign of az" (§8.4) pairs
 * with an arctan (not atan2) for the other angle, and with atan2 it would give an inconsistent pair upside down. Choice 3
 * is no rotation sequence; it keeps the course's sign of az on both roots (positive at az = 0), and its quaternion is
 * built as choice 1's. The pitch sign is the annex's derivation (tan theta = -ax / ..., §18.2.5): §8.2 and §8.3 print +ax.
 *
 * Own angles (own_angles.h): the choice's roll and pitch as computed, no yaw. Singular (within 5 deg, §8.4): choice 1's
 * pitch atan2(-ax, az) at roll +-90 (|(ax, az)| < sin 5 deg |a|); choice 2's roll atan2(ay, az) at pitch +-90
 * (|(ay, az)| small); choice 3 wherever the sign of az decides both roots, i.e. the board near vertical (|az| small):
 * its pitch jumps between 0 and 180 at roll +-90, its roll likewise at pitch +-90.
 */
#ifndef IMUBENCH_ACCEL_TILT_H
#define IMUBENCH_ACCEL_TILT_H

#include "imu_math.h"
#include "own_angles.h"

typedef struct AccelTiltSettings {
    uint8_t choice; /* 1, 2 or 3 (default 1) */
} AccelTiltSettings;

extern const AccelTiltSettings accelTiltDefaultSettings;

typedef struct AccelTilt {
    AccelTiltSettings settings;
    float roll, pitch; /* degrees, last update */
    bool singular;     /* the last reading was in the choice's singular zone */
} AccelTilt;

void accelTiltInit(AccelTilt *filter, const AccelTiltSettings *settings);
/* Accelerometer in any unit (g); a zero vector keeps the previous angles. */
void accelTiltUpdate(AccelTilt *filter, ImuVector accel);
/* The angles of one accelerometer reading for a choice, degrees. */
void accelTiltAngles(uint8_t choice, ImuVector accel, float *roll, float *pitch);
ImuQuaternion accelTiltQuaternion(const AccelTilt *filter);
/* True when a reading is within 5 deg of the choice's singularity (see above). */
bool accelTiltSingular(uint8_t choice, ImuVector accel);
/* The choice's own roll and pitch (no yaw) and whether the last reading was singular. */
ImuOwnAngles accelTiltOwnAngles(const AccelTilt *filter);

#endif
