/*
 * calibration.h - the course's calibration at rest (§6.4; the rig's sketch on button D4): average N raw samples with the
 * board still and flat, keep the means as offsets, and "rectify" Z so that it reads +1 g: the Z offset is the mean minus
 * one g in LSB. Raw int16 in, offsets in LSB (float), no heap.
 */
#ifndef IMUBENCH_CALIBRATION_H
#define IMUBENCH_CALIBRATION_H

#include <stdbool.h>
#include <stdint.h>

typedef struct ImuCalibrationSettings {
    uint16_t samples;     /* 500 on the rig (the course says 1000); 0: no calibration, offsets stay 0 */
    bool rectifyGravityZ; /* true: the board lies flat, Z up, during calibration */
    bool calibrateAccel;  /* true; false: gyro offsets only (the board may be tilted while it calibrates) */
} ImuCalibrationSettings;

extern const ImuCalibrationSettings imuCalibrationDefaultSettings;

typedef struct ImuCalibration {
    ImuCalibrationSettings settings;
    int32_t sum[6];    /* gyro X, Y, Z, accel X, Y, Z */
    uint16_t count;
    float offset[6];   /* LSB */
    bool done;
} ImuCalibration;

void imuCalibrationInit(ImuCalibration *cal, const ImuCalibrationSettings *settings);
/* Adds one sample; returns true once `samples` have been averaged (offsets ready). accelLsbPerG: 1 / sensitivity. */
bool imuCalibrationAdd(ImuCalibration *cal, const int16_t gyro[3], const int16_t accel[3], float accelLsbPerG);
/* Raw minus offsets, in LSB. */
void imuCalibrationApply(const ImuCalibration *cal, const int16_t gyro[3], const int16_t accel[3], float gyroOut[3],
                         float accelOut[3]);

#endif
