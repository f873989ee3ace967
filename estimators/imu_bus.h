/*
 * imu_bus.h - the byte bus the LSM6DS3 driver talks through (I2C-like: device address, register, bytes).
 *
 * On the board the Arduino Wire library implements it (see arduino/examples); in imubench the virtual chip does.
 * Both functions return true when the device acknowledged. No allocation, no exceptions.
 */
#ifndef IMUBENCH_IMU_BUS_H
#define IMUBENCH_IMU_BUS_H

#include <stdbool.h>
#include <stdint.h>

typedef struct ImuBus {
    void *context; /* passed back to the functions: the caller's bus object */
    /* Writes one register. */
    bool (*write)(void *context, uint8_t address, uint8_t reg, uint8_t value);
    /* Reads `count` bytes starting at register `reg` (the chip auto-increments when its IF_INC bit is set). */
    bool (*read)(void *context, uint8_t address, uint8_t reg, uint8_t count, uint8_t *buffer);
} ImuBus;

#endif
