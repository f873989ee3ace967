/*
 * MadgwickAHRS.h - Madgwick's gradient-descent orientation filter with the interface of Arduino's MadgwickAHRS
 * library (class Madgwick), which the course's sketches use:
 *
 *     #include <MadgwickAHRS.h>
 *     Madgwick filter;
 *     void setup() { filter.begin(25); }              // the rate at which update...() will be called, Hz
 *     void loop()  { filter.updateIMU(gx, gy, gz, ax, ay, az);  // deg/s, any accelerometer unit
 *                    float roll = filter.getRoll(); }            // degrees
 *
 * Clean-room implementation (imubench), written from S. Madgwick, "An efficient orientation filter for inertial and
 * inertial/magnetic sensor arrays" (2010 report): the quaternion rate of the gyro, minus beta times the normalised
 * gradient of the accelerometer (and magnetometer) objective function, integrated over the fixed step
 * 1 / sampleFrequency and renormalised. float throughout; inverse square roots are 1.0f / sqrtf(x).
 *
 * Quaternion q = (q0, q1, q2, q3) = (w, x, y, z): the sensor frame relative to the Earth frame (Earth z up, so a level
 * sensor at rest reads a = (0, 0, +1 g)). Starts at the identity. Angles (ZYX: yaw about z, then pitch about y, then
 * roll about x) are computed from q when first asked for after an update:
 *     roll  = atan2(q0 q1 + q2 q3, 0.5 - q1^2 - q2^2)
 *     pitch = asin(-2 (q1 q3 - q0 q2))
 *     yaw   = atan2(q1 q2 + q0 q3, 0.5 - q2^2 - q3^2)
 * getYaw() adds 180 degrees (0..360) as the original does; the ...Radians() getters do not.
 */
#ifndef IMUBENCH_COMPAT_MADGWICKAHRS_H
#define IMUBENCH_COMPAT_MADGWICKAHRS_H

class Madgwick {
  public:
    /* beta = 0.1, 512 Hz until begin(), identity quaternion. */
    Madgwick(void);

    /* The rate at which update()/updateIMU() are called: each call integrates 1 / sampleFrequency seconds. */
    void begin(float sampleFrequency) { invSampleFreq = 1.0f / sampleFrequency; }

    /* 9 axes: gyro in deg/s, accelerometer and magnetometer in any unit (both are normalised). A magnetometer of
       exactly (0, 0, 0) runs updateIMU() instead; an accelerometer of (0, 0, 0) skips the whole correction. */
    void update(float gx, float gy, float gz, float ax, float ay, float az, float mx, float my, float mz);

    /* 6 axes: gyro in deg/s (converted with 0.0174533 rad/deg), accelerometer in any unit (normalised). An
       accelerometer of exactly (0, 0, 0) skips the correction (gyro only). */
    void updateIMU(float gx, float gy, float gz, float ax, float ay, float az);

    /* Degrees; yaw in 0..360 (the ZYX yaw + 180). */
    float getRoll() {
        if (!anglesComputed) computeAngles();
        return roll * 57.29578f;
    }
    float getPitch() {
        if (!anglesComputed) computeAngles();
        return pitch * 57.29578f;
    }
    float getYaw() {
        if (!anglesComputed) computeAngles();
        return yaw * 57.29578f + 180.0f;
    }
    /* Radians; yaw in -pi..pi (no offset). */
    float getRollRadians() {
        if (!anglesComputed) computeAngles();
        return roll;
    }
    float getPitchRadians() {
        if (!anglesComputed) computeAngles();
        return pitch;
    }
    float getYawRadians() {
        if (!anglesComputed) computeAngles();
        return yaw;
    }

    /* imubench extension (not in the original library): the quaternion (w, x, y, z). */
    void getQuaternion(float* w, float* x, float* y, float* z) const {
        *w = q0;
        *x = q1;
        *y = q2;
        *z = q3;
    }

  private:
    void computeAngles();
    void integrate(float qDot0, float qDot1, float qDot2, float qDot3);

    float beta; /* 2 x the proportional gain; no setter in the original */
    float q0, q1, q2, q3;
    float invSampleFreq;
    float roll, pitch, yaw; /* radians, valid when anglesComputed */
    char anglesComputed;
};

#endif
