/* complementary.cpp - see complementary.h */
#include "complementary.h"

#include "accel_tilt.h"

const ComplementarySettings complementaryDefaultSettings = {0.5f, 0.0f};
const RigBlendSettings rigBlendDefaultSettings = {0.9f};

float complementaryAlpha(float cutoffHz, float dt) {
    if (!(cutoffHz > 0.0f)) return 1.0f;
    const float tau = 1.0f / (2.0f * IMU_PI * cutoffHz);
    return tau / (tau + dt);
}

void complementaryInit(Complementary *f, const ComplementarySettings *s) {
    f->settings = *s;
    f->roll = f->pitch = f->yaw = 0.0f;
    f->started = false;
}

static bool validInputs(ImuVector g, ImuVector a, float dt) {
    return imuVectorIsFinite(g) && imuVectorIsFinite(a) && imuIsFinite(dt) && dt >= 0.0f;
}

void complementaryUpdate(Complementary *f, ImuVector g, ImuVector a, float dt) {
    if (!validInputs(g, a, dt)) return;
    const bool haveAccel = !imuVectorIsZero(a);
    float accRoll = f->roll, accPitch = f->pitch;
    if (haveAccel) accelTiltAngles(1, a, &accRoll, &accPitch);
    if (!f->started) {
        f->roll = accRoll;
        f->pitch = accPitch;
        f->started = haveAccel;
        return;
    }
    const ImuEuler d = imuEulerRates(f->roll, f->pitch, g);
    const float gyroRoll = f->roll + d.roll * dt, gyroPitch = f->pitch + d.pitch * dt;
    const float alpha = f->settings.alpha > 0.0f ? f->settings.alpha : complementaryAlpha(f->settings.cutoffHz, dt);
    const float k = haveAccel ? 1.0f - alpha : 0.0f;
    f->roll = imuWrap180(gyroRoll + k * imuWrap180(accRoll - gyroRoll));
    f->pitch = imuWrap180(gyroPitch + k * imuWrap180(accPitch - gyroPitch));
    f->roll = imuClamp(f->roll, -90.0f, 90.0f);
    f->yaw = imuWrap180(f->yaw + d.yaw * dt);
}

ImuOwnAngles complementaryOwnAngles(const Complementary *f) {
    return imuOwnAnglesEuler(f->roll, f->pitch, f->yaw, true);
}

ImuOwnAngles rigBlendOwnAngles(const RigBlend *f) { return imuOwnAnglesEuler(f->roll, f->pitch, f->yaw, true); }

ImuQuaternion complementaryQuaternion(const Complementary *f) {
    ImuEuler e = {f->roll, f->pitch, f->yaw};
    return imuEulerToQuaternion(e);
}

void rigBlendInit(RigBlend *f, const RigBlendSettings *s) {
    f->settings = *s;
    gyroNaiveInit(&f->gyro);
    f->roll = f->pitch = f->yaw = 0.0f;
}

void rigBlendUpdate(RigBlend *f, ImuVector g, ImuVector a, float dt) {
    if (!validInputs(g, a, dt)) return;
    gyroNaiveUpdate(&f->gyro, g, dt);
    float accRoll = 0.0f, accPitch = 0.0f;
    if (!imuVectorIsZero(a)) accelTiltAngles(1, a, &accRoll, &accPitch);
    const float w = f->settings.gyroWeight;
    f->roll = w * f->gyro.roll + (1.0f - w) * accRoll;
    f->pitch = w * f->gyro.pitch + (1.0f - w) * accPitch;
    f->yaw = f->gyro.yaw;
}

ImuQuaternion rigBlendQuaternion(const RigBlend *f) {
    ImuEuler e = {f->roll, f->pitch, f->yaw};
    return imuEulerToQuaternion(e);
}
