#include "app/config/hand_motion.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sensors/random.h"
#include "sim/attitude.h"

namespace imubench {

namespace {

constexpr int kTones = 12;
constexpr double kTapS = 0.010;  // a tap's length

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

// The random draws of 12 tones per axis: where each frequency lies in its band (u in [0, 1)) and its phase.
struct Draws {
  double u[3][kTones], phase[3][kTones];
};

Draws draws(uint64_t seed, const char* name) {
  RandomStream rnd(seed, name);
  Draws d;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < kTones; ++k) {
      d.u[a][k] = rnd.uniform();
      d.phase[a][k] = 2 * kPi * rnd.uniform();
    }
  return d;
}

// The mean over [0, duration] of the squared norm of the tones' `order`-th derivative, exactly: per axis the sum over
// pairs of b_j b_k <sin(w_j t + p_j) sin(w_k t + p_k)> = b_j b_k / 2 (<cos(dw t + dp)> - <cos(sw t + sp)>), with
// <cos(W t + P)> = (sin(W T + P) - sin P) / (W T) (cos P for W = 0). Two tones close in frequency do not average out
// over a short segment; this counts them as they are.
double meanSquare(const Tones& t, double duration, int order) {
  auto mean_cos = [&](double W, double P) {
    const double WT = W * duration;
    return std::abs(WT) < 1e-9 ? std::cos(P) : (std::sin(WT + P) - std::sin(P)) / WT;
  };
  double ms = 0;
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < kTones; ++j)
      for (int k = 0; k < kTones; ++k) {
        const double wj = 2 * kPi * t.f[a][j], wk = 2 * kPi * t.f[a][k];
        const double bj = t.amp[a][j] * std::pow(wj, order), bk = t.amp[a][k] * std::pow(wk, order);
        ms += 0.5 * bj * bk *
              (mean_cos(wj - wk, t.phase[a][j] - t.phase[a][k]) - mean_cos(wj + wk, t.phase[a][j] + t.phase[a][k]));
      }
  return ms;
}

// The tones at frequencies uniform in [lo, 1] x bandwidth, with amplitudes scaled so that the RMS norm of the
// `order`-th derivative is `rms`: on average over phases (duration 0), or over [0, duration] exactly.
Tones tones(const Draws& d, double bandwidth, double lo, int order, double rms, double duration = 0) {
  Tones t;
  double ms = 0;  // mean square of the order-th derivative's norm (sum over axes of half the squared amplitudes)
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < kTones; ++k) {
      t.f[a][k] = bandwidth * (lo + (1 - lo) * d.u[a][k]);
      t.phase[a][k] = d.phase[a][k];
      const double w = 2 * kPi * t.f[a][k];
      t.amp[a][k] = 1 / std::pow(w, order);  // the same derivative amplitude at every frequency
      ms += 0.5 * std::pow(t.amp[a][k] * std::pow(w, order), 2);
    }
  if (duration > 0) ms = meanSquare(t, duration, order);
  const double scale = ms > 0 ? rms / std::sqrt(ms) : 0;
  for (auto& axis : t.amp)
    for (double& x : axis) x *= scale;
  return t;
}

// A bound on |x_a(t)| over t in [0, duration] for every axis a of the tones. Sum |A_k| bounds it for any duration; over a
// finite one the tones rarely all peak together, so the sum is sampled at 20 points per period of the bandwidth (a
// phasor per tone, turned by one step each sample) and the sampled peak is raised by what a C2 function can exceed its
// chords by between samples, h^2 / 8 max|x''| <= h^2 / 8 sum |A_k| w_k^2. Past kMaxSamples samples (a segment of
// thousands of periods, where the sampled peak nears the sum anyway) the sum is the bound.
double peakBound(const Tones& t, double duration, double bandwidth) {
  constexpr double kMaxSamples = 65536;
  const double n = std::ceil(duration * 20 * bandwidth);
  double bound = 0;
  for (int a = 0; a < 3; ++a) {
    double sum = 0, curvature = 0;
    for (int k = 0; k < kTones; ++k) {
      const double w = 2 * kPi * t.f[a][k];
      sum += std::abs(t.amp[a][k]);
      curvature += std::abs(t.amp[a][k]) * w * w;
    }
    if (!(n <= kMaxSamples) || !(duration > 0)) {
      bound = std::max(bound, sum);
      continue;
    }
    const double h = duration / n;
    double re[kTones], im[kTones], step_re[kTones], step_im[kTones];
    for (int k = 0; k < kTones; ++k) {
      re[k] = std::cos(t.phase[a][k]);
      im[k] = std::sin(t.phase[a][k]);
      step_re[k] = std::cos(2 * kPi * t.f[a][k] * h);
      step_im[k] = std::sin(2 * kPi * t.f[a][k] * h);
    }
    double peak = 0;
    for (long i = 0; i <= static_cast<long>(n); ++i) {
      double x = 0;
      for (int k = 0; k < kTones; ++k) {
        x += t.amp[a][k] * im[k];
        const double r = re[k] * step_re[k] - im[k] * step_im[k];
        im[k] = re[k] * step_im[k] + im[k] * step_re[k];
        re[k] = r;
      }
      peak = std::max(peak, std::abs(x));
    }
    // 1e-9 of the sum covers the phasors' rounding over the samples (about 1e-16 per step).
    bound = std::max(bound, std::min(sum, peak + h * h / 8 * curvature + 1e-9 * sum));
  }
  return bound;
}

// The taps' and the vibration's largest offset of the chip from the hand (see HandMotion::at): a tap moves the board
// by A T^2 / 2 pi along its Z and the next one moves it back; the vibration's (sin, cos - 1) is at most 2 amplitudes.
double bodyOffsetBound(const HandMotionSpec& s) {
  double d = 0;
  if (s.taps_per_s > 0) d += s.tap_g * kStandardGravity * kTapS * kTapS / (2 * kPi);
  if (s.vibration_hz > 0) d += 2 * s.vibration_g * kStandardGravity / std::pow(2 * kPi * s.vibration_hz, 2);
  return d;
}

struct Translation {
  Tones tones;
  HandTranslationInfo info;
};

// The translation's tones, their RMS acceleration over the segment acc_rms_g: over [0.1, 1] x bandwidth if that stays
// within reach, else over [lo, 1] x bandwidth with lo the lowest that does (bisection: raising lo shrinks the amplitudes
// a / w^2), else at the bandwidth itself, scaled down to the reach.
Translation translation(const HandMotionSpec& s) {
  const Draws d = draws(s.motion_seed, "hand.translation");
  const double rms = s.acc_rms_g * kStandardGravity, B = s.bandwidth_hz;
  Translation out;
  out.info.reach_m = std::max(0.0, kHandReachM - bodyOffsetBound(s));
  auto peak = [&](double lo) { return peakBound(tones(d, B, lo, 2, rms, s.duration_s), s.duration_s, B); };
  double lo = 0.1, p = peak(lo), scale = 1;
  if (p > out.info.reach_m) {
    const double p1 = peak(1);
    if (p1 > out.info.reach_m) {
      lo = 1;
      scale = p1 > 0 ? out.info.reach_m / p1 : 0;
      p = out.info.reach_m;
    } else {
      double fails = 0.1;
      lo = 1;
      p = p1;
      for (int i = 0; i < 14; ++i) {
        const double mid = 0.5 * (fails + lo), pm = peak(mid);
        if (pm <= out.info.reach_m) {
          lo = mid;
          p = pm;
        } else {
          fails = mid;
        }
      }
    }
  }
  out.tones = tones(d, B, lo, 2, rms * scale, s.duration_s);
  out.info.lowest_hz = lo * B;
  out.info.acc_rms_g = s.acc_rms_g * scale;
  out.info.peak_m = p;
  return out;
}

// The motion evaluated where it is asked for (no sampling: vibration and taps are exact at any physics step).
class HandMotion : public PoseSource {
 public:
  HandMotion(const HandMotionSpec& s, Translation t)
      : s_(s), rot_(tones(draws(s.motion_seed, "hand.rotation"), s.bandwidth_hz, 0.1, 1, s.rate_rms_dps * kPi / 180)),
        pos_(std::move(t.tones)) {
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
    // A tap: a(tau) = +-A sin(2 pi tau / T) along the board's Z for one period T, so x(tau) = +-A T / 2pi (tau - T / 2pi
    // sin(2 pi tau / T)): a tap moves the board by D = A T^2 / 2pi, the first (and every other) one up its Z, the next
    // one back down, so the taps never carry the board away from the hand.
    const double A = s_.tap_g * kStandardGravity, D = A * kTapS * kTapS / (2 * kPi);
    const size_t k = static_cast<size_t>(std::upper_bound(taps_.begin(), taps_.end(), t) - taps_.begin());
    double z = 0;
    if (k > 0) {
      const double tau = t - taps_[k - 1];
      const double x = tau >= kTapS ? D : A * kTapS / (2 * kPi) * (tau - kTapS / (2 * kPi) * std::sin(2 * kPi * tau / kTapS));
      z = (k - 1) % 2 == 0 ? x : D - x;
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

std::shared_ptr<const PoseSource> makeHandMotion(const HandMotionSpec& s, HandTranslationInfo* info) {
  Translation t = translation(s);
  if (info) *info = t.info;
  return std::make_shared<const HandMotion>(s, std::move(t));
}

HandTranslationInfo handTranslationInfo(const HandMotionSpec& s) { return translation(s).info; }

}  // namespace imubench
