/* gyro_integration.cpp - see gyro_integration.h */
#include "gyro_integration.h"

#include "accel_tilt.h"

const GyroEulerSettings gyroEulerDefaultSettings = {true, true};
const GyroNaiveSettings gyroNaiveDefaultSettings = {false};

ImuEuler imuEulerRates(float rollDeg, float pitchDeg, ImuVector w) {
    const float r = rollDeg * IMU_DEG_TO_RAD, p = pitchDeg * IMU_DEG_TO_RAD;
    const float sp = sinf(p), cp = cosf(p), sr = sinf(r);
    float cr = cosf(r);
    if (cr >= 0.0f && cr < 1e-3f) cr = 1e-3f;
    if (cr < 0.0f && cr > -1e-3f) cr = -1e-3f;
    ImuEuler d;
    d.roll = w.x * cp + w.z * sp;
    d.yaw = (-w.x * sp + w.z * cp) / cr;
    d.pitch = w.y + (w.x * sp - w.z * cp) * (sr / cr);
    return d;
}

void gyroNaiveInit(GyroNaive *f) { gyroNaiveInitWith(f, &gyroNaiveDefaultSettings); }

void gyroNaiveInitWith(GyroNaive *f, const GyroNaiveSettings *s) {
    f->settings = *s;
    f->roll = f->pitch = f->yaw = 0.0f;
}

void gyroNaiveUpdate(GyroNaive *f, ImuVector g, float dt) {
    if (!imuVectorIsFinite(g) || !imuIsFinite(dt)) return;
    f->roll += g.x * dt;
    f->pitch += g.y * dt;
    f->yaw += g.z * dt;
    if (f->settings.wrap) {
        f->roll = imuWrap180(f->roll);
        f->pitch = imuWrap180(f->pitch);
        f->yaw = imuWrap180(f->yaw);
    }
}

ImuOwnAngles gyroNaiveOwnAngles(const GyroNaive *f) {
    ImuOwnAngles o = imuOwnAnglesEuler(f->roll, f->pitch, f->yaw, true);
    o.singular = false;
    return o;
}

ImuQuaternion gyroNaiveQuaternion(const GyroNaive *f) {
    ImuEuler e = {f->roll, f->pitch, f->yaw};
    return imuEulerToQuaternion(e);
}

void gyroEulerInit(GyroEuler *f, const GyroEulerSettings *s) {
    f->settings = *s;
    f->roll = f->pitch = f->yaw = 0.0f;
}

void gyroEulerUpdate(GyroEuler *f, ImuVector g, ImuVector a, float dt) {
    if (!imuVectorIsFinite(g) || !imuIsFinite(dt)) return;
    float roll = f->roll, pitch = f->pitch;
    if (f->settings.useAccelAngles && !imuVectorIsZero(a)) accelTiltAngles(1, a, &roll, &pitch);
    const ImuEuler d = imuEulerRates(roll, pitch, g);
    f->roll += d.roll * dt;
    f->pitch += d.pitch * dt;
    f->yaw += d.yaw * dt;
    if (f->settings.wrap) {
        f->roll = imuWrap180(f->roll);
        f->pitch = imuWrap180(f->pitch);
        f->yaw = imuWrap180(f->yaw);
    }
}

ImuOwnAngles gyroEulerOwnAngles(const GyroEuler *f) { return imuOwnAnglesEuler(f->roll, f->pitch, f->yaw, true); }

ImuQuaternion gyroEulerQuaternion(const GyroEuler *f) {
    ImuEuler e = {f->roll, f->pitch, f->yaw};
    return imuEulerToQuaternion(e);
}
