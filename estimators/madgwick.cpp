/* madgwick.cpp - see madgwick.h. The equations are those of S. Madgwick, "An efficient orientation filter for inertial
   and inertial/magnetic sensor arrays" (2010), IMU case: the objective f = q* g q - a with g = (0, 0, 1), its gradient
   J^T f, normalised and scaled by beta, subtracted from the gyro's quaternion rate. */
#include "madgwick.h"

#include "quaternion_filters.h"

#include <string.h>

const MadgwickSettings madgwickDefaultSettings = {0.1f, 512.0f, false, true};

static float fastInvSqrt(float x) {
    /* One Newton step from the 0x5f3759df guess. */
    const float half = 0.5f * x;
    uint32_t i;
    memcpy(&i, &x, sizeof(i));
    i = 0x5f3759dfUL - (i >> 1);
    float y;
    memcpy(&y, &i, sizeof(y));
    return y * (1.5f - half * y * y);
}

static float invSqrtFor(const MadgwickState *f, float x) { return f->settings.fastInvSqrt ? fastInvSqrt(x) : imuInvSqrt(x); }

void madgwickInit(MadgwickState *f, const MadgwickSettings *s) {
    f->settings = *s;
    f->q0 = 1.0f;
    f->q1 = f->q2 = f->q3 = 0.0f;
    f->invSampleFreq = 1.0f / s->sampleFreqHz;
    f->started = false;
}

void madgwickStartFromAccel(MadgwickState *f, ImuVector a) {
    const ImuQuaternion q = quatFromAccel(a);
    f->q0 = q.w;
    f->q1 = q.x;
    f->q2 = q.y;
    f->q3 = q.z;
    f->started = true;
}

void madgwickUpdateImuDt(MadgwickState *f, float gx, float gy, float gz, float ax, float ay, float az, float dt) {
    const ImuVector g = {gx, gy, gz}, a = {ax, ay, az};
    if (!imuVectorIsFinite(g) || !imuVectorIsFinite(a) || !imuIsFinite(dt)) return;
    const bool haveAccel = !imuVectorIsZero(a);
    if (f->settings.initFromAccel && !f->started) {
        if (haveAccel) madgwickStartFromAccel(f, a);
        return;
    }
    gx *= 0.0174533f; /* deg/s to rad/s, with the Arduino library's constant */
    gy *= 0.0174533f;
    gz *= 0.0174533f;
    float q0 = f->q0, q1 = f->q1, q2 = f->q2, q3 = f->q3;
    /* Quaternion rate from the gyro: 0.5 q (x) (0, w). */
    float qd0 = 0.5f * (-q1 * gx - q2 * gy - q3 * gz);
    float qd1 = 0.5f * (q0 * gx + q2 * gz - q3 * gy);
    float qd2 = 0.5f * (q0 * gy - q1 * gz + q3 * gx);
    float qd3 = 0.5f * (q0 * gz + q1 * gy - q2 * gx);
    if (haveAccel) {
        const float r = invSqrtFor(f, ax * ax + ay * ay + az * az);
        ax *= r;
        ay *= r;
        az *= r;
        /* Gradient J^T f of the objective, expanded (the Arduino library's arrangement of the same terms, assuming
           |q| = 1): f = [2(q1q3 - q0q2) - ax, 2(q0q1 + q2q3) - ay, 2(1/2 - q1^2 - q2^2) - az]. */
        const float q0q0 = q0 * q0, q1q1 = q1 * q1, q2q2 = q2 * q2, q3q3 = q3 * q3;
        float s0 = 4.0f * q0 * q2q2 + 2.0f * q2 * ax + 4.0f * q0 * q1q1 - 2.0f * q1 * ay;
        float s1 = 4.0f * q1 * q3q3 - 2.0f * q3 * ax + 4.0f * q0q0 * q1 - 2.0f * q0 * ay - 4.0f * q1 +
                   8.0f * q1 * q1q1 + 8.0f * q1 * q2q2 + 4.0f * q1 * az;
        float s2 = 4.0f * q0q0 * q2 + 2.0f * q0 * ax + 4.0f * q2 * q3q3 - 2.0f * q3 * ay - 4.0f * q2 +
                   8.0f * q2 * q1q1 + 8.0f * q2 * q2q2 + 4.0f * q2 * az;
        float s3 = 4.0f * q1q1 * q3 - 2.0f * q1 * ax + 4.0f * q2q2 * q3 - 2.0f * q2 * ay;
        const float n2 = s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3;
        if (n2 > 0.0f) { /* zero exactly at the optimum: no step */
            const float rs = invSqrtFor(f, n2);
            qd0 -= f->settings.beta * s0 * rs;
            qd1 -= f->settings.beta * s1 * rs;
            qd2 -= f->settings.beta * s2 * rs;
            qd3 -= f->settings.beta * s3 * rs;
        }
    }
    q0 += qd0 * dt;
    q1 += qd1 * dt;
    q2 += qd2 * dt;
    q3 += qd3 * dt;
    const float n2 = q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3;
    if (!(n2 > 1e-30f) || !imuIsFinite(n2)) {
        f->q0 = 1.0f;
        f->q1 = f->q2 = f->q3 = 0.0f;
        return;
    }
    const float rq = invSqrtFor(f, n2);
    f->q0 = q0 * rq;
    f->q1 = q1 * rq;
    f->q2 = q2 * rq;
    f->q3 = q3 * rq;
}

void madgwickUpdateImu(MadgwickState *f, float gx, float gy, float gz, float ax, float ay, float az) {
    madgwickUpdateImuDt(f, gx, gy, gz, ax, ay, az, f->invSampleFreq);
}

ImuQuaternion madgwickQuaternion(const MadgwickState *f) {
    ImuQuaternion q = {f->q0, f->q1, f->q2, f->q3};
    return q;
}

ImuOwnAngles madgwickOwnAngles(const MadgwickState *f) {
    ImuOwnAngles o;
    o.roll = madgwickArduinoRoll(f);
    o.pitch = madgwickArduinoPitch(f);
    o.yaw = madgwickArduinoYaw(f);
    o.hasYaw = true;
    o.singular = (float)fabsf((float)cosf(o.pitch * IMU_DEG_TO_RAD)) < IMU_SINGULAR_SIN;
    return o;
}

float madgwickArduinoRoll(const MadgwickState *f) {
    return (float)atan2f(f->q0 * f->q1 + f->q2 * f->q3, 0.5f - f->q1 * f->q1 - f->q2 * f->q2) * 57.29578f;
}

float madgwickArduinoPitch(const MadgwickState *f) {
    return (float)asinf(imuClamp(-2.0f * (f->q1 * f->q3 - f->q0 * f->q2), -1.0f, 1.0f)) * 57.29578f;
}

float madgwickArduinoYaw(const MadgwickState *f) {
    return (float)atan2f(f->q1 * f->q2 + f->q0 * f->q3, 0.5f - f->q2 * f->q2 - f->q3 * f->q3) * 57.29578f + 180.0f;
}
