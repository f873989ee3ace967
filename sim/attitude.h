// Attitude conventions of imubench, host side (double precision, Eigen). One place for them; README "Conventions".
//
//   World R0: Z up, X forward (the course's X_T, "north"), Y completing a right-handed frame. Gravity is -Z.
//   Body: the chip's X_IMU, Y_IMU, Z_IMU. Quaternion: Hamilton, (w, x, y, z), rotates body vectors into the world.
//   Euler: the course's §9.5.1 order, "LACET puis ROULIS puis TANGAGE": R = Rz(yaw) * Rx(roll) * Ry(pitch).
//          Roll is the middle angle (gimbal lock at roll = +-90 deg); on the rig the three joint angles equal these.
#pragma once

#include <Eigen/Geometry>

#include "estimators/imu_math.h"

namespace imubench {

struct Euler {
  double roll = 0;   // phi, about X0 [rad], in [-pi/2, pi/2]
  double pitch = 0;  // theta, about Y1 [rad], in (-pi, pi]
  double yaw = 0;    // psi, about Z0 [rad], in (-pi, pi]
};

// The quaternion with w >= 0 (q and -q are the same rotation; imubench prints the one with w >= 0).
Eigen::Quaterniond canonical(const Eigen::Quaterniond& q);

// R = Rz(yaw) Rx(roll) Ry(pitch).
Eigen::Quaterniond quatFromEuler(const Euler& e);

// Inverse of quatFromEuler. At gimbal lock (|cos roll| ~ 0) pitch is set to 0 and yaw carries the combined turn.
Euler eulerFromQuat(const Eigen::Quaterniond& q);

// Angle [rad] between the gravity directions the two attitudes put in the body frame (convention-free tilt error).
double tiltError(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_true);

// The angle [rad] a unit quaternion with w >= 0 turns by: 2 atan2(|v|, w).
double rotationAngle(const Eigen::Quaterniond& d);
// Geodesic angle [rad] of q_est * q_true^-1 (total attitude error).
double totalError(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_true);

// The firmware's quaternions (estimators/imu_math.h, float) on the host, and back.
inline Eigen::Quaterniond toEigen(const ImuQuaternion& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
inline ImuQuaternion toImu(const Eigen::Quaterniond& q) {
  return ImuQuaternion{static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
                       static_cast<float>(q.z())};
}
// An estimate that can be scored: finite and not zero (a filter that diverged gives neither).
inline bool scorable(const Eigen::Quaterniond& q) { return q.coeffs().allFinite() && q.norm() > 1e-9; }

// One home for these (sim/, sensors/ and app/ use them).
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;    // multiply degrees by this to get radians
constexpr double kStandardGravity = 9.80665;  // m/s^2, 1 g

}  // namespace imubench
