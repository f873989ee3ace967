// Accuracy of the estimators against the truth, over the scored part of a run (every firmware loop pass after
// calibration). Convention-free errors: tilt (angle between the true and estimated gravity directions in the body),
// heading (the twist about world Z of q_est * q_true^-1), total (geodesic angle of q_est * q_true^-1); and the course
// convention's roll, pitch, yaw differences (wrapped to +-180 deg). All in degrees.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "app/util/lang.h"
#include "estimators/imu_math.h"
#include "sim/attitude.h"

namespace imubench {

struct AttitudeError {
  double tilt = 0, heading = 0, total = 0, roll = 0, pitch = 0, yaw = 0;  // deg
};

AttitudeError attitudeError(const Eigen::Quaterniond& est, const Eigen::Quaterniond& truth);
// The same with the truth's Euler angles already computed (once per row, not once per estimator).
AttitudeError attitudeError(const Eigen::Quaterniond& est, const Eigen::Quaterniond& truth, const Euler& truth_euler);

struct EstimatorMetrics {
  std::string name;
  double tilt_rms_deg = 0, tilt_max_deg = 0, total_rms_deg = 0, heading_rms_deg = 0;
  double roll_rms_deg = 0, pitch_rms_deg = 0, yaw_rms_deg = 0, final_tilt_deg = 0;
  // Heading, yaw and total errors only where the estimator has a heading (registry has_heading; NaN = null, "—"
  // otherwise). Pitch and yaw RMS leave out the samples where the true roll is within 5 deg of +-90 (the course
  // convention's gimbal lock: pitch and yaw are undefined there, only their sum is), counted here.
  bool has_heading = true;
  long long euler_singular_samples = 0;
  long long nan_count = 0;
  long long samples = 0;
  double converge_s = -1;  // from the first scored estimate until the tilt error stays below 1 deg (-1: it never does)
  // Why there are no figures ("no estimate"; or the run's bus returned garbage): every figure above is then NaN
  // (null in metrics.json) and never the best of a sweep. Empty when scored.
  std::string unscored;
  std::string unscored_fr;  // the same in French, for the report (metrics.json keeps the English)
  bool scored() const { return unscored.empty(); }
  const std::string& unscoredIn(Lang lang) const {
    return lang == Lang::fr && !unscored_fr.empty() ? unscored_fr : unscored;
  }
};

// Makes every estimator's figures NaN with the reason given (the run's data were not the chip's outputs), in English and
// in French.
void markUnscored(std::vector<EstimatorMetrics>& m, const std::string& why, const std::string& why_fr = "");

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const std::vector<std::string>& names);
  // One firmware pass: estimate k of every estimator against the truth at time t; a non-finite estimate counts as NaN
  // and is not scored (its errors are NaN in `out`, if given).
  void add(double t, const std::vector<ImuQuaternion>& est, const Eigen::Quaterniond& truth,
           std::vector<AttitudeError>* out = nullptr);
  std::vector<EstimatorMetrics> result() const;

 private:
  struct Sums {
    double tilt2 = 0, tilt_max = 0, total2 = 0, heading2 = 0, roll2 = 0, pitch2 = 0, yaw2 = 0, final_tilt = 0;
    long long n = 0, nan = 0, n_defined = 0;  // n_defined: samples with the true pitch and yaw defined
    double first_t = 0, last_bad_t = -1, last_t = 0;
  };
  std::vector<std::string> names_;
  std::vector<Sums> sums_;
  std::vector<bool> has_heading_;
};

// The p-quantile (0 <= p <= 1) of sorted values, by linear interpolation between closest ranks (Hyndman & Fan type 7,
// the default of R and NumPy): h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). NaN when empty.
double quantileSorted(const std::vector<double>& sorted, double p);

// The metrics a batch (sweep, campaign) can rank by, in this order, and one of them by name (NaN for an unknown name:
// check isMetricName first).
const std::vector<std::string>& metricNames();
bool isMetricName(const std::string& name);
double metricByName(const EstimatorMetrics& m, const std::string& name);

}  // namespace imubench
