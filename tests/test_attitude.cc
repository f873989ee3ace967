// The attitude conventions (README "Conventions"): R = Rz(yaw) Rx(roll) Ry(pitch), Hamilton quaternions body -> world.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/attitude.h"

using namespace imubench;

namespace {

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

TEST(Attitude, QuaternionIsTheSeedChainOfRotations) {
  const Euler e{0.3, -0.7, 2.1};
  const Eigen::Matrix3d expected = Rz(e.yaw) * Rx(e.roll) * Ry(e.pitch);
  EXPECT_LT((quatFromEuler(e).toRotationMatrix() - expected).norm(), 1e-12);
}

TEST(Attitude, CourseQuaternionFormulaGivesTheSameAttitude) {
  // Course §13.1.4 gives q from (phi, theta, psi) for its own ordering; the physical check that matters for imubench is
  // that a pitch of +45 deg (board X tilted down) puts gravity at (-sin45, 0, cos45) in the body, as on the wedge.
  const Eigen::Quaterniond q = quatFromEuler({0, 45 * kDeg, 0});
  const Eigen::Vector3d f_world(0, 0, 1);  // specific force at rest points up
  const Eigen::Vector3d f_body = q.conjugate() * f_world;
  EXPECT_NEAR(f_body.x(), -std::sin(45 * kDeg), 1e-12);
  EXPECT_NEAR(f_body.y(), 0, 1e-12);
  EXPECT_NEAR(f_body.z(), std::cos(45 * kDeg), 1e-12);
  // And a roll of +30 deg about X puts it at (0, sin30, cos30).
  const Eigen::Vector3d f2 = quatFromEuler({30 * kDeg, 0, 0}).conjugate() * f_world;
  EXPECT_NEAR(f2.y(), std::sin(30 * kDeg), 1e-12);
  EXPECT_NEAR(f2.z(), std::cos(30 * kDeg), 1e-12);
}

TEST(Attitude, RoundTripIsExactAwayFromGimbalLock) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> roll(-89.0 * kDeg, 89.0 * kDeg), ang(-179.9 * kDeg, 179.9 * kDeg);
  for (int i = 0; i < 20000; ++i) {
    const Euler e{roll(rng), ang(rng), ang(rng)};
    const Euler back = eulerFromQuat(quatFromEuler(e));
    ASSERT_NEAR(back.roll, e.roll, 1e-9);
    ASSERT_NEAR(back.pitch, e.pitch, 1e-9);
    ASSERT_NEAR(back.yaw, e.yaw, 1e-9);
    // and quaternion -> Euler -> quaternion
    const Eigen::Quaterniond q = quatFromEuler(e);
    const Eigen::Quaterniond q2 = quatFromEuler(eulerFromQuat(q));
    ASSERT_LT((q.coeffs() - q2.coeffs()).norm(), 1e-9);
  }
}

TEST(Attitude, GimbalLockGivesTheSameRotation) {
  for (double roll : {90.0, -90.0}) {
    const Euler e{roll * kDeg, 25 * kDeg, -40 * kDeg};
    const Eigen::Quaterniond q = quatFromEuler(e);
    const Euler back = eulerFromQuat(q);
    EXPECT_TRUE(std::isfinite(back.pitch) && std::isfinite(back.yaw));
    EXPECT_NEAR(back.roll, e.roll, 1e-6);
    EXPECT_LT(totalError(quatFromEuler(back), q), 1e-6);
  }
}

TEST(Attitude, ErrorMetrics) {
  const Eigen::Quaterniond a = quatFromEuler({0, 0, 0});
  // A pure heading change has no tilt error; its total error is the heading change.
  EXPECT_NEAR(tiltError(quatFromEuler({0, 0, 0.5}), a), 0, 1e-12);
  EXPECT_NEAR(totalError(quatFromEuler({0, 0, 0.5}), a), 0.5, 1e-12);
  // A 10 deg roll has 10 deg of tilt error.
  EXPECT_NEAR(tiltError(quatFromEuler({10 * kDeg, 0, 0}), a), 10 * kDeg, 1e-12);
  // q and -q are the same attitude.
  Eigen::Quaterniond n = a;
  n.coeffs() = -n.coeffs();
  EXPECT_NEAR(totalError(n, a), 0, 1e-12);
  EXPECT_GE(canonical(n).w(), 0);
}
