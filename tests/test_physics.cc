// Truth from the MuJoCo models, checked against physics: gravity at rest, a constant turn, wedge faces, the rig's chain.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/runner.h"
#include "app/scenario.h"
#include "sim/attitude.h"

using namespace imubench;

namespace {

std::vector<TruthSample> run(const std::string& name, const std::vector<std::string>& sets = {}) {
  const Scenario s = loadScenario(imubenchHome() + "/scenarios/" + name + ".yaml", sets);
  std::vector<TruthSample> out;
  simulate(s, [&](const TruthSample& t) { out.push_back(t); });
  return out;
}

double deg(double rad) { return rad / kDeg; }

}  // namespace

TEST(Physics, FlatAtRestReadsPlusOneGOnZAndNoRate) {
  const auto samples = run("static_flat", {"duration_s=3", "motion.0.hold_s=3"});
  ASSERT_EQ(samples.size(), 3000u);
  for (const auto& s : samples) {
    ASSERT_NEAR(s.f_body.x(), 0, 0.01);
    ASSERT_NEAR(s.f_body.y(), 0, 0.01);
    ASSERT_NEAR(s.f_body.z(), 9.81, 0.01);
    ASSERT_NEAR(s.f_body.z(), kStandardGravity, 1e-6);  // and exactly standard gravity: nothing moves
    ASSERT_LT(s.omega_body.norm(), 1e-9);
    ASSERT_NEAR(s.temp_c, 25, 1e-12);
  }
}

TEST(Physics, Spin36DpsTurnsAtThirtySixDegreesPerSecond) {
  const auto samples = run("spin_36dps");
  ASSERT_EQ(samples.size(), 12000u);
  // Constant-rate part of the 2..7 s segment (outside the 0.05 s half-blends at its ends).
  double yaw_before = 0, yaw_after = 0, unwrapped = 0, prev = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const double yaw = eulerFromQuat(s.q).yaw;
    if (i) unwrapped += std::remainder(yaw - prev, 2 * kPi);
    prev = yaw;
    if (s.t > 2.1 && s.t < 6.9) {
      ASSERT_NEAR(deg(s.omega_body.z()), 36.0, 0.05) << "t=" << s.t;
      ASSERT_NEAR(deg(s.omega_body.x()), 0.0, 0.01);
      ASSERT_NEAR(deg(s.omega_body.y()), 0.0, 0.01);
    }
    if (std::fabs(s.t - 1.9) < 1e-9) yaw_before = unwrapped;
    if (std::fabs(s.t - 7.5) < 1e-9) yaw_after = unwrapped;
  }
  EXPECT_NEAR(deg(yaw_after - yaw_before), 180.0, 1.0);
}

class Wedge : public ::testing::TestWithParam<int> {};

TEST_P(Wedge, SpecificForceTiltEqualsTheFaceAngle) {
  const int angle = GetParam();
  const auto samples = run("wedge_" + std::to_string(angle));
  // After it has settled (the board starts 0.3 mm above the face), the last second.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& s : samples) {
    if (s.t < samples.back().t - 1.0) continue;
    const double tilt = std::acos(s.f_body.z() / s.f_body.norm());
    ASSERT_NEAR(deg(tilt), angle, 0.3) << "t=" << s.t;
    mean += s.f_body;
    ++n;
  }
  mean /= n;
  const double a = angle * kDeg;
  EXPECT_NEAR(mean.x(), -kStandardGravity * std::sin(a), kStandardGravity * 0.3 * kDeg);
  EXPECT_NEAR(mean.y(), 0, kStandardGravity * 0.3 * kDeg);
  EXPECT_NEAR(mean.z(), kStandardGravity * std::cos(a), kStandardGravity * 0.3 * kDeg);
  EXPECT_NEAR(mean.norm(), kStandardGravity, 0.01);  // at rest
}

TEST_P(Wedge, TheSettledBoardIsStillerThanTheChipCanSee) {
  // At rest the truth is constant up to contact micro-motion, which must stay far below what the chip resolves: its
  // standard deviation under a tenth of the chip's white noise per sample, N sqrt(ODR / 2) (accel 90 ug/sqrt(Hz) and
  // gyro 7 mdps/sqrt(Hz) at 416 Hz: 1.3 mg and 0.10 dps). From 1 s on (the board settles within 0.35 s).
  const std::string name = "wedge_" + std::to_string(GetParam());
  const Scenario sc = loadScenario(imubenchHome() + "/scenarios/" + name + ".yaml");
  const auto samples = run(name);
  const double half_band = std::sqrt(416.0 / 2);
  const double accel_noise = sc.chipError("accel_noise_g_rthz") * half_band * kStandardGravity;  // m/s^2
  const double gyro_noise = sc.chipError("gyro_noise_dps_rthz") * half_band * kDeg;              // rad/s
  ASSERT_GT(accel_noise, 0);
  ASSERT_GT(gyro_noise, 0);
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), f_sq = Eigen::Vector3d::Zero(), w_sq = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& t : samples) {
    if (t.t < 1.0) continue;
    f_sum += t.f_body;
    f_sq += t.f_body.cwiseProduct(t.f_body);
    w_sq += t.omega_body.cwiseProduct(t.omega_body);
    ++n;
  }
  const Eigen::Vector3d f_mean = f_sum / n;
  for (int k = 0; k < 3; ++k) {
    const double f_sd = std::sqrt(std::max(0.0, f_sq[k] / n - f_mean[k] * f_mean[k]));
    EXPECT_LT(f_sd, accel_noise / 10) << "axis " << k << ": " << f_sd / kStandardGravity * 1e3 << " mg";
    EXPECT_LT(std::sqrt(w_sq[k] / n), gyro_noise / 10) << "axis " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Faces, Wedge, ::testing::Values(45, 60, 75, 90));

TEST(Physics, RigJointAnglesAreTheSeedEulerAngles) {
  const auto samples = run("rig_sweep");
  double max_err = 0, max_roll = 0, max_pitch = 0;
  for (const auto& s : samples) {
    ASSERT_TRUE(s.has_joint[0] && s.has_joint[1] && s.has_joint[2]);
    const Euler e = eulerFromQuat(s.q);
    max_err = std::max({max_err, std::fabs(std::remainder(e.yaw - s.joints[0], 2 * kPi)),
                        std::fabs(e.roll - s.joints[1]), std::fabs(std::remainder(e.pitch - s.joints[2], 2 * kPi))});
    max_roll = std::max(max_roll, std::fabs(s.joints[1]));
    max_pitch = std::max(max_pitch, std::fabs(s.joints[2]));
  }
  EXPECT_LT(deg(max_err), 0.01);
  // The sweep really went through +-60 deg on both rings.
  EXPECT_NEAR(deg(max_roll), 60, 1.0);
  EXPECT_NEAR(deg(max_pitch), 60, 1.0);
}

TEST(Physics, RigGyroIsTheBodyRateOfTheEulerRates) {
  // Course §9.5.3: phi' = wx cos(theta) + wz sin(theta), psi' = (-wx sin(theta) + wz cos(theta)) / cos(phi),
  // theta' = wy + (wx sin(theta) - wz cos(theta)) tan(phi), checked against the joint angles' rates over each step
  // (MuJoCo's semi-implicit Euler advances q by dt * qvel(t + dt); the angles are taken at the middle of the step).
  const auto samples = run("rig_sweep");
  double max_err = 0;
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    const auto& a = samples[i];
    const auto& b = samples[i + 1];
    const double dt = b.t - a.t;
    const double psi_d = (b.joints[0] - a.joints[0]) / dt;
    const double phi_d = (b.joints[1] - a.joints[1]) / dt;
    const double th_d = (b.joints[2] - a.joints[2]) / dt;
    const double phi = 0.5 * (a.joints[1] + b.joints[1]), th = 0.5 * (a.joints[2] + b.joints[2]);
    const Eigen::Vector3d w = b.omega_body;
    const double phi_c = w.x() * std::cos(th) + w.z() * std::sin(th);
    const double psi_c = (-w.x() * std::sin(th) + w.z() * std::cos(th)) / std::cos(phi);
    const double th_c = w.y() + (w.x() * std::sin(th) - w.z() * std::cos(th)) * std::tan(phi);
    max_err = std::max({max_err, std::fabs(phi_c - phi_d), std::fabs(psi_c - psi_d), std::fabs(th_c - th_d)});
  }
  EXPECT_LT(deg(max_err), 0.05);
}

namespace {

std::vector<TruthSample> runText(const std::string& text) {
  const Scenario s = parseScenario(text, "inline.yaml");
  std::vector<TruthSample> out;
  simulate(s, [&](const TruthSample& t) { out.push_back(t); });
  return out;
}

const TruthSample& at(const std::vector<TruthSample>& v, double t) {
  return v[static_cast<size_t>(std::llround(t / (v[1].t - v[0].t)))];
}

}  // namespace

TEST(Physics, MotorBenchHoldsItsSpeedAndCoastsDownExponentiallyWhenFree) {
  const auto s = runText(R"(name: coast
description: spin up to 300 rpm, hold, let go
duration_s: 5
setup: motor_bench
motion:
  - { rate: { yaw_rpm: 300 }, for_s: 3 }
  - { free: [yaw], for_s: 2 }
)");
  // The speed loop holds 300 rpm = 1800 deg/s once the start blend is over.
  for (double t = 0.2; t < 2.9; t += 0.1) ASSERT_NEAR(deg(at(s, t).omega_body.z()), 1800, 0.5) << t;
  // Free, the shaft obeys I w' = -c w: w(t) = w0 exp(-c t / I), with c the joint damping and I its inertia.
  const World w = loadWorld(imubenchHome() + "/models/motor_bench.xml");
  const double c = w.m->dof_damping[w.joints[0].dof];
  const double I = w.d->qM[w.m->dof_Madr[w.joints[0].dof]];
  ASSERT_GT(c, 0);
  const double w1 = at(s, 3.5).omega_body.z(), w2 = at(s, 4.5).omega_body.z();
  EXPECT_NEAR(w2 / w1, std::exp(-c / I * 1.0), 0.005 * std::exp(-c / I));
  EXPECT_LT(w2, w1);
}

TEST(Physics, LockedRollRingStaysPutWhileTheRestMoves) {
  const auto s = runText(R"(name: lock
description: roll locked at 20 deg by the knob, yaw and pitch driven
duration_s: 6
setup: { kind: rig, start: { roll_deg: 20 }, locked: [roll] }
motion:
  - { rate: { yaw_dps: 90 }, for_s: 3 }
  - { move: { pitch_deg: 60 }, for_s: 1 }
  - { move: { pitch_deg: -30 }, for_s: 1 }
)");
  for (const auto& t : s) ASSERT_NEAR(deg(t.joints[1]), 20, 0.05) << t.t;
  EXPECT_NEAR(deg(s.back().joints[2]), -30, 0.5);
}

TEST(Physics, TemperatureRampIsLinear) {
  const auto s = runText(R"(name: temp
description: ramp
duration_s: 2
setup: table
temperature: { start_c: 25, end_c: 45 }
motion: []
)");
  EXPECT_NEAR(at(s, 0).temp_c, 25, 1e-12);
  EXPECT_NEAR(at(s, 1).temp_c, 35, 1e-9);
}

TEST(Physics, ServosHoldTheirMotionAtEveryTimestepAScenarioAccepts) {
  // The Euler integrator is unstable for an explicit velocity gain once h kv / M > 2 (the rig's pitch ring at 5 ms);
  // the driver makes each servo's velocity gain joint damping, which Euler integrates implicitly. So the course's spin
  // and the rig's sweep must run and follow their motion from the shortest to the longest timestep.
  for (double h : {1e-4, 1e-3, 5e-3}) {
    const std::string step = "physics.timestep_s=" + std::to_string(h);
    const auto spin = run("spin_36dps", {step});
    for (const auto& t : spin)
      if (t.t > 2.5 && t.t < 6.5) {
        ASSERT_NEAR(deg(t.omega_body.z()), 36.0, 0.05) << "h " << h << " t " << t.t;
      }
    const auto sweep = run("rig_sweep", {step});
    for (const auto& t : sweep) ASSERT_TRUE(t.omega_body.allFinite() && t.f_body.allFinite()) << h;
    // rig_sweep ends still at zero after its last move and a 1 s hold, off by no more than a servo's static error:
    // (gravity torque about the joint + its dry friction) / kp.
    const World w = loadWorld(imubenchHome() + "/models/rig.xml");
    for (int k : {1, 2}) {
      const DrivenJoint& j = *w.joint(k == 1 ? "roll" : "pitch");
      const double bound = (std::fabs(w.d->qfrc_bias[j.dof]) + w.m->dof_frictionloss[j.dof]) / j.kp;
      EXPECT_LE(std::fabs(sweep.back().joints[k]), bound) << "h " << h << " " << j.name;
    }
    EXPECT_NEAR(sweep.back().f_body.z(), kStandardGravity, 1e-3) << h;
  }
}
