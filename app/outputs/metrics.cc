#include "app/outputs/metrics.h"

#include <algorithm>
#include <cmath>

#include "app/config/estimators.h"
#include "sim/attitude.h"

namespace imubench {

AttitudeError attitudeError(const Eigen::Quaterniond& est, const Eigen::Quaterniond& truth) {
  return attitudeError(est, truth, eulerFromQuat(truth));
}

AttitudeError attitudeError(const Eigen::Quaterniond& est, const Eigen::Quaterniond& truth, const Euler& b) {
  AttitudeError e;
  e.tilt = tiltError(est, truth) / kDeg;
  // d = q_est * q_true^-1 (w >= 0): its twist about world Z is the heading error.
  const Eigen::Quaterniond d = canonical(est.normalized() * truth.normalized().conjugate());
  e.total = rotationAngle(d) / kDeg;  // totalError(est, truth), from the d already made
  e.heading = std::remainder(2.0 * std::atan2(d.z(), d.w()), 2 * kPi) / kDeg;
  const Euler a = eulerFromQuat(est);
  e.roll = std::remainder(a.roll - b.roll, 2 * kPi) / kDeg;
  e.pitch = std::remainder(a.pitch - b.pitch, 2 * kPi) / kDeg;
  e.yaw = std::remainder(a.yaw - b.yaw, 2 * kPi) / kDeg;
  return e;
}

MetricsAccumulator::MetricsAccumulator(const std::vector<std::string>& names) : names_(names), sums_(names.size()) {
  for (const auto& n : names) has_heading_.push_back(estimatorHasHeading(n));
}

void MetricsAccumulator::add(double t, const std::vector<ImuQuaternion>& est, const Eigen::Quaterniond& truth,
                             std::vector<AttitudeError>* out) {
  const Euler truth_euler = eulerFromQuat(truth);
  const bool euler_defined = std::fabs(std::cos(truth_euler.roll)) >= std::sin(5 * kDeg);
  if (out) out->resize(est.size());
  for (size_t i = 0; i < est.size() && i < sums_.size(); ++i) {
    Sums& s = sums_[i];
    if (s.n == 0 && s.nan == 0) s.first_t = t;
    s.last_t = t;
    const Eigen::Quaterniond q = toEigen(est[i]);
    if (!scorable(q)) {
      ++s.nan;
      s.last_bad_t = t;
      if (out) (*out)[i] = AttitudeError{NAN, NAN, NAN, NAN, NAN, NAN};
      continue;
    }
    const AttitudeError e = attitudeError(q, truth, truth_euler);
    s.tilt2 += e.tilt * e.tilt;
    s.tilt_max = std::max(s.tilt_max, e.tilt);
    s.total2 += e.total * e.total;
    s.heading2 += e.heading * e.heading;
    s.roll2 += e.roll * e.roll;
    if (euler_defined) {
      s.pitch2 += e.pitch * e.pitch;
      s.yaw2 += e.yaw * e.yaw;
      ++s.n_defined;
    }
    s.final_tilt = e.tilt;
    if (e.tilt >= 1.0) s.last_bad_t = t;
    ++s.n;
    if (out) (*out)[i] = e;
  }
}

std::vector<EstimatorMetrics> MetricsAccumulator::result() const {
  std::vector<EstimatorMetrics> out;
  for (size_t i = 0; i < names_.size(); ++i) {
    const Sums& s = sums_[i];
    EstimatorMetrics m;
    m.name = names_[i];
    m.samples = s.n;
    m.nan_count = s.nan;
    m.has_heading = has_heading_[i];
    m.euler_singular_samples = s.n - s.n_defined;
    if (s.n == 0) {
      std::vector<EstimatorMetrics> one(1, m);
      markUnscored(one, s.nan > 0 ? "no estimate (every one was NaN)" : "no estimate",
                   s.nan > 0 ? "aucune estimation (toutes valaient NaN)" : "aucune estimation");
      m = one[0];
    } else {
      const double n = static_cast<double>(s.n);
      m.tilt_rms_deg = std::sqrt(s.tilt2 / n);
      m.tilt_max_deg = s.tilt_max;
      m.total_rms_deg = std::sqrt(s.total2 / n);
      m.heading_rms_deg = std::sqrt(s.heading2 / n);
      m.roll_rms_deg = std::sqrt(s.roll2 / n);
      m.pitch_rms_deg = s.n_defined ? std::sqrt(s.pitch2 / static_cast<double>(s.n_defined)) : NAN;
      m.yaw_rms_deg = s.n_defined ? std::sqrt(s.yaw2 / static_cast<double>(s.n_defined)) : NAN;
      if (!m.has_heading) m.heading_rms_deg = m.yaw_rms_deg = m.total_rms_deg = NAN;
      m.final_tilt_deg = s.final_tilt;
      m.converge_s = s.last_bad_t < 0 ? 0 : (s.last_bad_t >= s.last_t ? -1 : s.last_bad_t - s.first_t);
    }
    out.push_back(m);
  }
  return out;
}

void markUnscored(std::vector<EstimatorMetrics>& m, const std::string& why, const std::string& why_fr) {
  for (auto& e : m) {
    e.tilt_rms_deg = e.tilt_max_deg = e.total_rms_deg = e.heading_rms_deg = NAN;
    e.roll_rms_deg = e.pitch_rms_deg = e.yaw_rms_deg = e.final_tilt_deg = e.converge_s = NAN;
    e.unscored = why;
    e.unscored_fr = why_fr;
  }
}

double quantileSorted(const std::vector<double>& x, double p) {
  if (x.empty()) return NAN;
  const double h = (static_cast<double>(x.size()) - 1) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= x.size()) return x.back();
  return x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]);
}

const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names = {"tilt_rms_deg",   "tilt_max_deg",  "heading_rms_deg",
                                                 "total_rms_deg",  "final_tilt_deg", "roll_rms_deg",
                                                 "pitch_rms_deg",  "yaw_rms_deg"};
  return names;
}

bool isMetricName(const std::string& name) {
  const auto& n = metricNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

double metricByName(const EstimatorMetrics& m, const std::string& name) {
  const double* v[] = {&m.tilt_rms_deg,  &m.tilt_max_deg, &m.heading_rms_deg, &m.total_rms_deg,
                       &m.final_tilt_deg, &m.roll_rms_deg, &m.pitch_rms_deg,   &m.yaw_rms_deg};
  const auto& n = metricNames();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return *v[i];
  return NAN;
}

}  // namespace imubench
