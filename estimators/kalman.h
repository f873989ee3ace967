/*
 * kalman.h - the classic one-axis Kalman filter (state: angle and gyro bias) that Arduino sketches run once for roll and
 * once for pitch (course §11.5): predict with the gyro rate, correct with the accelerometer angle (choice 1, §8.1).
 *   predict: angle += dt (rate - bias);  P += dt [[dt P11 - P01 - P10 + Qangle, -P11], [-P11, Qbias]]
 *   correct: K = P [1 0]^T / (P00 + R);  x += K (measured - angle);  P -= K [1 0] P
 * Yaw has no measurement: it is the integrated Z rate.
 */
#ifndef IMUBENCH_KALMAN_H
#define IMUBENCH_KALMAN_H

#include <stdbool.h>

#include "imu_math.h"
#include "own_angles.h"

typedef struct KalmanSettings {
    float qAngle;   /* process noise of the angle [deg^2/s]: 0.001 */
    float qBias;    /* process noise of the bias [(deg/s)^2/s]: 0.003 */
    float rMeasure; /* variance of the accelerometer angle [deg^2]: 0.03 */
} KalmanSettings;

extern const KalmanSettings kalmanDefaultSettings;

typedef struct KalmanAxis {
    float angle, bias; /* deg, deg/s */
    float p[2][2];
} KalmanAxis;

typedef struct Kalman {
    KalmanSettings settings;
    KalmanAxis roll, pitch;
    float yaw;
    bool started;
} Kalman;

void kalmanInit(Kalman *filter, const KalmanSettings *settings);
void kalmanUpdate(Kalman *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion kalmanQuaternion(const Kalman *filter);
/* The two axes' angles and the yaw sum as the sketch prints them (not clamped); singular at |roll| > 85 deg. */
ImuOwnAngles kalmanOwnAngles(const Kalman *filter);
/* One axis: a rate (deg/s) and a measured angle (deg). */
void kalmanAxisStep(KalmanAxis *axis, const KalmanSettings *settings, float rate, float measured, float dt);

#endif
