#include "sensors/lsm6ds3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sensors/chip_errors.h"
#include "sim/attitude.h"

namespace imubench {

namespace {
constexpr long long kNever = std::numeric_limits<long long>::max();
constexpr double kTempOdrHz = 52;

// floor(a / b) for b > 0.
long long floorDiv(__int128 a, __int128 b) {
  __int128 q = a / b;
  if (a % b != 0 && a < 0) --q;
  return static_cast<long long>(q);
}
}  // namespace

long long Lsm6ds3Chip::period(double odr_hz) {
  if (!(odr_hz > 0)) return 0;
  const long long f = std::llround(odr_hz);
  if (f <= 0 || f != odr_hz || kClockHz % f != 0)
    throw std::logic_error("ODR " + std::to_string(odr_hz) + " Hz is not a divisor of the chip's clock");
  return kClockHz / f;
}

long long Lsm6ds3Chip::clockCount(double t) const {
  // count = floor(t * kClockHz * (1 + ppb * 1e-9)) with t = t_ns * 1e-9: exact in 128-bit integers.
  const long long t_ns = std::llround(t * 1e9);
  return floorDiv(static_cast<__int128>(t_ns) * kClockHz * (1000000000LL + clock_ppb_),
                  static_cast<__int128>(1000000000LL) * 1000000000LL);
}

double Lsm6ds3Chip::clockTime(long long count) const {
  return static_cast<double>(count) / (static_cast<double>(kClockHz) * (1.0 + clock_ppb_ * 1e-9));
}

ChipParams ChipParams::datasheet() {
  ChipParams p;
  for (const auto& k : chipErrorKeys()) setChipError(p, k, k.datasheet);  // sensors/chip_errors.cc: the values, sources
  return p;
}

ChipParams ChipParams::ideal() { return ChipParams{}; }

int16_t quantize(double value, double per_lsb, bool* clipped) {
  const double lsb = std::nearbyint(value / per_lsb);
  bool c = false;
  int16_t out;
  if (!(lsb < 32767)) {
    out = 32767;
    c = lsb > 32767 || std::isnan(lsb);
  } else if (lsb <= -32768) {
    out = -32768;
    c = lsb < -32768;
  } else {
    out = static_cast<int16_t>(lsb);
  }
  if (clipped) *clipped = c || out == 32767 || out == -32768;
  return out;
}

Lsm6ds3Chip::Lsm6ds3Chip(const ChipParams& p, uint64_t seed, double physics_hz)
    : regs_(p.trc ? 0x6A : 0x69),
      trc_(p.trc),
      clock_ppb_(std::llround(p.clock_ppm * 1000.0)),
      physics_hz_(physics_hz),
      gyro_err_(p.gyro, seed, "gyro"),
      accel_err_(p.accel, seed, "accel") {
  RandomStream temp_rng(seed, "temp");
  temp_offset_c_ = p.temp_offset_sigma_c * temp_rng.normal();
  next_g_ = next_xl_ = next_t_ = kNever;
}

void Lsm6ds3Chip::reconfigure(long long count, double a) {
  const ChipConfig old = cfg_;
  cfg_ = decodeConfig(regs_);
  const double odr_g = cfg_.g_sleep ? 0 : cfg_.odr_g_hz;
  const double odr_xl = cfg_.odr_xl_hz;
  // A sensor that starts or changes rate starts counting its ODR periods now: its first sample is one period later.
  if (odr_g != cfg_odr_g_) {
    period_g_ = period(odr_g);
    next_g_ = odr_g > 0 ? count + period_g_ : kNever;
  }
  if (odr_xl != cfg_odr_xl_) {
    period_xl_ = period(odr_xl);
    next_xl_ = odr_xl > 0 ? count + period_xl_ : kNever;
  }
  const bool any = odr_g > 0 || odr_xl > 0;
  bool temp_starts = false;
  if (!any) {
    next_t_ = kNever;
  } else if (next_t_ == kNever) {
    // The temperature sensor runs with the first sensor that turns on: it converts at once, then at 52 Hz.
    period_t_ = period(kTempOdrHz);
    next_t_ = count + period_t_;
    temp_starts = true;
  }
  if (odr_g != cfg_odr_g_ || cfg_.lpf_g_hz != cfg_lpf_g_) {
    for (int i = 0; i < 3; ++i) {
      sig_g_[i] = LowPass2(cfg_.lpf_g_hz, physics_hz_);
      sig_g_[i].reset(now_.omega[i]);
      noise_g_[i] = odr_g > 0 ? LowPass2(cfg_.lpf_g_hz, odr_g) : LowPass2();
      noise_g_[i].reset(0);
    }
    prev_g_f_ = now_g_f_ = now_.omega;
  }
  if (odr_xl != cfg_odr_xl_ || cfg_.aa_xl_hz != cfg_aa_) {
    for (int i = 0; i < 3; ++i) {
      sig_xl_[i] = LowPass2(cfg_.aa_xl_hz, physics_hz_);
      sig_xl_[i].reset(now_.f[i]);
      noise_xl_[i] = odr_xl > 0 ? LowPass2(cfg_.aa_xl_hz, odr_xl) : LowPass2();
      noise_xl_[i].reset(0);
    }
    prev_xl_f_ = now_xl_f_ = now_.f;
  }
  if (odr_xl > 0 && (odr_xl != cfg_odr_xl_ || cfg_.lpf2_xl != old.lpf2_xl || cfg_.lpf2_xl_hz != old.lpf2_xl_hz ||
                     cfg_.hp_xl != old.hp_xl))
    for (int i = 0; i < 3; ++i) {
      lpf2_xl_[i] = cfg_.lpf2_xl ? LowPass2(cfg_.lpf2_xl_hz, odr_xl) : LowPass2();
      lpf2_xl_[i].reset(now_.f[i] / kStandardGravity);
      hp_xl_[i] = cfg_.hp_xl ? HighPass1(cfg_.hp_xl_hz, odr_xl) : HighPass1();
      hp_xl_[i].reset(now_.f[i] / kStandardGravity);
    }
  if (odr_g > 0 && (odr_g != cfg_odr_g_ || cfg_.hp_g != old.hp_g || cfg_.hp_g_hz != old.hp_g_hz))
    for (int i = 0; i < 3; ++i) {
      hp_g_[i] = cfg_.hp_g ? HighPass1(cfg_.hp_g_hz, odr_g) : HighPass1();
      hp_g_[i].reset(now_.omega[i] / kDeg);
    }
  cfg_odr_g_ = odr_g;
  cfg_odr_xl_ = odr_xl;
  cfg_lpf_g_ = cfg_.lpf_g_hz;
  cfg_aa_ = cfg_.aa_xl_hz;
  if (temp_starts) sampleTemp(a);
}

Eigen::Vector3d Lsm6ds3Chip::withErrors(TriadErrors& err, const Eigen::Vector3d& prev, const Eigen::Vector3d& now,
                                        double a, double odr, Eigen::Vector3d* white) {
  const Eigen::Vector3d x = prev + a * (now - prev);
  const double temp = prev_.temp_c + a * (now_.temp_c - prev_.temp_c);
  *white = err.noise(odr);
  return err.apply(x, temp, 1.0 / odr);
}

void Lsm6ds3Chip::sampleGyro(double a) {
  Eigen::Vector3d n;
  Eigen::Vector3d y = withErrors(gyro_err_, prev_g_f_, now_g_f_, a, cfg_odr_g_, &n);
  for (int i = 0; i < 3; ++i) y[i] += noise_g_[i].step(n[i]);
  int16_t out[3];
  bool clipped = false;
  for (int i = 0; i < 3; ++i) {
    const double dps = cfg_.orient_sign[i] * y[cfg_.orient_perm[i]] / kDeg;
    const double v = hp_g_[i].step(dps);
    bool c = false;
    out[i] = cfg_.g_axis[i] ? quantize(v, cfg_.sens_g_dps, &c) : 0;
    clipped |= c;
  }
  regs_.publishGyro(out);
  ++n_g_;
  clipped_g_ += clipped;
}

void Lsm6ds3Chip::sampleAccel(double a) {
  Eigen::Vector3d n;
  const Eigen::Vector3d y = withErrors(accel_err_, prev_xl_f_, now_xl_f_, a, cfg_odr_xl_, &n);
  int16_t out[3];
  bool clipped = false;
  for (int i = 0; i < 3; ++i) {
    double g = (y[i] + noise_xl_[i].step(n[i])) / kStandardGravity;
    g = lpf2_xl_[i].step(g);
    g = hp_xl_[i].step(g);
    bool c = false;
    out[i] = cfg_.xl_axis[i] ? quantize(g, cfg_.sens_xl_g, &c) : 0;
    clipped |= c;
  }
  regs_.publishAccel(out);
  ++n_xl_;
  clipped_xl_ += clipped;
}

void Lsm6ds3Chip::sampleTemp(double a) {
  const double temp = prev_.temp_c + a * (now_.temp_c - prev_.temp_c) + temp_offset_c_;
  regs_.publishTemperature(quantize(temp - 25.0, trc_ ? 1.0 / 256 : 1.0 / 16));
}

void Lsm6ds3Chip::feed(const ChipInput& in, const std::function<void(const ChipEvent&)>& on_event) {
  if (!started_) {
    prev_ = now_ = in;
    prev_g_f_ = now_g_f_ = in.omega;
    prev_xl_f_ = now_xl_f_ = in.f;
    started_ = true;
  } else {
    prev_ = now_;
    now_ = in;
    prev_g_f_ = now_g_f_;
    prev_xl_f_ = now_xl_f_;
    for (int i = 0; i < 3; ++i) {
      now_g_f_[i] = sig_g_[i].step(in.omega[i]);
      now_xl_f_[i] = sig_xl_[i].step(in.f[i]);
    }
  }
  // Configuration written by the firmware since the last step takes effect now.
  const long long c1 = clockCount(in.t);
  if (regs_.configChanged()) reconfigure(c1, 1.0);
  const double t0 = prev_.t, t1 = now_.t;
  const double span = t1 - t0;
  // Every tick at or before this step's time, in order; ticks of several sensors at one count are one event.
  for (;;) {
    const long long next = std::min({next_g_, next_xl_, next_t_});
    if (next > c1) break;
    const double tn = clockTime(next);
    const double a = span > 0 ? std::clamp((tn - t0) / span, 0.0, 1.0) : 1.0;
    ChipEvent ev;
    ev.t = tn;
    if (next_g_ == next) {
      sampleGyro(a);
      next_g_ += period_g_;
      ev.gyro = true;
    }
    if (next_xl_ == next) {
      sampleAccel(a);
      next_xl_ += period_xl_;
      ev.accel = true;
    }
    if (next_t_ == next) {
      sampleTemp(a);
      next_t_ += period_t_;
      ev.temp = true;
    }
    on_event(ev);
    // The reader may have reconfigured the chip from inside the event.
    if (regs_.configChanged()) reconfigure(next, a);
  }
}

}  // namespace imubench
