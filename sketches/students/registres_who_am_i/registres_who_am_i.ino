/*
 * registres_who_am_i - register-level access with Wire only (course §15-§17, datasheet register map), done the
 * datasheet's way rather than the course's: WHO_AM_I (0Fh) checked, then
 *   CTRL1_XL (10h) = 0x60 : 416 Hz, ±2 g (FS_XL = 00), 0.061 mg/LSB   <- the most sensitive range, saturates at ±2 g
 *   CTRL2_G  (11h) = 0x6C : 416 Hz, ±2000 dps, 70 mdps/LSB
 *   CTRL3_C  (12h) = 0x44 : BDU (no torn high/low bytes) + IF_INC, little-endian (BLE = 0, the default)
 * and one 14-byte burst from OUT_TEMP_L (20h): temperature, gyro X/Y/Z, accel X/Y/Z, low byte first.
 * Serial 115200, 5 lines/s: "T = 25.0 C | gx = … gy = … gz = … dps | ax = … ay = … az = … g".
 *
 * Scenarios: static_flat, wedge_45, shake (with ±2 g it clips), spin_36dps, temperature_ramp.
 * A correct run prints:
 *   - first "WHO_AM_I = 0x69" (0x6A for the LSM6DS3TR-C variant; any other value -> "wrong chip" and it stops)
 *   - static_flat: ax ≈ ay ≈ 0.00 ± 0.04 (uncalibrated zero-g offset, 1σ), az ≈ 1.00 ± 0.05; gyro ≈ its zero-rate
 *     offset (±10 dps 1σ, not calibrated here); T ≈ 25 C + the chip's offset (temp_offset_c, 5 C 1σ)
 *   - wedge_45: ax ≈ -0.71, ay ≈ 0.00, az ≈ +0.71 (f = g(-sin45°, 0, cos45°))
 *   - shake (3 g peaks along X): ax pinned at -1.999 / +1.999 (raw -32768 / +32767 × 0.061 mg) on the peaks
 *   - spin_36dps: gz ≈ 36 dps + its offset during the turn
 *   - temperature_ramp: T rises by 20 C (25 -> 45 C) in 2 min, 16 LSB per degree (the TR-C variant counts 256 LSB
 *     per degree: this sketch would then show 16 times the change)
 * Convention: none (no angles are printed).
 */
#include <Wire.h>

const uint8_t IMU = 0x6A;

void writeReg(uint8_t reg, uint8_t value) {
  Wire.beginTransmission(IMU);
  Wire.write(reg);
  Wire.write(value);
  Wire.endTransmission();
}

uint8_t readRegs(uint8_t reg, uint8_t *buf, uint8_t n) {
  Wire.beginTransmission(IMU);
  Wire.write(reg);
  if (Wire.endTransmission(false) != 0) return 0;   // repeated start, as the datasheet's read sequence
  uint8_t got = Wire.requestFrom(IMU, n);
  for (uint8_t i = 0; i < got; i++) buf[i] = Wire.read();
  return got;
}

void setup() {
  Serial.begin(115200);
  Wire.begin();
  uint8_t id = 0;
  readRegs(0x0F, &id, 1);
  Serial.print("WHO_AM_I = 0x");
  Serial.println(id, HEX);
  if (id != 0x69 && id != 0x6A) {
    Serial.println("wrong chip");
    while (true) {}
  }
  writeReg(0x10, 0x60);
  writeReg(0x11, 0x6C);
  writeReg(0x12, 0x44);
  delay(20);   // let the first samples come out of power-down
}

void loop() {
  uint8_t b[14];
  if (readRegs(0x20, b, 14) == 14) {
    int16_t v[7];
    for (int i = 0; i < 7; i++) v[i] = (int16_t)(b[2 * i] | (b[2 * i + 1] << 8));
    Serial.print("T = "); Serial.print(v[0] / 16.0 + 25, 1);
    Serial.print(" C | gx = "); Serial.print(v[1] * 0.070, 2);
    Serial.print(" gy = "); Serial.print(v[2] * 0.070, 2);
    Serial.print(" gz = "); Serial.print(v[3] * 0.070, 2);
    Serial.print(" dps | ax = "); Serial.print(v[4] * 0.000061, 3);
    Serial.print(" ay = "); Serial.print(v[5] * 0.000061, 3);
    Serial.print(" az = "); Serial.print(v[6] * 0.000061, 3);
    Serial.println(" g");
  }
  delay(200);
}
