#include "sensors/registers.h"

#include <cstdio>

namespace imubench {

namespace {

struct RegInfo {
  uint8_t address;
  const char* name;
  bool writable;
  uint8_t reset;     // power-on value
  uint8_t reserved;  // bits that must be written 0
};

// The registers the datasheet names (§9, table 16). Those not listed are reserved addresses.
constexpr RegInfo kRegs[] = {
    {0x01, "FUNC_CFG_ACCESS", true, 0x00, 0x7F},
    {0x04, "SENSOR_SYNC_TIME_FRAME", true, 0x00, 0x00},
    {0x06, "FIFO_CTRL1", true, 0x00, 0x00},
    {0x07, "FIFO_CTRL2", true, 0x00, 0x00},
    {0x08, "FIFO_CTRL3", true, 0x00, 0xC0},
    {0x09, "FIFO_CTRL4", true, 0x00, 0x00},
    {0x0A, "FIFO_CTRL5", true, 0x00, 0x80},
    {0x0B, "ORIENT_CFG_G", true, 0x00, 0xC0},
    {0x0D, "INT1_CTRL", true, 0x00, 0x00},
    {0x0E, "INT2_CTRL", true, 0x00, 0x00},
    {0x0F, "WHO_AM_I", false, 0x69, 0x00},
    {0x10, "CTRL1_XL", true, 0x00, 0x00},
    {0x11, "CTRL2_G", true, 0x00, 0x01},
    {0x12, "CTRL3_C", true, 0x04, 0x00},
    {0x13, "CTRL4_C", true, 0x00, 0x02},
    {0x14, "CTRL5_C", true, 0x00, 0x10},
    {0x15, "CTRL6_C", true, 0x00, 0x0F},
    {0x16, "CTRL7_G", true, 0x00, 0x03},
    {0x17, "CTRL8_XL", true, 0x00, 0x1A},
    {0x18, "CTRL9_XL", true, 0x38, 0xC7},
    {0x19, "CTRL10_C", true, 0x38, 0xC0},
    {0x1A, "MASTER_CONFIG", true, 0x00, 0x00},
    {0x1B, "WAKE_UP_SRC", false, 0x00, 0x00},
    {0x1C, "TAP_SRC", false, 0x00, 0x00},
    {0x1D, "D6D_SRC", false, 0x00, 0x00},
    {0x1E, "STATUS_REG", false, 0x00, 0x00},
    {0x20, "OUT_TEMP_L", false, 0x00, 0x00},
    {0x21, "OUT_TEMP", false, 0x00, 0x00},
    {0x22, "OUTX_L_G", false, 0x00, 0x00},
    {0x23, "OUTX_H_G", false, 0x00, 0x00},
    {0x24, "OUTY_L_G", false, 0x00, 0x00},
    {0x25, "OUTY_H_G", false, 0x00, 0x00},
    {0x26, "OUTZ_L_G", false, 0x00, 0x00},
    {0x27, "OUTZ_H_G", false, 0x00, 0x00},
    {0x28, "OUTX_L_XL", false, 0x00, 0x00},
    {0x29, "OUTX_H_XL", false, 0x00, 0x00},
    {0x2A, "OUTY_L_XL", false, 0x00, 0x00},
    {0x2B, "OUTY_H_XL", false, 0x00, 0x00},
    {0x2C, "OUTZ_L_XL", false, 0x00, 0x00},
    {0x2D, "OUTZ_H_XL", false, 0x00, 0x00},
    {0x3A, "FIFO_STATUS1", false, 0x00, 0x00},
    {0x3B, "FIFO_STATUS2", false, 0x00, 0x00},
    {0x3C, "FIFO_STATUS3", false, 0x00, 0x00},
    {0x3D, "FIFO_STATUS4", false, 0x00, 0x00},
    {0x3E, "FIFO_DATA_OUT_L", false, 0x00, 0x00},
    {0x3F, "FIFO_DATA_OUT_H", false, 0x00, 0x00},
    {0x40, "TIMESTAMP0_REG", false, 0x00, 0x00},
    {0x41, "TIMESTAMP1_REG", false, 0x00, 0x00},
    {0x42, "TIMESTAMP2_REG", true, 0x00, 0x00},
    {0x4B, "STEP_TIMESTAMP_L", false, 0x00, 0x00},
    {0x4C, "STEP_TIMESTAMP_H", false, 0x00, 0x00},
    {0x4D, "STEP_COUNTER_L", false, 0x00, 0x00},
    {0x4E, "STEP_COUNTER_H", false, 0x00, 0x00},
    {0x53, "FUNC_SRC", false, 0x00, 0x00},
    {0x58, "TAP_CFG", true, 0x00, 0x00},
    {0x59, "TAP_THS_6D", true, 0x00, 0x00},
    {0x5A, "INT_DUR2", true, 0x00, 0x00},
    {0x5B, "WAKE_UP_THS", true, 0x00, 0x00},
    {0x5C, "WAKE_UP_DUR", true, 0x00, 0x00},
    {0x5D, "FREE_FALL", true, 0x00, 0x00},
    {0x5E, "MD1_CFG", true, 0x00, 0x00},
    {0x5F, "MD2_CFG", true, 0x00, 0x00},
};

const RegInfo* info(uint8_t address) {
  for (const auto& r : kRegs)
    if (r.address == address) return &r;
  return nullptr;
}

}  // namespace

uint8_t reservedBits(uint8_t address) {
  const RegInfo* r = info(address);
  return r ? r->reserved : 0;
}

const char* registerName(uint8_t address) {
  const RegInfo* r = info(address);
  return r ? r->name : "";
}

int registerAddress(const std::string& name) {
  for (const auto& r : kRegs)
    if (name == r.name) return r.address;
  return -1;
}

Lsm6ds3Registers::Lsm6ds3Registers(uint8_t who_am_i) : who_am_i_(who_am_i) { reset(); }

void Lsm6ds3Registers::reset() {
  for (auto& r : regs_) r = 0;
  for (const auto& r : kRegs) regs_[r.address] = r.reset;
  regs_[reg::WHO_AM_I] = who_am_i_;
  for (int i = 0; i < 7; ++i) {
    out_[i] = pending_[i] = 0;
    has_pending_[i] = false;
    half_read_[i] = 0;
  }
  status_ = 0;
  changed_ = true;
}

void Lsm6ds3Registers::report(uint8_t address, uint8_t value, const std::string& what, Misuse::Kind kind, uint8_t bits) {
  ++misuse_count_;
  if (misuse_.size() < 100) misuse_.push_back({address, value, what, kind, bits});
}

void Lsm6ds3Registers::write(uint8_t address, uint8_t value) {
  address &= 0x7F;
  const RegInfo* r = info(address);
  char hex[8];
  std::snprintf(hex, sizeof(hex), "0x%02X", address);
  if (!r) {
    report(address, value, std::string("write to reserved address ") + hex, Misuse::reserved_address);
    return;
  }
  if (!r->writable) {
    report(address, value, std::string("write to read-only register ") + r->name + " (" + hex + ")", Misuse::read_only);
    return;
  }
  if (value & r->reserved) {
    char bits[8];
    std::snprintf(bits, sizeof(bits), "0x%02X", value & r->reserved);
    report(address, value, std::string("write of reserved bits ") + bits + " in " + r->name + " (" + hex + ")",
           Misuse::reserved_bits, static_cast<uint8_t>(value & r->reserved));
    value &= static_cast<uint8_t>(~r->reserved);  // the chip ignores them
  }
  if (address == reg::CTRL3_C && (value & (kSwReset | kBoot))) {
    // SW_RESET and BOOT put every control register back to its power-on value; both bits clear themselves.
    reset();
    return;
  }
  regs_[address] = value;
  changed_ = true;
}

uint8_t Lsm6ds3Registers::readByte(uint8_t address) {
  address &= 0x7F;
  if (address == reg::STATUS_REG) return status_;
  if (address >= reg::OUT_TEMP_L && address <= reg::OUTZ_H_XL) {
    const int word = (address - reg::OUT_TEMP_L) / 2;
    const bool low_address = ((address - reg::OUT_TEMP_L) & 1) == 0;
    const bool ble = regs_[reg::CTRL3_C] & kBle;
    const uint16_t v = static_cast<uint16_t>(out_[word]);
    // BLE = 0: LSB at the lower address. BLE = 1: MSB at the lower address.
    const uint8_t byte = static_cast<uint8_t>(low_address != ble ? (v & 0xFF) : (v >> 8));
    // Reading an output clears its data-ready flag.
    status_ &= static_cast<uint8_t>(~(word == 0 ? kTda : word <= 3 ? kGda : kXlda));
    half_read_[word] |= low_address ? 1 : 2;
    if (half_read_[word] == 3) {
      half_read_[word] = 0;
      if (has_pending_[word]) {  // BDU: the pair has been read whole, the waiting value may land
        out_[word] = pending_[word];
        has_pending_[word] = false;
      }
    }
    return byte;
  }
  return regs_[address];
}

void Lsm6ds3Registers::read(uint8_t address, uint8_t n, uint8_t* out) {
  const bool inc = regs_[reg::CTRL3_C] & kIfInc;
  if (!inc && n > 1) {
    ++no_inc_bursts_;
    ++no_inc_by_address_[address & 0x7F];
    no_inc_length_[address & 0x7F] = n;
  }
  for (uint8_t i = 0; i < n; ++i) {
    out[i] = readByte(address);
    if (inc) address = static_cast<uint8_t>((address + 1) & 0x7F);
  }
}

void Lsm6ds3Registers::publish(int first_word, int n, const int16_t* v, uint8_t flag) {
  const bool bdu = regs_[reg::CTRL3_C] & kBdu;
  for (int i = 0; i < n; ++i) {
    const int w = first_word + i;
    if (bdu && (half_read_[w] == 1 || half_read_[w] == 2)) {
      pending_[w] = v[i];  // one byte of this pair has been read: hold the pair until the other is
      has_pending_[w] = true;
    } else {
      out_[w] = v[i];
      half_read_[w] = 0;
    }
  }
  status_ |= flag;
}

void Lsm6ds3Registers::publishTemperature(int16_t t) { publish(0, 1, &t, kTda); }
void Lsm6ds3Registers::publishGyro(const int16_t g[3]) { publish(1, 3, g, kGda); }
void Lsm6ds3Registers::publishAccel(const int16_t a[3]) { publish(4, 3, a, kXlda); }

}  // namespace imubench
