// The register file's semantics, against the datasheet (DocID026899 §9): WHO_AM_I, defaults, IF_INC, BLE, BDU,
// data-ready flags, SW_RESET, read-only and reserved writes.
#include <gtest/gtest.h>

#include "app/pipeline/chip_reader.h"
#include "sensors/config.h"
#include "sensors/registers.h"

using namespace imubench;

namespace {
const int16_t kG[3] = {0x1234, -2, 0x7F01};
const int16_t kA[3] = {100, -100, 0x4000};
}  // namespace

TEST(Registers, WhoAmIAndPowerOnDefaults) {
  Lsm6ds3Registers r;
  uint8_t b = 0;
  r.read(reg::WHO_AM_I, 1, &b);
  EXPECT_EQ(b, 0x69);
  Lsm6ds3Registers trc(0x6A);
  trc.read(reg::WHO_AM_I, 1, &b);
  EXPECT_EQ(b, 0x6A);
  EXPECT_EQ(r.value(reg::CTRL3_C), 0x04);  // IF_INC
  EXPECT_EQ(r.value(reg::CTRL9_XL), 0x38);
  EXPECT_EQ(r.value(reg::CTRL10_C), 0x38);
  EXPECT_EQ(r.value(reg::CTRL1_XL), 0x00);  // power-down
  EXPECT_EQ(r.value(reg::CTRL2_G), 0x00);
}

TEST(Registers, LittleEndianByDefaultAndBleSwapsEveryPair) {
  Lsm6ds3Registers r;
  r.publishGyro(kG);
  r.publishAccel(kA);
  r.publishTemperature(-300);
  uint8_t b[14];
  r.read(reg::OUT_TEMP_L, 14, b);
  EXPECT_EQ(static_cast<int16_t>(b[0] | b[1] << 8), -300);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(static_cast<int16_t>(b[2 + 2 * i] | b[3 + 2 * i] << 8), kG[i]);
    EXPECT_EQ(static_cast<int16_t>(b[8 + 2 * i] | b[9 + 2 * i] << 8), kA[i]);
  }
  r.write(reg::CTRL3_C, kIfInc | kBle);
  uint8_t s[14];
  r.read(reg::OUT_TEMP_L, 14, s);
  for (int i = 0; i < 14; i += 2) {
    EXPECT_EQ(s[i], b[i + 1]);
    EXPECT_EQ(s[i + 1], b[i]);
  }
}

TEST(Registers, WithoutIfIncTheSameRegisterRepeats) {
  Lsm6ds3Registers r;
  r.publishGyro(kG);
  r.write(reg::CTRL3_C, 0x00);  // IF_INC = 0 (the course's §16.2 listing writes CTRL3_C = 0b00000010)
  uint8_t b[6];
  r.read(reg::OUTX_L_G, 6, b);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(b[i], 0x34) << i;
}

TEST(Registers, BduHoldsAPairUntilBothBytesAreRead) {
  Lsm6ds3Registers r;
  r.write(reg::CTRL3_C, kIfInc | kBdu);
  r.publishGyro(kG);
  uint8_t lo = 0, hi = 0;
  r.read(reg::OUTX_L_G, 1, &lo);  // half of X read
  const int16_t newer[3] = {0x5678, 1, 2};
  r.publishGyro(newer);
  r.read(reg::OUTX_L_G + 1, 1, &hi);  // the other half: still the old value
  EXPECT_EQ(static_cast<int16_t>(lo | hi << 8), kG[0]);
  // Y was not half-read: it updated at once. And X shows the newer value now that its pair was read whole.
  EXPECT_EQ(r.output(2), 1);
  EXPECT_EQ(r.output(1), 0x5678);
  // Without BDU the pair tears.
  Lsm6ds3Registers c;
  c.publishGyro(kG);
  c.read(reg::OUTX_L_G, 1, &lo);
  c.publishGyro(newer);
  c.read(reg::OUTX_L_G + 1, 1, &hi);
  EXPECT_EQ(static_cast<int16_t>(lo | hi << 8), static_cast<int16_t>(0x5634));
}

TEST(Registers, DataReadyFlagsSetOnNewDataAndClearWhenRead) {
  Lsm6ds3Registers r;
  uint8_t st = 0xFF;
  r.read(reg::STATUS_REG, 1, &st);
  EXPECT_EQ(st, 0);
  r.publishGyro(kG);
  r.publishAccel(kA);
  r.publishTemperature(5);
  r.read(reg::STATUS_REG, 1, &st);
  EXPECT_EQ(st, kXlda | kGda | kTda);
  uint8_t b[6];
  r.read(reg::OUTX_L_G, 6, b);
  r.read(reg::STATUS_REG, 1, &st);
  EXPECT_EQ(st, kXlda | kTda);
  r.read(reg::OUTX_L_XL, 6, b);
  r.read(reg::OUT_TEMP_L, 2, b);
  r.read(reg::STATUS_REG, 1, &st);
  EXPECT_EQ(st, 0);
}

TEST(Registers, SwResetRestoresDefaults) {
  Lsm6ds3Registers r;
  r.write(reg::CTRL1_XL, 0x64);
  r.write(reg::CTRL3_C, 0x46);
  r.write(reg::CTRL3_C, kSwReset | 0x46);
  EXPECT_EQ(r.value(reg::CTRL1_XL), 0x00);
  EXPECT_EQ(r.value(reg::CTRL3_C), 0x04);  // and SW_RESET cleared itself
  r.write(reg::CTRL2_G, 0x6C);
  r.write(reg::CTRL3_C, kBoot);
  EXPECT_EQ(r.value(reg::CTRL2_G), 0x00);
  EXPECT_EQ(r.misuseCount(), 0);
}

TEST(Registers, MisuseIsReported) {
  Lsm6ds3Registers r;
  r.write(reg::WHO_AM_I, 0x12);     // read-only
  r.write(0x00, 0x01);              // reserved address
  r.write(reg::CTRL2_G, 0x6D);      // bit 0 of CTRL2_G must be 0
  EXPECT_EQ(r.misuseCount(), 3);
  ASSERT_EQ(r.misuse().size(), 3u);
  EXPECT_NE(r.misuse()[0].what.find("read-only register WHO_AM_I"), std::string::npos);
  EXPECT_NE(r.misuse()[1].what.find("reserved address 0x00"), std::string::npos);
  EXPECT_NE(r.misuse()[2].what.find("reserved bits 0x01 in CTRL2_G"), std::string::npos);
  EXPECT_EQ(r.value(reg::CTRL2_G), 0x6C);  // the reserved bit was ignored
  uint8_t b = 0;
  r.read(reg::WHO_AM_I, 1, &b);
  EXPECT_EQ(b, 0x69);
}

TEST(Registers, NamesAndAddresses) {
  EXPECT_EQ(registerAddress("CTRL1_XL"), 0x10);
  EXPECT_EQ(registerAddress("OUTZ_H_XL"), 0x2D);
  EXPECT_EQ(std::string(registerName(0x1E)), "STATUS_REG");
  EXPECT_EQ(registerAddress("CTRL11"), -1);
}

TEST(Registers, BurstsWithoutIfIncAreCounted) {
  Lsm6ds3Registers r;
  uint8_t b[6];
  r.read(reg::OUTX_L_G, 6, b);  // IF_INC on (the default): not counted
  EXPECT_EQ(r.burstsWithoutIncrement(), 0);
  r.write(reg::CTRL3_C, kBle);  // the course's 0x02: IF_INC off
  r.read(reg::OUTX_L_G, 6, b);
  r.read(reg::OUTX_L_G, 6, b);
  r.read(reg::OUT_TEMP_L, 2, b);
  r.read(reg::STATUS_REG, 1, b);  // one byte: auto-increment does not matter
  EXPECT_EQ(r.burstsWithoutIncrement(), 3);
  EXPECT_EQ(r.burstsWithoutIncrement(reg::OUTX_L_G), 2);
  EXPECT_EQ(r.burstLengthWithoutIncrement(reg::OUTX_L_G), 6);
  EXPECT_EQ(r.burstsWithoutIncrement(reg::OUT_TEMP_L), 1);
  EXPECT_EQ(r.burstLengthWithoutIncrement(reg::OUT_TEMP_L), 2);
}

TEST(Registers, SleepGIsNotDescribedAsRunning) {
  // CTRL2_G 0x6C (416 Hz) with SLEEP_G (CTRL4_C bit 6): the gyro gives no sample, so it is not "gyro: 416 Hz".
  Lsm6ds3Registers r;
  r.write(reg::CTRL1_XL, 0x64);
  r.write(reg::CTRL2_G, 0x6C);
  r.write(reg::CTRL4_C, 0x40);
  const std::string d = describeConfig(summariseConfig(r, decodeConfig(r)), Lang::en);
  EXPECT_EQ(d.find("gyro:  416 Hz"), std::string::npos) << d;
  EXPECT_NE(d.find("gyro:  sleep"), std::string::npos) << d;
  r.write(reg::CTRL4_C, 0x00);
  EXPECT_NE(describeConfig(summariseConfig(r, decodeConfig(r)), Lang::en).find("gyro:  416 Hz"), std::string::npos);
}

TEST(Registers, ChipConfigurationInFrench) {
  // CTRL1_XL 0x64: ODR_XL 0110 (416 Hz), FS_XL 01 (+-16 g: 0.488 mg/LSB, datasheet table 3); CTRL2_G 0x6C: 416 Hz,
  // FS_G 11 (+-2000 dps: 70 mdps/LSB). Under fr: French words, the decimal comma, the register names and values as written.
  Lsm6ds3Registers r;
  r.write(reg::CTRL1_XL, 0x64);
  r.write(reg::CTRL2_G, 0x6C);
  const ChipSummary c = summariseConfig(r, decodeConfig(r));
  const std::string fr = describeConfig(c, Lang::fr), en = describeConfig(c, Lang::en);
  EXPECT_NE(fr.find("CTRL1_XL 0x64, CTRL2_G 0x6C"), std::string::npos) << fr;
  EXPECT_NE(fr.find("accéléromètre : 416 Hz, ±16 g (0,488 mg/LSB), mode haute performance, filtre anti-repliement "),
            std::string::npos) << fr;
  EXPECT_NE(fr.find("gyromètre : 416 Hz, ±2000 °/s (70,000 mdps/LSB)"), std::string::npos) << fr;
  EXPECT_NE(fr.find("filtre passe-bas "), std::string::npos) << fr;
  EXPECT_NE(fr.find("interface : IF_INC 1"), std::string::npos) << fr;
  for (const char* english : {"anti-alias", "high-performance", "low-pass", "accel:", "gyro:", "dps ("})
    EXPECT_EQ(fr.find(english), std::string::npos) << english << " in " << fr;
  EXPECT_NE(en.find("accel: 416 Hz, +-16 g (0.488 mg/LSB), high-performance mode, anti-alias "), std::string::npos) << en;
  EXPECT_NE(en.find("gyro:  416 Hz, +-2000 dps (70.000 mdps/LSB), high-performance mode, low-pass "), std::string::npos)
      << en;
  r.write(reg::CTRL4_C, 0x40);  // SLEEP_G
  EXPECT_NE(describeConfig(summariseConfig(r, decodeConfig(r)), Lang::fr).find("gyromètre : veille (CTRL4_C SLEEP_G"),
            std::string::npos);
  r.write(reg::CTRL1_XL, 0x00);  // ODR_XL 0000: power-down
  EXPECT_NE(describeConfig(summariseConfig(r, decodeConfig(r)), Lang::fr).find("accéléromètre : arrêt (power-down), "),
            std::string::npos);
  EXPECT_EQ(describeConfig(ChipSummary(), Lang::fr), "");  // no chip, nothing to say
}

TEST(Registers, ErrorDrawInFrench) {
  // A draw of known values: gyro bias (1, -2, 0.5) dps, sensitivity +1 %, -0.5 %, 0; accel bias 9.80665e-3 m/s^2 on X
  // (1 mg); temperature offset +1.5 degC.
  ChipSummary c;
  c.known = true;
  const double deg = 3.14159265358979323846 / 180;
  c.gyro.bias = Eigen::Vector3d(1 * deg, -2 * deg, 0.5 * deg);
  c.gyro.gain.diagonal() = Eigen::Vector3d(1.01, 0.995, 1);
  c.accel.bias = Eigen::Vector3d(9.80665e-3, 0, 0);
  c.temp_offset_c = 1.5;
  const std::string fr = describeDraw(c, Lang::fr), en = describeDraw(c, Lang::en);
  EXPECT_NE(fr.find("gyromètre (X ; Y ; Z) : +1,000 ; -2,000 ; +0,500 °/s — erreur de sensibilité : +1,000 ; -0,500 ; "
                    "+0,000 %"),
            std::string::npos) << fr;
  EXPECT_NE(fr.find("(X ; Y ; Z) : +1,00 ; +0,00 ; +0,00 mg"), std::string::npos) << fr;
  EXPECT_NE(fr.find("°/s/°C"), std::string::npos) << fr;
  EXPECT_NE(fr.find("décalage du capteur de température : +1,50 °C\n"), std::string::npos) << fr;
  for (const char* english : {"degC", "sensitivity error", "turn-on bias", "dps"})
    EXPECT_EQ(fr.find(english), std::string::npos) << english << " in " << fr;
  EXPECT_NE(en.find("gyro turn-on bias (X, Y, Z): +1.000, -2.000, +0.500 dps; sensitivity error +1.000, -0.500, +0.000 %"),
            std::string::npos) << en;
  EXPECT_NE(en.find("temperature sensor offset +1.50 degC\n"), std::string::npos) << en;
}
