/* mahony.cpp - see mahony.h */
#include "mahony.h"

const MahonySettings mahonyDefaultSettings = {0.5f, 0.0f};

void mahonyInit(Mahony *f, const MahonySettings *s) {
    f->settings = *s;
    f->q = imuQuaternionIdentity;
    f->integral.x = f->integral.y = f->integral.z = 0.0f;
}

void mahonyUpdate(Mahony *f, ImuVector g, ImuVector a, float dt) {
    if (!imuVectorIsFinite(g) || !imuVectorIsFinite(a) || !imuIsFinite(dt)) return;
    float gx = g.x * IMU_DEG_TO_RAD, gy = g.y * IMU_DEG_TO_RAD, gz = g.z * IMU_DEG_TO_RAD;
    const ImuQuaternion q = f->q;
    if (!imuVectorIsZero(a)) {
        const float r = imuInvSqrt(a.x * a.x + a.y * a.y + a.z * a.z);
        const float ax = a.x * r, ay = a.y * r, az = a.z * r;
        /* Predicted up direction in the body frame, and the error (measured x predicted). */
        const ImuVector v = imuQuaternionGravity(q);
        const float ex = ay * v.z - az * v.y, ey = az * v.x - ax * v.z, ez = ax * v.y - ay * v.x;
        if (f->settings.ki > 0.0f) {
            f->integral.x += f->settings.ki * ex * dt;
            f->integral.y += f->settings.ki * ey * dt;
            f->integral.z += f->settings.ki * ez * dt;
        } else {
            f->integral.x = f->integral.y = f->integral.z = 0.0f;
        }
        gx += f->settings.kp * ex + f->integral.x;
        gy += f->settings.kp * ey + f->integral.y;
        gz += f->settings.kp * ez + f->integral.z;
    }
    const float h = 0.5f * dt;
    ImuQuaternion n;
    n.w = q.w + (-q.x * gx - q.y * gy - q.z * gz) * h;
    n.x = q.x + (q.w * gx + q.y * gz - q.z * gy) * h;
    n.y = q.y + (q.w * gy - q.x * gz + q.z * gx) * h;
    n.z = q.z + (q.w * gz + q.x * gy - q.y * gx) * h;
    f->q = imuQuaternionNormalise(n);
}

ImuQuaternion mahonyQuaternion(const Mahony *f) { return f->q; }

ImuOwnAngles mahonyOwnAngles(const Mahony *f) { return imuOwnAnglesCourse(mahonyQuaternion(f), true); }
