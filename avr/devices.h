// The bench's I2C slaves on the emulated Uno's bus.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "avr/uno.h"
#include "sensors/registers.h"

namespace imubench::avr {

// The virtual LSM6DS3 on I2C (datasheet §6.1.1): after SLA+W the first byte is the register address, each further
// byte written goes to the register pointed at; after a (repeated) START with SLA+R the bytes come from the pointer.
// The pointer advances after each byte when CTRL3_C.IF_INC is set, as Lsm6ds3Registers::read does for a burst, so
// IF_INC, BLE, BDU and STATUS_REG behave exactly as in host mode.
class Lsm6ds3I2c : public I2cDevice {
 public:
  explicit Lsm6ds3I2c(Lsm6ds3Registers& regs) : regs_(regs) {}
  bool start(bool read) override;
  bool write(uint8_t byte) override;
  uint8_t read() override;
  void stop() override;

  // Called at the end of every read transaction (STOP): its first register and the bytes read.
  std::function<void(uint8_t first, const uint8_t* bytes, int n)> on_read;
  std::function<void(uint8_t address, uint8_t value)> on_write;

 private:
  void advance();
  Lsm6ds3Registers& regs_;
  uint8_t pointer_ = 0;
  bool have_pointer_ = false, reading_ = false;
  uint8_t first_ = 0;
  uint8_t buf_[32] = {};
  int n_ = 0;
};

// The Grove LCD RGB Backlight: a 16x2 character display (an HD44780-compatible controller on I2C at 0x3E: each
// transfer is a control byte, Co = bit 7 (another control byte follows the next byte), RS = bit 6 (data, else an
// instruction), then the byte) and an RGB LED driver at 0x62 (PCA9633: a control byte whose low 4 bits address a
// register and bits 7..5 select auto-increment; PWM0 blue, PWM1 green, PWM2 red).
class GroveLcd {
 public:
  I2cDevice* text() { return &text_; }
  I2cDevice* rgb() { return &rgb_; }
  std::string line(int row) const;        // 16 characters, ASCII (0xDF as 'o', '?' for the others: the video's font)
  std::string lineUtf8(int row) const;    // the same in UTF-8 from the controller's character ROM (0xDF is °)
  std::string display() const;            // both lines, '\n' between; empty when the display is off
  uint8_t red() const { return led_[4]; }
  uint8_t green() const { return led_[3]; }
  uint8_t blue() const { return led_[2]; }
  bool on() const { return display_on_; }
  long long writes() const { return writes_; }

 private:
  void instruction(uint8_t c);
  void data(uint8_t c);
  struct Text : I2cDevice {
    GroveLcd* lcd;
    explicit Text(GroveLcd* l) : lcd(l) {}
    bool control = true, co = false, rs = false;
    bool start(bool read) override { control = true; return !read; }
    bool write(uint8_t b) override;
    uint8_t read() override { return 0; }
  } text_{this};
  struct Rgb : I2cDevice {
    GroveLcd* lcd;
    explicit Rgb(GroveLcd* l) : lcd(l) {}
    bool have_reg = false, inc = false;
    uint8_t reg = 0;
    bool start(bool read) override { have_reg = false; return !read; }
    bool write(uint8_t b) override;
    uint8_t read() override { return 0; }
  } rgb_{this};
  std::array<char, 0x68> ddram_ = [] { std::array<char, 0x68> a{}; a.fill(' '); return a; }();
  uint8_t addr_ = 0;
  bool increment_ = true, display_on_ = false;
  std::array<uint8_t, 16> led_{};
  long long writes_ = 0;
};

}  // namespace imubench::avr
