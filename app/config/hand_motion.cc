#include "app/config/hand_motion.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sensors/random.h"
#include "sim/attitude.h"

namespace imubench {

namespace {

constexpr int kTones = 12;

double smootherstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

struct Tones {
  double f[3][kTones], phase[3][kTones], amp[3][kTones];
  double at(int a, double t) const {
    double x = 0;
    for (int k = 0; k < kTones; ++k) x += amp[a][k] * std::sin(2 * kPi * f[a][k] * t + phase[a][k]);
    return x;
  }
};

// Random tones with amplitudes scaled so that the RMS norm of the `order`-th derivative is `rms`.
Tones tones(RandomStream& rnd, double bandwidth, int order, double rms) {
  Tones t;
  double ms = 0;  // mean square of the order-th derivative's norm (sum over axes of half the squared amplitudes)
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < kTones; ++k) {
      t.f[a][k] = bandwidth * (0.1 + 0.9 * rnd.uniform());
      t.phase[a][k] = 2 * kPi * rnd.uniform();
      const double w = 2 * kPi * t.f[a][k];
      t.amp[a][k] = 1 / std::pow(w, order);  // the same derivative amplitude at every frequency
      ms += 0.5 * std::pow(t.amp[a][k] * std::pow(w, order), 2);
    }
  const double scale = ms > 0 ? rms / std::sqrt(ms) : 0;
  for (auto& axis : t.amp)
    for (double& x : axis) x *= scale;
  return t;
}


// The motion evaluated where it is asked for (no sampling: vibration and taps are exact at any physics step).
class HandMotion : public PoseSource {
 public:
  explicit HandMotion(const HandMotionSpec& s)
      : s_(s), rot_(make(s.motion_seed, "hand.rotation", s.bandwidth_hz, 1, s.rate_rms_dps * kPi / 180)),
        pos_(make(s.motion_seed, "hand.translation", s.bandwidth_hz, 2, s.acc_rms_g * kStandardGravity)) {
    // Rests: 1 s at each end, and rest_s every rest_every_s.
    rests_ = {{-1, 1}, {s.duration_s - 1, s.duration_s + 1}};
    if (s.rest_every_s > 0)
      for (double t = s.rest_every_s; t + s.rest_s < s.duration_s - 1; t += s.rest_every_s) rests_.push_back({t, t + s.rest_s});
    // Taps at Poisson times while moving.
    RandomStream rnd(s.motion_seed, "hand.taps");
    if (s.taps_per_s > 0)
      for (double t = 1.5;;) {
        t += -std::log(1 - rnd.uniform()) / s.taps_per_s;
        if (t > s.duration_s - 1.5) break;
        if (envelope(t) > 0.99 && envelope(t + kTapS) > 0.99) taps_.push_back(t);
      }
    if (s.vibration_hz > 0) {
      vib_w_ = 2 * kPi * s.vibration_hz;
      vib_amp_ = s.vibration_g * kStandardGravity / (vib_w_ * vib_w_);
    }
  }
  double start() const override { return 0; }
  double end() const override { return s_.duration_s; }
  PoseSample at(double t) const override {
    t = std::clamp(t, 0.0, s_.duration_s);
    const double e = envelope(t);
    Eigen::Vector3d r, p;
    for (int a = 0; a < 3; ++a) {
      r[a] = e * rot_.at(a, t);
      p[a] = e * pos_.at(a, t);
    }
    const double angle = r.norm();
    const Eigen::Quaterniond q =
        angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle)) : Eigen::Quaterniond::Identity();
    // A tap: a(tau) = A sin(2 pi tau / T) along the board's Z for one period T, so x(tau) = A T / 2pi (tau - T / 2pi
    // sin(2 pi tau / T)); each tap before moves the board by A T^2 / 2pi.
    const double A = s_.tap_g * kStandardGravity;
    const size_t k = static_cast<size_t>(std::upper_bound(taps_.begin(), taps_.end(), t) - taps_.begin());
    double z = 0;
    if (k > 0) {
      const double tau = t - taps_[k - 1];
      z = static_cast<double>(k - 1) * A * kTapS * kTapS / (2 * kPi) +
          (tau >= kTapS ? A * kTapS * kTapS / (2 * kPi)
                        : A * kTapS / (2 * kPi) * (tau - kTapS / (2 * kPi) * std::sin(2 * kPi * tau / kTapS)));
    }
    Eigen::Vector3d body(0, 0, z);
    if (vib_amp_ > 0) body += e * vib_amp_ * Eigen::Vector3d(std::sin(vib_w_ * t), std::cos(vib_w_ * t) - 1, 0);
    PoseSample out;
    out.t = t;
    out.p = Eigen::Vector3d(0, 0, 1) + p + q * body;  // a hand 1 m above the floor
    out.q = q;
    return out;
  }

 private:
  static constexpr double kTapS = 0.010;
  static Tones make(uint64_t seed, const char* name, double bandwidth, int order, double rms) {
    RandomStream rnd(seed, name);
    return tones(rnd, bandwidth, order, rms);
  }
  double envelope(double t) const {
    double e = 1;
    for (const auto& r : rests_) {
      if (t >= r.first && t <= r.second) return 0.0;
      if (t < r.first) e = std::min(e, smootherstep((r.first - t) / 0.5));
      if (t > r.second) e = std::min(e, smootherstep((t - r.second) / 0.5));
    }
    return e;
  }
  HandMotionSpec s_;
  Tones rot_, pos_;
  std::vector<std::pair<double, double>> rests_;
  std::vector<double> taps_;
  double vib_w_ = 0, vib_amp_ = 0;
};

}  // namespace

std::shared_ptr<const PoseSource> makeHandMotion(const HandMotionSpec& s) { return std::make_shared<const HandMotion>(s); }

}  // namespace imubench
