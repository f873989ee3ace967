/*
 * MadgwickAHRS.cpp - see MadgwickAHRS.h. Clean-room implementation (imubench) from Madgwick's 2010 report.
 *
 * Notation: q = (q0, q1, q2, q3) rotates sensor-frame vectors into the Earth frame. The filter minimises
 *     f(q) = q* (x) d (x) q - s
 * for the Earth-frame reference d and the normalised sensor reading s, by one normalised gradient step per sample:
 *     qDot = 0.5 q (x) (0, w)  -  beta * J^T f / |J^T f|,     q += qDot * dt,     q /= |q|.
 *
 * Gravity, d = (0, 0, 1):
 *     f_g = [ 2(q1q3 - q0q2) - ax,  2(q0q1 + q2q3) - ay,  2(1/2 - q1^2 - q2^2) - az ]
 *     J_g = [ -2q2   2q3  -2q0   2q1 ]
 *           [  2q1   2q0   2q3   2q2 ]
 *           [   0   -4q1  -4q2    0  ]
 * Magnetic field, d = (bx, 0, bz), where b is the measured field turned into the Earth frame (h = q (x) m (x) q*)
 * with its horizontal part put on the x axis: bx = |(hx, hy)|, bz = hz:
 *     f_b = [ 2bx(1/2 - q2^2 - q3^2) + 2bz(q1q3 - q0q2) - mx,
 *             2bx(q1q2 - q0q3)       + 2bz(q0q1 + q2q3) - my,
 *             2bx(q0q2 + q1q3)       + 2bz(1/2 - q1^2 - q2^2) - mz ]
 *     J_b = [ -2bz q2            2bz q3             -4bx q2 - 2bz q0   -4bx q3 + 2bz q1 ]
 *           [ -2bx q3 + 2bz q1   2bx q2 + 2bz q0     2bx q1 + 2bz q3   -2bx q0 + 2bz q2 ]
 *           [  2bx q2            2bx q3 - 4bz q1     2bx q0 - 4bz q2    2bx q1          ]
 *
 * In updateIMU the product J_g^T f_g is expanded with |q| = 1 (q0^2 + q1^2 + q2^2 + q3^2 = 1 folds the a_z terms),
 * in the same arrangement as imubench's estimators/madgwick.cpp so that both give the same floats.
 */
#include "MadgwickAHRS.h"

#include <math.h>

#define MADGWICK_DEG_TO_RAD 0.0174533f

Madgwick::Madgwick(void)
    : beta(0.1f), q0(1.0f), q1(0.0f), q2(0.0f), q3(0.0f), invSampleFreq(1.0f / 512.0f), roll(0.0f), pitch(0.0f),
      yaw(0.0f), anglesComputed(0) {}

/* q += qDot * dt, then back to unit length (identity if it collapsed to zero). */
void Madgwick::integrate(float qDot0, float qDot1, float qDot2, float qDot3) {
    float w = q0 + qDot0 * invSampleFreq;
    float x = q1 + qDot1 * invSampleFreq;
    float y = q2 + qDot2 * invSampleFreq;
    float z = q3 + qDot3 * invSampleFreq;
    const float n2 = w * w + x * x + y * y + z * z;
    if (n2 > 1e-30f) {
        const float r = 1.0f / sqrtf(n2);
        q0 = w * r;
        q1 = x * r;
        q2 = y * r;
        q3 = z * r;
    } else {
        q0 = 1.0f;
        q1 = q2 = q3 = 0.0f;
    }
    anglesComputed = 0;
}

void Madgwick::updateIMU(float gx, float gy, float gz, float ax, float ay, float az) {
    gx *= MADGWICK_DEG_TO_RAD;
    gy *= MADGWICK_DEG_TO_RAD;
    gz *= MADGWICK_DEG_TO_RAD;

    /* Rate of the quaternion from the gyro: 0.5 q (x) (0, gx, gy, gz). */
    float qDot0 = 0.5f * (-q1 * gx - q2 * gy - q3 * gz);
    float qDot1 = 0.5f * (q0 * gx + q2 * gz - q3 * gy);
    float qDot2 = 0.5f * (q0 * gy - q1 * gz + q3 * gx);
    float qDot3 = 0.5f * (q0 * gz + q1 * gy - q2 * gx);

    if (!(ax == 0.0f && ay == 0.0f && az == 0.0f)) {
        const float ra = 1.0f / sqrtf(ax * ax + ay * ay + az * az);
        ax *= ra;
        ay *= ra;
        az *= ra;

        /* J_g^T f_g with |q| = 1. */
        const float q0q0 = q0 * q0, q1q1 = q1 * q1, q2q2 = q2 * q2, q3q3 = q3 * q3;
        const float s0 = 4.0f * q0 * q2q2 + 2.0f * q2 * ax + 4.0f * q0 * q1q1 - 2.0f * q1 * ay;
        const float s1 = 4.0f * q1 * q3q3 - 2.0f * q3 * ax + 4.0f * q0q0 * q1 - 2.0f * q0 * ay - 4.0f * q1 +
                         8.0f * q1 * q1q1 + 8.0f * q1 * q2q2 + 4.0f * q1 * az;
        const float s2 = 4.0f * q0q0 * q2 + 2.0f * q0 * ax + 4.0f * q2 * q3q3 - 2.0f * q3 * ay - 4.0f * q2 +
                         8.0f * q2 * q1q1 + 8.0f * q2 * q2q2 + 4.0f * q2 * az;
        const float s3 = 4.0f * q1q1 * q3 - 2.0f * q1 * ax + 4.0f * q2q2 * q3 - 2.0f * q2 * ay;

        const float sn2 = s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3;
        if (sn2 > 0.0f) { /* exactly 0 at the optimum: no step (and no 0 * inf) */
            const float rs = 1.0f / sqrtf(sn2);
            qDot0 -= beta * s0 * rs;
            qDot1 -= beta * s1 * rs;
            qDot2 -= beta * s2 * rs;
            qDot3 -= beta * s3 * rs;
        }
    }
    integrate(qDot0, qDot1, qDot2, qDot3);
}

void Madgwick::update(float gx, float gy, float gz, float ax, float ay, float az, float mx, float my, float mz) {
    if (mx == 0.0f && my == 0.0f && mz == 0.0f) {
        updateIMU(gx, gy, gz, ax, ay, az);
        return;
    }
    gx *= MADGWICK_DEG_TO_RAD;
    gy *= MADGWICK_DEG_TO_RAD;
    gz *= MADGWICK_DEG_TO_RAD;

    float qDot0 = 0.5f * (-q1 * gx - q2 * gy - q3 * gz);
    float qDot1 = 0.5f * (q0 * gx + q2 * gz - q3 * gy);
    float qDot2 = 0.5f * (q0 * gy - q1 * gz + q3 * gx);
    float qDot3 = 0.5f * (q0 * gz + q1 * gy - q2 * gx);

    if (!(ax == 0.0f && ay == 0.0f && az == 0.0f)) {
        const float ra = 1.0f / sqrtf(ax * ax + ay * ay + az * az);
        ax *= ra;
        ay *= ra;
        az *= ra;
        const float rm = 1.0f / sqrtf(mx * mx + my * my + mz * mz);
        mx *= rm;
        my *= rm;
        mz *= rm;

        /* Products of the quaternion used below. */
        const float q0q1 = q0 * q1, q0q2 = q0 * q2, q0q3 = q0 * q3;
        const float q1q1 = q1 * q1, q1q2 = q1 * q2, q1q3 = q1 * q3;
        const float q2q2 = q2 * q2, q2q3 = q2 * q3, q3q3 = q3 * q3;

        /* The field in the Earth frame, h = R(q) m, rows of the rotation matrix. */
        const float hx = 2.0f * (mx * (0.5f - q2q2 - q3q3) + my * (q1q2 - q0q3) + mz * (q1q3 + q0q2));
        const float hy = 2.0f * (mx * (q1q2 + q0q3) + my * (0.5f - q1q1 - q3q3) + mz * (q2q3 - q0q1));
        const float hz = 2.0f * (mx * (q1q3 - q0q2) + my * (q2q3 + q0q1) + mz * (0.5f - q1q1 - q2q2));
        const float bx = sqrtf(hx * hx + hy * hy);
        const float bz = hz;

        /* Objective: gravity part and magnetic part. */
        const float fg0 = 2.0f * (q1q3 - q0q2) - ax;
        const float fg1 = 2.0f * (q0q1 + q2q3) - ay;
        const float fg2 = 2.0f * (0.5f - q1q1 - q2q2) - az;
        const float fb0 = 2.0f * bx * (0.5f - q2q2 - q3q3) + 2.0f * bz * (q1q3 - q0q2) - mx;
        const float fb1 = 2.0f * bx * (q1q2 - q0q3) + 2.0f * bz * (q0q1 + q2q3) - my;
        const float fb2 = 2.0f * bx * (q0q2 + q1q3) + 2.0f * bz * (0.5f - q1q1 - q2q2) - mz;

        /* Gradient J^T f, column by column of J = [J_g; J_b]. */
        const float bx2 = 2.0f * bx, bz2 = 2.0f * bz, bx4 = 4.0f * bx, bz4 = 4.0f * bz;
        const float s0 = -2.0f * q2 * fg0 + 2.0f * q1 * fg1 - bz2 * q2 * fb0 + (bz2 * q1 - bx2 * q3) * fb1 +
                         bx2 * q2 * fb2;
        const float s1 = 2.0f * q3 * fg0 + 2.0f * q0 * fg1 - 4.0f * q1 * fg2 + bz2 * q3 * fb0 +
                         (bx2 * q2 + bz2 * q0) * fb1 + (bx2 * q3 - bz4 * q1) * fb2;
        const float s2 = -2.0f * q0 * fg0 + 2.0f * q3 * fg1 - 4.0f * q2 * fg2 - (bx4 * q2 + bz2 * q0) * fb0 +
                         (bx2 * q1 + bz2 * q3) * fb1 + (bx2 * q0 - bz4 * q2) * fb2;
        const float s3 = 2.0f * q1 * fg0 + 2.0f * q2 * fg1 + (bz2 * q1 - bx4 * q3) * fb0 +
                         (bz2 * q2 - bx2 * q0) * fb1 + bx2 * q1 * fb2;

        const float sn2 = s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3;
        if (sn2 > 0.0f) {
            const float rs = 1.0f / sqrtf(sn2);
            qDot0 -= beta * s0 * rs;
            qDot1 -= beta * s1 * rs;
            qDot2 -= beta * s2 * rs;
            qDot3 -= beta * s3 * rs;
        }
    }
    integrate(qDot0, qDot1, qDot2, qDot3);
}

void Madgwick::computeAngles() {
    roll = atan2f(q0 * q1 + q2 * q3, 0.5f - q1 * q1 - q2 * q2);
    float sp = -2.0f * (q1 * q3 - q0 * q2);
    if (sp > 1.0f) sp = 1.0f; /* rounding can push a unit quaternion's term just past +-1: asin would be NaN */
    if (sp < -1.0f) sp = -1.0f;
    pitch = asinf(sp);
    yaw = atan2f(q1 * q2 + q0 * q3, 0.5f - q2 * q2 - q3 * q3);
    anglesComputed = 1;
}
