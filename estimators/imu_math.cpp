/* imu_math.cpp - see imu_math.h */
#include "imu_math.h"

#include <string.h>

const ImuQuaternion imuQuaternionIdentity = {1.0f, 0.0f, 0.0f, 0.0f};

ImuQuaternion imuQuaternionMultiply(ImuQuaternion a, ImuQuaternion b) {
    ImuQuaternion r;
    r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    r.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    r.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    r.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    return r;
}

ImuQuaternion imuQuaternionConjugate(ImuQuaternion q) {
    ImuQuaternion r = {q.w, -q.x, -q.y, -q.z};
    return r;
}

int imuIsFinite(float x) {
    /* Exponent bits all ones: NaN or infinity. */
    uint32_t bits;
    memcpy(&bits, &x, sizeof(bits));
    return (bits & 0x7F800000UL) != 0x7F800000UL;
}

ImuQuaternion imuQuaternionNormalise(ImuQuaternion q) {
    const float n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (!(n2 > 1e-30f) || !imuIsFinite(n2)) return imuQuaternionIdentity;
    const float r = imuInvSqrt(n2);
    ImuQuaternion o = {q.w * r, q.x * r, q.y * r, q.z * r};
    return o;
}

ImuVector imuQuaternionRotate(ImuQuaternion q, ImuVector v) {
    const ImuQuaternion p = {0.0f, v.x, v.y, v.z};
    const ImuQuaternion r = imuQuaternionMultiply(imuQuaternionMultiply(q, p), imuQuaternionConjugate(q));
    ImuVector o = {r.x, r.y, r.z};
    return o;
}

ImuVector imuQuaternionGravity(ImuQuaternion q) {
    /* Third row of R(q): R20, R21, R22. */
    ImuVector g;
    g.x = 2.0f * (q.x * q.z - q.w * q.y);
    g.y = 2.0f * (q.y * q.z + q.w * q.x);
    g.z = 1.0f - 2.0f * (q.x * q.x + q.y * q.y);
    return g;
}

ImuEuler imuQuaternionToEuler(ImuQuaternion q) {
    /* R = Rz Rx Ry: R21 = sin roll, R20 = -cos roll sin pitch, R22 = cos roll cos pitch,
       R01 = -sin yaw cos roll, R11 = cos yaw cos roll. */
    const float r21 = 2.0f * (q.y * q.z + q.w * q.x);
    const float r20 = 2.0f * (q.x * q.z - q.w * q.y);
    const float r22 = 1.0f - 2.0f * (q.x * q.x + q.y * q.y);
    const float r01 = 2.0f * (q.x * q.y - q.w * q.z);
    const float r11 = 1.0f - 2.0f * (q.x * q.x + q.z * q.z);
    ImuEuler e;
    e.roll = (float)asinf(imuClamp(r21, -1.0f, 1.0f)) * IMU_RAD_TO_DEG;
    if (r01 * r01 + r11 * r11 > 1e-12f) {
        e.pitch = (float)atan2f(-r20, r22) * IMU_RAD_TO_DEG;
        e.yaw = (float)atan2f(-r01, r11) * IMU_RAD_TO_DEG;
    } else {
        const float r00 = 1.0f - 2.0f * (q.y * q.y + q.z * q.z);
        const float r10 = 2.0f * (q.x * q.y + q.w * q.z);
        e.pitch = 0.0f;
        e.yaw = (float)atan2f(r10, r00) * IMU_RAD_TO_DEG;
    }
    return e;
}

ImuQuaternion imuEulerToQuaternion(ImuEuler e) {
    const float hr = 0.5f * e.roll * IMU_DEG_TO_RAD, hp = 0.5f * e.pitch * IMU_DEG_TO_RAD,
                hy = 0.5f * e.yaw * IMU_DEG_TO_RAD;
    const ImuQuaternion qz = {cosf(hy), 0.0f, 0.0f, sinf(hy)};
    const ImuQuaternion qx = {cosf(hr), sinf(hr), 0.0f, 0.0f};
    const ImuQuaternion qy = {cosf(hp), 0.0f, sinf(hp), 0.0f};
    return imuQuaternionMultiply(imuQuaternionMultiply(qz, qx), qy);
}

float imuWrap180(float d) {
    if (!imuIsFinite(d)) return 0.0f;
    if (d > -180.0f && d <= 180.0f) return d;
    d = fmodf(d + 180.0f, 360.0f);
    if (d <= 0.0f) d += 360.0f;
    return d - 180.0f;
}

float imuVectorNorm(ImuVector v) { return sqrtf(v.x * v.x + v.y * v.y + v.z * v.z); }

float imuInvSqrt(float x) { return 1.0f / sqrtf(x); }

float imuClamp(float x, float lo, float hi) { return x < lo ? lo : (x > hi ? hi : x); }
