#include "sim/truth.h"

#include "sim/attitude.h"

namespace imubench {

TruthJoints truthJoints(const World& w) {
  TruthJoints tj;
  const char* names[3] = {"yaw", "roll", "pitch"};
  for (int k = 0; k < 3; ++k)
    if (const DrivenJoint* j = w.joint(names[k]); j && j->hinge) tj.qpos[k] = j->qpos;
  return tj;
}

void readTruthKinematics(const World& w, const TruthJoints& tj, TruthSample& s) {
  const mjData* d = w.d.get();
  const mjtNum* q = d->sensordata + w.quat_adr;
  s.t = d->time;
  s.q = canonical(Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
  const mjtNum* g = d->sensordata + w.gyro_adr;
  s.omega_body = Eigen::Vector3d(g[0], g[1], g[2]);
  for (int k = 0; k < 3; ++k) {
    s.has_joint[k] = tj.qpos[k] >= 0;
    s.joints[k] = s.has_joint[k] ? d->qpos[tj.qpos[k]] : 0.0;
  }
}

void readTruthAcceleration(const World& w, TruthSample& s) {
  const mjtNum* a = w.d->sensordata + w.acc_adr;
  s.f_body = Eigen::Vector3d(a[0], a[1], a[2]);
}

}  // namespace imubench
