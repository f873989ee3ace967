/*
 * Kalman.cpp - see Kalman.h. Clean-room implementation (imubench) of the two-state angle / gyro-bias Kalman filter.
 */
#include "Kalman.h"

Kalman::Kalman()
    : Q_angle(0.001f), Q_bias(0.003f), R_measure(0.03f), angle(0.0f), bias(0.0f), rate(0.0f) {
    P[0][0] = 0.0f;
    P[0][1] = 0.0f;
    P[1][0] = 0.0f;
    P[1][1] = 0.0f;
}

float Kalman::getAngle(float newAngle, float newRate, float dt) {
    /* Predict the state: the angle moves by the bias-corrected rate, the bias stays. */
    rate = newRate - bias;
    angle += dt * rate;

    /* Predict the covariance, P = F P F^T + Q dt with F = [1 -dt; 0 1] (written out; P stays symmetric up to
       rounding, but both off-diagonal terms are carried as the model gives them). */
    const float p11 = P[1][1];
    P[0][0] += dt * (dt * p11 - P[0][1] - P[1][0] + Q_angle);
    P[0][1] -= dt * p11;
    P[1][0] -= dt * p11;
    P[1][1] += Q_bias * dt;

    /* Update with the measured angle: innovation y, its variance S, gain K = P H^T / S. */
    const float y = newAngle - angle;
    const float S = P[0][0] + R_measure;
    const float K0 = P[0][0] / S;
    const float K1 = P[1][0] / S;
    angle += K0 * y;
    bias += K1 * y;

    /* P = (I - K H) P: every row loses K_i times the first row of the prior P. */
    const float p00 = P[0][0];
    const float p01 = P[0][1];
    P[0][0] -= K0 * p00;
    P[0][1] -= K0 * p01;
    P[1][0] -= K1 * p00;
    P[1][1] -= K1 * p01;

    return angle;
}

void Kalman::setAngle(float newAngle) { angle = newAngle; }
float Kalman::getRate() { return rate; }

void Kalman::setQangle(float newQ_angle) { Q_angle = newQ_angle; }
void Kalman::setQbias(float newQ_bias) { Q_bias = newQ_bias; }
void Kalman::setRmeasure(float newR_measure) { R_measure = newR_measure; }

float Kalman::getQangle() { return Q_angle; }
float Kalman::getQbias() { return Q_bias; }
float Kalman::getRmeasure() { return R_measure; }
