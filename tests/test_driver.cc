// The firmware's LSM6DS3 driver against a scripted register file and against the virtual chip.
#include <gtest/gtest.h>

#include <cstring>

#include "app/pipeline/virtual_bus.h"
#include "estimators/lsm6ds3_driver.h"
#include "sim/attitude.h"

using namespace imubench;

namespace {

// A register file that answers what the test scripts, and records writes.
struct Script {
  uint8_t regs[128] = {};
  uint8_t address = 0x6A;
  std::vector<std::pair<uint8_t, uint8_t>> writes;
  static bool write(void* c, uint8_t a, uint8_t r, uint8_t v) {
    auto* s = static_cast<Script*>(c);
    if (a != s->address) return false;
    s->writes.emplace_back(r, v);
    s->regs[r] = v;
    return true;
  }
  static bool read(void* c, uint8_t a, uint8_t r, uint8_t n, uint8_t* b) {
    auto* s = static_cast<Script*>(c);
    if (a != s->address) return false;
    for (uint8_t i = 0; i < n; ++i) b[i] = s->regs[(r + i) & 0x7F];
    return true;
  }
  ImuBus bus() { return ImuBus{this, write, read}; }
};

}  // namespace

TEST(Driver, BeginChecksWhoAmIAndWritesTheSettings) {
  Script s;
  s.regs[0x0F] = 0x69;
  const ImuBus bus = s.bus();
  Lsm6ds3 dev;
  ASSERT_EQ(lsm6ds3Begin(&dev, &bus, &lsm6ds3DefaultSettings), LSM6DS3_OK);
  ASSERT_GE(s.writes.size(), 3u);
  EXPECT_EQ(s.writes[0], std::make_pair(uint8_t(0x12), uint8_t(0x06)));  // CTRL3_C first
  EXPECT_EQ(s.regs[0x10], 0x64);
  EXPECT_EQ(s.regs[0x11], 0x6C);
  EXPECT_EQ(s.regs[0x13], 0x80);
  EXPECT_FLOAT_EQ(dev.gyroDpsPerLsb, 0.070f);
  EXPECT_FLOAT_EQ(dev.accelGPerLsb, 0.000488f);

  Script wrong;
  wrong.regs[0x0F] = 0x33;
  const ImuBus wb = wrong.bus();
  EXPECT_EQ(lsm6ds3Begin(&dev, &wb, &lsm6ds3DefaultSettings), LSM6DS3_ERROR_WHO_AM_I);
  EXPECT_TRUE(wrong.writes.empty());
  Lsm6ds3Settings other = lsm6ds3DefaultSettings;
  other.address = 0x6B;
  EXPECT_EQ(lsm6ds3Begin(&dev, &bus, &other), LSM6DS3_ERROR_BUS);
}

TEST(Driver, HonoursBle) {
  Script s;
  s.regs[0x0F] = 0x6A;  // TR-C
  const uint8_t bytes[6] = {0x12, 0x34, 0xFF, 0xFE, 0x00, 0x80};
  std::memcpy(&s.regs[0x22], bytes, 6);
  const ImuBus bus = s.bus();
  Lsm6ds3 dev;
  Lsm6ds3Settings le = lsm6ds3DefaultSettings;
  le.ctrl3_c = 0x04;  // BLE = 0
  ASSERT_EQ(lsm6ds3Begin(&dev, &bus, &le), LSM6DS3_OK);
  int16_t raw[3];
  ASSERT_EQ(lsm6ds3ReadGyroRaw(&dev, raw), LSM6DS3_OK);
  EXPECT_EQ(raw[0], 0x3412);
  EXPECT_EQ(raw[1], -257);  // 0xFEFF
  EXPECT_EQ(raw[2], -32768);
  ASSERT_EQ(lsm6ds3Begin(&dev, &bus, &lsm6ds3DefaultSettings), LSM6DS3_OK);  // BLE = 1
  ASSERT_EQ(lsm6ds3ReadGyroRaw(&dev, raw), LSM6DS3_OK);
  EXPECT_EQ(raw[0], 0x1234);
  EXPECT_EQ(raw[1], -2);  // 0xFFFE
  EXPECT_EQ(raw[2], 0x0080);
  EXPECT_FLOAT_EQ(dev.tempLsbPerC, 256.0f);
}

TEST(Driver, ReadsTheVirtualChipInEitherByteOrder) {
  for (uint8_t ctrl3 : {uint8_t(0x04), uint8_t(0x06), uint8_t(0x44)}) {
    Lsm6ds3Chip chip(ChipParams::ideal(), 1, 1000);
    VirtualBus vb;
    vb.chip = &chip;
    const ImuBus bus = vb.bus();
    Lsm6ds3Settings st = lsm6ds3DefaultSettings;
    st.ctrl3_c = ctrl3;
    Lsm6ds3 dev;
    ASSERT_EQ(lsm6ds3Begin(&dev, &bus, &st), LSM6DS3_OK);
    ChipInput in;
    in.omega = Eigen::Vector3d(0.5, -0.25, 0.125);  // rad/s
    in.f = Eigen::Vector3d(1, -2, 9.80665);
    for (int i = 0; i < 100; ++i) {
      in.t = i * 1e-3;
      chip.feed(in, [](const ChipEvent&) {});
    }
    int16_t g[3], a[3];
    ASSERT_EQ(lsm6ds3ReadGyroRaw(&dev, g), LSM6DS3_OK);
    ASSERT_EQ(lsm6ds3ReadAccelRaw(&dev, a), LSM6DS3_OK);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(g[k], chip.registers().output(1 + k));
      EXPECT_EQ(a[k], chip.registers().output(4 + k));
    }
    EXPECT_NEAR(lsm6ds3GyroDps(&dev, g[0]), 0.5 * 180 / kPi, 0.07);
    EXPECT_NEAR(lsm6ds3AccelG(&dev, a[2]), 1.0, 0.0005);
  }
}

TEST(Driver, WithoutIfIncABurstReadRepeatsTheFirstRegister) {
  // The course's §16.2 listing writes CTRL3_C = 0b00000010 (BLE without IF_INC): every burst returns one byte 6 times.
  Lsm6ds3Chip chip(ChipParams::ideal(), 1, 1000);
  VirtualBus vb;
  vb.chip = &chip;
  const ImuBus bus = vb.bus();
  Lsm6ds3Settings st = lsm6ds3DefaultSettings;
  st.ctrl3_c = 0x02;
  Lsm6ds3 dev;
  ASSERT_EQ(lsm6ds3Begin(&dev, &bus, &st), LSM6DS3_OK);
  ChipInput in;
  in.omega = Eigen::Vector3d(0.5, -0.25, 0.125);
  in.f = Eigen::Vector3d(0, 0, 9.80665);
  for (int i = 0; i < 100; ++i) {
    in.t = i * 1e-3;
    chip.feed(in, [](const ChipEvent&) {});
  }
  int16_t g[3];
  ASSERT_EQ(lsm6ds3ReadGyroRaw(&dev, g), LSM6DS3_OK);
  EXPECT_EQ(g[0], g[1]);
  EXPECT_EQ(g[1], g[2]);
  EXPECT_NE(g[0], chip.registers().output(1));
}

TEST(Driver, SeesIdenticalBytesInEveryBurstWhenIfIncIsOff) {
  // With IF_INC off every burst is one register repeated: all its bytes are equal. With IF_INC on the accelerometer's
  // burst (0, 0, +1 g) is not, so the bus does not look stuck even when the gyro reads exactly 0 on every axis.
  for (uint8_t ctrl3 : {uint8_t(0x02), uint8_t(0x00), uint8_t(0x06)}) {
    Lsm6ds3Chip chip(ChipParams::ideal(), 1, 1000);
    VirtualBus vb;
    vb.chip = &chip;
    const ImuBus bus = vb.bus();
    Lsm6ds3Settings st = lsm6ds3DefaultSettings;
    st.ctrl3_c = ctrl3;
    Lsm6ds3 dev;
    ASSERT_EQ(lsm6ds3Begin(&dev, &bus, &st), LSM6DS3_OK);
    EXPECT_EQ(dev.bursts, 0u);
    ChipInput in;
    in.f = Eigen::Vector3d(0, 0, 9.80665);
    int16_t g[3], a[3], t;
    for (int i = 0; i < 100; ++i) {
      in.t = i * 1e-3;
      chip.feed(in, [](const ChipEvent&) {});
      ASSERT_EQ(lsm6ds3ReadGyroRaw(&dev, g), LSM6DS3_OK);
      ASSERT_EQ(lsm6ds3ReadAccelRaw(&dev, a), LSM6DS3_OK);
      ASSERT_EQ(lsm6ds3ReadTempRaw(&dev, &t), LSM6DS3_OK);
    }
    EXPECT_EQ(dev.bursts, 300u);
    const bool inc = ctrl3 & 0x04;
    EXPECT_EQ(lsm6ds3BusLooksStuck(&dev), !inc) << int(ctrl3);
    if (!inc) {
      EXPECT_EQ(dev.identicalBursts, 300u);
    }
    // With IF_INC on, the gyro at exactly 0 and the temperature read identical bytes, and so does everything before
    // the first sample (2.4 ms: all outputs 0); the accelerometer at +1 g after it never.
    if (inc) {
      EXPECT_LE(dev.identicalBursts, 200u + 3u);
    }
    EXPECT_EQ(chip.registers().burstsWithoutIncrement(), inc ? 0 : 300);
  }
}
