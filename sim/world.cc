#include "sim/world.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "app/util/lang.h"

namespace imubench {
namespace {

std::mutex g_warn_mutex;
std::vector<std::string> g_warnings;

void onMujocoError(const char* msg) {
  std::fprintf(stderr, msgText("imubench: MuJoCo error: %s\n", "imubench: erreur MuJoCo : %s\n"), msg);
  std::exit(1);  // atexit handlers (the run directory's cleanup) still run
}

void onMujocoWarning(const char* msg) {
  std::lock_guard<std::mutex> lock(g_warn_mutex);
  g_warnings.emplace_back(msg);
}

int requireId(const mjModel* m, int type, const std::string& name, const std::string& what, const std::string& path) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw SimError(path + ": the model has no " + what + " '" + name + "'");
  return id;
}

}  // namespace

void installMujocoHandlers() {
  mju_user_error = onMujocoError;
  mju_user_warning = onMujocoWarning;
}

std::vector<std::string> takeMujocoWarnings() {
  std::lock_guard<std::mutex> lock(g_warn_mutex);
  std::vector<std::string> out;
  out.swap(g_warnings);
  return out;
}

const DrivenJoint* World::joint(const std::string& name) const {
  for (const auto& j : joints)
    if (j.name == name) return &j;
  return nullptr;
}

World loadWorld(const std::string& model_path) {
  installMujocoHandlers();
  World w;
  w.model_path = model_path;
  char error[1024] = "";
  {
    static std::mutex load_mutex;  // MuJoCo's XML parser is not documented as thread-safe: one load at a time
    std::lock_guard<std::mutex> lock(load_mutex);
    w.m.reset(mj_loadXML(model_path.c_str(), nullptr, error, sizeof(error)));
  }
  if (!w.m) {
    std::string msg = error;  // MuJoCo's message spans lines; keep one
    for (auto& ch : msg)
      if (ch == '\n') ch = ' ';
    throw ModelError(model_path + msgText(": cannot load model: ", ": impossible de charger le modèle : ") + msg);
  }
  w.d.reset(mj_makeData(w.m.get()));
  if (!w.d) throw SimError(model_path + ": cannot allocate mjData");
  const mjModel* m = w.m.get();

  w.acc_adr = m->sensor_adr[requireId(m, mjOBJ_SENSOR, "imu_acc", "sensor", model_path)];
  w.gyro_adr = m->sensor_adr[requireId(m, mjOBJ_SENSOR, "imu_gyro", "sensor", model_path)];
  w.quat_adr = m->sensor_adr[requireId(m, mjOBJ_SENSOR, "imu_quat", "sensor", model_path)];
  w.imu_site = requireId(m, mjOBJ_SITE, "imu", "site", model_path);

  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) continue;
    DrivenJoint dj;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    if (!name) throw SimError(model_path + ": joint " + std::to_string(j) + " has no name");
    dj.name = name;
    dj.hinge = type == mjJNT_HINGE;
    dj.joint = j;
    dj.qpos = m->jnt_qposadr[j];
    dj.dof = m->jnt_dofadr[j];
    dj.damping = m->dof_damping[dj.dof];
    dj.actuator = mj_name2id(m, mjOBJ_ACTUATOR, (dj.name + "_servo").c_str());
    if (dj.actuator >= 0) {
      dj.kp = m->actuator_gainprm[dj.actuator * mjNGAIN];
      dj.kv = -m->actuator_biasprm[dj.actuator * mjNBIAS + 2];
      if (dj.kp <= 0 || dj.kv <= 0)
        throw SimError(model_path + ": actuator '" + dj.name + "_servo' needs kp > 0 and kv > 0");
    }
    w.joints.push_back(dj);
  }
  mj_forward(m, w.d.get());
  return w;
}

void setJointPosition(World& w, const std::string& joint, double value) {
  const DrivenJoint* j = w.joint(joint);
  if (!j) throw SimError(w.model_path + ": the model has no joint '" + joint + "'");
  w.d->qpos[j->qpos] = value;
  w.d->qvel[j->dof] = 0;
  mj_forward(w.m.get(), w.d.get());
}

void lockJoint(World& w, const std::string& equality, const std::string& joint) {
  mjModel* m = w.m.get();
  const int eq = requireId(m, mjOBJ_EQUALITY, equality, "equality", w.model_path);
  const DrivenJoint* j = w.joint(joint);
  if (!j) throw SimError(w.model_path + ": the model has no joint '" + joint + "'");
  if (m->eq_type[eq] != mjEQ_JOINT || m->eq_obj1id[eq] != j->joint || m->eq_obj2id[eq] >= 0)
    throw SimError(w.model_path + ": equality '" + equality + "' is not a one-joint lock of '" + joint + "'");
  mjtNum* poly = m->eq_data + eq * mjNEQDATA;
  poly[0] = w.d->qpos[j->qpos];
  for (int k = 1; k < 5; ++k) poly[k] = 0;
  m->eq_active[eq] = 1;
}

void placeBodyAtSite(World& w, const std::string& body, const std::string& site, double lift) {
  const mjModel* m = w.m.get();
  mjData* d = w.d.get();
  const int b = requireId(m, mjOBJ_BODY, body, "body", w.model_path);
  const int s = requireId(m, mjOBJ_SITE, site, "site", w.model_path);
  const int jnt = m->body_jntadr[b];
  if (m->body_jntnum[b] != 1 || m->jnt_type[jnt] != mjJNT_FREE)
    throw SimError(w.model_path + ": body '" + body + "' is not a free body");
  mj_kinematics(m, d);
  const mjtNum* p = d->site_xpos + 3 * s;
  const mjtNum* R = d->site_xmat + 9 * s;  // row-major; column 2 is the site's z axis in the world
  mjtNum* qpos = d->qpos + m->jnt_qposadr[jnt];
  for (int k = 0; k < 3; ++k) qpos[k] = p[k] + lift * R[3 * k + 2];
  mju_mat2Quat(qpos + 3, R);
  for (int k = 0; k < 6; ++k) d->qvel[m->jnt_dofadr[jnt] + k] = 0;
  mj_forward(m, d);
}

}  // namespace imubench
