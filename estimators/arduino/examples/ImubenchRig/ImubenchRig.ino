/*
 * ImubenchRig - the course rig's sketch (§10.2) rewritten on the imubench library: a Grove LSM6DS3 on I2C (0x6A), read at
 * 100 Hz on millis(), calibrated at rest (2 s: 200 samples), and the course's angles printed on the serial monitor:
 * the potentiometers' "real" roll/pitch, the accelerometer's, the gyro's (Euler rates), the complementary filter's and
 * Madgwick's (converted to the course convention). D4 recalibrates (board flat and still); D5 picks the fused filter shown.
 * The same library code runs in the imubench bench, which is how its numbers were checked before flashing.
 *
 * Its rate is one the Uno sustains: a pass (two burst reads, five estimators in software float) costs about 7.5 ms at
 * 16 MHz, so the rig sketch's 250 Hz (4 ms) cannot be kept. Every filter, Madgwick included, is given the pass's measured
 * dt: a pass that runs late (the printing ones) is integrated for as long as it really lasted. (The Arduino Madgwick's
 * begin(f) with updateIMU() steps a fixed 1/f: a loop at f' then integrates f'/f of every rotation - build with
 * -DMADGWICK_FIXED_STEP=1 to see it, imubench's scenario pil_madgwick_fixed_step.)
 *
 * The Grove LCD RGB backlight (I2C 0x3E text, 0x62 colour) shows the fused filter's roll and pitch twice a second.
 * Machine-readable line (imubench's processor-in-the-loop mode reads it into estimates.csv), with each human line:
 *   E,<millis() of the pass>,<its dt in ms>,<complementary q w,x,y,z>,<madgwick q w,x,y,z>,<kalman q w,x,y,z>
 * each quaternion component as the 8 hex digits of its IEEE-754 float (exact, no rounding in the print).
 */
#include <Arduino.h>
#include <Wire.h>
#include <imubench.h>

/* Each can be given on the compiler's command line (-DF_ECH=50): imubench's PIL mode builds the scenario's. */
#ifndef F_ECH
#define F_ECH 100           /* Hz: what a pass sustains on the Uno (the rig's sketch asks 250) */
#endif
#ifndef CAL_SAMPLES
#define CAL_SAMPLES (2 * F_ECH) /* 2 s at rest, as the rig sketch's 500 samples at 250 Hz */
#endif
#ifndef CAL_ACCEL
#define CAL_ACCEL 1         /* 0: gyro offsets only (a board that starts tilted) */
#endif
#ifndef MADGWICK_FIXED_STEP
#define MADGWICK_FIXED_STEP 0 /* 1: Madgwick steps begin(F_ECH)'s fixed 1/F_ECH whatever the loop does (the mistake) */
#endif
/* -DLANG_FR: the words a person reads in French, the course's (ROULIS, TANGAGE, étalonnage); the E line never changes.
   The serial monitor shows UTF-8, so its lines keep their accents. The LCD does not: the HD44780's character ROM (A00,
   the Grove LCD's) has no accented letter - the bytes of "é" would show as two Japanese characters - so the LCD's French
   is written in plain ASCII capitals (ROUL, TANG), as the course's own LCD text does ("ETALONNAGE EN COURS"). */
#ifdef LANG_FR
#define TXT_CALIBRATING "étalonnage : garder la carte à plat et immobile"
#define TXT_NOT_FOUND "LSM6DS3 introuvable : erreur "
#define TXT_REAL "réel "
#define TXT_COMPLEMENTARY " | complémentaire "
#define TXT_LCD_COMP "ROUL comp"
#define TXT_LCD_MADG "ROUL madg"
#define TXT_LCD_KALM "ROUL kalm"
#define TXT_LCD_PITCH "TANG"
#else
#define TXT_CALIBRATING "calibrating: keep the board flat and still"
#define TXT_NOT_FOUND "LSM6DS3 not found: error "
#define TXT_REAL "real "
#define TXT_COMPLEMENTARY " | complementary "
#define TXT_LCD_COMP "comp roll"
#define TXT_LCD_MADG "madg roll"
#define TXT_LCD_KALM "kalm roll"
#define TXT_LCD_PITCH "pitch"
#endif
#define PIN_CALIBRATE 4
#define PIN_FILTER 5
#ifndef PRINT_EVERY
#define PRINT_EVERY (F_ECH / 10) /* passes between prints: 10 Hz */
#endif
#define LCD_EVERY (F_ECH / 2)    /* passes between LCD refreshes: 2 Hz */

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
/* The LCD's two rows, formatted on one pass and sent half a row per pass: the DDRAM address (control 0x80: Co = 1, an
   instruction follows), then control 0x40 (Co = 0, RS = 1: every following byte is a character) and 8 characters, or
   0x40 and the next 8 (the address moves on by itself) - about 1 ms at 100 kHz each, where a transmission per
   character took 5 ms a row. */
static char lcdText[2][17];
static void lcdFormat(uint8_t row, const char *label, float value) {
    char num[9];
    dtostrf(value, 7, 1, num);
    snprintf(lcdText[row], sizeof(lcdText[row]), "%-9s%s", label, num);
}
static void lcdSendHalf(uint8_t half) { /* 0..3: row 0 left, row 0 right, row 1 left, row 1 right */
    const uint8_t row = half >> 1, from = (uint8_t)((half & 1) * 8);
    Wire.beginTransmission(0x3E);
    if (from == 0) {
        Wire.write(0x80);
        Wire.write((uint8_t)(0x80 | (row ? 0x40 : 0x00)));
    }
    Wire.write(0x40);
    for (uint8_t i = from; i < from + 8 && lcdText[row][i]; ++i) Wire.write((uint8_t)lcdText[row][i]);
    Wire.endTransmission();
}

/* The serial output never stalls a pass: a line is formatted into out[] and handed to Serial on the following calls of
   loop() in pieces that fit its 64-byte transmit buffer (availableForWrite), so the UART sends it while the loop goes on
   (190 bytes take 16.5 ms at 115200 baud, longer than a pass). Only when a new line is due before the last one has gone
   does the loop wait for it (printing on every pass: the loop then runs at the UART's pace, as it must). */
static char out[224];
static uint8_t outLen = 0, outPos = 0;
static void outDrain(bool wait) {
    while (outPos < outLen) {
        int room = Serial.availableForWrite();
        if (room <= 0) {
            if (!wait) return;
            room = 1; /* write() waits for that byte's place */
        }
        uint8_t n = (uint8_t)(outLen - outPos);
        if (n > room) n = (uint8_t)room;
        Serial.write((const uint8_t *)out + outPos, n);
        outPos = (uint8_t)(outPos + n);
    }
    outLen = outPos = 0;
}
static void outChar(char c) {
    if (outLen < sizeof(out)) out[outLen++] = c;
}
static void outText(const char *t) {
    while (*t) outChar(*t++);
}
static void outUint(uint32_t v) {
    char t[11];
    ultoa(v, t, 10);
    outText(t);
}
static void outFloat(float v, uint8_t decimals) {
    char t[16];
    dtostrf(v, 1, decimals, t);
    outText(t);
}
static void outHexFloat(float v) {
    uint32_t bits;
    memcpy(&bits, &v, sizeof(bits));
    for (int8_t shift = 28; shift >= 0; shift -= 4) outChar("0123456789abcdef"[(bits >> shift) & 0xF]);
}
static void outQuaternion(ImuQuaternion q) {
    outChar(',');
    outHexFloat(q.w);
    outChar(',');
    outHexFloat(q.x);
    outChar(',');
    outHexFloat(q.y);
    outChar(',');
    outHexFloat(q.z);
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
    outDrain(true); /* after the line on its way, not inside it */
    Serial.println(F(TXT_CALIBRATING));
}

void setup() {
    Serial.begin(115200);
    Wire.begin();
    pinMode(PIN_CALIBRATE, INPUT_PULLUP);
    pinMode(PIN_FILTER, INPUT_PULLUP);
    lcdBegin();
    const Lsm6ds3Result r = lsm6ds3Begin(&imu, &bus, &lsm6ds3DefaultSettings);
    if (r != LSM6DS3_OK) {
        Serial.print(F(TXT_NOT_FOUND));
        Serial.println((int)r);
        while (true) {
        }
    }
    startCalibration();
    t0 = millis();
}

static ImuEuler fusedEuler() {
    if (shown == 0) return imuQuaternionToEuler(complementaryQuaternion(&complementary));
    if (shown == 1) return imuQuaternionToEuler(madgwick.getQuaternion());
    return imuQuaternionToEuler(kalmanQuaternion(&kalman));
}

/* The output of one E pass, in pieces of at most about 1 ms of work, one piece a pass, so that no pass runs much past
   its 10 ms (9.2 ms when millis() steps by 2): a pass's own work is about 7.3 ms (the two burst reads 1.6 ms, the four
   filters 5.3 ms). The E line is that pass's (its millis(), dt and quaternions, the filters' states kept for the
   conversions); the human line follows with the values of the passes that print it. */
static uint8_t step = 0; /* the next piece: 1..6; 0: none due */
static uint32_t eT0, eDt;
static Complementary eComplementary;
static Kalman eKalman;
static ImuQuaternion eMadgwick;

static void outputStep(ImuVector acc) {
    float x, y;
    switch (step) {
    case 1:
        outText("E,");
        outUint(eT0); /* the pass's millis() */
        outChar(',');
        outUint(eDt);
        outQuaternion(complementaryQuaternion(&eComplementary));
        break;
    case 2:
        outQuaternion(eMadgwick);
        outQuaternion(kalmanQuaternion(&eKalman));
        outText("\r\n");
        break;
    case 3: /* the human line: the pots' "real" angles (rig_pots.h: the rig sketch's two-point line), */
        outText(TXT_REAL);
        outFloat(rigPotRollDeg(analogRead(A0)), 0);
        outChar(' ');
        outFloat(rigPotPitchDeg(analogRead(A1)), 0);
        break;
    case 4: /* the accelerometer's, */
        accelTiltAngles(1, acc, &x, &y);
        outText(" | acc ");
        outFloat(x, 1);
        outChar(' ');
        outFloat(y, 1);
        break;
    case 5: /* the gyro's, */
        outText(" | gyro ");
        outFloat(gyro.roll, 1);
        outChar(' ');
        outFloat(gyro.pitch, 1);
        break;
    default: { /* and the fused filter's */
        const ImuEuler fused = fusedEuler();
        outText(shown == 0 ? TXT_COMPLEMENTARY : shown == 1 ? " | madgwick " : " | kalman ");
        outFloat(fused.roll, 1);
        outChar(' ');
        outFloat(fused.pitch, 1);
        outText("\r\n");
        step = 0;
        return;
    }
    }
    ++step;
}

/* Ends the output in progress where a line may end (before a message of another kind). */
static void finishLine() {
    const ImuVector none = {0.0f, 0.0f, 0.0f};
    if (step == 2) outputStep(none); /* the E line's second half needs no input */
    if (step) {
        outText("\r\n");
        step = 0;
    }
}

void loop() {
    if (digitalRead(PIN_CALIBRATE) == LOW) {
        finishLine();
        startCalibration();
    }
    if (digitalRead(PIN_FILTER) == LOW) {
        shown = (uint8_t)((shown + 1) % 3);
        delay(200);
    }
    const uint32_t tEch = millis() - t0;
    if (tEch < 1000 / F_ECH) {
        outDrain(false); /* between passes: the pending output that fits */
        return;
    }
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

    gyroEulerUpdate(&gyro, w, acc, dt);
    complementaryUpdate(&complementary, w, acc, dt);
#if MADGWICK_FIXED_STEP
    madgwick.updateIMU(w.x, w.y, w.z, acc.x, acc.y, acc.z); /* begin(F_ECH)'s 1/F_ECH, however long the pass was */
#else
    madgwick.updateIMU(w.x, w.y, w.z, acc.x, acc.y, acc.z, dt); /* the measured dt, as the other filters */
#endif
    kalmanUpdate(&kalman, w, acc, dt);

    static uint16_t every = 0, lcdEvery = 0;
    static uint8_t lcdStep = 5; /* 0: format both rows, 1..4: send half a row; 5: none due */
    if (++lcdEvery >= LCD_EVERY) {
        lcdEvery = 0;
        lcdStep = 0;
    }
    if (++every >= PRINT_EVERY) {
        every = 0;
        while (step) outputStep(acc); /* the last line first, if it is not done (printing on almost every pass) */
        outDrain(true);               /* and out: the loop waits for the UART only then */
        eT0 = t0;
        eDt = tEch;
        eComplementary = complementary;
        eKalman = kalman;
        eMadgwick = madgwick.getQuaternion();
        step = 1;
        if (PRINT_EVERY < 6) { /* not enough passes for a piece each: both lines now, and to the UART */
            while (step) outputStep(acc);
            outDrain(false);
        } else
            outputStep(acc);
    } else if (step) {
        outputStep(acc);
    } else if (lcdStep < 5) {
        if (lcdStep == 0) {
            const ImuEuler fused = fusedEuler();
            lcdFormat(0, shown == 0 ? TXT_LCD_COMP : shown == 1 ? TXT_LCD_MADG : TXT_LCD_KALM, fused.roll);
            lcdFormat(1, TXT_LCD_PITCH, fused.pitch);
        } else {
            lcdSendHalf((uint8_t)(lcdStep - 1));
        }
        ++lcdStep;
    }
}
