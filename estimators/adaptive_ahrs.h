/*
 * adaptive_ahrs.h - imubench's modern 6-axis filter: a quaternion complementary filter (Mahony form) with the three
 * things the course's filters lack (§11.1, §12):
 *   - gyro-bias estimation: learnt fast while the board is at rest (rest detection), slowly from the tilt error while it
 *     moves (integral feedback);
 *   - acceleration rejection: an accelerometer reading whose norm is far from 1 g, or whose direction disagrees with the
 *     estimate by more than a gate angle, is not used (shaking, translation); after rejecting for recoveryTime the filter
 *     trusts the accelerometer again with a 10x gain until it agrees within 1 deg (so a real attitude change is never
 *     ignored for long); the same boost applies at rest when the estimate is more than 2 deg off;
 *   - a time constant instead of a raw gain: tilt errors decay as exp(-t / tauAcc); the first accelerometer reading sets
 *     the tilt at once.
 * Float, no heap, about 3x the cost of Mahony's update: it fits the Uno at 100 Hz (README, cycle table).
 */
#ifndef IMUBENCH_ADAPTIVE_AHRS_H
#define IMUBENCH_ADAPTIVE_AHRS_H

#include <stdbool.h>

#include "imu_math.h"
#include "own_angles.h"

typedef struct AdaptiveAhrsSettings {
    float tauAcc;             /* tilt correction time constant [s]: 1 */
    float biasTauRest;        /* bias learning time constant at rest [s]: 1 */
    float biasGainMotion;     /* integral gain on the tilt error while moving [1/s^2]: 0.002 */
    float restGyroDps;        /* rest: |gyro - bias| below this [deg/s]: 2 */
    float restAccG;           /* rest: |accel - its low-pass| below this [g]: 0.03 */
    float restTime;           /* rest: conditions held this long [s]: 1 */
    float rejectNormG;        /* reject accelerometer readings whose norm differs from 1 g by more [g]: 0.1 */
    float rejectAngleDeg;     /* ... or whose direction is further from the estimate [deg]: 10 */
    float recoveryTime;       /* after rejecting this long, trust the accelerometer again [s]: 3 */
    float minCorrectionDps;   /* a constant-rate part of the correction [deg/s]: 1 (small errors still get pulled in, as
                                 Madgwick's normalised step does, so a gyro's cross-axis leak cannot park the tilt) */
} AdaptiveAhrsSettings;

extern const AdaptiveAhrsSettings adaptiveAhrsDefaultSettings;

typedef struct AdaptiveAhrs {
    AdaptiveAhrsSettings settings;
    ImuQuaternion q;
    ImuVector bias;     /* rad/s */
    ImuVector accLp;    /* g, low-passed accelerometer (rest detection) */
    float restTimer;    /* s the rest conditions have held */
    float rejectTimer;  /* s the accelerometer has been rejected */
    bool started;
    /* diagnostics */
    bool atRest;
    bool rejecting;
    bool recovering;
} AdaptiveAhrs;

void adaptiveAhrsInit(AdaptiveAhrs *filter, const AdaptiveAhrsSettings *settings);
void adaptiveAhrsUpdate(AdaptiveAhrs *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion adaptiveAhrsQuaternion(const AdaptiveAhrs *filter);
/* No conversion of its own in the course: the course convention of its quaternion (own_angles.h). */
ImuOwnAngles adaptiveAhrsOwnAngles(const AdaptiveAhrs *filter);

#endif
