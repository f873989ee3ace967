/*
 * Kalman.h - a one-axis angle Kalman filter with a gyro-bias state, with the interface of TKJ Electronics'
 * KalmanFilter Arduino library (class Kalman), which the course's sketches use once for roll and once for pitch:
 *
 *     #include <Kalman.h>
 *     Kalman kalmanX;
 *     void setup() { kalmanX.setAngle(accRoll); }
 *     void loop()  { float roll = kalmanX.getAngle(accRoll, gyroXrate, dt); }   // deg, deg/s, s
 *
 * Clean-room implementation (imubench), derived from the textbook two-state model, written from scratch:
 *     state x = [angle, bias]; the gyro measures rate + bias.
 *     predict  x = F x + B u   with F = [1 -dt; 0 1], B = [dt; 0], u = newRate
 *              P = F P F^T + Q dt,   Q = diag(Q_angle, Q_bias)
 *     update   z = newAngle, H = [1 0], S = H P H^T + R_measure, K = P H^T / S
 *              x += K (z - angle),   P = (I - K H) P
 * float throughout (no double arithmetic on the AVR).
 */
#ifndef IMUBENCH_COMPAT_KALMAN_H
#define IMUBENCH_COMPAT_KALMAN_H

class Kalman {
  public:
    /* Q_angle 0.001, Q_bias 0.003, R_measure 0.03; angle and bias 0; P = 0 (the starting angle is taken as known:
       call setAngle() with the first measured angle). */
    Kalman();

    /* One step: newAngle the measured angle (deg, e.g. from the accelerometer), newRate the gyro rate (deg/s), dt the
       time since the last call (s). Returns the filtered angle (deg). */
    float getAngle(float newAngle, float newRate, float dt);

    void setAngle(float angle); /* sets the starting angle */
    float getRate();            /* the last bias-corrected rate, newRate - bias (deg/s) */

    /* Tuning. */
    void setQangle(float Q_angle);
    void setQbias(float Q_bias);
    void setRmeasure(float R_measure);
    float getQangle();
    float getQbias();
    float getRmeasure();

  private:
    float Q_angle;   /* process noise of the angle, per second */
    float Q_bias;    /* process noise of the gyro bias, per second */
    float R_measure; /* variance of the angle measurement */

    float angle; /* state: the angle (deg) */
    float bias;  /* state: the gyro bias (deg/s) */
    float rate;  /* newRate - bias of the last step */

    float P[2][2]; /* error covariance of [angle, bias] */
};

#endif
