/*
 * LSM6DS3.cpp - see LSM6DS3.h. Clean-room implementation (imubench) of the Seeed/SparkFun LSM6DS3 Arduino API,
 * written from its documented behaviour and the LSM6DS3 datasheet (ST DocID026899).
 */
#include "LSM6DS3.h"

#include <Arduino.h>
#include <Wire.h>

#ifndef BUFFER_LENGTH
#define BUFFER_LENGTH 32 /* the Wire library's receive buffer */
#endif

/* ---------------------------------------------------------------------------------------------------------------- */
/* LSM6DS3Core: the bus                                                                                              */
/* ---------------------------------------------------------------------------------------------------------------- */

LSM6DS3Core::LSM6DS3Core(uint8_t busType, uint8_t inputArg)
    : commInterface(busType), I2CAddress(0x6A), chipSelectPin(10), tempSensitivity(16) {
    if (commInterface == I2C_MODE)
        I2CAddress = inputArg;
    else
        chipSelectPin = inputArg;
}

status_t LSM6DS3Core::beginCore(void) {
    if (commInterface != I2C_MODE) return IMU_HW_ERROR; /* SPI is not implemented (no SPI chip on the bench) */
    Wire.begin();

    /* A few milliseconds for the chip's boot, as a busy loop (independent of the timer interrupt). */
    for (volatile uint16_t i = 0; i < 10000; i = i + 1) {
    }

    uint8_t id = 0;
    const status_t err = readRegister(&id, LSM6DS3_ACC_GYRO_WHO_AM_I_REG);
    if (err != IMU_SUCCESS) return IMU_HW_ERROR;
    if (id == LSM6DS3_ACC_GYRO_WHO_AM_I) {
        tempSensitivity = 16;
    } else if (id == LSM6DS3_C_ACC_GYRO_WHO_AM_I) {
        tempSensitivity = 256;
    } else {
        return IMU_HW_ERROR;
    }
    return IMU_SUCCESS;
}

status_t LSM6DS3Core::readRegisterRegion(uint8_t* outputPointer, uint8_t offset, uint8_t length) {
    uint8_t done = 0;
    status_t result = IMU_SUCCESS;
    if (commInterface != I2C_MODE) result = IMU_HW_ERROR;
    while (result == IMU_SUCCESS && done < length) {
        uint8_t chunk = (uint8_t)(length - done);
        if (chunk > BUFFER_LENGTH) chunk = BUFFER_LENGTH;
        /* Register address, STOP, then the read: the chip keeps the address pointer across the STOP. */
        Wire.beginTransmission(I2CAddress);
        Wire.write((uint8_t)(offset + done));
        if (Wire.endTransmission() != 0) {
            result = IMU_HW_ERROR;
            break;
        }
        const uint8_t got = Wire.requestFrom(I2CAddress, chunk);
        uint8_t n = 0;
        while (n < chunk && Wire.available()) {
            outputPointer[done + n] = (uint8_t)Wire.read();
            ++n;
        }
        done = (uint8_t)(done + n);
        if (got < chunk || n < chunk) result = IMU_HW_ERROR;
    }
    for (uint8_t i = done; i < length; ++i) outputPointer[i] = 0;
    return result;
}

status_t LSM6DS3Core::readRegister(uint8_t* outputPointer, uint8_t offset) {
    return readRegisterRegion(outputPointer, offset, 1);
}

status_t LSM6DS3Core::readRegisterInt16(int16_t* outputPointer, uint8_t offset) {
    uint8_t b[2];
    const status_t result = readRegisterRegion(b, offset, 2);
    *outputPointer = (int16_t)(uint16_t)((uint16_t)b[0] | ((uint16_t)b[1] << 8));
    return result;
}

status_t LSM6DS3Core::writeRegister(uint8_t offset, uint8_t dataToWrite) {
    if (commInterface != I2C_MODE) return IMU_HW_ERROR;
    Wire.beginTransmission(I2CAddress);
    Wire.write(offset);
    Wire.write(dataToWrite);
    return Wire.endTransmission() == 0 ? IMU_SUCCESS : IMU_HW_ERROR;
}

status_t LSM6DS3Core::embeddedPage(void) {
    return writeRegister(LSM6DS3_ACC_GYRO_FUNC_CFG_ACCESS, LSM6DS3_ACC_GYRO_FUNC_CFG_EN_ENABLED);
}

status_t LSM6DS3Core::basePage(void) {
    return writeRegister(LSM6DS3_ACC_GYRO_FUNC_CFG_ACCESS, LSM6DS3_ACC_GYRO_FUNC_CFG_EN_DISABLED);
}

/* ---------------------------------------------------------------------------------------------------------------- */
/* LSM6DS3                                                                                                           */
/* ---------------------------------------------------------------------------------------------------------------- */

LSM6DS3::LSM6DS3(uint8_t busType, uint8_t inputArg) : LSM6DS3Core(busType, inputArg), allOnesCounter(0),
                                                      nonSuccessCounter(0) {
    settings.gyroEnabled = 1;
    settings.gyroRange = 2000;
    settings.gyroSampleRate = 416;
    settings.gyroBandWidth = 400;
    settings.gyroFifoEnabled = 1;
    settings.gyroFifoDecimation = 1;

    settings.accelEnabled = 1;
    settings.accelODROff = 1;
    settings.accelRange = 16;
    settings.accelSampleRate = 416;
    settings.accelBandWidth = 100;
    settings.accelFifoEnabled = 1;
    settings.accelFifoDecimation = 1;

    settings.tempEnabled = 1;
    settings.commMode = 1;

    settings.fifoThreshold = 3000;
    settings.fifoSampleRate = 10;
    settings.fifoModeWord = 0;
}

static uint8_t accelBits(const SensorSettings& s) {
    uint8_t v = 0;
    switch (s.accelBandWidth) {
        case 50: v |= LSM6DS3_ACC_GYRO_BW_XL_50Hz; break;
        case 100: v |= LSM6DS3_ACC_GYRO_BW_XL_100Hz; break;
        case 200: v |= LSM6DS3_ACC_GYRO_BW_XL_200Hz; break;
        default: v |= LSM6DS3_ACC_GYRO_BW_XL_400Hz; break;
    }
    switch (s.accelRange) {
        case 2: v |= LSM6DS3_ACC_GYRO_FS_XL_2g; break;
        case 4: v |= LSM6DS3_ACC_GYRO_FS_XL_4g; break;
        case 8: v |= LSM6DS3_ACC_GYRO_FS_XL_8g; break;
        default: v |= LSM6DS3_ACC_GYRO_FS_XL_16g; break;
    }
    switch (s.accelSampleRate) {
        case 13: v |= LSM6DS3_ACC_GYRO_ODR_XL_13Hz; break;
        case 26: v |= LSM6DS3_ACC_GYRO_ODR_XL_26Hz; break;
        case 52: v |= LSM6DS3_ACC_GYRO_ODR_XL_52Hz; break;
        case 208: v |= LSM6DS3_ACC_GYRO_ODR_XL_208Hz; break;
        case 416: v |= LSM6DS3_ACC_GYRO_ODR_XL_416Hz; break;
        case 833: v |= LSM6DS3_ACC_GYRO_ODR_XL_833Hz; break;
        case 1660: v |= LSM6DS3_ACC_GYRO_ODR_XL_1660Hz; break;
        case 3330: v |= LSM6DS3_ACC_GYRO_ODR_XL_3330Hz; break;
        case 6660: v |= LSM6DS3_ACC_GYRO_ODR_XL_6660Hz; break;
        default: v |= LSM6DS3_ACC_GYRO_ODR_XL_104Hz; break; /* 104, and the unknown 1666 / 3332 / 6664 */
    }
    return v;
}

static uint8_t gyroBits(const SensorSettings& s) {
    uint8_t v = 0;
    switch (s.gyroRange) {
        case 125: v |= LSM6DS3_ACC_GYRO_FS_125_ENABLED; break;
        case 245: v |= LSM6DS3_ACC_GYRO_FS_G_245dps; break;
        case 500: v |= LSM6DS3_ACC_GYRO_FS_G_500dps; break;
        case 1000: v |= LSM6DS3_ACC_GYRO_FS_G_1000dps; break;
        default: v |= LSM6DS3_ACC_GYRO_FS_G_2000dps; break;
    }
    switch (s.gyroSampleRate) {
        case 13: v |= LSM6DS3_ACC_GYRO_ODR_G_13Hz; break;
        case 26: v |= LSM6DS3_ACC_GYRO_ODR_G_26Hz; break;
        case 52: v |= LSM6DS3_ACC_GYRO_ODR_G_52Hz; break;
        case 208: v |= LSM6DS3_ACC_GYRO_ODR_G_208Hz; break;
        case 416: v |= LSM6DS3_ACC_GYRO_ODR_G_416Hz; break;
        case 833: v |= LSM6DS3_ACC_GYRO_ODR_G_833Hz; break;
        case 1660: v |= LSM6DS3_ACC_GYRO_ODR_G_1660Hz; break;
        default: v |= LSM6DS3_ACC_GYRO_ODR_G_104Hz; break;
    }
    return v;
}

status_t LSM6DS3::begin(void) {
    status_t result = beginCore();
    if (result != IMU_SUCCESS) return result;

    /* Accelerometer: CTRL1_XL, then the XL_BW_SCAL_ODR bit of CTRL4_C (read-modify-write). */
    result = writeRegister(LSM6DS3_ACC_GYRO_CTRL1_XL, settings.accelEnabled == 1 ? accelBits(settings) : 0);
    if (result != IMU_SUCCESS) return result;
    uint8_t ctrl4 = 0;
    result = readRegister(&ctrl4, LSM6DS3_ACC_GYRO_CTRL4_C);
    if (result != IMU_SUCCESS) return result;
    ctrl4 = (uint8_t)(ctrl4 & ~LSM6DS3_ACC_GYRO_BW_SCAL_ODR_ENABLED);
    if (settings.accelODROff == 1) ctrl4 |= LSM6DS3_ACC_GYRO_BW_SCAL_ODR_ENABLED;
    result = writeRegister(LSM6DS3_ACC_GYRO_CTRL4_C, ctrl4);
    if (result != IMU_SUCCESS) return result;

    /* Gyroscope: CTRL2_G. */
    result = writeRegister(LSM6DS3_ACC_GYRO_CTRL2_G, settings.gyroEnabled == 1 ? gyroBits(settings) : 0);

    /* Temperature: nothing to configure (always converted while a sensor runs). CTRL3_C is left at its reset value. */
    return result;
}

int16_t LSM6DS3::readRawInt16(uint8_t reg) {
    int16_t v = 0;
    const status_t err = readRegisterInt16(&v, reg);
    if (err != IMU_SUCCESS) {
        if (err == IMU_ALL_ONES_WARNING)
            ++allOnesCounter;
        else
            ++nonSuccessCounter;
    }
    return v;
}

int16_t LSM6DS3::readRawAccelX(void) { return readRawInt16(LSM6DS3_ACC_GYRO_OUTX_L_XL); }
int16_t LSM6DS3::readRawAccelY(void) { return readRawInt16(LSM6DS3_ACC_GYRO_OUTY_L_XL); }
int16_t LSM6DS3::readRawAccelZ(void) { return readRawInt16(LSM6DS3_ACC_GYRO_OUTZ_L_XL); }
int16_t LSM6DS3::readRawGyroX(void) { return readRawInt16(LSM6DS3_ACC_GYRO_OUTX_L_G); }
int16_t LSM6DS3::readRawGyroY(void) { return readRawInt16(LSM6DS3_ACC_GYRO_OUTY_L_G); }
int16_t LSM6DS3::readRawGyroZ(void) { return readRawInt16(LSM6DS3_ACC_GYRO_OUTZ_L_G); }
int16_t LSM6DS3::readRawTemp(void) { return readRawInt16(LSM6DS3_ACC_GYRO_OUT_TEMP_L); }

float LSM6DS3::calcAccel(int16_t input) {
    /* 0.061 mg/LSB at +-2 g, doubling with each range step: the range's half is the multiplier. */
    return (float)input * 0.061f * (float)(settings.accelRange >> 1) / 1000.0f;
}

float LSM6DS3::calcGyro(int16_t input) {
    /* 4.375 mdps/LSB at +-125 dps; 245 dps counts as twice 125 (8.75 mdps/LSB). */
    uint8_t divisor = (uint8_t)(settings.gyroRange / 125);
    if (settings.gyroRange == 245) divisor = 2;
    return (float)input * 4.375f * (float)divisor / 1000.0f;
}

float LSM6DS3::readFloatAccelX(void) { return calcAccel(readRawAccelX()); }
float LSM6DS3::readFloatAccelY(void) { return calcAccel(readRawAccelY()); }
float LSM6DS3::readFloatAccelZ(void) { return calcAccel(readRawAccelZ()); }
float LSM6DS3::readFloatGyroX(void) { return calcGyro(readRawGyroX()); }
float LSM6DS3::readFloatGyroY(void) { return calcGyro(readRawGyroY()); }
float LSM6DS3::readFloatGyroZ(void) { return calcGyro(readRawGyroZ()); }

float LSM6DS3::readTempC(void) { return (float)readRawTemp() / (float)tempSensitivity + 25.0f; }

float LSM6DS3::readTempF(void) { return readTempC() * 9.0f / 5.0f + 32.0f; }

/* ---------------------------------------------------------------------------------------------------------------- */
/* FIFO                                                                                                              */
/* ---------------------------------------------------------------------------------------------------------------- */

/* Decimation factor -> the 3-bit DEC_FIFO code (0: sensor not in the FIFO). */
static uint8_t decimationCode(uint8_t enabled, uint8_t factor) {
    if (enabled != 1) return 0;
    switch (factor) {
        case 2: return 2;
        case 3: return 3;
        case 4: return 4;
        case 8: return 5;
        case 16: return 6;
        case 32: return 7;
        default: return 1; /* 1 and anything unknown: no decimation */
    }
}

void LSM6DS3::fifoBegin(void) {
    const uint16_t threshold = settings.fifoThreshold & 0x0FFF;
    uint8_t odr;
    switch (settings.fifoSampleRate) {
        case 25: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_25Hz; break;
        case 50: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_50Hz; break;
        case 100: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_100Hz; break;
        case 200: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_200Hz; break;
        case 400: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_400Hz; break;
        case 800: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_800Hz; break;
        case 1600: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_1600Hz; break;
        case 3300: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_3300Hz; break;
        case 6600: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_6600Hz; break;
        default: odr = LSM6DS3_ACC_GYRO_ODR_FIFO_10Hz; break;
    }
    const uint8_t dec = (uint8_t)((decimationCode(settings.gyroFifoEnabled, settings.gyroFifoDecimation) << 3) |
                                  decimationCode(settings.accelFifoEnabled, settings.accelFifoDecimation));
    writeRegister(LSM6DS3_ACC_GYRO_FIFO_CTRL1, (uint8_t)(threshold & 0xFF));
    writeRegister(LSM6DS3_ACC_GYRO_FIFO_CTRL2, (uint8_t)(threshold >> 8));
    writeRegister(LSM6DS3_ACC_GYRO_FIFO_CTRL3, dec);
    writeRegister(LSM6DS3_ACC_GYRO_FIFO_CTRL4, 0);
    writeRegister(LSM6DS3_ACC_GYRO_FIFO_CTRL5, (uint8_t)(odr | (settings.fifoModeWord & 0x07)));
}

uint16_t LSM6DS3::fifoGetStatus(void) {
    uint8_t s[2] = {0, 0};
    readRegister(&s[0], LSM6DS3_ACC_GYRO_FIFO_STATUS1);
    readRegister(&s[1], LSM6DS3_ACC_GYRO_FIFO_STATUS2);
    return (uint16_t)(((uint16_t)s[1] << 8) | s[0]);
}

int16_t LSM6DS3::fifoRead(void) {
    uint8_t lo = 0, hi = 0;
    /* Two single reads: FIFO_DATA_OUT_L then _H pops one word whatever IF_INC says. */
    readRegister(&lo, LSM6DS3_ACC_GYRO_FIFO_DATA_OUT_L);
    readRegister(&hi, LSM6DS3_ACC_GYRO_FIFO_DATA_OUT_H);
    return (int16_t)(uint16_t)((uint16_t)lo | ((uint16_t)hi << 8));
}

void LSM6DS3::fifoClear(void) {
    /* Pops words until FIFO_EMPTY, or until no word is unread and the FIFO is not full (DIFF_FIFO = 0 also when all
       4096 words are taken, then FIFO_FULL is set), and at most 4096 words: a chip or a bus that never reports an
       empty FIFO must not hang the sketch. */
    for (uint16_t n = 0; n < 4096; ++n) {
        const uint16_t status = fifoGetStatus();
        if ((status & 0x1000) || (status & 0x2FFF) == 0) break;
        fifoRead();
    }
}

void LSM6DS3::fifoEnd(void) { writeRegister(LSM6DS3_ACC_GYRO_FIFO_CTRL5, LSM6DS3_ACC_GYRO_FIFO_MODE_BYPASS); }
