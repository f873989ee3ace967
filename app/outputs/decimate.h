// The run's plotted series kept in memory while it runs, bounded whatever its length: the PNGs (plots.h), report.html
// (report_html.h) and the Allan deviation are drawn from these, never by re-reading the run's CSVs (which stay complete).
//
// A DecimatedSeries cuts [0, duration] into `columns` equal time columns and keeps, per column, the minimum and the
// maximum of the samples that fell in it in the order they came, so a line through them (two points per column, at its
// first and third quarter) keeps every peak and every flat part of the full-rate curve: at one column per pixel or
// finer, the picture is the full-rate picture. A break (a wrap through ±180°) empties the column it falls in, so the
// curve is not drawn across the plot. Memory: 12 bytes a column, fixed at construction.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/config/scenario.h"
#include "app/outputs/metrics.h"
#include "app/pipeline/simulate.h"

namespace imubench {

class DecimatedSeries {
 public:
  DecimatedSeries(double duration_s, int columns);
  void add(double t, double v);  // a non-finite v is a break
  void breakAt(double t);
  int columns() const { return static_cast<int>(cols_.size()); }
  // The two points of column c (times at its first and third quarter, `columnTime`); false if the column is empty. A
  // broken column gives NaN.
  bool points(int c, float& first, float& second) const;
  double columnTime(int c, int half) const { return (c + 0.25 + 0.5 * half) * width_; }
  // [min, max] of every sample (false if none).
  bool range(double& lo, double& hi) const;

 private:
  struct Column {
    float lo = 0, hi = 0;
    uint8_t state = 0;  // 0 empty, 1 filled, 2 broken
    bool lo_first = true;
  };
  int columnOf(double t) const;
  std::vector<Column> cols_;
  double width_, inv_width_;
  double lo_ = INFINITY, hi_ = -INFINITY;
};

// An angle series through ±180°: `unwrap` adds the turns (continuous yaw), else a break where it wraps (pitch, heading
// error). A step of more than 270° between two samples is a wrap; the 180° flips near gimbal lock stay visible.
class AngleSeries {
 public:
  AngleSeries(double duration_s, int columns, bool unwrap) : s_(duration_s, columns), unwrap_(unwrap) {}
  void add(double t, double deg);
  const DecimatedSeries& series() const { return s_; }

 private:
  DecimatedSeries s_;
  bool unwrap_;
  bool have_ = false;
  double prev_ = 0, turns_ = 0;
};

// Overlapping Allan deviation of a rate signal, accumulated sample by sample in bounded memory: for each cluster size m
// (ten per decade from 4 samples up to a ninth of the expected run), theta (the running integral) is kept every
// b = ceil(m / 16) samples in a ring of 2m/b + 1 values, and sigma^2(m) = sum (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2 /
// (2 tau^2 terms) over every k that is a multiple of b: the IEEE Std 952 overlapping estimator (exactly it for m <= 16),
// its terms thinned to 16 per cluster length above. Memory: a few kB per channel, whatever the run's length.
class AllanAccumulator {
 public:
  AllanAccumulator(int channels, long long expected_samples);
  void add(const double* values);  // one sample of every channel
  long long samples() const { return n_; }
  struct Point {
    long long m;
    std::vector<double> adev;  // per channel, in the unit of the rate times... the rate's unit
  };
  // Cluster sizes with at least 2 cluster lengths of data on both sides (m <= n / 9, as the CSV's had), in order.
  std::vector<Point> result(double fs_hz) const;

 private:
  struct Tau {
    long long m, b;
    size_t ring;                 // values kept per channel
    std::vector<double> theta;   // ring of theta at multiples of b, per channel
    size_t head = 0, filled = 0;
    std::vector<double> sum;     // per channel
    long long terms = 0;
  };
  int channels_;
  long long n_ = 0;
  std::vector<double> theta_;  // running integral in samples (sum of values), per channel
  std::vector<Tau> taus_;
};

// Every series the run's plots draw, fed from the sinks' hooks (truth, imu and estimate rows) on simulate()'s worker
// thread. `estimators` are the plotted ones: outputs.plots.estimators, else under the course view the course's (the registry's
// in_course: accel_tilt, gyro sums, complementary, Madgwick, Kalman) when the run has one, else every estimator of the run.
class PlotSeries {
 public:
  static constexpr int kColumns = 1000;  // two points a column: 2000 points per curve
  // columns <= 0: kColumns, fewer for a short run (about two firmware loop passes a column, at least 100).
  explicit PlotSeries(const Scenario& s, int columns = 0);
  void addTruth(const TruthSample& t);
  void addImu(const ImuRow& r);
  // errors: the row's errors per estimator (ErrorsCsv's), if already computed.
  void addEstimate(const EstimateRow& r, const std::vector<AttitudeError>* errors = nullptr);

  struct Estimator {
    std::string name;
    size_t index;  // in Scenario::estimators (and EstimateRow::q)
    bool has_heading;
    std::vector<AngleSeries> angle;     // roll, pitch, yaw: the course view (yaw unwrapped), or its own (outputs.angles)
    std::vector<DecimatedSeries> q;     // w, x, y, z
    DecimatedSeries tilt_err;
    AngleSeries heading_err;            // wrapped, broken at the wrap
  };
  double duration_s;
  int columns;
  bool own_view;  // outputs.angles: own: the estimators' angles as their firmware gives them, wraps drawn as they are
  // roll, pitch, yaw, drawn continuously: the rig's joints where it has them (exactly the course convention, defined
  // through ROULIS ±90°), else the quaternion's angles on the branch nearest the previous sample (roll may pass ±90°,
  // yaw is unwrapped). In the course view each estimator's angles are drawn on the branch and turn nearest the truth's
  // (R = Rz(y) Rx(r) Ry(p) = Rz(y + 180) Rx(180 − r) Ry(p + 180)): the same attitude is drawn the same way.
  std::vector<AngleSeries> truth_angle;
  // Where the course convention's TANGAGE and LACET are undefined (the truth within 5° of ROULIS ±90°): [t0, t1] spans,
  // shaded in the pitch and yaw plots.
  std::vector<std::pair<double, double>> undefined_spans;
  std::vector<DecimatedSeries> truth_q;   // w, x, y, z
  std::vector<DecimatedSeries> truth_rate;  // body rate, dps
  std::vector<DecimatedSeries> raw;       // raw gx, gy, gz, ax, ay, az [LSB]
  std::vector<DecimatedSeries> conv;      // gx, gy, gz [dps], ax, ay, az [g] as the driver converted them
  std::vector<Estimator> estimators;
  // The rig: the potentiometers' angle (the sketch's conversion, estimators/rig_pots.h) and the gimbals' true joint
  // angles, roll and pitch (pots.png).
  bool has_pots = false;
  std::vector<DecimatedSeries> pot_angle, joint_angle, pot_error;  // pot_error: potentiometer - joint [deg]
  long long truth_rows = 0, imu_rows = 0, estimate_rows = 0;
  double truth_drawn[3] = {0, 0, 0};  // the truth's last drawn roll, pitch, yaw [deg]
  bool have_truth_drawn = false;
  int16_t raw_min[6], raw_max[6];
  // Per motion segment: the sums of the converted gyro rate (the segment means, shown on the rate plot).
  struct Segment {
    double t0, t1;
    double sum[3] = {};
    long long n = 0;
  };
  std::vector<Segment> segments;
  double gyro_dps_per_lsb = 0;  // the driver's sensitivity, as seen in the data (0: not seen)
  // Static scenarios: the Allan deviation of the six converted channels (null otherwise).
  std::unique_ptr<AllanAccumulator> allan;

 private:
  size_t segment_ = 0;
  bool rig_;                  // only the rig has potentiometers (and joints worth plotting against them)
  double joint_deg_[2] = {};  // the last truth's roll and pitch joints
  bool in_undefined_ = false;  // the last truth was in an undefined span
};

}  // namespace imubench
