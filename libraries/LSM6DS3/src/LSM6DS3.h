/*
 * LSM6DS3.h - an Arduino driver for the ST LSM6DS3 / LSM6DS3TR-C accelerometer + gyroscope, API-compatible with the
 * Seeed Grove "Seeed Arduino LSM6DS3" library (itself derived from SparkFun's LSM6DS3 library), which is what the
 * course's sketches include:
 *
 *     #include "LSM6DS3.h"
 *     #include "Wire.h"
 *     LSM6DS3 myIMU(I2C_MODE, 0x6A);
 *     void setup() { Serial.begin(9600); if (myIMU.begin() != 0) Serial.println("Device error"); }
 *     void loop() { Serial.println(myIMU.readFloatAccelX(), 4); }
 *
 * Clean-room implementation (imubench): written from the documented API and from the LSM6DS3 datasheet's register map
 * (ST DocID026899), no code taken from the original libraries. See libraries/README.md for the differences.
 *
 * Layout as in the original: LSM6DS3Core does the bus (register reads and writes), LSM6DS3 adds the settings, begin(),
 * the raw/float readers and the FIFO helpers.
 *
 * Bus: I2C through the core's Wire library. SPI_MODE is accepted by the constructor but not implemented (the imubench
 * testbench has no SPI chip): begin() and every register access return IMU_HW_ERROR in that mode without touching
 * any pin.
 */
#ifndef IMUBENCH_COMPAT_LSM6DS3_H
#define IMUBENCH_COMPAT_LSM6DS3_H

#include <stdint.h>

#define I2C_MODE 0
#define SPI_MODE 1

/* Return values of every bus operation and of begin(). 0 is success, so `if (myIMU.begin() != 0)` reads an error. */
typedef enum {
    IMU_SUCCESS,
    IMU_HW_ERROR,
    IMU_NOT_SUPPORTED,
    IMU_GENERIC_ERROR,
    IMU_OUT_OF_BOUNDS,
    IMU_ALL_ONES_WARNING,
} status_t;

/* What begin() and fifoBegin() apply. Edit the fields of `myIMU.settings` before calling begin(). Ranges and rates are
   given in physical units (g, dps, Hz); a value the switch in begin() does not know falls back to the marked default. */
struct SensorSettings {
  public:
    /* Gyroscope */
    uint8_t gyroEnabled;         /* 1: CTRL2_G is written from the two fields below; 0: CTRL2_G = 0 (power-down) */
    uint16_t gyroRange;          /* dps: 125, 245, 500, 1000, 2000 (default and fallback 2000) */
    uint16_t gyroSampleRate;     /* Hz: 13, 26, 52, 104 (fallback), 208, 416 (default), 833, 1660 */
    uint16_t gyroBandWidth;      /* kept for compatibility (400); the LSM6DS3 gyro has no bandwidth field */
    uint8_t gyroFifoEnabled;     /* 1: fifoBegin() puts the gyro in the FIFO */
    uint8_t gyroFifoDecimation;  /* FIFO decimation factor: 1 (default), 2, 3, 4, 8, 16, 32 */

    /* Accelerometer */
    uint8_t accelEnabled;         /* 1: CTRL1_XL is written from the fields below; 0: CTRL1_XL = 0 (power-down) */
    uint8_t accelODROff;          /* 1 (default): CTRL4_C.XL_BW_SCAL_ODR set, i.e. accelBandWidth selects the filter */
    uint16_t accelRange;          /* g: 2, 4, 8, 16 (default and fallback 16) */
    uint16_t accelSampleRate;     /* Hz: 13, 26, 52, 104 (fallback), 208, 416 (default), 833, 1660, 3330, 6660.
                                     Quirk kept from the original: 1666, 3332 and 6664 are not recognised: 104 Hz. */
    uint16_t accelBandWidth;      /* Hz: 50, 100 (default), 200, 400 (fallback) */
    uint8_t accelFifoEnabled;     /* 1: fifoBegin() puts the accelerometer in the FIFO */
    uint8_t accelFifoDecimation;  /* FIFO decimation factor: 1 (default), 2, 3, 4, 8, 16, 32 */

    /* Temperature: always on in the chip; kept for compatibility (1) */
    uint8_t tempEnabled;

    /* Kept for compatibility (1); the bus is chosen by the constructor */
    uint8_t commMode;

    /* FIFO (fifoBegin()) */
    uint16_t fifoThreshold;  /* watermark in 16-bit words, 0..4095 (default 3000) */
    int16_t fifoSampleRate;  /* Hz: 10 (default and fallback), 25, 50, 100, 200, 400, 800, 1600, 3300, 6600 */
    uint8_t fifoModeWord;    /* FIFO_CTRL5.FIFO_MODE: 0 bypass (default), 1 FIFO, 3 continuous-to-FIFO,
                                4 bypass-to-continuous, 6 continuous */
};

/* ------------------------------------------------------------------------------------------------------------------
 * Registers (datasheet register map). Bank A = normal registers; the "embedded functions" bank is selected by
 * FUNC_CFG_ACCESS (embeddedPage()/basePage()).
 * ------------------------------------------------------------------------------------------------------------------ */
#define LSM6DS3_ACC_GYRO_TEST_PAGE 0x00
#define LSM6DS3_ACC_GYRO_RAM_ACCESS 0x01 /* the same register as FUNC_CFG_ACCESS */
#define LSM6DS3_ACC_GYRO_FUNC_CFG_ACCESS 0x01
#define LSM6DS3_ACC_GYRO_SENSOR_SYNC_TIME 0x04
#define LSM6DS3_ACC_GYRO_SENSOR_SYNC_TIME_FRAME 0x04
#define LSM6DS3_ACC_GYRO_SENSOR_SYNC_EN 0x05
#define LSM6DS3_ACC_GYRO_FIFO_CTRL1 0x06
#define LSM6DS3_ACC_GYRO_FIFO_CTRL2 0x07
#define LSM6DS3_ACC_GYRO_FIFO_CTRL3 0x08
#define LSM6DS3_ACC_GYRO_FIFO_CTRL4 0x09
#define LSM6DS3_ACC_GYRO_FIFO_CTRL5 0x0A
#define LSM6DS3_ACC_GYRO_ORIENT_CFG_G 0x0B
#define LSM6DS3_ACC_GYRO_REFERENCE_G 0x0C
#define LSM6DS3_ACC_GYRO_INT1_CTRL 0x0D
#define LSM6DS3_ACC_GYRO_INT2_CTRL 0x0E
#define LSM6DS3_ACC_GYRO_WHO_AM_I_REG 0x0F
#define LSM6DS3_ACC_GYRO_CTRL1_XL 0x10
#define LSM6DS3_ACC_GYRO_CTRL2_G 0x11
#define LSM6DS3_ACC_GYRO_CTRL3_C 0x12
#define LSM6DS3_ACC_GYRO_CTRL4_C 0x13
#define LSM6DS3_ACC_GYRO_CTRL5_C 0x14
#define LSM6DS3_ACC_GYRO_CTRL6_C 0x15
#define LSM6DS3_ACC_GYRO_CTRL6_G 0x15 /* the SparkFun name of CTRL6_C */
#define LSM6DS3_ACC_GYRO_CTRL7_G 0x16
#define LSM6DS3_ACC_GYRO_CTRL8_XL 0x17
#define LSM6DS3_ACC_GYRO_CTRL9_XL 0x18
#define LSM6DS3_ACC_GYRO_CTRL10_C 0x19
#define LSM6DS3_ACC_GYRO_MASTER_CONFIG 0x1A
#define LSM6DS3_ACC_GYRO_WAKE_UP_SRC 0x1B
#define LSM6DS3_ACC_GYRO_TAP_SRC 0x1C
#define LSM6DS3_ACC_GYRO_D6D_SRC 0x1D
#define LSM6DS3_ACC_GYRO_STATUS_REG 0x1E
#define LSM6DS3_ACC_GYRO_OUT_TEMP_L 0x20
#define LSM6DS3_ACC_GYRO_OUT_TEMP_H 0x21
#define LSM6DS3_ACC_GYRO_OUTX_L_G 0x22
#define LSM6DS3_ACC_GYRO_OUTX_H_G 0x23
#define LSM6DS3_ACC_GYRO_OUTY_L_G 0x24
#define LSM6DS3_ACC_GYRO_OUTY_H_G 0x25
#define LSM6DS3_ACC_GYRO_OUTZ_L_G 0x26
#define LSM6DS3_ACC_GYRO_OUTZ_H_G 0x27
#define LSM6DS3_ACC_GYRO_OUTX_L_XL 0x28
#define LSM6DS3_ACC_GYRO_OUTX_H_XL 0x29
#define LSM6DS3_ACC_GYRO_OUTY_L_XL 0x2A
#define LSM6DS3_ACC_GYRO_OUTY_H_XL 0x2B
#define LSM6DS3_ACC_GYRO_OUTZ_L_XL 0x2C
#define LSM6DS3_ACC_GYRO_OUTZ_H_XL 0x2D
#define LSM6DS3_ACC_GYRO_SENSORHUB1_REG 0x2E
#define LSM6DS3_ACC_GYRO_SENSORHUB2_REG 0x2F
#define LSM6DS3_ACC_GYRO_SENSORHUB3_REG 0x30
#define LSM6DS3_ACC_GYRO_SENSORHUB4_REG 0x31
#define LSM6DS3_ACC_GYRO_SENSORHUB5_REG 0x32
#define LSM6DS3_ACC_GYRO_SENSORHUB6_REG 0x33
#define LSM6DS3_ACC_GYRO_SENSORHUB7_REG 0x34
#define LSM6DS3_ACC_GYRO_SENSORHUB8_REG 0x35
#define LSM6DS3_ACC_GYRO_SENSORHUB9_REG 0x36
#define LSM6DS3_ACC_GYRO_SENSORHUB10_REG 0x37
#define LSM6DS3_ACC_GYRO_SENSORHUB11_REG 0x38
#define LSM6DS3_ACC_GYRO_SENSORHUB12_REG 0x39
#define LSM6DS3_ACC_GYRO_FIFO_STATUS1 0x3A
#define LSM6DS3_ACC_GYRO_FIFO_STATUS2 0x3B
#define LSM6DS3_ACC_GYRO_FIFO_STATUS3 0x3C
#define LSM6DS3_ACC_GYRO_FIFO_STATUS4 0x3D
#define LSM6DS3_ACC_GYRO_FIFO_DATA_OUT_L 0x3E
#define LSM6DS3_ACC_GYRO_FIFO_DATA_OUT_H 0x3F
#define LSM6DS3_ACC_GYRO_TIMESTAMP0_REG 0x40
#define LSM6DS3_ACC_GYRO_TIMESTAMP1_REG 0x41
#define LSM6DS3_ACC_GYRO_TIMESTAMP2_REG 0x42
#define LSM6DS3_ACC_GYRO_TIMESTAMP_L 0x49 /* STEP_TIMESTAMP_L */
#define LSM6DS3_ACC_GYRO_TIMESTAMP_H 0x4A /* STEP_TIMESTAMP_H */
#define LSM6DS3_ACC_GYRO_STEP_TIMESTAMP_L 0x49
#define LSM6DS3_ACC_GYRO_STEP_TIMESTAMP_H 0x4A
#define LSM6DS3_ACC_GYRO_STEP_COUNTER_L 0x4B
#define LSM6DS3_ACC_GYRO_STEP_COUNTER_H 0x4C
#define LSM6DS3_ACC_GYRO_SENSORHUB13_REG 0x4D
#define LSM6DS3_ACC_GYRO_SENSORHUB14_REG 0x4E
#define LSM6DS3_ACC_GYRO_SENSORHUB15_REG 0x4F
#define LSM6DS3_ACC_GYRO_SENSORHUB16_REG 0x50
#define LSM6DS3_ACC_GYRO_SENSORHUB17_REG 0x51
#define LSM6DS3_ACC_GYRO_SENSORHUB18_REG 0x52
#define LSM6DS3_ACC_GYRO_FUNC_SRC 0x53
#define LSM6DS3_ACC_GYRO_TAP_CFG 0x58
#define LSM6DS3_ACC_GYRO_TAP_CFG1 0x58 /* the SparkFun name of TAP_CFG */
#define LSM6DS3_ACC_GYRO_TAP_THS_6D 0x59
#define LSM6DS3_ACC_GYRO_INT_DUR2 0x5A
#define LSM6DS3_ACC_GYRO_WAKE_UP_THS 0x5B
#define LSM6DS3_ACC_GYRO_WAKE_UP_DUR 0x5C
#define LSM6DS3_ACC_GYRO_FREE_FALL 0x5D
#define LSM6DS3_ACC_GYRO_MD1_CFG 0x5E
#define LSM6DS3_ACC_GYRO_MD2_CFG 0x5F
#define LSM6DS3_ACC_GYRO_OUT_MAG_RAW_X_L 0x66
#define LSM6DS3_ACC_GYRO_OUT_MAG_RAW_X_H 0x67
#define LSM6DS3_ACC_GYRO_OUT_MAG_RAW_Y_L 0x68
#define LSM6DS3_ACC_GYRO_OUT_MAG_RAW_Y_H 0x69
#define LSM6DS3_ACC_GYRO_OUT_MAG_RAW_Z_L 0x6A
#define LSM6DS3_ACC_GYRO_OUT_MAG_RAW_Z_H 0x6B

/* Embedded-functions bank (after embeddedPage()) */
#define LSM6DS3_ACC_GYRO_SLV0_ADD 0x02
#define LSM6DS3_ACC_GYRO_SLV0_SUBADD 0x03
#define LSM6DS3_ACC_GYRO_SLAVE0_CONFIG 0x04
#define LSM6DS3_ACC_GYRO_SLV1_ADD 0x05
#define LSM6DS3_ACC_GYRO_SLV1_SUBADD 0x06
#define LSM6DS3_ACC_GYRO_SLAVE1_CONFIG 0x07
#define LSM6DS3_ACC_GYRO_SLV2_ADD 0x08
#define LSM6DS3_ACC_GYRO_SLV2_SUBADD 0x09
#define LSM6DS3_ACC_GYRO_SLAVE2_CONFIG 0x0A
#define LSM6DS3_ACC_GYRO_SLV3_ADD 0x0B
#define LSM6DS3_ACC_GYRO_SLV3_SUBADD 0x0C
#define LSM6DS3_ACC_GYRO_SLAVE3_CONFIG 0x0D
#define LSM6DS3_ACC_GYRO_DATAWRITE_SRC_MODE_SUB_SLV0 0x0E
#define LSM6DS3_ACC_GYRO_CONFIG_PEDO_THS_MIN 0x0F
#define LSM6DS3_ACC_GYRO_SM_STEP_THS 0x13
#define LSM6DS3_ACC_GYRO_PEDO_DEB_REG 0x14
#define LSM6DS3_ACC_GYRO_STEP_COUNT_DELTA 0x15
#define LSM6DS3_ACC_GYRO_MAG_SI_XX 0x24
#define LSM6DS3_ACC_GYRO_MAG_SI_XY 0x25
#define LSM6DS3_ACC_GYRO_MAG_SI_XZ 0x26
#define LSM6DS3_ACC_GYRO_MAG_SI_YX 0x27
#define LSM6DS3_ACC_GYRO_MAG_SI_YY 0x28
#define LSM6DS3_ACC_GYRO_MAG_SI_YZ 0x29
#define LSM6DS3_ACC_GYRO_MAG_SI_ZX 0x2A
#define LSM6DS3_ACC_GYRO_MAG_SI_ZY 0x2B
#define LSM6DS3_ACC_GYRO_MAG_SI_ZZ 0x2C
#define LSM6DS3_ACC_GYRO_MAG_OFFX_L 0x2D
#define LSM6DS3_ACC_GYRO_MAG_OFFX_H 0x2E
#define LSM6DS3_ACC_GYRO_MAG_OFFY_L 0x2F
#define LSM6DS3_ACC_GYRO_MAG_OFFY_H 0x30
#define LSM6DS3_ACC_GYRO_MAG_OFFZ_L 0x31
#define LSM6DS3_ACC_GYRO_MAG_OFFZ_H 0x32

/* ------------------------------------------------------------------------------------------------------------------
 * Field values, already shifted into place: OR them together and write the register.
 * ------------------------------------------------------------------------------------------------------------------ */
/* WHO_AM_I answers */
typedef enum {
    LSM6DS3_ACC_GYRO_WHO_AM_I = 0x69,   /* LSM6DS3 */
    LSM6DS3_C_ACC_GYRO_WHO_AM_I = 0x6A, /* LSM6DS3TR-C */
} LSM6DS3_ACC_GYRO_WHO_AM_I_t;

/* FUNC_CFG_ACCESS */
typedef enum {
    LSM6DS3_ACC_GYRO_RAM_PAGE_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_RAM_PAGE_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_RAM_PAGE_t;
typedef enum {
    LSM6DS3_ACC_GYRO_FUNC_CFG_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_FUNC_CFG_EN_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_FUNC_CFG_EN_t;

/* FIFO_CTRL2 */
typedef enum {
    LSM6DS3_ACC_GYRO_TIMER_PEDO_FIFO_DRDY_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TIMER_PEDO_FIFO_DRDY_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_TIMER_PEDO_FIFO_DRDY_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TIMER_PEDO_FIFO_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TIMER_PEDO_FIFO_EN_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_TIMER_PEDO_FIFO_EN_t;

/* FIFO_CTRL3 */
typedef enum {
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_DATA_NOT_IN_FIFO = 0x00,
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_NO_DECIMATION = 0x01,
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_DECIMATION_BY_2 = 0x02,
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_DECIMATION_BY_3 = 0x03,
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_DECIMATION_BY_4 = 0x04,
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_DECIMATION_BY_8 = 0x05,
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_DECIMATION_BY_16 = 0x06,
    LSM6DS3_ACC_GYRO_DEC_FIFO_XL_DECIMATION_BY_32 = 0x07,
} LSM6DS3_ACC_GYRO_DEC_FIFO_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_DATA_NOT_IN_FIFO = 0x00,
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_NO_DECIMATION = 0x08,
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_DECIMATION_BY_2 = 0x10,
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_DECIMATION_BY_3 = 0x18,
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_DECIMATION_BY_4 = 0x20,
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_DECIMATION_BY_8 = 0x28,
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_DECIMATION_BY_16 = 0x30,
    LSM6DS3_ACC_GYRO_DEC_FIFO_G_DECIMATION_BY_32 = 0x38,
} LSM6DS3_ACC_GYRO_DEC_FIFO_G_t;

/* FIFO_CTRL4 */
typedef enum {
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_DATA_NOT_IN_FIFO = 0x00,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_NO_DECIMATION = 0x01,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_DECIMATION_BY_2 = 0x02,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_DECIMATION_BY_3 = 0x03,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_DECIMATION_BY_4 = 0x04,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_DECIMATION_BY_8 = 0x05,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_DECIMATION_BY_16 = 0x06,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_DECIMATION_BY_32 = 0x07,
} LSM6DS3_ACC_GYRO_DEC_FIFO_SLV0_t;
typedef enum {
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_DATA_NOT_IN_FIFO = 0x00,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_NO_DECIMATION = 0x08,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_DECIMATION_BY_2 = 0x10,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_DECIMATION_BY_3 = 0x18,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_DECIMATION_BY_4 = 0x20,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_DECIMATION_BY_8 = 0x28,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_DECIMATION_BY_16 = 0x30,
    LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_DECIMATION_BY_32 = 0x38,
} LSM6DS3_ACC_GYRO_DEC_FIFO_SLV1_t;
typedef enum {
    LSM6DS3_ACC_GYRO_HI_DATA_ONLY_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_HI_DATA_ONLY_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_HI_DATA_ONLY_t;

/* FIFO_CTRL5 */
typedef enum {
    LSM6DS3_ACC_GYRO_FIFO_MODE_BYPASS = 0x00,
    LSM6DS3_ACC_GYRO_FIFO_MODE_FIFO = 0x01,
    LSM6DS3_ACC_GYRO_FIFO_MODE_STREAM = 0x02,       /* reserved code on the LSM6DS3 */
    LSM6DS3_ACC_GYRO_FIFO_MODE_STF = 0x03,          /* continuous until trigger, then FIFO */
    LSM6DS3_ACC_GYRO_FIFO_MODE_BTS = 0x04,          /* bypass until trigger, then continuous */
    LSM6DS3_ACC_GYRO_FIFO_MODE_DYN_STREAM = 0x05,   /* reserved code on the LSM6DS3 */
    LSM6DS3_ACC_GYRO_FIFO_MODE_DYN_STREAM_2 = 0x06, /* continuous: new samples overwrite the oldest */
    LSM6DS3_ACC_GYRO_FIFO_MODE_BTF = 0x07,          /* reserved code on the LSM6DS3 */
} LSM6DS3_ACC_GYRO_FIFO_MODE_t;
typedef enum {
    LSM6DS3_ACC_GYRO_ODR_FIFO_10Hz = 0x08,
    LSM6DS3_ACC_GYRO_ODR_FIFO_25Hz = 0x10,
    LSM6DS3_ACC_GYRO_ODR_FIFO_50Hz = 0x18,
    LSM6DS3_ACC_GYRO_ODR_FIFO_100Hz = 0x20,
    LSM6DS3_ACC_GYRO_ODR_FIFO_200Hz = 0x28,
    LSM6DS3_ACC_GYRO_ODR_FIFO_400Hz = 0x30,
    LSM6DS3_ACC_GYRO_ODR_FIFO_800Hz = 0x38,
    LSM6DS3_ACC_GYRO_ODR_FIFO_1600Hz = 0x40,
    LSM6DS3_ACC_GYRO_ODR_FIFO_3300Hz = 0x48,
    LSM6DS3_ACC_GYRO_ODR_FIFO_6600Hz = 0x50,
} LSM6DS3_ACC_GYRO_ODR_FIFO_t;

/* ORIENT_CFG_G */
typedef enum {
    LSM6DS3_ACC_GYRO_ORIENT_XYZ = 0x00,
    LSM6DS3_ACC_GYRO_ORIENT_XZY = 0x01,
    LSM6DS3_ACC_GYRO_ORIENT_YXZ = 0x02,
    LSM6DS3_ACC_GYRO_ORIENT_YZX = 0x03,
    LSM6DS3_ACC_GYRO_ORIENT_ZXY = 0x04,
    LSM6DS3_ACC_GYRO_ORIENT_ZYX = 0x05,
} LSM6DS3_ACC_GYRO_ORIENT_t;
typedef enum {
    LSM6DS3_ACC_GYRO_SIGN_Z_G_POSITIVE = 0x00,
    LSM6DS3_ACC_GYRO_SIGN_Z_G_NEGATIVE = 0x08,
} LSM6DS3_ACC_GYRO_SIGN_Z_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_SIGN_Y_G_POSITIVE = 0x00,
    LSM6DS3_ACC_GYRO_SIGN_Y_G_NEGATIVE = 0x10,
} LSM6DS3_ACC_GYRO_SIGN_Y_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_SIGN_X_G_POSITIVE = 0x00,
    LSM6DS3_ACC_GYRO_SIGN_X_G_NEGATIVE = 0x20,
} LSM6DS3_ACC_GYRO_SIGN_X_G_t;

/* INT1_CTRL */
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_DRDY_XL_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_DRDY_XL_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_INT1_DRDY_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_DRDY_G_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_DRDY_G_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_INT1_DRDY_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_BOOT_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_BOOT_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_INT1_BOOT_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_FTH_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_FTH_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_INT1_FTH_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_OVR_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_OVR_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_INT1_OVR_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_FSS5_DISABLED = 0x00, /* INT1_FULL_FLAG */
    LSM6DS3_ACC_GYRO_INT1_FSS5_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_INT1_FSS5_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_SIGN_MOT_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_SIGN_MOT_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_INT1_SIGN_MOT_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_PEDO_DISABLED = 0x00, /* INT1_STEP_DETECTOR */
    LSM6DS3_ACC_GYRO_INT1_PEDO_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_INT1_PEDO_t;

/* INT2_CTRL */
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_DRDY_XL_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_DRDY_XL_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_INT2_DRDY_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_DRDY_G_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_DRDY_G_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_INT2_DRDY_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_FTH_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_FTH_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_INT2_FTH_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_OVR_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_OVR_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_INT2_OVR_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_FSS5_DISABLED = 0x00, /* INT2_FULL_FLAG */
    LSM6DS3_ACC_GYRO_INT2_FSS5_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_INT2_FSS5_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_SIGN_MOT_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_SIGN_MOT_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_INT2_SIGN_MOT_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_PEDO_DISABLED = 0x00, /* INT2_STEP_DELTA */
    LSM6DS3_ACC_GYRO_INT2_PEDO_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_INT2_PEDO_t;

/* CTRL1_XL */
typedef enum {
    LSM6DS3_ACC_GYRO_BW_XL_400Hz = 0x00,
    LSM6DS3_ACC_GYRO_BW_XL_200Hz = 0x01,
    LSM6DS3_ACC_GYRO_BW_XL_100Hz = 0x02,
    LSM6DS3_ACC_GYRO_BW_XL_50Hz = 0x03,
} LSM6DS3_ACC_GYRO_BW_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_FS_XL_2g = 0x00,
    LSM6DS3_ACC_GYRO_FS_XL_16g = 0x04,
    LSM6DS3_ACC_GYRO_FS_XL_4g = 0x08,
    LSM6DS3_ACC_GYRO_FS_XL_8g = 0x0C,
} LSM6DS3_ACC_GYRO_FS_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_ODR_XL_POWER_DOWN = 0x00,
    LSM6DS3_ACC_GYRO_ODR_XL_13Hz = 0x10,
    LSM6DS3_ACC_GYRO_ODR_XL_26Hz = 0x20,
    LSM6DS3_ACC_GYRO_ODR_XL_52Hz = 0x30,
    LSM6DS3_ACC_GYRO_ODR_XL_104Hz = 0x40,
    LSM6DS3_ACC_GYRO_ODR_XL_208Hz = 0x50,
    LSM6DS3_ACC_GYRO_ODR_XL_416Hz = 0x60,
    LSM6DS3_ACC_GYRO_ODR_XL_833Hz = 0x70,
    LSM6DS3_ACC_GYRO_ODR_XL_1660Hz = 0x80,
    LSM6DS3_ACC_GYRO_ODR_XL_3330Hz = 0x90,
    LSM6DS3_ACC_GYRO_ODR_XL_6660Hz = 0xA0,
} LSM6DS3_ACC_GYRO_ODR_XL_t;

/* CTRL2_G */
typedef enum {
    LSM6DS3_ACC_GYRO_FS_125_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_FS_125_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_FS_125_t;
typedef enum {
    LSM6DS3_ACC_GYRO_FS_G_245dps = 0x00,
    LSM6DS3_ACC_GYRO_FS_G_500dps = 0x04,
    LSM6DS3_ACC_GYRO_FS_G_1000dps = 0x08,
    LSM6DS3_ACC_GYRO_FS_G_2000dps = 0x0C,
} LSM6DS3_ACC_GYRO_FS_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_ODR_G_POWER_DOWN = 0x00,
    LSM6DS3_ACC_GYRO_ODR_G_13Hz = 0x10,
    LSM6DS3_ACC_GYRO_ODR_G_26Hz = 0x20,
    LSM6DS3_ACC_GYRO_ODR_G_52Hz = 0x30,
    LSM6DS3_ACC_GYRO_ODR_G_104Hz = 0x40,
    LSM6DS3_ACC_GYRO_ODR_G_208Hz = 0x50,
    LSM6DS3_ACC_GYRO_ODR_G_416Hz = 0x60,
    LSM6DS3_ACC_GYRO_ODR_G_833Hz = 0x70,
    LSM6DS3_ACC_GYRO_ODR_G_1660Hz = 0x80,
} LSM6DS3_ACC_GYRO_ODR_G_t;

/* CTRL3_C */
typedef enum {
    LSM6DS3_ACC_GYRO_SW_RESET_NORMAL_MODE = 0x00,
    LSM6DS3_ACC_GYRO_SW_RESET_RESET_DEVICE = 0x01,
} LSM6DS3_ACC_GYRO_SW_RESET_t;
typedef enum {
    LSM6DS3_ACC_GYRO_BLE_LSB = 0x00,
    LSM6DS3_ACC_GYRO_BLE_MSB = 0x02,
} LSM6DS3_ACC_GYRO_BLE_t;
typedef enum {
    LSM6DS3_ACC_GYRO_IF_INC_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_IF_INC_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_IF_INC_t;
typedef enum {
    LSM6DS3_ACC_GYRO_SIM_4_WIRE = 0x00,
    LSM6DS3_ACC_GYRO_SIM_3_WIRE = 0x08,
} LSM6DS3_ACC_GYRO_SIM_t;
typedef enum {
    LSM6DS3_ACC_GYRO_PP_OD_PUSH_PULL = 0x00,
    LSM6DS3_ACC_GYRO_PP_OD_OPEN_DRAIN = 0x10,
} LSM6DS3_ACC_GYRO_PP_OD_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT_ACT_LEVEL_ACTIVE_HI = 0x00,
    LSM6DS3_ACC_GYRO_INT_ACT_LEVEL_ACTIVE_LO = 0x20,
} LSM6DS3_ACC_GYRO_INT_ACT_LEVEL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_BDU_CONTINUOS = 0x00, /* sic: the original's spelling */
    LSM6DS3_ACC_GYRO_BDU_CONTINUOUS = 0x00,
    LSM6DS3_ACC_GYRO_BDU_BLOCK_UPDATE = 0x40,
} LSM6DS3_ACC_GYRO_BDU_t;
typedef enum {
    LSM6DS3_ACC_GYRO_BOOT_NORMAL_MODE = 0x00,
    LSM6DS3_ACC_GYRO_BOOT_REBOOT_MODE = 0x80,
} LSM6DS3_ACC_GYRO_BOOT_t;

/* CTRL4_C */
typedef enum {
    LSM6DS3_ACC_GYRO_STOP_ON_FTH_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_STOP_ON_FTH_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_STOP_ON_FTH_t;
typedef enum {
    LSM6DS3_ACC_GYRO_I2C_DISABLE_I2C_AND_SPI = 0x00,
    LSM6DS3_ACC_GYRO_I2C_DISABLE_SPI_ONLY = 0x04,
} LSM6DS3_ACC_GYRO_I2C_DISABLE_t;
typedef enum {
    LSM6DS3_ACC_GYRO_DRDY_MSK_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_DRDY_MSK_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_DRDY_MSK_t;
typedef enum {
    LSM6DS3_ACC_GYRO_FIFO_TEMP_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_FIFO_TEMP_EN_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_FIFO_TEMP_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_ON_INT1_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_ON_INT1_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_INT2_ON_INT1_t;
typedef enum {
    LSM6DS3_ACC_GYRO_SLEEP_G_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_SLEEP_G_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_SLEEP_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_BW_SCAL_ODR_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_BW_SCAL_ODR_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_BW_SCAL_ODR_t;

/* CTRL5_C */
typedef enum {
    LSM6DS3_ACC_GYRO_ST_XL_NORMAL_MODE = 0x00,
    LSM6DS3_ACC_GYRO_ST_XL_POS_SIGN_TEST = 0x01,
    LSM6DS3_ACC_GYRO_ST_XL_NEG_SIGN_TEST = 0x02,
    LSM6DS3_ACC_GYRO_ST_XL_NA = 0x03,
} LSM6DS3_ACC_GYRO_ST_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_ST_G_NORMAL_MODE = 0x00,
    LSM6DS3_ACC_GYRO_ST_G_POS_SIGN_TEST = 0x04,
    LSM6DS3_ACC_GYRO_ST_G_NA = 0x08,
    LSM6DS3_ACC_GYRO_ST_G_NEG_SIGN_TEST = 0x0C,
} LSM6DS3_ACC_GYRO_ST_G_t;

/* CTRL6_C */
typedef enum {
    LSM6DS3_ACC_GYRO_LP_XL_DISABLED = 0x00, /* XL_HM_MODE = 0: high-performance mode on */
    LSM6DS3_ACC_GYRO_LP_XL_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_LP_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_LVL2_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_LVL2_EN_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_LVL2_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_LVL_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_LVL_EN_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_LVL_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TRIG_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TRIG_EN_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_TRIG_EN_t;

/* CTRL7_G */
typedef enum {
    LSM6DS3_ACC_GYRO_RND_STATUS_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_RND_STATUS_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_RND_STATUS_t;
typedef enum {
    LSM6DS3_ACC_GYRO_HPCF_G_0_0081Hz = 0x00,
    LSM6DS3_ACC_GYRO_HPCF_G_0_0324Hz = 0x10,
    LSM6DS3_ACC_GYRO_HPCF_G_2_07Hz = 0x20,
    LSM6DS3_ACC_GYRO_HPCF_G_16_32Hz = 0x30,
} LSM6DS3_ACC_GYRO_HPCF_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_HP_G_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_HP_G_EN_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_HP_G_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_LP_EN_DISABLED = 0x00, /* G_HM_MODE = 0: high-performance mode on */
    LSM6DS3_ACC_GYRO_LP_EN_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_LP_EN_t;

/* CTRL8_XL */
typedef enum {
    LSM6DS3_ACC_GYRO_LOW_PASS_ON_6D_OFF = 0x00,
    LSM6DS3_ACC_GYRO_LOW_PASS_ON_6D_ON = 0x01,
} LSM6DS3_ACC_GYRO_LOW_PASS_ON_6D_t;
typedef enum {
    LSM6DS3_ACC_GYRO_HP_SLOPE_XL_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_HP_SLOPE_XL_EN_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_HP_SLOPE_XL_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_HPCF_XL_DIV4 = 0x00, /* HP: ODR/4 (slope filter); LPF2: ODR/50 */
    LSM6DS3_ACC_GYRO_HPCF_XL_DIV100 = 0x20, /* ODR/100 */
    LSM6DS3_ACC_GYRO_HPCF_XL_DIV9 = 0x40,   /* ODR/9 */
    LSM6DS3_ACC_GYRO_HPCF_XL_DIV400 = 0x60, /* ODR/400 */
} LSM6DS3_ACC_GYRO_HPCF_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_LPF2_XL_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_LPF2_XL_EN_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_LPF2_XL_EN_t;

/* CTRL9_XL */
typedef enum {
    LSM6DS3_ACC_GYRO_XEN_XL_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_XEN_XL_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_XEN_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_YEN_XL_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_YEN_XL_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_YEN_XL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_ZEN_XL_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_ZEN_XL_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_ZEN_XL_t;

/* CTRL10_C */
typedef enum {
    LSM6DS3_ACC_GYRO_SIGN_MOTION_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_SIGN_MOTION_EN_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_SIGN_MOTION_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_PEDO_RST_STEP_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_PEDO_RST_STEP_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_PEDO_RST_STEP_t;
typedef enum {
    LSM6DS3_ACC_GYRO_FUNC_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_FUNC_EN_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_FUNC_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_XEN_G_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_XEN_G_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_XEN_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_YEN_G_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_YEN_G_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_YEN_G_t;
typedef enum {
    LSM6DS3_ACC_GYRO_ZEN_G_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_ZEN_G_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_ZEN_G_t;

/* MASTER_CONFIG */
typedef enum {
    LSM6DS3_ACC_GYRO_MASTER_ON_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_MASTER_ON_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_MASTER_ON_t;
typedef enum {
    LSM6DS3_ACC_GYRO_IRON_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_IRON_EN_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_IRON_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_PASS_THRU_MODE_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_PASS_THRU_MODE_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_PASS_THRU_MODE_t;
typedef enum {
    LSM6DS3_ACC_GYRO_PULL_UP_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_PULL_UP_EN_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_PULL_UP_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_START_CONFIG_XL_G_DRDY = 0x00,
    LSM6DS3_ACC_GYRO_START_CONFIG_EXT_INT2 = 0x10,
} LSM6DS3_ACC_GYRO_START_CONFIG_t;
typedef enum {
    LSM6DS3_ACC_GYRO_DATA_VAL_SEL_FIFO_XL_G_DRDY = 0x00,
    LSM6DS3_ACC_GYRO_DATA_VAL_SEL_FIFO_SHUB_DRDY = 0x40,
} LSM6DS3_ACC_GYRO_DATA_VAL_SEL_FIFO_t;
typedef enum {
    LSM6DS3_ACC_GYRO_DRDY_ON_INT1_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_DRDY_ON_INT1_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_DRDY_ON_INT1_t;

/* STATUS_REG */
typedef enum {
    LSM6DS3_ACC_GYRO_XLDA_NO_DATA_AVAIL = 0x00,
    LSM6DS3_ACC_GYRO_XLDA_DATA_AVAIL = 0x01,
} LSM6DS3_ACC_GYRO_XLDA_t;
typedef enum {
    LSM6DS3_ACC_GYRO_GDA_NO_DATA_AVAIL = 0x00,
    LSM6DS3_ACC_GYRO_GDA_DATA_AVAIL = 0x02,
} LSM6DS3_ACC_GYRO_GDA_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TDA_NO_DATA_AVAIL = 0x00,
    LSM6DS3_ACC_GYRO_TDA_DATA_AVAIL = 0x04,
} LSM6DS3_ACC_GYRO_TDA_t;
typedef enum {
    LSM6DS3_ACC_GYRO_EV_BOOT_NO_BOOT_RUNNING = 0x00,
    LSM6DS3_ACC_GYRO_EV_BOOT_BOOT_IS_RUNNING = 0x08,
} LSM6DS3_ACC_GYRO_EV_BOOT_t;

/* FIFO_STATUS2 */
typedef enum {
    LSM6DS3_ACC_GYRO_FIFO_EMPTY_FIFO_NOT_EMPTY = 0x00,
    LSM6DS3_ACC_GYRO_FIFO_EMPTY_FIFO_EMPTY = 0x10,
} LSM6DS3_ACC_GYRO_FIFO_EMPTY_t;
typedef enum {
    LSM6DS3_ACC_GYRO_FIFO_FULL_FIFO_NOT_FULL = 0x00,
    LSM6DS3_ACC_GYRO_FIFO_FULL_FIFO_FULL = 0x20,
} LSM6DS3_ACC_GYRO_FIFO_FULL_t;
typedef enum {
    LSM6DS3_ACC_GYRO_OVERRUN_NO_OVERRUN = 0x00,
    LSM6DS3_ACC_GYRO_OVERRUN_OVERRUN = 0x40,
} LSM6DS3_ACC_GYRO_OVERRUN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_WTM_BELOW_WTM = 0x00,
    LSM6DS3_ACC_GYRO_WTM_ABOVE_OR_EQUAL_WTM = 0x80,
} LSM6DS3_ACC_GYRO_WTM_t;

/* TAP_CFG */
typedef enum {
    LSM6DS3_ACC_GYRO_LIR_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_LIR_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_LIR_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TAP_Z_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TAP_Z_EN_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_TAP_Z_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TAP_Y_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TAP_Y_EN_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_TAP_Y_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TAP_X_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TAP_X_EN_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_TAP_X_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_SLOPE_FDS_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_SLOPE_FDS_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_SLOPE_FDS_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TILT_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TILT_EN_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_TILT_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_PEDO_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_PEDO_EN_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_PEDO_EN_t;
typedef enum {
    LSM6DS3_ACC_GYRO_TIMER_EN_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_TIMER_EN_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_TIMER_EN_t;

/* TAP_THS_6D */
typedef enum {
    LSM6DS3_ACC_GYRO_SIXD_THS_80_degree = 0x00,
    LSM6DS3_ACC_GYRO_SIXD_THS_70_degree = 0x20,
    LSM6DS3_ACC_GYRO_SIXD_THS_60_degree = 0x40,
    LSM6DS3_ACC_GYRO_SIXD_THS_50_degree = 0x60,
} LSM6DS3_ACC_GYRO_SIXD_THS_t;

/* WAKE_UP_THS */
typedef enum {
    LSM6DS3_ACC_GYRO_INACTIVITY_ON_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INACTIVITY_ON_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_INACTIVITY_ON_t;
typedef enum {
    LSM6DS3_ACC_GYRO_SINGLE_DOUBLE_TAP_SINGLE_TAP = 0x00,
    LSM6DS3_ACC_GYRO_SINGLE_DOUBLE_TAP_DOUBLE_TAP = 0x80,
} LSM6DS3_ACC_GYRO_SINGLE_DOUBLE_TAP_t;

/* MD1_CFG / MD2_CFG */
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_TIMER_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_TIMER_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_INT1_TIMER_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_TILT_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_TILT_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_INT1_TILT_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_6D_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_6D_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_INT1_6D_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_TAP_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_TAP_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_INT1_TAP_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_FF_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_FF_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_INT1_FF_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_WU_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_WU_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_INT1_WU_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_SINGLE_TAP_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_SINGLE_TAP_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_INT1_SINGLE_TAP_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT1_SLEEP_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT1_SLEEP_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_INT1_SLEEP_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_TIMER_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_TIMER_ENABLED = 0x01,
} LSM6DS3_ACC_GYRO_INT2_TIMER_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_TILT_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_TILT_ENABLED = 0x02,
} LSM6DS3_ACC_GYRO_INT2_TILT_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_6D_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_6D_ENABLED = 0x04,
} LSM6DS3_ACC_GYRO_INT2_6D_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_TAP_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_TAP_ENABLED = 0x08,
} LSM6DS3_ACC_GYRO_INT2_TAP_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_FF_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_FF_ENABLED = 0x10,
} LSM6DS3_ACC_GYRO_INT2_FF_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_WU_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_WU_ENABLED = 0x20,
} LSM6DS3_ACC_GYRO_INT2_WU_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_SINGLE_TAP_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_SINGLE_TAP_ENABLED = 0x40,
} LSM6DS3_ACC_GYRO_INT2_SINGLE_TAP_t;
typedef enum {
    LSM6DS3_ACC_GYRO_INT2_SLEEP_DISABLED = 0x00,
    LSM6DS3_ACC_GYRO_INT2_SLEEP_ENABLED = 0x80,
} LSM6DS3_ACC_GYRO_INT2_SLEEP_t;

/* ------------------------------------------------------------------------------------------------------------------
 * The bus layer.
 * ------------------------------------------------------------------------------------------------------------------ */
class LSM6DS3Core {
  public:
    /* busType I2C_MODE: inputArg is the 7-bit I2C address (0x6A or 0x6B); SPI_MODE: inputArg is the chip-select pin
       (not implemented, see the top of this file). */
    LSM6DS3Core(uint8_t busType, uint8_t inputArg);
    ~LSM6DS3Core() {}

    /* Starts the bus (Wire.begin()), waits a few milliseconds (a busy loop) and reads WHO_AM_I: IMU_SUCCESS when it
       answers 0x69 (LSM6DS3, 16 LSB/degC) or 0x6A (LSM6DS3TR-C, 256 LSB/degC), else IMU_HW_ERROR (also when the chip
       does not answer). Writes nothing. */
    status_t beginCore(void);

    /* One byte at reg. On a bus error *outputPointer is 0 and the result IMU_HW_ERROR. */
    status_t readRegister(uint8_t* outputPointer, uint8_t offset);
    /* length bytes from reg upwards in one burst (relies on CTRL3_C.IF_INC, the chip's default); bursts longer than
       the Wire buffer (32 bytes) are split. On a bus error the bytes not read are 0 and the result IMU_HW_ERROR. */
    status_t readRegisterRegion(uint8_t* outputPointer, uint8_t offset, uint8_t length);
    /* Two bytes from reg, LSB first (CTRL3_C.BLE = 0, the default). */
    status_t readRegisterInt16(int16_t* outputPointer, uint8_t offset);
    status_t writeRegister(uint8_t offset, uint8_t dataToWrite);
    /* FUNC_CFG_ACCESS: select the embedded-functions register bank, or go back to the normal one. */
    status_t embeddedPage(void);
    status_t basePage(void);

  protected:
    uint8_t commInterface;
    uint8_t I2CAddress;
    uint8_t chipSelectPin;
    uint16_t tempSensitivity; /* LSB per degC: 16 (LSM6DS3) or 256 (LSM6DS3TR-C); set by beginCore() */
};

/* ------------------------------------------------------------------------------------------------------------------
 * The sensor.
 * ------------------------------------------------------------------------------------------------------------------ */
class LSM6DS3 : public LSM6DS3Core {
  public:
    SensorSettings settings; /* applied by begin(); edit before calling it */

    /* Bus errors seen by the readRaw...() functions. */
    uint16_t allOnesCounter;
    uint16_t nonSuccessCounter;

    LSM6DS3(uint8_t busType = I2C_MODE, uint8_t inputArg = 0x6A);
    ~LSM6DS3() {}

    /* beginCore(), then on success: CTRL1_XL = BW | FS | ODR from the accel settings (defaults: 0x66), CTRL4_C
       read-modify-written with XL_BW_SCAL_ODR = accelODROff, CTRL2_G = FS | ODR from the gyro settings (defaults:
       0x6C). CTRL3_C is never written (IF_INC on, BLE and BDU off: the chip's reset values). Returns IMU_SUCCESS (0)
       or the error of the first failing step. */
    status_t begin(void);

    /* Output registers, int16 LSB */
    int16_t readRawAccelX(void);
    int16_t readRawAccelY(void);
    int16_t readRawAccelZ(void);
    int16_t readRawGyroX(void);
    int16_t readRawGyroY(void);
    int16_t readRawGyroZ(void);
    int16_t readRawTemp(void);

    /* Converted with the ranges in `settings` (not read back from the chip): g, dps, degC, degF */
    float readFloatAccelX(void);
    float readFloatAccelY(void);
    float readFloatAccelZ(void);
    float readFloatGyroX(void);
    float readFloatGyroY(void);
    float readFloatGyroZ(void);
    float readTempC(void);
    float readTempF(void);

    /* raw * 0.061 mg * (accelRange / 2), in g */
    float calcAccel(int16_t input);
    /* raw * 4.375 mdps * (gyroRange / 125), in dps (245 dps counts as a divisor of 2) */
    float calcGyro(int16_t input);

    /* FIFO: fifoBegin() writes FIFO_CTRL1..5 from the settings (threshold, decimations, ODR, mode); fifoClear() reads
       words until FIFO_STATUS says empty (or shows no unread word; at most 4096); fifoRead() pops one 16-bit word; fifoGetStatus() returns FIFO_STATUS2 << 8 |
       FIFO_STATUS1 (bit 15 watermark, bit 14 overrun, bit 13 full, bit 12 empty, bits 11..0 unread words);
       fifoEnd() puts the FIFO back in bypass mode. */
    void fifoBegin(void);
    void fifoClear(void);
    int16_t fifoRead(void);
    uint16_t fifoGetStatus(void);
    void fifoEnd(void);

  private:
    int16_t readRawInt16(uint8_t reg);
};

#endif
