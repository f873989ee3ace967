/*
 * imu_math.h - the small float maths the estimators share: vectors, Hamilton quaternions (w, x, y, z) that rotate body
 * vectors into the world frame (Z up), and the course's Euler convention (§9.5.1, "LACET puis ROULIS puis TANGAGE"):
 * R = Rz(yaw) * Rx(roll) * Ry(pitch), angles in degrees, roll in [-90, 90], pitch and yaw in (-180, 180].
 * Portability: on AVR, avr-libc's sinf/atan2f/... are its double (32-bit) functions, so their results are cast back to
 * float wherever they meet a float expression (the build uses -Wdouble-promotion -Werror).
 */
#ifndef IMUBENCH_IMU_MATH_H
#define IMUBENCH_IMU_MATH_H

#include <math.h>
#include <stdint.h>

#define IMU_PI 3.14159265358979f
#define IMU_DEG_TO_RAD 0.0174532925199f
#define IMU_RAD_TO_DEG 57.2957795131f

typedef struct ImuVector {
    float x, y, z;
} ImuVector;

typedef struct ImuQuaternion {
    float w, x, y, z;
} ImuQuaternion;

typedef struct ImuEuler {
    float roll, pitch, yaw; /* degrees, course convention */
} ImuEuler;

extern const ImuQuaternion imuQuaternionIdentity;

ImuQuaternion imuQuaternionMultiply(ImuQuaternion a, ImuQuaternion b);
ImuQuaternion imuQuaternionConjugate(ImuQuaternion q);
/* Unit length; the identity if q is zero or not finite. */
ImuQuaternion imuQuaternionNormalise(ImuQuaternion q);
/* q * v * q^-1: a body vector in the world frame. */
ImuVector imuQuaternionRotate(ImuQuaternion q, ImuVector v);
/* The world's up axis (0, 0, 1) seen in the body frame: q^-1 * z * q. */
ImuVector imuQuaternionGravity(ImuQuaternion q);

/* Course-convention Euler angles of q; at gimbal lock (|cos roll| < 1e-6) pitch is 0 and yaw carries the turn. */
ImuEuler imuQuaternionToEuler(ImuQuaternion q);
ImuQuaternion imuEulerToQuaternion(ImuEuler e);

/* Angle wrapped into (-180, 180] degrees (course §10.4). */
float imuWrap180(float degrees);
float imuVectorNorm(ImuVector v);
/* 1 / sqrt(x) with sqrtf: on AVR faster than the bit trick, and defined behaviour everywhere. */
float imuInvSqrt(float x);
/* x limited to [lo, hi]. */
float imuClamp(float x, float lo, float hi);
/* True when x is neither NaN nor infinite. */
int imuIsFinite(float x);
/* True when every component of v is finite (imuIsFinite). */
static inline int imuVectorIsFinite(ImuVector v) { return imuIsFinite(v.x) && imuIsFinite(v.y) && imuIsFinite(v.z); }
/* True when every component of v is exactly 0 (an accelerometer that read nothing, or free fall: no direction). */
static inline int imuVectorIsZero(ImuVector v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

#endif
