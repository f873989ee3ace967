/* lsm6ds3_driver.cpp - see lsm6ds3_driver.h */
#include "lsm6ds3_driver.h"

const Lsm6ds3Settings lsm6ds3DefaultSettings = {
    0x6A, /* address */
    0x06, /* ctrl3_c */
    0x64, /* ctrl1_xl */
    0x6C, /* ctrl2_g */
    0x80, /* ctrl4_c */
    0x00, /* ctrl5_c */
    0x00, /* ctrl6_c */
    0x00, /* ctrl7_g */
    0x00, /* ctrl8_xl */
    0x38, /* ctrl9_xl */
    0x38, /* ctrl10_c */
    0x00, /* orient_cfg_g */
    0.0f  /* gyroSensitivityMdpsLsb: the datasheet's */
};

float lsm6ds3GyroSensitivity(uint8_t ctrl2_g) {
    if (ctrl2_g & 0x02) return 0.004375f; /* FS_125 */
    switch ((ctrl2_g >> 2) & 3) {
    case 0: return 0.00875f; /* 245 dps */
    case 1: return 0.0175f;  /* 500 dps */
    case 2: return 0.035f;   /* 1000 dps */
    default: return 0.070f;  /* 2000 dps */
    }
}

float lsm6ds3AccelSensitivity(uint8_t ctrl1_xl) {
    switch ((ctrl1_xl >> 2) & 3) {
    case 0: return 0.000061f; /* 2 g */
    case 1: return 0.000488f; /* 16 g */
    case 2: return 0.000122f; /* 4 g */
    default: return 0.000244f; /* 8 g */
    }
}

static Lsm6ds3Result writeReg(Lsm6ds3 *d, uint8_t reg, uint8_t value) {
    return d->bus.write(d->bus.context, d->settings.address, reg, value) ? LSM6DS3_OK : LSM6DS3_ERROR_BUS;
}

static Lsm6ds3Result readRegs(Lsm6ds3 *d, uint8_t reg, uint8_t count, uint8_t *buffer) {
    if (!d->bus.read(d->bus.context, d->settings.address, reg, count, buffer)) return LSM6DS3_ERROR_BUS;
    if (count >= 2) {
        bool same = true;
        for (uint8_t i = 1; i < count; ++i) same = same && buffer[i] == buffer[0];
        if (d->bursts != 0xFFFFFFFFu) {
            ++d->bursts;
            if (same) ++d->identicalBursts;
        }
    }
    return LSM6DS3_OK;
}

bool lsm6ds3BusLooksStuck(const Lsm6ds3 *device) {
    return device->bursts >= 16 && device->identicalBursts == device->bursts;
}

static int16_t word(const Lsm6ds3 *d, const uint8_t *b) {
    const uint16_t u = d->msbFirst ? (uint16_t)(((uint16_t)b[0] << 8) | b[1]) : (uint16_t)(((uint16_t)b[1] << 8) | b[0]);
    return (int16_t)u;
}

Lsm6ds3Result lsm6ds3Begin(Lsm6ds3 *device, const ImuBus *bus, const Lsm6ds3Settings *settings) {
    device->bus = *bus;
    device->settings = *settings;
    device->whoAmI = 0;
    device->bursts = 0;
    device->identicalBursts = 0;
    Lsm6ds3Result r = readRegs(device, LSM6DS3_REG_WHO_AM_I, 1, &device->whoAmI);
    if (r != LSM6DS3_OK) return r;
    if (device->whoAmI != LSM6DS3_WHO_AM_I_VALUE && device->whoAmI != LSM6DS3TRC_WHO_AM_I_VALUE)
        return LSM6DS3_ERROR_WHO_AM_I;
    const uint8_t regs[12][2] = {
        {LSM6DS3_REG_CTRL3_C, settings->ctrl3_c},   {LSM6DS3_REG_CTRL1_XL, settings->ctrl1_xl},
        {LSM6DS3_REG_CTRL2_G, settings->ctrl2_g},   {LSM6DS3_REG_CTRL4_C, settings->ctrl4_c},
        {LSM6DS3_REG_CTRL5_C, settings->ctrl5_c},   {LSM6DS3_REG_CTRL6_C, settings->ctrl6_c},
        {LSM6DS3_REG_CTRL7_G, settings->ctrl7_g},   {LSM6DS3_REG_CTRL8_XL, settings->ctrl8_xl},
        {LSM6DS3_REG_CTRL9_XL, settings->ctrl9_xl}, {LSM6DS3_REG_CTRL10_C, settings->ctrl10_c},
        {LSM6DS3_REG_ORIENT_CFG_G, settings->orient_cfg_g}, {0, 0}};
    for (uint8_t i = 0; i < 11; ++i) {
        r = writeReg(device, regs[i][0], regs[i][1]);
        if (r != LSM6DS3_OK) return r;
    }
    device->msbFirst = (settings->ctrl3_c & 0x02) != 0;
    device->gyroDpsPerLsb = settings->gyroSensitivityMdpsLsb > 0.0f ? settings->gyroSensitivityMdpsLsb * 0.001f
                                                                    : lsm6ds3GyroSensitivity(settings->ctrl2_g);
    device->accelGPerLsb = lsm6ds3AccelSensitivity(settings->ctrl1_xl);
    device->tempLsbPerC = device->whoAmI == LSM6DS3TRC_WHO_AM_I_VALUE ? 256.0f : 16.0f;
    return LSM6DS3_OK;
}

Lsm6ds3Result lsm6ds3ReadStatus(Lsm6ds3 *device, uint8_t *status) {
    return readRegs(device, LSM6DS3_REG_STATUS, 1, status);
}

static Lsm6ds3Result readTriad(Lsm6ds3 *device, uint8_t reg, int16_t raw[3]) {
    uint8_t b[6];
    const Lsm6ds3Result r = readRegs(device, reg, 6, b);
    if (r != LSM6DS3_OK) return r;
    for (uint8_t i = 0; i < 3; ++i) raw[i] = word(device, b + 2 * i);
    return LSM6DS3_OK;
}

Lsm6ds3Result lsm6ds3ReadGyroRaw(Lsm6ds3 *device, int16_t raw[3]) {
    return readTriad(device, LSM6DS3_REG_OUTX_L_G, raw);
}

Lsm6ds3Result lsm6ds3ReadAccelRaw(Lsm6ds3 *device, int16_t raw[3]) {
    return readTriad(device, LSM6DS3_REG_OUTX_L_XL, raw);
}

Lsm6ds3Result lsm6ds3ReadTempRaw(Lsm6ds3 *device, int16_t *raw) {
    uint8_t b[2];
    const Lsm6ds3Result r = readRegs(device, LSM6DS3_REG_OUT_TEMP_L, 2, b);
    if (r != LSM6DS3_OK) return r;
    *raw = word(device, b);
    return LSM6DS3_OK;
}

float lsm6ds3GyroDps(const Lsm6ds3 *device, int16_t raw) { return (float)raw * device->gyroDpsPerLsb; }
float lsm6ds3AccelG(const Lsm6ds3 *device, int16_t raw) { return (float)raw * device->accelGPerLsb; }
float lsm6ds3TempC(const Lsm6ds3 *device, int16_t raw) { return (float)raw / device->tempLsbPerC + 25.0f; }
