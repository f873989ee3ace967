/*
 * vqf.h - a 6-axis orientation filter of the VQF class, written for this library from the published algorithm:
 * D. Laidig, T. Seel, "VQF: Highly accurate IMU orientation estimation with bias estimation and magnetic disturbance
 * rejection", Information Fusion 91 (2023) 187-204 (no magnetometer part here).
 *
 *   - strapdown integration of the bias-corrected gyro: qGyr, body -> an "almost inertial" frame I (exact exponential
 *     step, the actual dt);
 *   - the specific force rotated into I and low-passed there by a second-order Butterworth filter (cut-off
 *     f_c = sqrt(2) / (2 pi tauAcc)): in an inertial frame accelerations average out (velocity does not grow without
 *     bound) and gravity stays, so the filter sees through translation, tapping and vibration;
 *   - inclination correction: qInc (I -> world, Z up) is updated every sample by the smallest rotation that takes the
 *     filtered vector onto world Z; the output is qInc * qGyr (its heading is that of the gyro integral: arbitrary);
 *   - rest detection: gyro and accelerometer close to their own low-pass (Butterworth, restFilterTau) for restMinT;
 *   - gyro bias estimation, a Kalman filter on the 3-vector bias (deg/s) with covariance P: at rest the low-passed gyro
 *     measures the bias directly (sigma biasSigmaRest); in motion the inclination correction does, since a bias b
 *     makes the filtered vector turn at LP(R b) in the world frame (R = body -> world), so the correction rate of the
 *     horizontal axes, plus LP(R b_est), measures LP(R) b (sigma biasSigmaMotion); the vertical component, which the
 *     accelerometer cannot see, gets an artificial zero measurement weighted by biasVerticalForgettingFactor (it decays
 *     slowly instead of wandering); P grows by (0.1 deg/s)^2 per biasForgettingTime; estimates and innovations are
 *     clipped to biasClip.
 *
 * The low-pass filters are the bilinear-transform (prewarped) Butterworth realised as a state-variable filter, whose
 * states stay near the signal's size: in float, the direct form's coefficients for f_c = 0.075 Hz at 250 Hz would
 * lose the filter's DC gain to rounding. The filters are designed for settings.sampleRateHz (the sketch's f_ech);
 * the gyro integration uses the dt given. Float, no heap, caller-owned state (about 220 bytes).
 */
#ifndef IMUBENCH_VQF_H
#define IMUBENCH_VQF_H

#include <stdbool.h>

#include "imu_math.h"
#include "own_angles.h"

typedef struct VqfSettings {
    float sampleRateHz;          /* nominal sample rate the filters are designed for [Hz]: 250 */
    float tauAcc;                /* accelerometer low-pass time constant [s]: 3 (the paper's default) */
    bool restBiasEst;            /* bias estimation at rest: true */
    bool motionBiasEst;          /* bias estimation in motion: true */
    float biasSigmaInit;         /* initial bias uncertainty [deg/s]: 0.5 */
    float biasForgettingTime;    /* time for the uncertainty to grow from 0 to 0.1 deg/s [s]: 100 */
    float biasClip;              /* largest bias estimate and innovation [deg/s]: 2 */
    float biasSigmaMotion;       /* measurement sigma of the motion update [deg/s]: 0.5 (the paper: 0.1; with this
                                    library's measurement, 0.1 follows translation into the bias: 0.5 was chosen on the
                                    simulator catalogue and the BROAD development half together, docs/real-data.md) */
    float biasVerticalForgettingFactor; /* weight of the zero measurement of the vertical bias: 0.0001 */
    float biasSigmaRest;         /* measurement sigma of the rest update [deg/s]: 0.03 */
    float restMinT;              /* rest: conditions held this long [s]: 1.5 */
    float restFilterTau;         /* rest: low-pass time constant [s]: 0.5 */
    float restThGyr;             /* rest: |gyro - its low-pass| below [deg/s]: 2 */
    float restThAcc;             /* rest: |accel - its low-pass| below [m/s^2]: 0.5 */
} VqfSettings;

extern const VqfSettings vqfDefaultSettings;

/* One channel of a second-order low-pass (state-variable form). */
typedef struct VqfLowPass {
    float s1, s2;
} VqfLowPass;

typedef struct VqfLowPassCoeffs {
    float a1, a2, a3;
} VqfLowPassCoeffs;

typedef struct Vqf {
    VqfSettings settings;
    float ts;                        /* 1 / sampleRateHz [s] */
    VqfLowPassCoeffs accCoeffs, restCoeffs;
    float biasV, biasMotionW, biasVerticalW, biasRestW; /* (deg/s)^2 */
    ImuQuaternion qGyr;              /* body -> almost inertial frame */
    ImuQuaternion qInc;              /* almost inertial -> world (inclination correction) */
    VqfLowPass accLp[3];             /* specific force in the almost inertial frame [g] */
    VqfLowPass rLp[6];               /* rows x, y of R = body -> world */
    VqfLowPass rbLp[2];              /* x, y of R * bias [deg/s] */
    VqfLowPass restGyrLp[3];         /* deg/s */
    VqfLowPass restAccLp[3];         /* g */
    ImuVector bias;                  /* gyro bias estimate [deg/s] */
    float p[3][3];                   /* its covariance [(deg/s)^2] */
    float restTime;                  /* s the rest conditions have held */
    bool started;
    bool rest;                       /* diagnostics: rest detected at the last update */
} Vqf;

void vqfInit(Vqf *filter, const VqfSettings *settings);
void vqfUpdate(Vqf *filter, ImuVector gyroDps, ImuVector accelG, float dt);
ImuQuaternion vqfQuaternion(const Vqf *filter);
/* No conversion of its own in the course: the course convention of its quaternion (own_angles.h). */
ImuOwnAngles vqfOwnAngles(const Vqf *filter);
/* The gyro bias estimate [deg/s] and its standard deviation (the largest of the three axes) [deg/s]. */
ImuVector vqfBias(const Vqf *filter);
float vqfBiasSigma(const Vqf *filter);

#endif
