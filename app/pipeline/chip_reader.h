// The firmware's data-ready reads, one per chip output sample (every sample is read), for imu.csv: STATUS_REG, then the
// gyro, accelerometer and temperature bursts through the firmware's driver, converted as the firmware does; on the rig,
// its potentiometers read at the truth's joint angles. In firmware.mode pil, the registers' values as the sketch would
// read them (PilFirmware::imuRow), without touching BDU or STATUS. And what the chip did over the run (summariseChip).
#pragma once

#include "app/config/scenario.h"
#include "app/pipeline/simulate.h"
#include "app/util/lang.h"
#include "estimators/lsm6ds3_driver.h"
#include "sensors/lsm6ds3.h"
#include "sensors/potentiometer.h"

namespace imubench {

class PilFirmware;

class ChipReader {
 public:
  // dev: the firmware's driver (FirmwareLoop::driver()); pil: the PIL run's firmware, or null in host mode.
  ChipReader(const Scenario& s, Lsm6ds3& dev, const PilFirmware* pil);
  // The reads of one output sample (a gyro or accelerometer sample, or both) at the truth of its physics step.
  const ImuRow& read(const ChipEvent& ev, const TruthSample& truth);
  const ImuRow& last() const { return row_; }
  bool busOk() const { return bus_ok_; }

 private:
  Lsm6ds3& dev_;
  const PilFirmware* pil_;
  const bool rig_;
  Potentiometer pot_roll_, pot_pitch_;
  ImuRow row_;
  bool bus_ok_ = true;
};

// What the chip did over the run, into stats: its configuration as decoded from its registers and this device's draw,
// the sample and saturation counts, and the warnings about them (IF_INC off first, then register misuse, saturation,
// sensors in power-down). last: the last data-ready read; dev: the firmware's driver if it booted (its burst counters),
// else null. The warnings are in `lang`.
void summariseChip(const Lsm6ds3Chip& chip, const ImuRow& last, const Lsm6ds3* dev, Lang lang, SimStats& stats);

// The chip's configuration, one line per setting, for the summary and the report, in the reader's language (register
// names and values as written in both): "CTRL1_XL 0x64, ...\naccel: 416 Hz, +-16 g (0.488 mg/LSB), high-performance
// mode, anti-alias 400 Hz\n..." or "...\naccéléromètre : 416 Hz, ±16 g (0,488 mg/LSB), mode haute performance, filtre
// anti-repliement 400 Hz\n...". Empty when the summary is not known.
std::string describeConfig(const ChipSummary& c, Lang lang);

// This device's error-model draw, one line per term: "gyro turn-on bias (X, Y, Z): +0.123, ... dps; sensitivity error
// ... %", the same for the accelerometer, their bias drifts, the temperature sensor's offset. Empty when not known.
std::string describeDraw(const ChipSummary& c, Lang lang);

}  // namespace imubench
