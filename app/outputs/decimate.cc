#include "app/outputs/decimate.h"

#include <algorithm>
#include <limits>

#include "sim/attitude.h"
#include "estimators/rig_pots.h"

namespace imubench {

DecimatedSeries::DecimatedSeries(double duration_s, int columns)
    : cols_(static_cast<size_t>(std::max(1, columns))),
      width_(std::max(duration_s, 1e-9) / std::max(1, columns)),
      inv_width_(1.0 / width_) {}

int DecimatedSeries::columnOf(double t) const {
  const double c = t * inv_width_;
  if (!(c >= 0)) return 0;
  return c >= static_cast<double>(cols_.size()) ? static_cast<int>(cols_.size()) - 1 : static_cast<int>(c);
}

void DecimatedSeries::add(double t, double v) {
  if (!std::isfinite(v)) {
    breakAt(t);
    return;
  }
  Column& c = cols_[static_cast<size_t>(columnOf(t))];
  const float f = static_cast<float>(v);
  if (c.state == 2) return;
  if (c.state == 0) {
    c.lo = c.hi = f;
    c.state = 1;
    c.lo_first = true;
  } else if (f < c.lo) {
    c.lo = f;
    c.lo_first = false;  // the minimum came after the maximum
  } else if (f > c.hi) {
    c.hi = f;
    c.lo_first = true;
  }
  lo_ = std::min(lo_, v);
  hi_ = std::max(hi_, v);
}

void DecimatedSeries::breakAt(double t) { cols_[static_cast<size_t>(columnOf(t))].state = 2; }

bool DecimatedSeries::points(int c, float& first, float& second) const {
  const Column& col = cols_[static_cast<size_t>(c)];
  if (col.state == 0) return false;
  if (col.state == 2) {
    first = second = std::numeric_limits<float>::quiet_NaN();
    return true;
  }
  first = col.lo_first ? col.lo : col.hi;
  second = col.lo_first ? col.hi : col.lo;
  return true;
}

bool DecimatedSeries::range(double& lo, double& hi) const {
  if (!(lo_ <= hi_)) return false;
  lo = lo_;
  hi = hi_;
  return true;
}

void AngleSeries::add(double t, double deg) {
  if (!std::isfinite(deg)) {
    s_.breakAt(t);
    have_ = false;
    return;
  }
  if (have_) {
    const double d = deg - prev_;
    if (d > 270 || d < -270) {
      if (unwrap_)
        turns_ += d > 0 ? -360 : 360;
      else
        s_.breakAt(t);
    }
  }
  prev_ = deg;
  have_ = true;
  s_.add(t, deg + turns_);
}

AllanAccumulator::AllanAccumulator(int channels, long long expected_samples)
    : channels_(channels), theta_(static_cast<size_t>(channels), 0.0) {
  long long last = 0;
  for (int i = 0;; ++i) {
    long long m = std::llround(4 * std::pow(10.0, i / 10.0));
    if (m > expected_samples / 9 + 1) break;
    const long long b = (m + 15) / 16;
    m = std::max(b, b * ((m + b / 2) / b));
    if (m <= last) continue;
    last = m;
    Tau t;
    t.m = m;
    t.b = b;
    t.ring = static_cast<size_t>(2 * (m / b) + 1);
    t.theta.assign(t.ring * static_cast<size_t>(channels), 0.0);
    t.sum.assign(static_cast<size_t>(channels), 0.0);
    t.filled = 1;  // theta_0 = 0 at slot 0
    t.head = 1;
    taus_.push_back(std::move(t));
  }
}

void AllanAccumulator::add(const double* values) {
  for (int c = 0; c < channels_; ++c) theta_[static_cast<size_t>(c)] += values[c];
  ++n_;
  for (Tau& t : taus_) {
    if (n_ % t.b != 0) continue;
    const size_t slot = t.head;
    for (int c = 0; c < channels_; ++c) t.theta[static_cast<size_t>(c) * t.ring + slot] = theta_[static_cast<size_t>(c)];
    t.head = (t.head + 1) % t.ring;
    if (t.filled < t.ring) ++t.filled;
    if (t.filled < t.ring) continue;
    // The ring holds theta at n, n - b, ..., n - 2m: n - m is m / b slots back, n - 2m is the oldest (the next head).
    const size_t back_m = (slot + t.ring - static_cast<size_t>(t.m / t.b)) % t.ring, back_2m = t.head;
    for (int c = 0; c < channels_; ++c) {
      const double* th = &t.theta[static_cast<size_t>(c) * t.ring];
      const double d = th[slot] - 2 * th[back_m] + th[back_2m];
      t.sum[static_cast<size_t>(c)] += d * d;
    }
    ++t.terms;
  }
}

std::vector<AllanAccumulator::Point> AllanAccumulator::result(double fs_hz) const {
  (void)fs_hz;  // theta is kept in samples: sigma^2 = sum d^2 / (2 m^2 terms), whatever the rate
  std::vector<Point> out;
  for (const Tau& t : taus_) {
    if (t.m > n_ / 9 || t.terms == 0) continue;
    Point p;
    p.m = t.m;
    for (int c = 0; c < channels_; ++c)
      p.adev.push_back(std::sqrt(t.sum[static_cast<size_t>(c)] /
                                 (2.0 * static_cast<double>(t.m) * static_cast<double>(t.m) * static_cast<double>(t.terms))));
    out.push_back(std::move(p));
  }
  return out;
}

namespace {
int columnsFor(const Scenario& s, int cols) {
  if (cols > 0) return cols;
  const double passes = s.duration_s * s.loop_hz / 2;
  return passes >= PlotSeries::kColumns ? PlotSeries::kColumns : std::max(100, static_cast<int>(passes));
}
}  // namespace

namespace {

// (r, p, y) [deg] as the representation of the same attitude nearest `ref`: itself or (180 − r, p + 180, y + 180), each
// angle moved by whole turns to the nearest of ref's. Without `yaw` (an estimator with no heading) only roll and
// pitch decide.
void nearestBranch(const double ref[3], double r, double p, double y, bool yaw, double out[3]) {
  const double cand[2][3] = {{r, p, y}, {180 - r, p + 180, y + 180}};
  double best = INFINITY;
  for (const auto& c : cand) {
    double v[3], cost = 0;
    for (int k = 0; k < 3; ++k) {
      v[k] = c[k] + 360 * std::round((ref[k] - c[k]) / 360);
      if (k < 2 || yaw) cost += std::fabs(v[k] - ref[k]);
    }
    if (cost < best) {
      best = cost;
      for (int k = 0; k < 3; ++k) out[k] = v[k];
    }
  }
}

}  // namespace

PlotSeries::PlotSeries(const Scenario& s, int c)
    : duration_s(s.duration_s), columns(columnsFor(s, c)), own_view(s.own_angles), rig_(s.setup == SetupKind::rig) {
  const double d = s.duration_s;
  const int cols = columns;
  for (int a = 0; a < 3; ++a) truth_angle.emplace_back(d, cols, false);  // continuous by construction (addTruth)
  for (int k = 0; k < 4; ++k) truth_q.emplace_back(d, cols);
  for (int k = 0; k < 3; ++k) truth_rate.emplace_back(d, cols);
  for (int k = 0; k < 2; ++k) pot_angle.emplace_back(d, cols), joint_angle.emplace_back(d, cols), pot_error.emplace_back(d, cols);
  for (int k = 0; k < 6; ++k) {
    raw.emplace_back(d, cols);
    conv.emplace_back(d, cols);
    raw_min[k] = 32767;
    raw_max[k] = -32768;
  }
  // outputs.plots.estimators, else under the course view the course's own estimators (the registry's in_course) when the
  // run has any, else every estimator of the run.
  std::vector<std::string> chosen = s.plot_estimators;
  if (chosen.empty() && !s.own_angles)
    for (const auto& e : s.estimators)
      if (estimatorInCourse(e.name)) chosen.push_back(e.name);
  for (size_t i = 0; i < s.estimators.size(); ++i) {
    const std::string& n = s.estimators[i].name;
    if (!chosen.empty() && std::find(chosen.begin(), chosen.end(), n) == chosen.end()) continue;
    Estimator e{n, i, estimatorHasHeading(n), {}, {}, DecimatedSeries(d, cols), AngleSeries(d, cols, false)};
    for (int a = 0; a < 3; ++a) e.angle.emplace_back(d, cols, false);  // course view: on the truth's branch
    for (int k = 0; k < 4; ++k) e.q.emplace_back(d, cols);
    estimators.push_back(std::move(e));
  }
  double t = 0;
  for (const auto& m : s.motion) {
    segments.push_back({t, std::min(t + m.duration_s, d)});
    t += m.duration_s;
    if (t >= d) break;
  }
  bool is_static = !s.motion.empty();
  for (const auto& seg : s.motion) is_static &= seg.kind == MotionKind::hold;
  if (is_static) allan = std::make_unique<AllanAccumulator>(6, static_cast<long long>(d * 6664) + 1);
}

void PlotSeries::addTruth(const TruthSample& t) {
  ++truth_rows;
  double drawn[3];
  if (t.has_joint[0] && t.has_joint[1] && t.has_joint[2]) {  // the rig's gimbals: roll, pitch, yaw as they turn
    drawn[0] = t.joints[1] / kDeg, drawn[1] = t.joints[2] / kDeg, drawn[2] = t.joints[0] / kDeg;
  } else {
    const Euler e = eulerFromQuat(t.q);
    const double a[3] = {e.roll / kDeg, e.pitch / kDeg, e.yaw / kDeg};
    if (have_truth_drawn) nearestBranch(truth_drawn, a[0], a[1], a[2], true, drawn);
    else std::copy(a, a + 3, drawn);
  }
  std::copy(drawn, drawn + 3, truth_drawn);
  have_truth_drawn = true;
  for (size_t k = 0; k < 3; ++k) truth_angle[k].add(t.t, drawn[k]);
  // Within 5° of ROULIS ±90° (any branch: |cos roll| small) the course convention's pitch and yaw are undefined.
  const bool undefined = std::fabs(std::cos(drawn[0] * kDeg)) < std::sin(5 * kDeg);
  if (undefined && (undefined_spans.empty() || !in_undefined_)) undefined_spans.push_back({t.t, t.t});
  if (undefined) undefined_spans.back().second = t.t;
  in_undefined_ = undefined;
  truth_q[0].add(t.t, t.q.w());
  truth_q[1].add(t.t, t.q.x());
  truth_q[2].add(t.t, t.q.y());
  truth_q[3].add(t.t, t.q.z());
  for (int k = 0; k < 3; ++k) truth_rate[static_cast<size_t>(k)].add(t.t, t.omega_body[k] / kDeg);
  if (rig_) {  // the rig's joints: yaw, roll, pitch (pots.png)
    joint_deg_[0] = t.joints[1] / kDeg;
    joint_deg_[1] = t.joints[2] / kDeg;
    joint_angle[0].add(t.t, joint_deg_[0]);
    joint_angle[1].add(t.t, joint_deg_[1]);
  }
}

void PlotSeries::addImu(const ImuRow& r) {
  ++imu_rows;
  if (r.has_pots) {
    has_pots = true;
    const double pot[2] = {rigPotRollDeg(r.pot_roll), rigPotPitchDeg(r.pot_pitch)};
    for (size_t k = 0; k < 2; ++k) {
      pot_angle[k].add(r.t, pot[k]);
      pot_error[k].add(r.t, pot[k] - joint_deg_[k]);
    }
  }
  double v[6];
  for (int k = 0; k < 3; ++k) {
    raw[static_cast<size_t>(k)].add(r.t, r.raw_g[k]);
    raw[static_cast<size_t>(3 + k)].add(r.t, r.raw_a[k]);
    conv[static_cast<size_t>(k)].add(r.t, r.g_dps[k]);
    conv[static_cast<size_t>(3 + k)].add(r.t, r.a_g[k]);
    raw_min[k] = std::min(raw_min[k], r.raw_g[k]);
    raw_max[k] = std::max(raw_max[k], r.raw_g[k]);
    raw_min[3 + k] = std::min(raw_min[3 + k], r.raw_a[k]);
    raw_max[3 + k] = std::max(raw_max[3 + k], r.raw_a[k]);
    if (gyro_dps_per_lsb == 0 && r.raw_g[k] != 0) gyro_dps_per_lsb = r.g_dps[k] / r.raw_g[k];  // g = raw x sensitivity
    v[k] = r.g_dps[k];
    v[3 + k] = r.a_g[k];
  }
  while (segment_ < segments.size() && r.t >= segments[segment_].t1) ++segment_;
  if (segment_ < segments.size() && r.t >= segments[segment_].t0) {
    Segment& sg = segments[segment_];
    for (int k = 0; k < 3; ++k) sg.sum[k] += r.g_dps[k];
    ++sg.n;
  }
  if (allan) allan->add(v);
}

void PlotSeries::addEstimate(const EstimateRow& r, const std::vector<AttitudeError>* errors) {
  ++estimate_rows;
  const Euler te = errors ? Euler{} : eulerFromQuat(r.truth.q);
  for (Estimator& e : estimators) {
    if (e.index >= r.q.size()) continue;
    const ImuQuaternion& qf = r.q[e.index];
    const Eigen::Quaterniond q = canonical(Eigen::Quaterniond(qf.w, qf.x, qf.y, qf.z));
    if (own_view && e.index < r.own.size()) {  // as the firmware prints them (no heading: no yaw curve)
      const ImuOwnAngles& o = r.own[e.index];
      e.angle[0].add(r.t, o.roll);
      e.angle[1].add(r.t, o.pitch);
      e.angle[2].add(r.t, o.hasYaw ? o.yaw : std::nan(""));
    } else {
      const Euler ea = eulerFromQuat(q);
      double v[3] = {ea.roll / kDeg, ea.pitch / kDeg, ea.yaw / kDeg};
      if (have_truth_drawn) nearestBranch(truth_drawn, v[0], v[1], v[2], e.has_heading, v);
      for (size_t k = 0; k < 3; ++k) e.angle[k].add(r.t, v[k]);
    }
    e.q[0].add(r.t, q.w());
    e.q[1].add(r.t, q.x());
    e.q[2].add(r.t, q.y());
    e.q[3].add(r.t, q.z());
    const AttitudeError err =
        errors && e.index < errors->size() ? (*errors)[e.index] : attitudeError(q, r.truth.q, te);
    e.tilt_err.add(r.t, err.tilt);
    e.heading_err.add(r.t, err.heading);
  }
}

}  // namespace imubench
