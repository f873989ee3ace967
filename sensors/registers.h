// The LSM6DS3's register file as the bus sees it (datasheet DocID026899 §9): addresses, power-on defaults, read-only and
// reserved registers and bits, and the semantics of IF_INC, BLE and BDU on the output registers, STATUS_REG's data-ready
// flags, SW_RESET and BOOT. The chip's signal chain (sensors/lsm6ds3.h) publishes samples into it; the firmware reads
// and writes it through the bus. Misuse (a write to a read-only register, a reserved address or a reserved bit) is
// counted and kept for the run's warnings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace imubench {

namespace reg {
constexpr uint8_t FUNC_CFG_ACCESS = 0x01;
constexpr uint8_t ORIENT_CFG_G = 0x0B;
constexpr uint8_t WHO_AM_I = 0x0F;
constexpr uint8_t CTRL1_XL = 0x10;
constexpr uint8_t CTRL2_G = 0x11;
constexpr uint8_t CTRL3_C = 0x12;
constexpr uint8_t CTRL4_C = 0x13;
constexpr uint8_t CTRL5_C = 0x14;
constexpr uint8_t CTRL6_C = 0x15;
constexpr uint8_t CTRL7_G = 0x16;
constexpr uint8_t CTRL8_XL = 0x17;
constexpr uint8_t CTRL9_XL = 0x18;
constexpr uint8_t CTRL10_C = 0x19;
constexpr uint8_t STATUS_REG = 0x1E;
constexpr uint8_t OUT_TEMP_L = 0x20;
constexpr uint8_t OUTX_L_G = 0x22;
constexpr uint8_t OUTX_L_XL = 0x28;
constexpr uint8_t OUTZ_H_XL = 0x2D;
}  // namespace reg

// CTRL3_C bits.
constexpr uint8_t kBoot = 0x80, kBdu = 0x40, kIfInc = 0x04, kBle = 0x02, kSwReset = 0x01;
// STATUS_REG bits.
constexpr uint8_t kXlda = 0x01, kGda = 0x02, kTda = 0x04;

// The bits of a register that must be written 0 (0 for an unknown address).
uint8_t reservedBits(uint8_t address);

// The name of a register address ("CTRL1_XL"), or "" for a reserved address.
const char* registerName(uint8_t address);
// The address of a register name; -1 if unknown.
int registerAddress(const std::string& name);

class Lsm6ds3Registers {
 public:
  explicit Lsm6ds3Registers(uint8_t who_am_i = 0x69);

  // The bus. Reads of n bytes start at `address`; with IF_INC the address advances after each byte, without it the
  // same register is returned n times (and the burst is counted, see burstsWithoutIncrement()).
  void write(uint8_t address, uint8_t value);
  void read(uint8_t address, uint8_t n, uint8_t* out);

  // The signal chain's side. Output words: 0 = temperature, 1..3 = gyro X,Y,Z, 4..6 = accel X,Y,Z.
  void publishTemperature(int16_t t);
  void publishGyro(const int16_t g[3]);
  void publishAccel(const int16_t a[3]);

  uint8_t value(uint8_t address) const { return regs_[address & 0x7F]; }  // a control register as written
  int16_t output(int word) const { return out_[word]; }                   // the value the chip holds (tests)
  bool configChanged() { bool c = changed_; changed_ = false; return c; }   // a control register was written

  struct Misuse {
    enum Kind { reserved_address, read_only, reserved_bits };
    uint8_t address;
    uint8_t value;
    std::string what;  // in English; the kind and the bits let a report say it in another language
    Kind kind = reserved_address;
    uint8_t bits = 0;  // reserved_bits: the reserved bits that were set
  };
  const std::vector<Misuse>& misuse() const { return misuse_; }
  long long misuseCount() const { return misuse_count_; }

  // Multi-byte reads made while IF_INC was 0 (each returned its first register n times), in all and by start address,
  // with the length of the last such burst at that address. The bench's instrumentation: SW_RESET does not clear it.
  long long burstsWithoutIncrement() const { return no_inc_bursts_; }
  long long burstsWithoutIncrement(uint8_t address) const { return no_inc_by_address_[address & 0x7F]; }
  uint8_t burstLengthWithoutIncrement(uint8_t address) const { return no_inc_length_[address & 0x7F]; }

 private:
  void reset();
  void publish(int first_word, int n, const int16_t* v, uint8_t flag);
  uint8_t readByte(uint8_t address);
  void report(uint8_t address, uint8_t value, const std::string& what, Misuse::Kind kind, uint8_t bits = 0);

  uint8_t who_am_i_;
  uint8_t regs_[128] = {};
  int16_t out_[7] = {};       // what the output registers show
  int16_t pending_[7] = {};   // BDU: a newer value waiting for the other byte of its pair to be read
  bool has_pending_[7] = {};
  uint8_t half_read_[7] = {}; // BDU: bit 0 = low address byte read, bit 1 = high address byte read, since the last update
  uint8_t status_ = 0;
  bool changed_ = true;
  std::vector<Misuse> misuse_;
  long long misuse_count_ = 0;
  long long no_inc_bursts_ = 0;
  long long no_inc_by_address_[128] = {};
  uint8_t no_inc_length_[128] = {};
};

}  // namespace imubench
