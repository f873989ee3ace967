/*
 * lsm6ds3_driver.h - LSM6DS3 / LSM6DS3TR-C driver over an ImuBus.
 *
 * begin() checks WHO_AM_I (0x69, or 0x6A for the TR-C) and writes the register configuration of the settings; the
 * sensitivities follow the full scales written (datasheet DocID026899 table 3). Burst reads of the gyro (0x22) and
 * accelerometer (0x28) outputs assemble each int16 in the byte order the BLE bit of CTRL3_C selects, exactly as the
 * course's sketches do. Caller-owned state, no heap, float only.
 *
 * Bus check: every read of two bytes or more is counted in `bursts`, and in `identicalBursts` when all its bytes are
 * equal. That is what a chip with IF_INC off returns (the first register n times, e.g. OUTX_L_G six times, so the
 * three axes read equal); an output at exactly 0 on every axis also counts, so a few identical bursts are not proof,
 * identical bursts on every read are. lsm6ds3BusLooksStuck() says so.
 */
#ifndef IMUBENCH_LSM6DS3_DRIVER_H
#define IMUBENCH_LSM6DS3_DRIVER_H

#include <stdbool.h>
#include <stdint.h>

#include "imu_bus.h"

enum {
    LSM6DS3_ADDRESS_SA0_LOW = 0x6A,
    LSM6DS3_ADDRESS_SA0_HIGH = 0x6B,
    LSM6DS3_WHO_AM_I_VALUE = 0x69,
    LSM6DS3TRC_WHO_AM_I_VALUE = 0x6A
};

enum {
    LSM6DS3_REG_ORIENT_CFG_G = 0x0B,
    LSM6DS3_REG_WHO_AM_I = 0x0F,
    LSM6DS3_REG_CTRL1_XL = 0x10,
    LSM6DS3_REG_CTRL2_G = 0x11,
    LSM6DS3_REG_CTRL3_C = 0x12,
    LSM6DS3_REG_CTRL4_C = 0x13,
    LSM6DS3_REG_CTRL5_C = 0x14,
    LSM6DS3_REG_CTRL6_C = 0x15,
    LSM6DS3_REG_CTRL7_G = 0x16,
    LSM6DS3_REG_CTRL8_XL = 0x17,
    LSM6DS3_REG_CTRL9_XL = 0x18,
    LSM6DS3_REG_CTRL10_C = 0x19,
    LSM6DS3_REG_STATUS = 0x1E,
    LSM6DS3_REG_OUT_TEMP_L = 0x20,
    LSM6DS3_REG_OUTX_L_G = 0x22,
    LSM6DS3_REG_OUTX_L_XL = 0x28
};

/* STATUS_REG bits */
enum { LSM6DS3_STATUS_XLDA = 0x01, LSM6DS3_STATUS_GDA = 0x02, LSM6DS3_STATUS_TDA = 0x04 };

typedef enum Lsm6ds3Result {
    LSM6DS3_OK = 0,
    LSM6DS3_ERROR_BUS = -1,     /* no acknowledge */
    LSM6DS3_ERROR_WHO_AM_I = -2 /* the device at the address is not an LSM6DS3 */
} Lsm6ds3Result;

/* The registers begin() writes, in this order: CTRL3_C first (it sets the byte order and auto-increment). */
typedef struct Lsm6ds3Settings {
    uint8_t address;      /* I2C address: 0x6A (SA0 low, the Grove board) */
    uint8_t ctrl3_c;      /* 0x06: IF_INC + BLE (values read as byte0 << 8 | byte1) */
    uint8_t ctrl1_xl;     /* 0x64: 416 Hz, +-16 g, BW_XL 400 Hz */
    uint8_t ctrl2_g;      /* 0x6C: 416 Hz, +-2000 dps */
    uint8_t ctrl4_c;      /* 0x80: XL_BW_SCAL_ODR (anti-alias from BW_XL) */
    uint8_t ctrl5_c;      /* 0x00 */
    uint8_t ctrl6_c;      /* 0x00: accelerometer high-performance */
    uint8_t ctrl7_g;      /* 0x00: gyro high-performance, no high-pass */
    uint8_t ctrl8_xl;     /* 0x00: no LPF2 / high-pass */
    uint8_t ctrl9_xl;     /* 0x38: accelerometer X, Y, Z enabled */
    uint8_t ctrl10_c;     /* 0x38: gyro X, Y, Z enabled */
    uint8_t orient_cfg_g; /* 0x00: gyro axes as the chip's */
    /* The gyro sensitivity the conversions use, mdps/LSB: 0 (default) the datasheet's for the full scale written
       (70 at +-2000 dps); else this value, e.g. the "computed" 2 x 2000 / 2^16 = 61.04 of course §6.2.2, to show
       what the wrong one does to the angles. */
    float gyroSensitivityMdpsLsb;
} Lsm6ds3Settings;

/* The rig sketch's configuration (course annex, FACTS). */
extern const Lsm6ds3Settings lsm6ds3DefaultSettings;

typedef struct Lsm6ds3 {
    /* "private": set by begin() */
    ImuBus bus;
    Lsm6ds3Settings settings;
    uint8_t whoAmI;
    bool msbFirst;       /* BLE: MSB at the lower address */
    float gyroDpsPerLsb; /* from FS_G / FS_125, or settings.gyroSensitivityMdpsLsb */
    float accelGPerLsb;  /* from FS_XL */
    float tempLsbPerC;   /* 16, or 256 on the TR-C */
    /* bus check since begin() (saturating counters) */
    uint32_t bursts;          /* reads of 2 bytes or more */
    uint32_t identicalBursts; /* ... whose bytes were all equal */
} Lsm6ds3;

/* Checks WHO_AM_I and writes the settings. */
Lsm6ds3Result lsm6ds3Begin(Lsm6ds3 *device, const ImuBus *bus, const Lsm6ds3Settings *settings);
Lsm6ds3Result lsm6ds3ReadStatus(Lsm6ds3 *device, uint8_t *status);
/* Raw int16 outputs X, Y, Z (one 6-byte burst). */
Lsm6ds3Result lsm6ds3ReadGyroRaw(Lsm6ds3 *device, int16_t raw[3]);
Lsm6ds3Result lsm6ds3ReadAccelRaw(Lsm6ds3 *device, int16_t raw[3]);
Lsm6ds3Result lsm6ds3ReadTempRaw(Lsm6ds3 *device, int16_t *raw);

/* True when at least 16 bursts were read and every one of them returned identical bytes (IF_INC off, or a bus stuck
 * at one value): the values read are not the chip's outputs. */
bool lsm6ds3BusLooksStuck(const Lsm6ds3 *device);

/* Conversions with the datasheet sensitivity of the configured full scale. */
float lsm6ds3GyroDps(const Lsm6ds3 *device, int16_t raw);
float lsm6ds3AccelG(const Lsm6ds3 *device, int16_t raw);
float lsm6ds3TempC(const Lsm6ds3 *device, int16_t raw);

/* Sensitivities of a full-scale setting. */
float lsm6ds3GyroSensitivity(uint8_t ctrl2_g);  /* dps/LSB */
float lsm6ds3AccelSensitivity(uint8_t ctrl1_xl); /* g/LSB */

#endif
