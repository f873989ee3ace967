// The LSM6DS3's error terms, each a small model with its own parameters (SI units inside: rad/s for the gyro, m/s^2 for
// the accelerometer). A triad (three axes) draws its per-device values once from the run's seed and then applies them.
//
//   y = (I + diag(s_T (T - 25))) G x + b + b_T (T - 25) + b_GM(t) + b_RW(t) + n
//   G = I + diag(scale) + cross-axis off-diagonals    (per-device draw)
//   b       turn-on bias (zero-g / zero-rate level)   (per-device draw)
//   b_T     bias temperature coefficient              (per-device draw)
//   s_T     sensitivity temperature coefficient       (per-device draw)
//   b_GM    bias instability, first-order Gauss-Markov (sigma, correlation time)
//   b_RW    rate random walk (random-walk bias)
//   n       white noise of density N: per sample at rate fs, N sqrt(fs) before the chip's filters
// Every per-device draw is Gaussian with the datasheet's "typ." figure as its standard deviation (ST's terminology: the
// zero-g level tolerance "describes the standard deviation of the range of zero-g levels of a population of sensors";
// docs/chip-model.md, "Noise density").
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "sensors/random.h"

namespace imubench {

// The noise-density convention, settled from ST's documents (docs/chip-model.md, "Noise density"):
// the datasheet's density N is the strength of continuous-time white noise (two-sided PSD N^2), as ST's design tip
// DT0064 Rev 1 (p. 5) reads it: "ARW in deg/sqrt(s) = noise density deg/s/sqrt(Hz)", ARW being the Allan deviation's
// tau^-1/2 line at tau = 1 s. So the Allan deviation of the rate is N / sqrt(tau) (not N / sqrt(2 tau), the one-sided
// reading), and an unfiltered sample at rate fs has sigma N sqrt(fs) (not N sqrt(fs / 2)).
inline double whiteNoiseAllanDeviation(double density, double tau_s) { return density / std::sqrt(tau_s); }
inline double whiteNoiseSampleSigma(double density, double fs_hz) { return density * std::sqrt(fs_hz); }

// White noise of continuous-time density `density` [unit/sqrt(Hz)], sampled at fs: sigma = whiteNoiseSampleSigma.
struct WhiteNoise {
  double density = 0;
  double sample(RandomStream& rng, double fs_hz) const;
};

// First-order Gauss-Markov process: stationary sigma, correlation time tau.
struct GaussMarkov {
  double sigma = 0, tau_s = 100;
  double x = 0;
  void start(RandomStream& rng);  // draws x from the stationary distribution
  double step(RandomStream& rng, double dt);
};

// Random walk of strength k [unit/sqrt(s)]: x grows as k sqrt(t).
struct RandomWalk {
  double k = 0;
  double x = 0;
  double step(RandomStream& rng, double dt);
};

struct TriadParams {
  double noise_density = 0;      // [SI/sqrt(Hz)]
  double bias_sigma = 0;         // [SI] turn-on bias, 1 sigma per axis
  double bias_instability = 0;   // [SI] Gauss-Markov sigma (0: off)
  double bias_corr_s = 100;      // [s] its correlation time
  double random_walk = 0;        // [SI/sqrt(s)] (0: off)
  double scale_sigma = 0;        // [-] sensitivity error, 1 sigma per axis
  double cross_axis_sigma = 0;   // [-] each off-diagonal term, 1 sigma
  double bias_tempco_sigma = 0;  // [SI/degC]
  double scale_tempco_sigma = 0; // [1/degC]
};

// One device's draw.
struct TriadDraw {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Matrix3d gain = Eigen::Matrix3d::Identity();
  Eigen::Vector3d bias_tempco = Eigen::Vector3d::Zero();
  Eigen::Vector3d scale_tempco = Eigen::Vector3d::Zero();
};

TriadDraw drawTriad(const TriadParams& p, RandomStream& rng);

class TriadErrors {
 public:
  TriadErrors() = default;
  TriadErrors(const TriadParams& p, uint64_t seed, const char* name);  // streams "<name>.draw", "<name>.bias", "<name>.noise"

  // The measured value before white noise: everything but n, advancing the slow processes by dt.
  Eigen::Vector3d apply(const Eigen::Vector3d& x, double temp_c, double dt);
  // White noise for one sample at rate fs.
  Eigen::Vector3d noise(double fs_hz);

  const TriadDraw& draw() const { return draw_; }

 private:
  TriadDraw draw_;
  GaussMarkov gm_[3];
  RandomWalk rw_[3];
  WhiteNoise white_;
  RandomStream bias_rng_{0, "bias"}, noise_rng_{0, "noise"};
};

}  // namespace imubench
