#include "app/config/trajectory.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <Eigen/Dense>

#include "app/util/lang.h"
#include "app/util/run_dir.h"
#include "app/util/text.h"
#include "sensors/filters.h"
#include "sim/attitude.h"

namespace imubench {

namespace {

// The even part of the signal about its first sample, beyond that sample: c2 t^2 + c4 t^4 of the least-squares
// polynomial of degree d through x[0..w-1] (samples 1/fs apart, t from x[0]; w > d >= 2; c4 = 0 below degree 4).
struct EvenPart {
  double c2 = 0, c4 = 0;
  double at(double t) const { return (c2 + c4 * t * t) * t * t; }
};
EvenPart edgeEvenPart(const std::vector<double>& x, size_t w, int d, double fs) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(w), d + 1);
  Eigen::VectorXd y(static_cast<Eigen::Index>(w));
  for (size_t k = 0; k < w; ++k) {
    const double u = static_cast<double>(k) / static_cast<double>(w - 1);  // scaled to [0, 1] for conditioning
    for (int p = 0; p <= d; ++p) a(static_cast<Eigen::Index>(k), p) = std::pow(u, p);
    y[static_cast<Eigen::Index>(k)] = x[k];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
  const double span = static_cast<double>(w - 1) / fs;
  EvenPart e;
  e.c2 = c[2] / (span * span);
  if (d >= 4) e.c4 = c[4] / std::pow(span, 4);
  return e;
}

// Zero-phase smoothing, as the usual filtfilt: the second-order Butterworth forward, then backward, over the signal
// extended at each end by its reflection about the end sample, each pass starting at steady state on its first value,
// and the extensions cut off again. A plain odd reflection (scipy's, x[-k] = 2 x[0] - x[k]) continues the position and
// its slope, so a recording that starts or ends moving is not filtered as a jump from rest; but it continues every
// even term of the signal about its end with the wrong sign (its curvature is minus the signal's), which pulls the
// smoothed acceleration at the ends to zero (by the whole end acceleration, decaying over ~20 ms at 15 Hz). So the
// reflection is about the end's even part E(t) = x[0] + c2 t^2 + c4 t^4 instead: x[-k] = 2 E(k / fs) - x[k], exact for
// any quintic, with c2 and c4 from a least-squares quartic over the first 3 / fc s (about the filter's own resolution).
// The extensions are 5 / fc s long (at most the signal's length): the filter's start-up, which decays as
// exp(-0.707 * 2 pi fc t), is down to e^-22 when the signal begins.
void filtfilt(std::vector<double>& x, double fc, double fs) {
  const size_t n = x.size();
  if (fc <= 0 || n < 3) return;
  LowPass2 f(fc, fs);
  if (f.bypassed()) return;
  const size_t pad = std::min(n - 1, static_cast<size_t>(std::ceil(5 * fs / fc)));
  const size_t w = std::min(n, static_cast<size_t>(std::ceil(3 * fs / fc)) + 1);
  const int d = static_cast<int>(std::min<size_t>(4, w >= 2 ? w - 2 : 0));  // fewer samples: a lower degree
  std::vector<double> rev(x.rbegin(), x.rend());
  const EvenPart front = d >= 2 ? edgeEvenPart(x, w, d, fs) : EvenPart{};
  const EvenPart back = d >= 2 ? edgeEvenPart(rev, w, d, fs) : EvenPart{};
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (size_t k = pad; k >= 1; --k) y.push_back(2 * (x.front() + front.at(static_cast<double>(k) / fs)) - x[k]);
  y.insert(y.end(), x.begin(), x.end());
  for (size_t k = 1; k <= pad; ++k) y.push_back(2 * (x.back() + back.at(static_cast<double>(k) / fs)) - x[n - 1 - k]);
  f.reset(y.front());
  for (double& v : y) v = f.step(v);
  f.reset(y.back());
  for (size_t i = y.size(); i-- > 0;) y[i] = f.step(y[i]);
  std::copy(y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n), x.begin());
}

// A pose file's rows as written: times and p x y z, q w x y z (nan where a value is missing; valid = a whole pose).
struct PoseRows {
  std::vector<double> t;
  std::vector<std::array<double, 7>> pose;
  std::vector<char> valid;
};

// Read line by line from `in` (a stream: the text itself is never held whole).
PoseRows readPoseRows(LineReader& in) {
  const std::string& file = in.name();
  std::string line;
  std::vector<std::string> header;
  if (!readCsvHeader(in, header))
    throw TrajectoryError(file + msgText(":1: empty file (a header with t_s and q_w.. was expected)",
                                         ":1: fichier vide (un en-tête avec t_s et q_w.. était attendu)"));
  auto column = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      for (size_t i = 0; i < header.size(); ++i)
        if (header[i] == n) return static_cast<int>(i);
    return -1;
  };
  const int ct = column({"t_s"});
  const int cq[4] = {column({"true_q_w", "q_w"}), column({"true_q_x", "q_x"}), column({"true_q_y", "q_y"}),
                     column({"true_q_z", "q_z"})};
  const int cp[3] = {column({"true_pos_x_m", "pos_x_m"}), column({"true_pos_y_m", "pos_y_m"}),
                     column({"true_pos_z_m", "pos_z_m"})};
  if (ct < 0) throw TrajectoryError(file + msgText(":1: missing column 't_s'", ":1: colonne « t_s » manquante"));
  for (int k = 0; k < 4; ++k)
    if (cq[k] < 0)
      throw TrajectoryError(file + msgText(":1: missing column '", ":1: colonne « ") + std::string("true_q_") +
                            "wxyz"[k] + msgText("' (or q_", " » manquante (ou q_") + "wxyz"[k] + ")");
  const bool has_pos = cp[0] >= 0 && cp[1] >= 0 && cp[2] >= 0;
  if (!has_pos && (cp[0] >= 0 || cp[1] >= 0 || cp[2] >= 0))
    throw TrajectoryError(file + msgText(":1: a position needs all three columns pos_x_m, pos_y_m, pos_z_m",
                                         ":1: une position demande les trois colonnes pos_x_m, pos_y_m, pos_z_m"));
  PoseRows rows;
  while (in.next(line)) {
    const uint64_t line_no = in.lineNumber();
    std::vector<std::string> f = splitCsvLine(line);
    if (f.size() == 1 && trimSpaces(f[0]).empty()) continue;  // a blank line
    for (auto& x : f) x = trimSpaces(x);
    auto number = [&](int col, bool nan_ok) {
      const std::string where = file + ":" + std::to_string(line_no) + ":" + std::to_string(col + 1) + " (" +
                                header[static_cast<size_t>(col)] + "): ";
      if (static_cast<size_t>(col) >= f.size())
        throw TrajectoryError(where + msgText("the row is too short", "la ligne est trop courte"));
      const std::string& s = f[static_cast<size_t>(col)];
      if (nan_ok && (s == "nan" || s == "NaN" || s == "NAN")) return std::nan("");
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
        throw TrajectoryError(where + msgText("'", "« ") + s +
                              msgText("' is not a finite number", " » n'est pas un nombre fini"));
      return v;
    };
    const double ti = number(ct, false);
    if (!rows.t.empty() && !(ti > rows.t.back()))
      throw TrajectoryError(file + ":" + std::to_string(line_no) + ":" + std::to_string(ct + 1) +
                            msgText(" (t_s): the time must increase", " (t_s): le temps doit croître"));
    std::array<double, 7> v{};
    for (int k = 0; k < 3; ++k) v[static_cast<size_t>(k)] = has_pos ? number(cp[k], true) : 0.0;
    for (int k = 0; k < 4; ++k) v[static_cast<size_t>(3 + k)] = number(cq[k], true);
    bool ok = true;
    for (double x : v) ok = ok && std::isfinite(x);
    if (ok && std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]) < 0.5)
      throw TrajectoryError(file + ":" + std::to_string(line_no) +
                            msgText(": the quaternion is not a rotation", ": le quaternion n'est pas une rotation"));
    rows.t.push_back(ti);
    rows.pose.push_back(v);
    rows.valid.push_back(ok);
  }
  return rows;
}

// Positions and unit quaternions at every row; a gap is bridged from its valid neighbours (linearly, spherically for
// the orientation), the rows before the first and after the last valid one hold it. Returns how many were bridged.
size_t bridgeGaps(const std::string& file, const PoseRows& r, std::vector<Eigen::Vector3d>& p,
                  std::vector<Eigen::Quaterniond>& q) {
  const size_t n = r.t.size();
  size_t first = n, last = 0, bridged = 0;
  for (size_t i = 0; i < n; ++i)
    if (r.valid[i]) first = std::min(first, i), last = i;
  if (first == n || first == last)
    throw TrajectoryError(file + msgText(": fewer than two rows with a whole pose (t_s, orientation, position)",
                                         ": moins de deux lignes avec une pose complète (t_s, orientation, position)"));
  p.assign(n, Eigen::Vector3d::Zero());
  q.assign(n, Eigen::Quaterniond::Identity());
  for (size_t i = 0; i < n; ++i)
    if (r.valid[i]) {
      p[i] = Eigen::Vector3d(r.pose[i][0], r.pose[i][1], r.pose[i][2]);
      q[i] = Eigen::Quaterniond(r.pose[i][3], r.pose[i][4], r.pose[i][5], r.pose[i][6]).normalized();
    }
  for (size_t i = 0; i < n; ++i) {
    if (r.valid[i]) continue;
    ++bridged;
    if (i < first || i > last) {
      const size_t j = i < first ? first : last;
      p[i] = p[j], q[i] = q[j];
      continue;
    }
    size_t a = i, b = i;
    while (!r.valid[a]) --a;
    while (!r.valid[b]) ++b;
    const double w = (r.t[i] - r.t[a]) / (r.t[b] - r.t[a]);
    p[i] = p[a] + w * (p[b] - p[a]);
    q[i] = q[a].slerp(w, q[b]);
  }
  return bridged;
}

// Every position coordinate and quaternion component low-passed at cutoff_hz, zero phase, at the file's median rate.
void smoothPoses(double cutoff_hz, double fs, std::vector<Eigen::Vector3d>& p, std::vector<Eigen::Quaterniond>& q) {
  const size_t n = p.size();
  std::vector<double> ch(n);
  for (int k = 0; k < 7; ++k) {
    if (stopRequested()) throw Interrupted("interrupted");
    for (size_t i = 0; i < n; ++i) ch[i] = k < 3 ? p[i][k] : (k == 3 ? q[i].w() : q[i].vec()[k - 4]);
    filtfilt(ch, cutoff_hz, fs);
    for (size_t i = 0; i < n; ++i) {
      if (k < 3)
        p[i][k] = ch[i];
      else if (k == 3)
        q[i].w() = ch[i];
      else
        q[i].vec()[k - 4] = ch[i];
    }
  }
}

}  // namespace

std::shared_ptr<const PoseSource> loadTrajectory(const TrajectorySpec& spec, TrajectoryInfo* info) {
  PoseRows rows;
  try {
    LineReader in(spec.file, msgText("trajectory file", "fichier de trajectoire"));
    rows = readPoseRows(in);
  } catch (const TextFileError& e) {
    throw TrajectoryError(e.what());
  }
  const std::vector<double>& t = rows.t;
  const size_t n = t.size();
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Quaterniond> q;
  // Between the stages (each well under 0.1 s at the bound on lines) a stop request is honoured, as while reading.
  auto stopPoint = [] {
    if (stopRequested()) throw Interrupted("interrupted");
  };
  stopPoint();
  const size_t bridged = bridgeGaps(spec.file, rows, p, q);
  stopPoint();
  // The bench's frame: ENU (x east, y north) -> X north, Y west, Z up is a turn of -90 deg about Z.
  if (spec.frame == "enu") {
    const Eigen::Quaterniond c(Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitZ()));
    for (size_t i = 0; i < n; ++i) p[i] = c * p[i], q[i] = c * q[i];
  }
  const Eigen::Vector3d lever(spec.lever_arm_m[0], spec.lever_arm_m[1], spec.lever_arm_m[2]);
  for (size_t i = 0; i < n; ++i) {
    if (i && q[i].dot(q[i - 1]) < 0) q[i].coeffs() = -q[i].coeffs();  // signs continuous
    p[i] += q[i] * lever;
  }
  std::vector<double> dts;
  for (size_t i = 1; i < n; ++i) dts.push_back(t[i] - t[i - 1]);
  std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
  const double fs = 1.0 / dts[dts.size() / 2];
  stopPoint();
  smoothPoses(spec.cutoff_hz, fs, p, q);
  stopPoint();
  std::vector<PoseSample> samples(n);
  for (size_t i = 0; i < n; ++i) samples[i] = {t[i], p[i], q[i].normalized()};
  if (info) *info = {n, bridged, fs, t.front(), t.back()};
  try {
    return std::make_shared<const PoseTrack>(samples);
  } catch (const SimError& e) {
    throw TrajectoryError(spec.file + ": " + e.what());
  }
}

}  // namespace imubench
