#include "avr/devices.h"

namespace imubench::avr {

bool Lsm6ds3I2c::start(bool read) {
  if (read) {
    reading_ = true;
    first_ = pointer_;
    n_ = 0;
  } else {
    reading_ = false;
    have_pointer_ = false;
  }
  return true;
}

void Lsm6ds3I2c::advance() {
  if (regs_.value(reg::CTRL3_C) & kIfInc) pointer_ = static_cast<uint8_t>((pointer_ + 1) & 0x7F);
}

bool Lsm6ds3I2c::write(uint8_t byte) {
  if (!have_pointer_) {
    pointer_ = byte & 0x7F;
    have_pointer_ = true;
    return true;
  }
  const uint8_t at = pointer_;
  regs_.write(at, byte);
  advance();
  if (on_write) on_write(at, byte);
  return true;
}

uint8_t Lsm6ds3I2c::read() {
  uint8_t b = 0;
  regs_.read(pointer_, 1, &b);
  advance();
  if (n_ < static_cast<int>(sizeof(buf_))) buf_[n_++] = b;
  return b;
}

void Lsm6ds3I2c::stop() {
  if (reading_ && on_read && n_ > 0) on_read(first_, buf_, n_);
  reading_ = false;
}

bool GroveLcd::Text::write(uint8_t b) {
  if (control) {
    co = b & 0x80;
    rs = b & 0x40;
    control = false;
    return true;
  }
  if (rs)
    lcd->data(b);
  else
    lcd->instruction(b);
  if (co) control = true;
  return true;
}

bool GroveLcd::Rgb::write(uint8_t b) {
  if (!have_reg) {
    reg = b & 0x0F;
    inc = (b & 0xE0) != 0;
    have_reg = true;
    return true;
  }
  lcd->led_[reg] = b;
  ++lcd->writes_;
  if (inc) reg = static_cast<uint8_t>((reg + 1) & 0x0F);
  return true;
}

void GroveLcd::instruction(uint8_t c) {
  ++writes_;
  if (c & 0x80) {  // set DDRAM address
    addr_ = c & 0x7F;
  } else if (c & 0x40) {
    // set CGRAM address: custom characters are not drawn
  } else if (c & 0x20) {
    // function set (8-bit / 2 lines / font): the display is always 16x2
  } else if (c & 0x10) {
    // cursor or display shift: not modelled
  } else if (c & 0x08) {
    display_on_ = c & 0x04;
  } else if (c & 0x04) {
    increment_ = c & 0x02;
  } else if (c & 0x02) {
    addr_ = 0;  // return home
  } else if (c & 0x01) {
    ddram_.fill(' ');
    addr_ = 0;
    increment_ = true;
  }
}

void GroveLcd::data(uint8_t c) {
  ++writes_;
  if (addr_ < ddram_.size()) ddram_[addr_] = static_cast<char>(c);
  // Two lines: 0x00..0x27 and 0x40..0x67.
  if (increment_) addr_ = addr_ == 0x27 ? 0x40 : addr_ == 0x67 ? 0x00 : static_cast<uint8_t>(addr_ + 1);
  else addr_ = addr_ == 0x00 ? 0x67 : addr_ == 0x40 ? 0x27 : static_cast<uint8_t>(addr_ - 1);
}

std::string GroveLcd::line(int row) const {
  std::string s(ddram_.begin() + (row ? 0x40 : 0), ddram_.begin() + (row ? 0x40 : 0) + 16);
  for (char& c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u == 0xDF) c = 'o';  // the ROM's degree sign, in an ASCII font
    else if (u < 0x20 || u > 0x7E) c = '?';
  }
  return s;
}

// The HD44780's character ROM A00 (the Grove LCD's, datasheet Table 4) in UTF-8 where it differs from ASCII: the
// degree sign a sketch writes as 0xDF among them; its katakana and the 8 custom characters are shown as '?'.
std::string GroveLcd::lineUtf8(int row) const {
  static const std::pair<unsigned char, const char*> rom[] = {
      {0x5C, "¥"}, {0x7E, "→"}, {0x7F, "←"}, {0xA5, "・"}, {0xDF, "°"}, {0xE0, "α"}, {0xE2, "β"}, {0xE3, "ε"},
      {0xE4, "µ"}, {0xE5, "σ"}, {0xE6, "ρ"}, {0xF2, "θ"}, {0xF3, "∞"}, {0xF4, "Ω"}, {0xF6, "Σ"}, {0xF7, "π"},
      {0xFD, "÷"}, {0xFF, "█"}};
  std::string out;
  for (int k = 0; k < 16; ++k) {
    const unsigned char c = static_cast<unsigned char>(ddram_[static_cast<size_t>((row ? 0x40 : 0) + k)]);
    const char* u = nullptr;
    for (const auto& [code, text] : rom)
      if (code == c) u = text;
    if (u) out += u;
    else out += c < 0x20 || c > 0x7E ? '?' : static_cast<char>(c);
  }
  return out;
}

std::string GroveLcd::display() const { return display_on_ ? line(0) + "\n" + line(1) : std::string(); }

}  // namespace imubench::avr
