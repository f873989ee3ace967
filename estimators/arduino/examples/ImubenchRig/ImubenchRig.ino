/*
 * ImubenchRig - the course rig's sketch (§10.2) rewritten on the imubench library: a Grove LSM6DS3 on I2C (0x6A), read at
 * 250 Hz on millis(), calibrated at rest (500 samples), and the course's angles printed on the serial monitor:
 * the potentiometers' "real" roll/pitch, the accelerometer's, the gyro's (Euler rates), the complementary filter's and
 * Madgwick's (converted to the course convention). D4 recalibrates (board flat and still); D5 picks the fused filter shown.
 * The same library code runs in the imubench bench, which is how its numbers were checked before flashing.
 *
 * The Grove LCD RGB backlight (I2C 0x3E text, 0x62 colour) shows the fused filter's roll and pitch twice a second.
 * Machine-readable line (imubench's processor-in-the-loop mode reads it into estimates.csv), with each human line:
 *   E,<millis() of the pass>,<its dt in ms>,<complementary q w,x,y,z>,<madgwick q w,x,y,z>,<kalman q w,x,y,z>
 * each quaternion component as the 8 hex digits of its IEEE-754 float (exact, no rounding in the print).
 */
#include <Arduino.h>
#include <Wire.h>
#include <imubench.h>

/* Each can be given on the compiler's command line (-DF_ECH=100): imubench's PIL mode builds the scenario's. */
#ifndef F_ECH
#define F_ECH 250           /* Hz, as the rig's sketch */
#endif
#ifndef CAL_SAMPLES
#define CAL_SAMPLES 500
#endif
#ifndef CAL_ACCEL
#define CAL_ACCEL 1         /* 0: gyro offsets only (a board that starts tilted) */
#endif
#define PIN_CALIBRATE 4
#define PIN_FILTER 5
#ifndef PRINT_EVERY
#define PRINT_EVERY 25 /* passes between prints: 10 Hz */
#endif
#define LCD_EVERY 125  /* passes between LCD refreshes: 2 Hz */

static bool wireWrite(void *, uint8_t address, uint8_t reg, uint8_t value) {
    Wire.beginTransmission(address);
    Wire.write(reg);
    Wire.write(value);
    return Wire.endTransmission() == 0;
}

static bool wireRead(void *, uint8_t address, uint8_t reg, uint8_t count, uint8_t *buffer) {
    Wire.beginTransmission(address);
    Wire.write(reg);
    if (Wire.endTransmission(false) != 0) return false;
    if (Wire.requestFrom(address, count) != count) return false;
    for (uint8_t i = 0; i < count; ++i) buffer[i] = (uint8_t)Wire.read();
    return true;
}

static const ImuBus bus = {0, wireWrite, wireRead};

/* Grove LCD RGB backlight: text controller (control byte 0x80 = instruction, 0x40 = data), RGB driver PCA9633. */
static void lcdSend(uint8_t control, uint8_t value) {
    Wire.beginTransmission(0x3E);
    Wire.write(control);
    Wire.write(value);
    Wire.endTransmission();
}
static void lcdRgb(uint8_t reg, uint8_t value) {
    Wire.beginTransmission(0x62);
    Wire.write(reg);
    Wire.write(value);
    Wire.endTransmission();
}
static void lcdBegin() {
    lcdSend(0x80, 0x28); /* 2 lines */
    lcdSend(0x80, 0x0C); /* display on, no cursor */
    lcdSend(0x80, 0x01); /* clear */
    delay(2);
    lcdSend(0x80, 0x06); /* left to right */
    lcdRgb(0x00, 0x00);  /* MODE1: normal */
    lcdRgb(0x08, 0xAA);  /* LEDOUT: PWM */
    lcdRgb(0x04, 0);     /* red */
    lcdRgb(0x03, 80);    /* green */
    lcdRgb(0x02, 160);   /* blue */
}
static void lcdLine(uint8_t row, const char *label, float value) {
    char text[17], num[9];
    dtostrf(value, 7, 1, num);
    snprintf(text, sizeof(text), "%-9s%s", label, num);
    lcdSend(0x80, (uint8_t)(0x80 | (row ? 0x40 : 0x00)));
    for (uint8_t i = 0; text[i]; ++i) lcdSend(0x40, (uint8_t)text[i]);
}

static void printHexFloat(float v) {
    uint32_t bits;
    memcpy(&bits, &v, sizeof(bits));
    for (int8_t shift = 28; shift >= 0; shift -= 4) Serial.print((char)"0123456789abcdef"[(bits >> shift) & 0xF]);
}
static void printQuaternion(ImuQuaternion q) {
    Serial.print(',');
    printHexFloat(q.w);
    Serial.print(',');
    printHexFloat(q.x);
    Serial.print(',');
    printHexFloat(q.y);
    Serial.print(',');
    printHexFloat(q.z);
}
static Lsm6ds3 imu;
static ImuCalibration calibration;
static GyroEuler gyro;
static Complementary complementary;
static Madgwick madgwick;
static Kalman kalman;
static uint8_t shown = 0; /* 0 complementary, 1 Madgwick, 2 Kalman */
static uint32_t t0;


static void startCalibration() {
    ImuCalibrationSettings cal = imuCalibrationDefaultSettings;
    cal.samples = CAL_SAMPLES;
    cal.calibrateAccel = CAL_ACCEL;
    imuCalibrationInit(&calibration, &cal);
    gyroEulerInit(&gyro, &gyroEulerDefaultSettings);
    complementaryInit(&complementary, &complementaryDefaultSettings);
    madgwick = Madgwick();
    madgwick.begin(F_ECH);
    kalmanInit(&kalman, &kalmanDefaultSettings);
    Serial.println(F("calibrating: keep the board flat and still"));
}

void setup() {
    Serial.begin(115200);
    Wire.begin();
    pinMode(PIN_CALIBRATE, INPUT_PULLUP);
    pinMode(PIN_FILTER, INPUT_PULLUP);
    lcdBegin();
    const Lsm6ds3Result r = lsm6ds3Begin(&imu, &bus, &lsm6ds3DefaultSettings);
    if (r != LSM6DS3_OK) {
        Serial.print(F("LSM6DS3 not found: error "));
        Serial.println((int)r);
        while (true) {
        }
    }
    startCalibration();
    t0 = millis();
}

void loop() {
    if (digitalRead(PIN_CALIBRATE) == LOW) startCalibration();
    if (digitalRead(PIN_FILTER) == LOW) {
        shown = (uint8_t)((shown + 1) % 3);
        delay(200);
    }
    const uint32_t tEch = millis() - t0;
    if (tEch < 1000 / F_ECH) return;
    t0 = millis();
    const float dt = (float)tEch / 1000.0f;

    int16_t g[3], a[3];
    if (lsm6ds3ReadGyroRaw(&imu, g) != LSM6DS3_OK || lsm6ds3ReadAccelRaw(&imu, a) != LSM6DS3_OK) return;
    if (!calibration.done) {
        imuCalibrationAdd(&calibration, g, a, 1.0f / imu.accelGPerLsb);
        return;
    }
    float gl[3], al[3];
    imuCalibrationApply(&calibration, g, a, gl, al);
    const ImuVector w = {gl[0] * imu.gyroDpsPerLsb, gl[1] * imu.gyroDpsPerLsb, gl[2] * imu.gyroDpsPerLsb};
    const ImuVector acc = {al[0] * imu.accelGPerLsb, al[1] * imu.accelGPerLsb, al[2] * imu.accelGPerLsb};

    float accRoll, accPitch;
    accelTiltAngles(1, acc, &accRoll, &accPitch);
    gyroEulerUpdate(&gyro, w, acc, dt);
    complementaryUpdate(&complementary, w, acc, dt);
    madgwick.updateIMU(w.x, w.y, w.z, acc.x, acc.y, acc.z);
    kalmanUpdate(&kalman, w, acc, dt);

    static uint8_t every = 0, lcdEvery = 0;
    const bool lcdNow = ++lcdEvery >= LCD_EVERY;
    if (lcdNow) lcdEvery = 0;
    if (++every < PRINT_EVERY && !lcdNow) return;
    ImuEuler fused;
    if (shown == 0) fused = imuQuaternionToEuler(complementaryQuaternion(&complementary));
    else if (shown == 1) fused = imuQuaternionToEuler(madgwick.getQuaternion());
    else fused = imuQuaternionToEuler(kalmanQuaternion(&kalman));
    if (lcdNow) {
        lcdLine(0, shown == 0 ? "comp roll" : shown == 1 ? "madg roll" : "kalm roll", fused.roll);
        lcdLine(1, "pitch", fused.pitch);
    }
    if (every < PRINT_EVERY) return;
    every = 0;
    Serial.print(F("E,"));
    Serial.print(t0); /* the pass's millis() */
    Serial.print(',');
    Serial.print(tEch);
    printQuaternion(complementaryQuaternion(&complementary));
    printQuaternion(madgwick.getQuaternion());
    printQuaternion(kalmanQuaternion(&kalman));
    Serial.println();
    Serial.print(F("real "));
    Serial.print(rigPotRollDeg(analogRead(A0)), 0); /* rig_pots.h: the rig sketch's two-point line */
    Serial.print(' ');
    Serial.print(rigPotPitchDeg(analogRead(A1)), 0);
    Serial.print(F(" | acc "));
    Serial.print(accRoll, 1);
    Serial.print(' ');
    Serial.print(accPitch, 1);
    Serial.print(F(" | gyro "));
    Serial.print(gyro.roll, 1);
    Serial.print(' ');
    Serial.print(gyro.pitch, 1);
    Serial.print(shown == 0 ? F(" | complementary ") : shown == 1 ? F(" | madgwick ") : F(" | kalman "));
    Serial.print(fused.roll, 1);
    Serial.print(' ');
    Serial.println(fused.pitch, 1);
}
