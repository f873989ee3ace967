// Truth: what the virtual chip will sense, read from MuJoCo's noise-free sensors at the "imu" site every physics step.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "sim/world.h"

namespace imubench {

struct TruthSample {
  double t = 0;                    // s
  Eigen::Quaterniond q{1, 0, 0, 0};  // body -> world, w >= 0
  Eigen::Vector3d omega_body{0, 0, 0};  // rad/s, body frame (gyro)
  Eigen::Vector3d f_body{0, 0, 0};      // m/s^2, specific force a - g in the body frame (+g on Z flat at rest)
  std::array<double, 3> joints{};  // joint yaw, roll, pitch positions [rad] where the setup has them
  std::array<bool, 3> has_joint{};
  double temp_c = 25;              // die temperature [degC]
};

// Which of the setup's joints fill TruthSample::joints (yaw, roll, pitch), by name.
struct TruthJoints {
  std::array<int, 3> qpos{-1, -1, -1};
};
TruthJoints truthJoints(const World& w);

// Reads the sample for the state of the last mj_step1/mj_step2 pair: positions and velocities are those the sensors saw
// (call readTruthKinematics after mj_step1, readTruthAcceleration after mj_step2).
void readTruthKinematics(const World& w, const TruthJoints& tj, TruthSample& s);
void readTruthAcceleration(const World& w, TruthSample& s);

}  // namespace imubench
