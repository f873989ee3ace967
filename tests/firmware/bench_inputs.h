/*
 * bench_inputs.h - one deterministic input sequence for the firmware estimators, built from integers so that the host
 * and the AVR compute bit-identical floats (integer to float conversions and scaling by powers of two are exact). The
 * cycle bench runs it on the ATmega328p under simavr; the host test runs it on the same library and compares.
 */
#ifndef IMUBENCH_BENCH_INPUTS_H
#define IMUBENCH_BENCH_INPUTS_H

#include <stdint.h>

#include "estimators/imu_math.h"

#define BENCH_STEPS 400
#define BENCH_DT 0.00390625f /* 1/256 s: exact in binary */

/* Sample i: a slow wobble of a few tens of deg/s and a tilted, slightly noisy gravity (g). */
static inline void benchInput(int32_t i, ImuVector *gyro, ImuVector *accel) {
    const int32_t a = (i * 37) % 161 - 80; /* -80..80 */
    const int32_t b = (i * 53) % 141 - 70;
    const int32_t c = (i * 29) % 121 - 60;
    gyro->x = (float)a * 0.25f;
    gyro->y = (float)b * 0.25f;
    gyro->z = (float)c * 0.125f;
    accel->x = -0.25f + (float)(c % 9) * 0.0078125f;
    accel->y = 0.375f + (float)(a % 7) * 0.0078125f;
    accel->z = 0.875f + (float)(b % 5) * 0.0078125f;
}

#endif
