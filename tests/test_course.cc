// The course's own numbers (issue 15): each estimator's own angles and their singularities (analytic values of the
// course's formulas), the gyro sums' wrap (§10.4), the course tables filled from a run (the verification table's order
// and expected values from §8.5.1, the segment means of §5.2 after calibration, the sensitivity lesson of §6.2.2), the
// rig sketch's pot conversion, heading only where there is one, and the report in French.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "app/config/estimators.h"
#include "app/outputs/course_tables.h"
#include "app/outputs/decimate.h"
#include "app/outputs/metrics.h"
#include "app/outputs/report.h"
#include "app/pipeline/simulate.h"
#include "estimators/accel_tilt.h"
#include "estimators/gyro_integration.h"
#include "estimators/madgwick.h"
#include "estimators/rig_pots.h"

using namespace imubench;

namespace {

const double kR2D = 180.0 / M_PI;

std::unique_ptr<RunningEstimator> make(const std::string& name, const std::vector<std::pair<std::string, double>>& p = {}) {
  const EstimatorInfo* info = findEstimator(name);
  EstimatorSpec spec = defaultSpec(*info);
  for (const auto& kv : p)
    for (auto& q : spec.params)
      if (q.first == kv.first) q.second = kv.second;
  return info->make(spec, 250);
}

// A run's samples through the course tables, as runScenario hands them (no files).
struct TablesRun {
  Scenario s;
  SimStats st;
  std::vector<EstimatorMetrics> m;
  std::vector<CourseTableData> tables;
  EstimateRow last;
  const CourseTableData& table(const std::string& id) const {
    for (const auto& t : tables)
      if (t.id == id) return t;
    throw std::runtime_error("no table " + id);
  }
};

TablesRun runTables(const std::string& scenario, const std::vector<std::string>& sets, const std::string& estimators) {
  TablesRun r;
  r.s = loadScenario(imubenchHome() + "/scenarios/" + scenario + ".yaml", sets, estimators);
  CourseTables tables(r.s);
  std::vector<std::string> names;
  for (const auto& e : r.s.estimators) names.push_back(e.name);
  MetricsAccumulator acc(names);
  SimHooks h;
  h.truth = [&](const TruthSample& t) { tables.addTruth(t); };
  h.imu = [&](const ImuRow& row) { tables.addImu(row); };
  h.estimate = [&](const EstimateRow& row) {
    tables.addEstimate(row);
    acc.add(row.t, row.q, row.truth.q);
    r.last = row;
  };
  r.st = simulate(r.s, h);
  r.m = acc.result();
  r.tables = tables.tables(r.st, r.m);
  return r;
}

double cellValue(const TableCell& c) {
  EXPECT_EQ(c.kind, TableCell::Kind::Number);
  return c.value;
}

}  // namespace

// §8.1 vs §8.3 at ROULIS 90°: a = (-d, 1, +-d). Choice 1's TANGAGE is atan2(-ax, az) = atan2(d, +-d): 45° or 135°,
// whatever the true pitch (0); choice 3's is atan2(-ax, sign(az) sqrt(ay^2 + az^2)): atan(d / sqrt(1 + d^2)) or 180° minus
// it, depending on the sign of az alone. Both are flagged singular; away from 90° neither is.
TEST(OwnAngles, AccelTiltChoicesAtRoll90) {
  const double d = 0.01, small = std::atan(d / std::sqrt(1 + d * d)) * kR2D;
  auto c1 = make("accel_tilt", {{"choice", 1}}), c3 = make("accel_tilt", {{"choice", 3}});
  for (double sz : {1.0, -1.0}) {
    const ImuVector a = {static_cast<float>(-d), 1.0f, static_cast<float>(sz * d)};
    c1->update({0, 0, 0}, a, 0.004f);
    c3->update({0, 0, 0}, a, 0.004f);
    const ImuOwnAngles o1 = c1->ownAngles(), o3 = c3->ownAngles();
    EXPECT_NEAR(o1.pitch, sz > 0 ? 45.0 : 135.0, 1e-3);
    EXPECT_NEAR(o1.roll, std::atan2(1.0, std::sqrt(2) * d) * kR2D, 1e-3);
    EXPECT_NEAR(o3.pitch, sz > 0 ? small : 180.0 - small, 1e-3);
    EXPECT_NEAR(o3.roll, std::atan2(1.0, sz * std::sqrt(2) * d) * kR2D, 1e-3);
    EXPECT_TRUE(o1.singular);
    EXPECT_TRUE(o3.singular);
    EXPECT_FALSE(o1.hasYaw);
  }
  // ROULIS 60°, TANGAGE 20° (course convention): choice 1 gives both back, not singular.
  const double r = 60 / kR2D, p = 20 / kR2D;
  const ImuVector a = {static_cast<float>(-std::cos(r) * std::sin(p)), static_cast<float>(std::sin(r)),
                       static_cast<float>(std::cos(r) * std::cos(p))};
  c1->update({0, 0, 0}, a, 0.004f);
  EXPECT_NEAR(c1->ownAngles().roll, 60.0, 1e-3);
  EXPECT_NEAR(c1->ownAngles().pitch, 20.0, 1e-3);
  EXPECT_FALSE(c1->ownAngles().singular);
  // Choice 2 is singular at TANGAGE 90° (a = (-1, 0, 0)), not at ROULIS 90°.
  EXPECT_TRUE(accelTiltSingular(2, ImuVector{-1, 0, 0.001f}));
  EXPECT_FALSE(accelTiltSingular(2, ImuVector{0, 1, 0.001f}));
  EXPECT_TRUE(accelTiltSingular(1, ImuVector{0, 1, 0.001f}));
  EXPECT_FALSE(accelTiltSingular(1, ImuVector{-1, 0, 0.001f}));
}

// §10.4: 36 °/s about Z for 10 s is 360°. Unwrapped sums say 360; wrapped ones say 0 (mod 360). Both gyro sums.
TEST(OwnAngles, GyroSumsHonourTheirWrapSetting) {
  for (const char* name : {"gyro_naive", "gyro_euler"}) {
    auto grow = make(name, {{"wrap", 0}}), wrapped = make(name, {{"wrap", 1}});
    for (int i = 0; i < 1000; ++i) {
      grow->update({0, 0, 36}, {0, 0, 1}, 0.01f);
      wrapped->update({0, 0, 36}, {0, 0, 1}, 0.01f);
    }
    EXPECT_NEAR(grow->ownAngles().yaw, 360.0, 0.05) << name;
    EXPECT_NEAR(std::remainder(wrapped->ownAngles().yaw, 360.0), 0.0, 0.05) << name;
    EXPECT_GT(wrapped->ownAngles().yaw, -180.0f) << name;
    EXPECT_LE(wrapped->ownAngles().yaw, 180.0f) << name;
  }
  // The defaults: the §9.4 per-axis sketch does not wrap, the Euler-rate one (with §10.4's modulation) does.
  EXPECT_EQ(gyroNaiveDefaultSettings.wrap, false);
  EXPECT_EQ(gyroEulerDefaultSettings.wrap, true);
}

// §11.4: the Arduino library's getYaw adds 180°: at its identity start it prints LACET 180, the course convention 0.
TEST(OwnAngles, MadgwickPrintsTheLibrarysAngles) {
  auto m = make("madgwick");
  const ImuOwnAngles o = m->ownAngles();
  EXPECT_NEAR(o.yaw, 180.0, 1e-4);
  EXPECT_NEAR(o.roll, 0.0, 1e-4);
  EXPECT_NEAR(o.pitch, 0.0, 1e-4);
  EXPECT_NEAR(imuQuaternionToEuler(m->quaternion()).yaw, 0.0, 1e-4);
}

// The rig sketch's conversion: its two calibration points map onto -90 and +90, their midpoint onto 0.
TEST(Potentiometers, TheSketchsConversionThroughItsPoints) {
  // The sketch's two calibration points (876 / 158 counts roll, 161 / 885 pitch) and the line between them.
  EXPECT_FLOAT_EQ(rigPotRollDeg(876), -90.0f);
  EXPECT_FLOAT_EQ(rigPotRollDeg(158), 90.0f);
  EXPECT_FLOAT_EQ(rigPotRollDeg(517), 0.0f);
  EXPECT_FLOAT_EQ(rigPotPitchDeg(161), -90.0f);
  EXPECT_FLOAT_EQ(rigPotPitchDeg(885), 90.0f);
  EXPECT_FLOAT_EQ(rigPotPitchDeg(523), 0.0f);

}

// Heading only where there is one: accelerometer-only estimators have no heading, yaw nor total error (null).
TEST(Metrics, HeadingNullWithoutAHeading) {
  MetricsAccumulator acc({"accel_tilt", "quat_acc", "gyro_naive"});
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(143 * M_PI / 180, Eigen::Vector3d::UnitZ()));
  const std::vector<ImuQuaternion> est(3, ImuQuaternion{1, 0, 0, 0});
  for (int i = 0; i < 10; ++i) acc.add(i * 0.01, est, truth);
  const std::vector<EstimatorMetrics> m = acc.result();
  Scenario s;
  s.name = "x";
  const nlohmann::json j = nlohmann::json::parse(metricsJson(s, m));
  for (const char* n : {"accel_tilt", "quat_acc"}) {
    EXPECT_TRUE(j["estimators"][n]["heading_rms_deg"].is_null()) << n;
    EXPECT_TRUE(j["estimators"][n]["yaw_rms_deg"].is_null()) << n;
    EXPECT_TRUE(j["estimators"][n]["total_rms_deg"].is_null()) << n;
    EXPECT_NEAR(j["estimators"][n]["tilt_rms_deg"].get<double>(), 0.0, 1e-9) << n;
  }
  EXPECT_NEAR(j["estimators"]["gyro_naive"]["heading_rms_deg"].get<double>(), 143.0, 1e-6);
}

// §8.5.1's table, top to bottom.
TEST(CourseTables, VerificationRowsInTheCoursesOrder) {
  const std::vector<std::pair<char, int>> course = {{'Y', 90}, {'Y', 45}, {'X', 90},  {'X', 60},  {'X', 45}, {'0', 0},
                                                    {'X', -45}, {'X', -60}, {'X', -90}, {'Y', -45}, {'Y', -90}};
  ASSERT_EQ(courseVerificationRows().size(), course.size());
  for (size_t i = 0; i < course.size(); ++i) {
    EXPECT_EQ(courseVerificationRows()[i].axis, course[i].first);
    EXPECT_EQ(courseVerificationRows()[i].angle_deg, course[i].second);
  }
  double a[3];
  expectedAccel(0, 90, a);  // about Y +90: the accelerometer reads -1 g on X (§8.1: TANGAGE = atan2(-ax, az) = 90)
  EXPECT_NEAR(a[0], -1, 1e-12);
  EXPECT_NEAR(a[2], 0, 1e-12);
  expectedAccel(60, 0, a);  // about X +60: (0, sin 60, cos 60)
  EXPECT_NEAR(a[1], std::sqrt(3) / 2, 1e-12);
  EXPECT_NEAR(a[2], 0.5, 1e-12);
}

// The rig's verification run: every course position visited, in the course's order, expected values from the course's
// formulas, TANGAGE undefined (not scored) at ROULIS ±90°, the rest within the accelerometer's errors.
TEST(CourseTables, VerificationTableOnTheRig) {
  const TablesRun r = runTables("verification_table", {}, "accel_tilt");
  const CourseTableData& t = r.table("verification");
  ASSERT_GE(t.rows.size(), 12u);
  for (size_t i = 0; i < courseVerificationRows().size(); ++i) {
    const CourseTableRow& cr = courseVerificationRows()[i];
    const std::vector<TableCell>& row = t.rows[i];
    ASSERT_EQ(row.size(), t.header.size());
    const double roll = cr.axis == 'X' ? cr.angle_deg : 0, pitch = cr.axis == 'Y' ? cr.angle_deg : 0;
    double a[3];
    expectedAccel(roll, pitch, a);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(cellValue(row[1 + 2 * k]), a[k], 1e-9) << i;
      EXPECT_NEAR(cellValue(row[2 + 2 * k]), a[k], 0.03) << i;  // measured (mg-level biases and a 1 % scale error)
    }
    EXPECT_NEAR(cellValue(row[7]), roll, 1e-9) << i;
    if (std::abs(cr.angle_deg) == 90 && cr.axis == 'X') {
      EXPECT_EQ(row[10].kind, TableCell::Kind::None) << i;  // TANGAGE expected: undefined
      EXPECT_EQ(row[12].kind, TableCell::Kind::None) << i;  // and its error not scored
      EXPECT_EQ(row[11].kind, TableCell::Kind::Number) << i;  // what the sketch prints is shown
    } else {
      EXPECT_NEAR(cellValue(row[10]), pitch, 1e-9) << i;
      EXPECT_LT(std::fabs(cellValue(row[12])), 2.0) << i;
    }
    EXPECT_LT(std::fabs(cellValue(row[9])), 2.0) << i;
  }
  // The metrics leave the gimbal-lock samples out of the pitch RMS (it was ~50° with them).
  EXPECT_GT(r.m[0].euler_singular_samples, 0);
  EXPECT_LT(r.m[0].pitch_rms_deg, 2.0);
}

// §5.2: 180° in 5 s is 36 °/s. With a chip of exact sensitivity the calibrated gyro's mean over the turn is 36.00 ±
// 0.05 °/s (before calibration it is off by the zero-rate offset, ~5 °/s on this device).
TEST(CourseTables, SpinMeanRateAfterCalibration) {
  const TablesRun r = runTables("spin_36dps", {"chip.errors.gyro_scale=0", "chip.errors.gyro_cross_axis=0"}, "gyro_naive");
  const CourseTableData& t = r.table("segments");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_NEAR(cellValue(t.rows[1][6]), 36.0, 0.05);   // mean Gz
  EXPECT_NEAR(cellValue(t.rows[1][9]), 180.0, 0.3);   // angle turned by the gyro, blend edges included
  EXPECT_NEAR(cellValue(t.rows[1][10]), 180.0, 0.01); // the truth
  EXPECT_GT(std::fabs(r.st.offsets_lsb[2]), 10.0);    // there was an offset to remove
}

// §6.2.2: the driver converting with the "computed" 61.04 mdps/LSB instead of the datasheet's 70 scales every rate and
// every integrated angle by 61.04 / 70 (same seed: the same raw samples).
TEST(CourseTables, WrongSensitivityScalesTheAngles) {
  const TablesRun right = runTables("spin_36dps", {"duration_s=8"}, "gyro_naive");
  const TablesRun wrong = runTables("spin_36dps", {"duration_s=8", "firmware.gyro_sensitivity_mdps_lsb=61.04"}, "gyro_naive");
  const double ratio = 61.04 / 70.0;
  EXPECT_NEAR(wrong.last.own[0].yaw / right.last.own[0].yaw, ratio, 1e-4);
  EXPECT_NEAR(cellValue(wrong.table("segments").rows[1][6]) / cellValue(right.table("segments").rows[1][6]), ratio, 1e-4);
  // The sensitivity table says which one the driver used.
  EXPECT_NEAR(cellValue(wrong.table("sensitivity").rows[2][1]), 61.04, 1e-3);
  EXPECT_NEAR(cellValue(right.table("sensitivity").rows[2][1]), 70.0, 1e-4);  // the driver's float
  EXPECT_NEAR(cellValue(right.table("sensitivity").rows[1][1]), 4000.0 / 65536 * 1000, 1e-9);
}

// --lang fr: the report in the course's words, with the French decimal comma.
TEST(CourseTables, FrenchReport) {
  TablesRun r = runTables("spin_36dps", {"duration_s=4", "outputs.lang=fr"}, "accel_tilt,gyro_naive,complementary,madgwick");
  ReportExtras x;
  x.tables = r.tables;
  const std::string md = reportMarkdown(r.s, r.st, r.m, x);
  for (const char* term : {"ROULIS", "TANGAGE", "LACET", "accéléromètre", "gyromètre", "Étalonnage", "étalonnage",
                           "fréquence d'échantillonnage", "Tableau de vérification", "Métriques"})
    EXPECT_NE(md.find(term), std::string::npos) << term;
  EXPECT_NE(md.find("| 250,0 | millis |"), std::string::npos);  // f_ech with a decimal comma
  EXPECT_EQ(md.find("Metrics ("), std::string::npos);
  // The chip's configuration and this device's draw in French, with the decimal comma (spin_36dps runs the rig's sketch
  // settings: +-16 g, 0.488 mg/LSB in datasheet table 3); the register names and values as written.
  for (const char* term : {"accéléromètre : 416 Hz, ±16 g (0,488 mg/LSB)", "filtre anti-repliement", "CTRL1_XL 0x",
                           "biais à la mise sous tension du gyromètre", "erreur de sensibilité", "°/s/°C",
                           "décalage du capteur de température : "})
    EXPECT_NE(md.find(term), std::string::npos) << term;
  for (const char* english : {"anti-alias", "sensitivity error", "degC", "turn-on bias", "high-performance"})
    EXPECT_EQ(md.find(english), std::string::npos) << english;
  // The motion segments' names: spin_36dps holds, turns at 36 °/s, holds.
  EXPECT_NE(md.find("| palier |"), std::string::npos);  // a hold keeps the command: a still board, or a speed held
  EXPECT_NE(md.find("| vitesse imposée |"), std::string::npos);  // a rate segment: a step or a ramp of speed
  EXPECT_EQ(md.find("| hold |"), std::string::npos);
  r.s.lang = Lang::en;
  const std::string en = reportMarkdown(r.s, r.st, r.m, x);
  EXPECT_NE(en.find("## Metrics (after calibration"), std::string::npos);
  EXPECT_NE(en.find("accel: 416 Hz, +-16 g (0.488 mg/LSB)"), std::string::npos);
  EXPECT_NE(en.find("sensitivity error"), std::string::npos);
}

// Issue 25 item 6: the tables do not contradict themselves. The motor bench (2 s steps under a 2 s blend): its first
// hold does not turn (the ramp's blend is the next segment's), its steps have no steady part and are averaged whole,
// where the calibrated gyro reads the true rate (below the 2294 °/s saturation); the accelerometer's angles are given
// at rest only.
TEST(CourseTables, MotorBenchSegmentsSayWhatTheyAre) {
  const TablesRun r = runTables("motor_bench_500rpm", {}, "accel_tilt,gyro_naive");
  const CourseTableData& t = r.table("segments");
  ASSERT_EQ(t.rows.size(), 7u);
  ASSERT_EQ(t.header.back(), "means over");
  EXPECT_LT(std::fabs(cellValue(t.rows[0][10])), 0.5);  // "hold" turned (true): it held still
  for (int k = 1; k <= 2; ++k) {  // 100 rpm, 200 rpm: 600·k °/s, blended from 600·(k-1) and to 600·(k+1)
    const std::vector<TableCell>& row = t.rows[static_cast<size_t>(k)];
    const double gz = cellValue(row[6]), truth = cellValue(row[7]);
    EXPECT_GT(truth, 600.0 * (k - 1)) << k;
    EXPECT_LT(truth, 600.0 * (k + 1)) << k;
    EXPECT_NEAR(gz, truth, 0.01 * truth) << k;  // the gyro's scale error is under 1 %
    EXPECT_EQ(row[11].kind, TableCell::Kind::None) << k;  // ROULIS acc: moving
    EXPECT_EQ(row[11].text, "moving") << k;
    EXPECT_NE(row.back().text.find("whole segment"), std::string::npos) << k;
  }
  EXPECT_EQ(t.rows[6][11].kind, TableCell::Kind::Number);  // the last hold, at rest: the accelerometer's angles
  EXPECT_NE(t.rows[6].back().text.find("steady part"), std::string::npos);
  EXPECT_EQ(t.note.find("static only"), std::string::npos);
}

// The verification note tells what this run did: an accelerometer left uncalibrated is not called calibrated; a move
// with no hold after it is named as missing; choice 2's undefined angle is its ROULIS at TANGAGE ±90°.
TEST(CourseTables, VerificationNoteFollowsTheRun) {
  const TablesRun nocal = runTables("wedge_45", {"firmware.calibrate_accel=false"}, "accel_tilt");
  const std::string& n1 = nocal.table("verification").note;
  EXPECT_EQ(n1.find("(calibrated)"), std::string::npos) << n1;
  EXPECT_NE(n1.find("the accelerometer is not calibrated"), std::string::npos) << n1;
  const TablesRun unheld =
      runTables("verification_table", {"duration_s=8", "motion=[{hold_s: 3}, {move: {roll_deg: 45}, for_s: 1}, "
                                                        "{hold_s: 3}, {move: {roll_deg: 0}, for_s: 1}]"}, "accel_tilt");
  const CourseTableData& v = unheld.table("verification");
  EXPECT_NE(v.note.find("move of segment 3 is not in this table"), std::string::npos) << v.note;
  const TablesRun c2 = runTables("verification_table", {"outputs.angles=own", "estimators.accel_tilt.choice=2"},
                                 "accel_tilt");
  const std::string& n2 = c2.table("verification").note;
  EXPECT_NE(n2.find("at TANGAGE ±90° the ROULIS of choice 2"), std::string::npos) << n2;
  EXPECT_EQ(n2.find("TANGAGE of choice 1"), std::string::npos) << n2;
  // The calibration note counts this run's samples, not a fixed 500.
  const TablesRun few = runTables("wedge_45", {"firmware.calibration_samples=375"}, "accel_tilt");
  const std::string& cn = few.table("calibration").note;
  EXPECT_EQ(cn.rfind("375 samples", 0), 0u) << cn;
  EXPECT_EQ(cn.find("500 on the rig"), std::string::npos) << cn;
  EXPECT_NE(cn.find("which takes 1000"), std::string::npos) << cn;
}

// Issue 25 item 7: the same attitude is drawn the same way. The body turns about X through ROULIS 90° to 120° while
// spinning in yaw (two turns); an estimator 0.3° off about an arbitrary axis must be drawn as near the truth as that
// error allows on every angle outside the shaded span (where the course convention's TANGAGE and LACET are undefined), however its
// quaternion's angles fold (roll at 90°, pitch and yaw jumping 180°, yaw wrapping at ±180°).
TEST(PlotSeries, TheSameAttitudeIsDrawnTheSameWay) {
  const Scenario s = parseScenario("name: p\ndescription: d\nduration_s: 10\nsetup: table\nmotion:\n  - { hold_s: 10 }\n",
                                   "inline", {}, "madgwick");
  PlotSeries ps(s, 10000);  // one column per sample: every drawn value is kept
  const Eigen::Quaterniond err(Eigen::AngleAxisd(0.3 * M_PI / 180, Eigen::Vector3d(1, 2, -1).normalized()));
  std::vector<std::array<double, 3>> truth, est;
  for (int i = 0; i <= 10000; ++i) {
    const double t = i * 1e-3;
    const double roll = 120.0 * t / 10, yaw = 720.0 * t / 10, pitch = 20.0 * std::sin(t);
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(roll * M_PI / 180, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(pitch * M_PI / 180, Eigen::Vector3d::UnitY());
    TruthSample ts;
    ts.t = t;
    ts.q = canonical(q);
    ps.addTruth(ts);
    truth.push_back({ps.truth_drawn[0], ps.truth_drawn[1], ps.truth_drawn[2]});
    EstimateRow r;
    r.t = t;
    r.truth = ts;
    const Eigen::Quaterniond qe = canonical(q * err);
    r.q = {ImuQuaternion{static_cast<float>(qe.w()), static_cast<float>(qe.x()), static_cast<float>(qe.y()),
                         static_cast<float>(qe.z())}};
    ps.addEstimate(r);
  }
  // The truth is continuous (the rotation is smooth): no step over 2° between samples, outside the undefined span.
  ASSERT_EQ(ps.undefined_spans.size(), 1u);
  const auto span = ps.undefined_spans[0];
  EXPECT_NEAR(span.first, 85.0 / 12, 0.01);   // roll 85° at t = 85/120 × 10 s
  EXPECT_NEAR(span.second, 95.0 / 12, 0.01);  // roll 95°
  for (size_t i = 1; i < truth.size(); ++i) {
    const double t = i * 1e-3;
    if (t >= span.first - 0.01 && t <= span.second + 0.01) continue;
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::fabs(truth[i][k] - truth[i - 1][k]), 2.0) << i << " " << k;
  }
  EXPECT_NEAR(truth.back()[2] - truth.front()[2], 720.0, 1.0);  // yaw unwrapped: two turns
  // The estimator's drawn curve, read back from its decimated series (one column per sample), against the truth's.
  const auto& e = ps.estimators.at(0);
  for (int k = 0; k < 3; ++k) {
    const DecimatedSeries& es = e.angle[static_cast<size_t>(k)].series();
    const DecimatedSeries& tsr = ps.truth_angle[static_cast<size_t>(k)].series();
    int checked = 0;
    for (int c = 0; c < es.columns(); ++c) {
      float e1, e2, t1, t2;
      if (!es.points(c, e1, e2) || !tsr.points(c, t1, t2)) continue;
      const double at = es.columnTime(c, 0);
      if (at >= span.first - 0.05 && at <= span.second + 0.05) continue;
      // A 0.3° error moves roll by at most 0.3°, pitch and yaw by at most about 0.3° / |cos roll| (Rz Rx Ry's
      // conditioning); a fold or a wrap would be 180° or 360°.
      const double bound = k == 0 ? 0.5 : 0.5 / std::fabs(std::cos(12.0 * at * M_PI / 180)) + 0.1;
      EXPECT_LT(std::fabs(e1 - t1), bound) << "angle " << k << " at t = " << at;
      EXPECT_LT(std::fabs(e2 - t2), bound) << "angle " << k << " at t = " << at;
      ++checked;
    }
    EXPECT_GT(checked, 5000) << k;
  }
}

TEST(PlotSeries, TheCourseViewPlotsTheCoursesEstimatorsUnlessTheFileChooses) {
  // Issue 26 item 6: under outputs.angles: course the plots show what the course teaches (accelerometer angles §8, gyro
  // sums §9, complementary §11.3, Madgwick §11.4, Kalman §11.5); the others stay in the CSVs.
  auto plotted = [](const Scenario& s) {
    std::vector<std::string> names;
    for (const auto& e : PlotSeries(s).estimators) names.push_back(e.name);
    return names;
  };
  const std::string base = "name: p\ndescription: d\nduration_s: 1\nsetup: table\nmotion:\n  - { hold_s: 1 }\n";
  const Scenario course = parseScenario(base + "outputs: { angles: course }\n", "inline");
  ASSERT_GT(course.estimators.size(), 6u);  // the catalogue's every estimator runs
  EXPECT_EQ(plotted(course), (std::vector<std::string>{"accel_tilt", "gyro_naive", "gyro_euler", "complementary",
                                                        "madgwick", "kalman"}));
  for (const auto& e : estimatorCatalogue()) {
    const std::string n = e.name;
    const bool taught = n == "accel_tilt" || n == "gyro_naive" || n == "gyro_euler" || n == "complementary" ||
                        n == "madgwick" || n == "kalman";
    EXPECT_EQ(e.in_course, taught) << n;
  }
  // The own view compares every estimator's own angles: all of them; a file's list is the file's.
  const Scenario own = parseScenario(base + "outputs: { angles: own }\n", "inline");
  EXPECT_EQ(plotted(own).size(), own.estimators.size());
  const Scenario chosen =
      parseScenario(base + "outputs: { angles: course, plots: { enabled: true, estimators: [vqf, mahony] } }\n", "inline");
  EXPECT_EQ(plotted(chosen), (std::vector<std::string>{"mahony", "vqf"}));  // in the run's order
  // A run without any of the course's estimators plots what it has.
  const Scenario none = parseScenario(base + "outputs: { angles: course }\n", "inline", {}, "vqf,mahony");
  EXPECT_EQ(plotted(none).size(), 2u);
}
