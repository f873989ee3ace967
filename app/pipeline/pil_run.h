// firmware.mode: pil — the example sketch's own binary (estimators/arduino/examples/ImubenchRig, built for the Uno by
// tests/firmware against Debian's Arduino core) runs on the emulated ATmega328p of avr/, in lockstep with the physics:
// before each physics step's chip update the AVR runs up to that instant (cycle = (t - boot_s) * 16 MHz), so it reads
// the chip as the previous steps left it; the potentiometers' ADC inputs follow the rig's joints. The sketch's
// "E,<t_ms>,<dt_ms>,<12 hex floats>" lines (docs/pil.md) become the run's estimates; everything it prints
// is kept for serial.txt, and the LCD's text for the video's HUD.
#pragma once

#include <deque>
#include <nlohmann/json.hpp>
#include <memory>
#include <string>
#include <vector>

#include "app/pipeline/simulate.h"
#include "app/config/scenario.h"
#include "app/pipeline/sketch_build.h"
#include "sensors/lsm6ds3.h"
#include "sensors/potentiometer.h"

namespace imubench {

namespace avr {
class Uno;
class Lsm6ds3I2c;
class GroveLcd;
}  // namespace avr

// The scenario as a PIL run sees it: its estimators are the sketch's.
Scenario pilScenario(const Scenario& s);
// The ELF the run loads (build/firmware/arduino/ImubenchRig[_every1].elf); throws SimError if it is missing.
std::string pilElf(const Scenario& s);

// `imubench bench`'s pil section (app/cli/pil_bench.cc): AVR MHz achieved, real-time factor, wall time against host mode.
nlohmann::ordered_json pilBenchSection();
// `imubench bench`'s sketch section (app/cli/pil_bench.cc): a course sketch's build, cold and cached, and its run's speed.
nlohmann::ordered_json sketchBenchSection();

// report.md's section on the loop as measured in PIL (empty in host mode).
std::string pilReport(const SimStats& st);

class PilFirmware {
 public:
  PilFirmware(const Scenario& s, Lsm6ds3Chip& chip, const SimHooks& hooks);
  ~PilFirmware();
  // The AVR runs up to the sample's instant (the chip still holds what it published before); then the ADC inputs are
  // set from this sample for the next interval.
  void step(const TruthSample& sample);
  // A push button held from p.at_s for p.hold_s (simulated time, not before the AVR's present instant).
  void press(const Scenario::Press& p);
  // The chip's output sample as imu.csv shows it (the registers' values, read without touching BDU or STATUS).
  void imuRow(const ChipEvent& ev, ImuRow& row) const;
  // serial.txt's text, the loop's measured period / jitter / CPU load, warnings.
  void finish(SimStats& stats);
  const std::string& lcdText() const { return lcd_text_; }

 private:
  void onLine(const std::string& line, uint64_t cycle);
  void sketchWarnings(SimStats& stats) const;
  const TruthSample& truthAt(double t) const;
  void fillLoopStats(SimStats& stats) const;
  static constexpr size_t kMaxSerialLines = 1000000;  // serial.csv's rows at most (a flood is warned of)
  SketchBuild sketch_;
  std::vector<SimStats::SerialLine> serial_lines_;
  std::vector<SimStats::LcdState> lcd_states_;
  mutable double first_gyro_t_ = -1, first_accel_t_ = -1;  // the chip's first output samples
  double last_zero_read_t_ = -1;        // the sketch's last read of the outputs before it (they read 0)
  double prev_line_t_ = -1;             // the end of the last line printed with values
  std::string halted_;  // why the AVR stopped (it crashed), empty while it runs
  double halted_t_ = 0;
  const Scenario& s_;
  Lsm6ds3Chip& chip_;
  const SimHooks& hooks_;
  std::unique_ptr<avr::Uno> uno_;
  std::unique_ptr<avr::Lsm6ds3I2c> bus_;
  std::unique_ptr<avr::GroveLcd> lcd_;
  Potentiometer pot_roll_, pot_pitch_;
  std::deque<TruthSample> recent_;  // the truth of the last 0.5 s, for the estimates' instants
  std::string lcd_text_;
  long long lcd_writes_ = 0;
  // The loop as the chip sees it: the instants of the sketch's gyro burst reads (one per pass).
  std::vector<double> pass_t_, accel_t_;
  long long bad_lines_ = 0;
  double first_estimate_t_ = -1;
  double busy_cycles_ = 0;
};

}  // namespace imubench
