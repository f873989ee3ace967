/* calibration.cpp - see calibration.h */
#include "calibration.h"

const ImuCalibrationSettings imuCalibrationDefaultSettings = {500, true, true};

void imuCalibrationInit(ImuCalibration *c, const ImuCalibrationSettings *s) {
    c->settings = *s;
    for (uint8_t i = 0; i < 6; ++i) {
        c->sum[i] = 0;
        c->offset[i] = 0.0f;
    }
    c->count = 0;
    c->done = s->samples == 0;
}

bool imuCalibrationAdd(ImuCalibration *c, const int16_t g[3], const int16_t a[3], float accelLsbPerG) {
    if (c->done) return true;
    for (uint8_t i = 0; i < 3; ++i) {
        c->sum[i] += g[i];
        c->sum[3 + i] += a[i];
    }
    ++c->count;
    if (c->count < c->settings.samples) return false;
    for (uint8_t i = 0; i < 6; ++i) c->offset[i] = (float)c->sum[i] / (float)c->count;
    if (c->settings.rectifyGravityZ) c->offset[5] -= accelLsbPerG;
    if (!c->settings.calibrateAccel) c->offset[3] = c->offset[4] = c->offset[5] = 0.0f;
    c->done = true;
    return true;
}

void imuCalibrationApply(const ImuCalibration *c, const int16_t g[3], const int16_t a[3], float go[3], float ao[3]) {
    for (uint8_t i = 0; i < 3; ++i) {
        go[i] = (float)g[i] - c->offset[i];
        ao[i] = (float)a[i] - c->offset[3 + i];
    }
}
