// An emulated Arduino Uno: simavr's ATmega328p at 16 MHz running an ELF, with the bench's peripherals wired to it.
//   - I2C (TWI): devices attached at 7-bit addresses answer the AVR's master transactions; an address nobody answers
//     is not acknowledged. simavr 1.6 times every TWI bit at 1 us whatever TWBR says; the Uno rescales each of its
//     byte timers to the bit rate the sketch configured: SCL = F_CPU / (16 + 2 TWBR 4^TWPS) (ATmega328p §21.5.2).
//   - ADC: a millivolt value per channel (A0..A5), converted by simavr's ADC against AVCC = 5000 mV.
//   - digital inputs: pins driven high or low at given cycles (push buttons to ground, released = pulled up).
//   - UART0: every byte the sketch sends, at the baud rate it configured (simavr times the transmitter), kept and cut
//     into lines.
// Lockstep: advanceTo(cycle) runs the AVR until its cycle counter reaches `cycle`; the caller alternates it with the
// physics. Simulated time = cycle / 16 MHz.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace imubench::avr {

constexpr double kUnoHz = 16e6;

// A slave on the emulated I2C bus. start(): the master addressed it (read or write); return true to acknowledge.
class I2cDevice {
 public:
  virtual ~I2cDevice() = default;
  virtual bool start(bool read) = 0;
  virtual bool write(uint8_t byte) = 0;  // a byte the master sent; true: ACK
  virtual uint8_t read() = 0;            // a byte the master asks for
  virtual void stop() {}
};

struct UnoStats {
  uint64_t twi_starts = 0, twi_nacks = 0, twi_bytes = 0;
  uint64_t uart_bytes = 0;
  uint32_t twi_scl_hz = 0;  // the bus rate last configured (TWBR, TWPS)
  // The Arduino loop(), watched at its entry address (the ELF's `loop` symbol): calls, the cycle of the first, and
  // the cycles spent in the calls that used the I2C bus (the passes that did work; a call that only checks millis()
  // and returns, or sits in delay(), is idle). CPU load = busy / (now - first).
  uint64_t loop_calls = 0, loop_first_cycle = 0, loop_busy_cycles = 0;
  uint64_t loop_last_cycle = 0;  // the cycle of the last call of loop()
  uint64_t loop_busy_calls = 0, loop_busy_first = 0, loop_busy_last = 0;  // the calls that used the bus, their span
  // Jumps to address 0 after the start (a `jmp 0`, a null function pointer, a stack that ran wild): setup() runs again.
  uint64_t resets = 0;
  uint64_t nacked[2] = {0, 0};  // bit a: a START to 7-bit address a was not acknowledged
};

class Uno {
 public:
  // Loads the ELF (throws std::runtime_error naming the file if it cannot).
  explicit Uno(const std::string& elf_path);
  ~Uno();
  Uno(const Uno&) = delete;
  Uno& operator=(const Uno&) = delete;

  void attach(uint8_t address7, I2cDevice* device);  // not owned
  void setAnalogMillivolts(int channel, double mv);  // A0..A5 (channel 0..5)
  // An Arduino digital pin (0..13) driven high or low from `cycle` on (now if cycle <= the current cycle).
  void setDigitalPin(int pin, bool high, uint64_t cycle = 0);

  // Runs until the cycle counter reaches `cycle`. Throws std::runtime_error if the AVR crashed or stopped (a PC outside
  // the flash, a sleep with interrupts off); the Uno stays stopped at that cycle.
  void advanceTo(uint64_t cycle);
  uint64_t cycle() const;
  double seconds() const { return static_cast<double>(cycle()) / kUnoHz; }

  // UART0: everything sent so far, and a callback for each complete line ('\n'; '\r' dropped) with the cycle of its
  // last byte.
  const std::string& serial() const { return serial_; }
  std::function<void(const std::string& line, uint64_t cycle)> on_line;

  const UnoStats& stats() const { return stats_; }
  // A byte of the AVR's data space (SRAM, I/O) for tests.
  uint8_t data(uint16_t address) const;
  // UART0's baud rate as the sketch configured it (UBRR0, U2X0); 0 before Serial.begin().
  double baud() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::string serial_, line_;
  UnoStats stats_;
  friend struct Impl;
};

}  // namespace imubench::avr
