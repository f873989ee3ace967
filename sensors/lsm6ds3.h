// The virtual LSM6DS3: truth in, registers out. The signal chain runs in the chip's order:
//   truth (physics rate) -> anti-alias / gyro low-pass (continuous filters, discretised at the physics rate)
//   -> sampled on the chip's own ODR clock (optional ppm error; truth interpolated between physics steps)
//      The clock is one oscillator counted in whole periods of kClockHz (the least common multiple of every ODR, so
//      every ODR period is a whole number of counts) running clock_ppm fast; input times are taken to the nearest
//      nanosecond. A sensor's k-th sample has its tick at start + k * period counts, and it is in the output registers
//      for a read at time t exactly when its tick is at or before t (integer arithmetic, never accumulated times):
//      ticks of different sensors that coincide are one event.
//   -> error terms (sensors/error_model.h) and white noise (shaped by the same filter, discretised at the ODR)
//   -> gyro axis orientation (ORIENT_CFG_G) -> optional LPF2 / high-pass -> quantise with the datasheet sensitivity
//   -> saturate at int16 -> output registers (sensors/registers.h), STATUS_REG data-ready flags.
// Temperature: OUT_TEMP = (T + offset - 25) * 16 LSB/degC (256 on the TR-C), sampled when the first sensor turns on
// (so it is valid from the first read) and refreshed at 52 Hz while a sensor runs.
// Everything is decoded from the registers the firmware wrote; a power-down sensor (ODR 0000 or SLEEP_G) freezes its
// outputs and raises no data-ready flag.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>

#include "sensors/config.h"
#include "sensors/error_model.h"
#include "sensors/filters.h"
#include "sensors/registers.h"

namespace imubench {

struct ChipParams {
  bool trc = false;        // the LSM6DS3TR-C: WHO_AM_I 0x6A, 256 LSB/degC
  double clock_ppm = 0;    // ODR clock error [ppm]
  TriadParams gyro;        // SI: rad/s
  TriadParams accel;       // SI: m/s^2
  double temp_offset_sigma_c = 0;  // temperature sensor offset, 1 sigma per device
  // Datasheet-typical values (docs/chip-model.md, "Error model", lists them and how to override each).
  static ChipParams datasheet();
  // No error at all: quantisation and clipping only.
  static ChipParams ideal();
};

// What the chip senses at one physics step (SI, body frame).
struct ChipInput {
  double t = 0;                                  // s
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  // rad/s
  Eigen::Vector3d f = Eigen::Vector3d::Zero();      // m/s^2, specific force
  double temp_c = 25;
};

// One output event: new data landed in the output registers at time t.
struct ChipEvent {
  double t = 0;
  bool gyro = false, accel = false, temp = false;
};

class Lsm6ds3Chip {
 public:
  Lsm6ds3Chip(const ChipParams& p, uint64_t seed, double physics_hz);

  Lsm6ds3Registers& registers() { return regs_; }
  const Lsm6ds3Registers& registers() const { return regs_; }
  const ChipConfig& config() const { return cfg_; }

  // The next physics sample (t increasing). Publishes every output sample whose ODR tick falls in (t_prev, t], calling
  // on_event after each (so a data-ready-driven reader sees every sample).
  void feed(const ChipInput& in, const std::function<void(const ChipEvent&)>& on_event);

  long long clippedGyro() const { return clipped_g_; }    // samples with an axis at -32768 or +32767
  long long clippedAccel() const { return clipped_xl_; }
  long long samplesGyro() const { return n_g_; }
  long long samplesAccel() const { return n_xl_; }
  double tempOffset() const { return temp_offset_c_; }
  const TriadErrors& gyroErrors() const { return gyro_err_; }
  const TriadErrors& accelErrors() const { return accel_err_; }

 private:
  void reconfigure(long long count, double a);
  // One sample of each sensor, its input interpolated at fraction a of the physics step (0: its start, 1: its end).
  void sampleGyro(double a);
  void sampleAccel(double a);
  void sampleTemp(double a);
  // A sensor's (filtered) input at fraction a through its error model, everything but the white noise; *white: that
  // noise for one sample at odr.
  Eigen::Vector3d withErrors(TriadErrors& err, const Eigen::Vector3d& prev, const Eigen::Vector3d& now, double a,
                             double odr, Eigen::Vector3d* white);

 public:
  // The chip's clock: counts of kClockHz (LCM of 13, 26, 52, ..., 6660 Hz) periods, scaled by clock_ppm.
  static constexpr long long kClockHz = 47888436960LL;
  long long clockCount(double t) const;   // whole clock periods elapsed at time t (t to the nearest ns), floored
  double clockTime(long long count) const;  // the time of a count
  static long long period(double odr_hz);   // one ODR period in counts (0 for power-down)

 private:

  Lsm6ds3Registers regs_;
  ChipConfig cfg_;
  bool trc_;
  long long clock_ppb_;  // clock error in parts per billion
  double physics_hz_;
  TriadErrors gyro_err_, accel_err_;
  double temp_offset_c_ = 0;
  // Filters: signal at the physics rate, noise and post-filters at the ODR.
  LowPass2 sig_g_[3], sig_xl_[3], noise_g_[3], noise_xl_[3], lpf2_xl_[3];
  HighPass1 hp_g_[3], hp_xl_[3];
  double cfg_odr_g_ = -1, cfg_odr_xl_ = -1, cfg_lpf_g_ = -1, cfg_aa_ = -1;
  bool started_ = false;
  ChipInput prev_, now_;
  Eigen::Vector3d prev_g_f_ = Eigen::Vector3d::Zero(), now_g_f_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_xl_f_ = Eigen::Vector3d::Zero(), now_xl_f_ = Eigen::Vector3d::Zero();
  long long period_g_ = 0, period_xl_ = 0, period_t_ = 0;  // ODR periods in clock counts (0: off)
  long long next_g_ = 0, next_xl_ = 0, next_t_ = 0;        // next ticks in clock counts; kNever when off
  long long clipped_g_ = 0, clipped_xl_ = 0, n_g_ = 0, n_xl_ = 0;
};

// Quantise a value to int16 LSB with sensitivity `per_lsb` (same unit), saturating at -32768 / +32767.
int16_t quantize(double value, double per_lsb, bool* clipped = nullptr);

}  // namespace imubench
