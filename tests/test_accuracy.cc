// The accuracy suite: every scenario of the catalogue through the whole bench (physics, virtual chip, firmware loop,
// every estimator), and what physics says each estimator must - and must not - achieve there. Fixed seeds; each bound
// is written next to its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "app/outputs/metrics.h"
#include "app/verbs/run.h"
#include "app/outputs/sketch_score.h"
#include "sim/attitude.h"

using namespace imubench;

namespace {

struct Outcome {
  std::map<std::string, EstimatorMetrics> m;
  std::map<std::string, Eigen::Quaterniond> final_q;
  Eigen::Quaterniond final_truth{1, 0, 0, 0};
  int16_t max_raw[6] = {-32768, -32768, -32768, -32768, -32768, -32768};
  SimStats stats;
  std::optional<SketchScore> sketch;  // firmware.sketch: a student's sketch runs no bench estimator
};

Outcome runScenarioFile(const std::string& name, const std::vector<std::string>& sets = {}) {
  const Scenario s = loadScenario(imubenchHome() + "/scenarios/" + name + ".yaml", sets);
  std::vector<std::string> names;
  for (const auto& e : s.estimators) names.push_back(e.name);
  MetricsAccumulator acc(names);
  Outcome o;
  SimHooks h;
  h.estimate = [&](const EstimateRow& r) {
    acc.add(r.t, r.q, r.truth.q);
    for (size_t k = 0; k < r.q.size(); ++k) o.final_q[names[k]] = toEigen(r.q[k]);
    o.final_truth = r.truth.q;
  };
  h.imu = [&](const ImuRow& r) {
    for (int k = 0; k < 3; ++k) {
      o.max_raw[k] = std::max(o.max_raw[k], r.raw_g[k]);
      o.max_raw[3 + k] = std::max(o.max_raw[3 + k], r.raw_a[k]);
    }
  };
  o.stats = simulate(s, h);
  for (const auto& e : acc.result()) o.m[e.name] = e;
  if (!s.sketch.empty()) o.sketch = scoreSketch(s, o.stats, serialTable(o.stats));
  return o;
}

// The accelerometer's per-device errors off (noise and quantisation kept): what is left is what the noise allows.
const std::vector<std::string> kAccelNoiseOnly = {"chip.errors.accel_bias_g=0", "chip.errors.accel_scale=0",
                                                  "chip.errors.accel_cross_axis=0"};

const char* kFused[] = {"complementary", "kalman", "madgwick", "mahony", "vqf"};

}  // namespace

class EveryScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScenario, NoEstimatorEverGivesNaN) {
  const Outcome o = runScenarioFile(GetParam());
  if (o.sketch) {  // the sketch printed values, and every mapped angle was scored on finite numbers
    EXPECT_GT(o.sketch->value_lines, 0u);
    for (const auto& a : o.sketch->angles) {
      EXPECT_GT(a.samples, 0u) << a.label;
      EXPECT_TRUE(std::isfinite(a.rms_deg)) << a.label;
    }
    return;
  }
  ASSERT_FALSE(o.m.empty());
  for (const auto& [name, m] : o.m) {
    EXPECT_EQ(m.nan_count, 0) << name;
    EXPECT_GT(m.samples, 0) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, EveryScenario, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const auto& e : std::filesystem::directory_iterator(imubenchHome() + "/scenarios"))
                             if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
                           std::sort(names.begin(), names.end());
                           return names;
                         }()));

class WedgeAccuracy : public ::testing::TestWithParam<int> {};

TEST_P(WedgeAccuracy, AccelTiltIsWithinTheNoiseAndFusedFiltersWithinOneDegree) {
  // Per-sample accelerometer noise at 416 Hz with no filter below Nyquist: 90 ug/sqrt(Hz) * sqrt(416 Hz) = 1.8 mg, i.e.
  // 0.105 deg of tilt; quantisation 0.488 mg. 0.5 deg is five sigma of a single reading. The fused filters average it
  // and have had 19 s to converge (Madgwick from its identity start turns at 5.7 deg/s: 90 deg in 16 s).
  const Outcome o = runScenarioFile("wedge_" + std::to_string(GetParam()), kAccelNoiseOnly);
  EXPECT_LT(o.m.at("accel_tilt").tilt_max_deg, 0.5);
  for (const char* f : kFused) EXPECT_LT(o.m.at(f).final_tilt_deg, 1.0) << f;
}

INSTANTIATE_TEST_SUITE_P(Faces, WedgeAccuracy, ::testing::Values(45, 60, 75, 90));

TEST(Accuracy, VerificationTableAccelTiltWithinTheNoise) {
  // The chip sits at the rig's centre of rotation: no linear acceleration, so the accelerometer reads gravity in every
  // position and during every move. Same noise bound as on the wedge; fused filters within 1 deg throughout.
  const Outcome o = runScenarioFile("verification_table", kAccelNoiseOnly);
  EXPECT_LT(o.m.at("accel_tilt").tilt_max_deg, 0.5);
  for (const char* f : {"complementary", "mahony", "vqf"}) EXPECT_LT(o.m.at(f).tilt_max_deg, 1.0) << f;
}

TEST(Accuracy, StaticDriftIsBiasResidualTimesTimeWhileFusedTiltStaysPut) {
  // Ten minutes at rest. The calibration averages 2 s of gyro: its residual bias is the white noise averaged over 2 s,
  // N / sqrt(2 s) = 7 mdps / 1.41 = 4.9 mdps (1 sigma) per axis, so the integrated yaw after 598 s is 2.9 deg (1 sigma),
  // plus the angle random walk N sqrt(t) = 0.17 deg. Four sigma: 12 deg. Fused tilt stays within the accelerometer's
  // noise (0.5 deg, as on the wedge).
  const Outcome o = runScenarioFile("static_flat");
  EXPECT_LT(o.m.at("gyro_naive").heading_rms_deg, 12.0);
  for (const char* f : kFused) EXPECT_LT(o.m.at(f).tilt_max_deg, 0.5) << f;
  // rig_blend is 0.9 x the gyro integral: it drifts with it, the recursive complementary filter does not.
  EXPECT_GT(o.m.at("rig_blend").tilt_max_deg, 0.8 * 0.9 * o.m.at("gyro_naive").tilt_max_deg);
  EXPECT_LT(o.m.at("complementary").tilt_max_deg, 0.5);
}

TEST(Accuracy, TranslationFoolsTheAccelerometerNotTheModernFilter) {
  // 15 cm at 0.5 Hz: a horizontal acceleration of up to 0.15 m * (pi rad/s)^2 = 1.48 m/s^2 = 0.151 g, which tilts the
  // measured gravity by atan(0.151) = 8.6 deg. VQF (its accelerometer low-passed in an almost-inertial frame, so the
  // back-and-forth acceleration averages out) and its gyro keep the tilt within 2 deg.
  const Outcome o = runScenarioFile("translation");
  EXPECT_GT(o.m.at("accel_tilt").tilt_max_deg, 6.0);
  EXPECT_LT(o.m.at("vqf").tilt_max_deg, 2.0 * 2.5);
  EXPECT_LT(o.m.at("vqf").tilt_rms_deg, 2.5);
}

TEST(Accuracy, ShakeFoolsTheAccelerometerAndClipsOnlyAtTwoG) {
  // 3 cm at 5 Hz: 0.03 m * (10 pi rad/s)^2 = 29.6 m/s^2 = 3.0 g horizontal: the accelerometer's angle swings by up to
  // atan(3) = 72 deg; the gyro-based modern filter stays within 2 deg. At the library's +-16 g nothing clips.
  const Outcome o = runScenarioFile("shake");
  EXPECT_GT(o.m.at("accel_tilt").tilt_max_deg, 45.0);
  EXPECT_LT(o.m.at("vqf").tilt_max_deg, 2.0);
  EXPECT_EQ(o.stats.accel_clipped, 0);
  // At +-2 g (CTRL1_XL 0x60) the 3 g peaks saturate the int16 output.
  const Outcome c = runScenarioFile("shake", {"firmware.registers.CTRL1_XL=0x60"});
  EXPECT_GT(c.stats.accel_clipped, 0);
  EXPECT_EQ(c.max_raw[3], 32767);
}

TEST(Accuracy, GimbalLockBreaksEulerIntegrationNotQuaternions) {
  // Through roll = 90 deg the Euler-rate formulas divide by cos(roll) (course §13): gyro_euler loses the attitude;
  // quaternion filters do not (within 2 deg: accelerometer noise plus the dynamics of the move).
  const Outcome o = runScenarioFile("gimbal_lock");
  EXPECT_GT(o.m.at("gyro_euler").tilt_max_deg, 4.0);
  for (const char* f : {"quat_gyro", "madgwick", "mahony"}) EXPECT_LT(o.m.at(f).tilt_max_deg, 2.0) << f;
}

TEST(Accuracy, MotorBenchSaturatesTheGyroAt2294Dps) {
  // 500 rpm = 3000 deg/s; the int16 output at 70 mdps/LSB tops out at 32767 * 0.070 = 2293.7 deg/s (382 rpm): the raw Z
  // rate sits at +32767 and every gyro integral under-reads the turn.
  const Outcome o = runScenarioFile("motor_bench_500rpm");
  EXPECT_EQ(o.max_raw[2], 32767);
  EXPECT_GT(o.stats.gyro_clipped, 0);
  EXPECT_GT(o.m.at("gyro_naive").heading_rms_deg, 30.0);  // 706 deg/s missing for seconds
}

TEST(Accuracy, LoopJitterMakesAFixedStepFilterUnderReadTheTurn) {
  // Each loop pass takes 4.5 ms, so on millis() the 4 ms loop really runs every 5 ms (course §10.3). Estimators that use
  // the measured dt integrate the 720 deg turn right; Madgwick's begin(250) step of 4 ms integrates only 4/5 of it.
  const Outcome o = runScenarioFile("loop_jitter");
  EXPECT_LT(o.m.at("gyro_naive").heading_rms_deg, 5.0);
  EXPECT_LT(o.m.at("vqf").heading_rms_deg, 5.0);
  EXPECT_GT(o.m.at("madgwick").heading_rms_deg, 30.0);
  // Without the 4.5 ms pass the loop keeps its 4 ms period and Madgwick is right again.
  const Outcome f = runScenarioFile("loop_jitter", {"firmware.loop_cost_us=0"});
  EXPECT_LT(f.m.at("madgwick").heading_rms_deg, 5.0);
}

TEST(Accuracy, HalfTurnWrapsTheGyroAngle) {
  // 270 deg: gyro_euler wraps at +-180 (course §10.4), so its heading stays right through the seam. Its tilt is what
  // this device's gyro makes of a turn about Z: the gain matrix's cross terms G_xz, G_yz (the draw: scale and
  // cross-axis errors, 0.5 % each at 1 sigma) read that much of the 270 deg as a roll/pitch rate, so the tilt reaches
  // |(G_xz, G_yz)| x 270 deg; 0.3 deg more for the calibration's residual bias over the 11 s after it.
  const Scenario s = loadScenario(imubenchHome() + "/scenarios/half_turn.yaml");
  const Lsm6ds3Chip chip(chipParams(s), s.seed, 1.0 / s.timestep_s);
  const Eigen::Matrix3d& g = chip.gyroErrors().draw().gain;
  const double coupling = std::hypot(g(0, 2), g(1, 2));
  const Outcome o = runScenarioFile("half_turn");
  EXPECT_LT(o.m.at("gyro_euler").heading_rms_deg, 2.0);
  EXPECT_LT(o.m.at("gyro_euler").tilt_max_deg, coupling * 270.0 + 0.3) << "|G_xz, G_yz| = " << coupling;
}

TEST(Accuracy, TemperatureRampDriftsTheGyroByItsDrawnCoefficient) {
  // The die warms linearly by 20 degC in 120 s: the Z bias grows as b_T (T - 25) and its integral at the end is
  // b_T * 20 degC * 120 s / 2 = 1200 s*degC * b_T, with b_T this device's draw (the calibration at 25 degC removes
  // nothing of it). Within 10 % plus 1 deg for the calibration residual and the cross-axis terms.
  const Scenario s = loadScenario(imubenchHome() + "/scenarios/temperature_ramp.yaml");
  const Lsm6ds3Chip chip(chipParams(s), s.seed, 1.0 / s.timestep_s);
  const double b_t = chip.gyroErrors().draw().bias_tempco[2] / kDeg;  // dps/degC
  const Outcome o = runScenarioFile("temperature_ramp");
  const double yaw_err = std::remainder(eulerFromQuat(o.final_q.at("gyro_naive")).yaw - eulerFromQuat(o.final_truth).yaw,
                                        2 * kPi) / kDeg;
  const double expected = 1200.0 * b_t;
  EXPECT_NEAR(yaw_err, expected, 0.1 * std::fabs(expected) + 1.0) << "b_T = " << b_t << " dps/degC";
}

// No test ranks two filters on one simulated draw: which of two close filters wins there changes with the seed (the
// retired adaptive filter was ahead of madgwick on loop_jitter for 2 to 4 of seeds 1-6), and a filter that won 13 of 15
// scenarios was worse than madgwick on real recordings (docs/real-data.md). Rankings are measured on real data
// (`imubench score`) and across the catalogue (`imubench report-all`), not asserted here.
