/* own_angles.cpp - see own_angles.h */
#include "own_angles.h"

ImuOwnAngles imuOwnAnglesEuler(float roll, float pitch, float yaw, bool hasYaw) {
    ImuOwnAngles o;
    o.roll = roll;
    o.pitch = pitch;
    o.yaw = hasYaw ? yaw : 0.0f;
    o.hasYaw = hasYaw;
    o.singular = (float)fabsf((float)cosf(roll * IMU_DEG_TO_RAD)) < IMU_SINGULAR_SIN;
    return o;
}

ImuOwnAngles imuOwnAnglesCourse(ImuQuaternion q, bool hasYaw) {
    const ImuEuler e = imuQuaternionToEuler(q);
    return imuOwnAnglesEuler(e.roll, e.pitch, e.yaw, hasYaw);
}
