/* accel_tilt.cpp - see accel_tilt.h */
#include "accel_tilt.h"

const AccelTiltSettings accelTiltDefaultSettings = {1};

void accelTiltInit(AccelTilt *f, const AccelTiltSettings *s) {
    f->settings = *s;
    if (f->settings.choice < 1 || f->settings.choice > 3) f->settings.choice = 1;
    f->roll = 0.0f;
    f->pitch = 0.0f;
    f->singular = false;
}

void accelTiltAngles(uint8_t choice, ImuVector a, float *roll, float *pitch) {
    const float rxz = sqrtf(a.x * a.x + a.z * a.z);
    const float ryz = sqrtf(a.y * a.y + a.z * a.z);
    const float sign = a.z >= 0.0f ? 1.0f : -1.0f;
    switch (choice) {
    case 2:
        *roll = atan2f(a.y, a.z);
        *pitch = atan2f(-a.x, ryz);
        break;
    case 3:
        *roll = atan2f(a.y, sign * rxz);
        *pitch = atan2f(-a.x, sign * ryz);
        break;
    default:
        *roll = atan2f(a.y, rxz);
        *pitch = atan2f(-a.x, a.z);
        break;
    }
    *roll *= IMU_RAD_TO_DEG;
    *pitch *= IMU_RAD_TO_DEG;
}

void accelTiltUpdate(AccelTilt *f, ImuVector a) {
    if (imuVectorIsZero(a)) return; /* free fall: no information */
    if (!imuVectorIsFinite(a)) return;
    accelTiltAngles(f->settings.choice, a, &f->roll, &f->pitch);
    f->singular = accelTiltSingular(f->settings.choice, a);
}

bool accelTiltSingular(uint8_t choice, ImuVector a) {
    const float n2 = a.x * a.x + a.y * a.y + a.z * a.z, k2 = IMU_SINGULAR_SIN * IMU_SINGULAR_SIN * n2;
    switch (choice) {
    case 2: return a.y * a.y + a.z * a.z < k2;
    case 3: return a.z * a.z < k2;
    default: return a.x * a.x + a.z * a.z < k2;
    }
}

ImuOwnAngles accelTiltOwnAngles(const AccelTilt *f) {
    ImuOwnAngles o;
    o.roll = f->roll;
    o.pitch = f->pitch;
    o.yaw = 0.0f;
    o.hasYaw = false;
    o.singular = f->singular;
    return o;
}

ImuQuaternion accelTiltQuaternion(const AccelTilt *f) {
    const float hr = 0.5f * f->roll * IMU_DEG_TO_RAD, hp = 0.5f * f->pitch * IMU_DEG_TO_RAD;
    const ImuQuaternion qx = {cosf(hr), sinf(hr), 0.0f, 0.0f};
    const ImuQuaternion qy = {cosf(hp), 0.0f, sinf(hp), 0.0f};
    /* choice 2 is pitch then roll; 1 and 3 roll then pitch */
    return f->settings.choice == 2 ? imuQuaternionMultiply(qy, qx) : imuQuaternionMultiply(qx, qy);
}
