#include "sim/attitude.h"

#include <algorithm>
#include <cmath>

namespace imubench {

Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond n = q.normalized();
  if (n.w() < 0) n.coeffs() = -n.coeffs();
  return n;
}

Eigen::Quaterniond quatFromEuler(const Euler& e) {
  const Eigen::Quaterniond qz(Eigen::AngleAxisd(e.yaw, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond qx(Eigen::AngleAxisd(e.roll, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond qy(Eigen::AngleAxisd(e.pitch, Eigen::Vector3d::UnitY()));
  return canonical(qz * qx * qy);
}

// With R = Rz(psi) Rx(phi) Ry(theta):
//   R(2,1) = sin phi,  R(2,0) = -cos phi sin theta,  R(2,2) = cos phi cos theta,
//   R(0,1) = -sin psi cos phi,  R(1,1) = cos psi cos phi.
// At phi = +-90 deg, R(0,0) = cos(psi +- theta) and R(1,0) = sin(psi +- theta).
Euler eulerFromQuat(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  Euler e;
  e.roll = std::asin(std::clamp(R(2, 1), -1.0, 1.0));
  const double cos_roll = std::hypot(R(0, 1), R(1, 1));
  if (cos_roll > 1e-12) {
    e.pitch = std::atan2(-R(2, 0), R(2, 2));
    e.yaw = std::atan2(-R(0, 1), R(1, 1));
  } else {
    e.pitch = 0;
    e.yaw = std::atan2(R(1, 0), R(0, 0));
  }
  return e;
}

double tiltError(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_true) {
  const Eigen::Vector3d up(0, 0, 1);
  const Eigen::Vector3d a = q_est.normalized().conjugate() * up;
  const Eigen::Vector3d b = q_true.normalized().conjugate() * up;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double rotationAngle(const Eigen::Quaterniond& d) { return 2.0 * std::atan2(d.vec().norm(), d.w()); }

double totalError(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_true) {
  return rotationAngle(canonical(q_est.normalized() * q_true.normalized().conjugate()));
}

}  // namespace imubench
