// The firmware of a host-mode run, as the rig's sketch does it (estimators/arduino/examples/ImubenchRig), on the
// firmware library compiled for the host: setup() at firmware.boot_s (lsm6ds3Begin with the scenario's registers; the
// chip is in power-down until then), then loop(): `if (clock - t0 >= 1000 / f_ech)` on the scenario's LoopClock with dt
// from the measured period (course §9.4.1, §10.3), busy for firmware.loop_cost_us after each pass, the gyro and
// accelerometer bursts, the calibration at rest, then the estimator bank on the calibrated samples. In firmware.mode
// pil the sketch's own ELF does all of this (app/pipeline/pil_run.h) and this loop never boots.
#pragma once

#include <functional>

#include "app/config/scenario.h"
#include "app/pipeline/estimator_bank.h"
#include "app/pipeline/simulate.h"
#include "estimators/calibration.h"
#include "estimators/lsm6ds3_driver.h"

namespace imubench {

// The driver settings begin() writes: lsm6ds3DefaultSettings with the scenario's firmware.address and registers.
Lsm6ds3Settings firmwareSettings(const Scenario& s);

class FirmwareLoop {
 public:
  // bus: the firmware's I2C bus to the chip (kept by the driver). Boots now if firmware.boot_s is 0 (host mode).
  // on_estimate: every pass that updated the estimators (may be empty). Throws as boot() does.
  FirmwareLoop(const Scenario& s, const ImuBus& bus, std::function<void(const EstimateRow&)> on_estimate);
  FirmwareLoop(const FirmwareLoop&) = delete;
  FirmwareLoop& operator=(const FirmwareLoop&) = delete;

  // One physics step's instant: setup() once firmware.boot_s has come, else a loop() pass if its clock says it is due
  // and the previous pass is over. `truth`: the truth at t (the estimates' reference, and the calibration's check).
  void step(double t, const TruthSample& truth);

  // The firmware's driver: the data-ready reads (app/pipeline/chip_reader.h) go through it too.
  Lsm6ds3& driver() { return dev_; }
  const Lsm6ds3& driver() const { return dev_; }
  bool booted() const { return booted_; }
  bool busOk() const { return bus_ok_; }

  // A sample as the firmware would calibrate it: cal_* = (raw - offset) x sensitivity once its offsets are known.
  void applyCalibration(ImuRow& row) const;

  // The calibration's outcome into stats: its offsets, when it ended, and the warnings (board moving, not finished).
  void finish(SimStats& stats) const;

 private:
  // setup(): lsm6ds3Begin; throws ScenarioError (no acknowledge: firmware.address is not chip.address) or SimError.
  void boot(double t);
  // The sketch's `if (now - t0 >= period)` on the scenario's clock: true (and dt, t0 updated) when a pass is due.
  bool due(double t, float* dt);

  const Scenario& s_;
  const bool host_;  // firmware.mode host (pil: never boots)
  const ImuBus bus_;
  const Lsm6ds3Settings settings_;
  Lsm6ds3 dev_{};
  bool booted_ = false;
  bool bus_ok_ = true;
  std::function<void(const EstimateRow&)> on_estimate_;
  EstimatorBank bank_;
  ImuCalibrationSettings cal_settings_;
  ImuCalibration cal_{};
  double calibration_end_s_ = -1;  // when the calibration finished (-1: never)
  double cal_rate_sum_ = 0;        // the truth's rate while the firmware calibrates: its mean biases the gyro offsets
  long long cal_rate_n_ = 0;
  const long long loop_hz_int_;    // the sketch's integer f_ech (millis, micros)
  uint32_t loop_t0_ = 0;           // the sketch's t0 (ms or us)
  double loop_t0_exact_ = 0;       // exact clock
  double busy_until_ = 0;          // the loop is still busy with its previous pass (firmware.loop_cost_us)
  EstimateRow est_;
};

}  // namespace imubench
