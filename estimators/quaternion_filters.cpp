/* quaternion_filters.cpp - see quaternion_filters.h */
#include "quaternion_filters.h"

const QuatGyroSettings quatGyroDefaultSettings = {false};

ImuQuaternion quatFromAccel(ImuVector a) {
    const float n = imuVectorNorm(a);
    if (!(n > 0.0f) || !imuIsFinite(n)) return imuQuaternionIdentity;
    const float ax = a.x / n, ay = a.y / n, az = a.z / n;
    ImuQuaternion q;
    if (az >= 0.0f) {
        const float s = sqrtf(2.0f * (1.0f + az));
        q.w = 0.5f * s;
        q.x = ay / s;
        q.y = -ax / s;
        q.z = 0.0f;
    } else {
        const float s = sqrtf(2.0f * (1.0f - az));
        q.w = ay / s;
        q.x = 0.5f * s;
        q.y = 0.0f;
        q.z = ax / s;
    }
    return imuQuaternionNormalise(q);
}

ImuQuaternion quatIntegrate(ImuQuaternion q, ImuVector w, float dt) {
    const float h = 0.5f * dt;
    ImuQuaternion n;
    n.w = q.w + (-q.x * w.x - q.y * w.y - q.z * w.z) * h;
    n.x = q.x + (q.w * w.x + q.y * w.z - q.z * w.y) * h;
    n.y = q.y + (q.w * w.y - q.x * w.z + q.z * w.x) * h;
    n.z = q.z + (q.w * w.z + q.x * w.y - q.y * w.x) * h;
    return imuQuaternionNormalise(n);
}

void quatGyroInit(QuatGyro *f, const QuatGyroSettings *s) {
    f->settings = *s;
    f->q = imuQuaternionIdentity;
    f->started = false;
}

void quatGyroUpdate(QuatGyro *f, ImuVector g, ImuVector a, float dt) {
    if (!imuVectorIsFinite(g) || !imuIsFinite(dt)) return;
    if (f->settings.startFromAccel && !f->started) {
        if (imuVectorIsZero(a)) return;
        f->q = quatFromAccel(a);
        f->started = true;
        return;
    }
    ImuVector w = {g.x * IMU_DEG_TO_RAD, g.y * IMU_DEG_TO_RAD, g.z * IMU_DEG_TO_RAD};
    f->q = quatIntegrate(f->q, w, dt);
}

ImuQuaternion quatGyroQuaternion(const QuatGyro *f) { return f->q; }

void quatAccInit(QuatAcc *f) { f->q = imuQuaternionIdentity; }

void quatAccUpdate(QuatAcc *f, ImuVector a) {
    if (imuVectorIsZero(a)) return;
    if (!imuVectorIsFinite(a)) return;
    f->q = quatFromAccel(a);
}

ImuQuaternion quatAccQuaternion(const QuatAcc *f) { return f->q; }

ImuOwnAngles quatGyroOwnAngles(const QuatGyro *f) { return imuOwnAnglesCourse(quatGyroQuaternion(f), true); }

ImuOwnAngles quatAccOwnAngles(const QuatAcc *f) { return imuOwnAnglesCourse(quatAccQuaternion(f), false); }
