#include "app/runner.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>

#include "app/csv.h"
#include "app/run_dir.h"
#include "sim/attitude.h"
#include "sim/motion.h"

namespace imubench {

std::string imubenchHome() {
  if (const char* h = std::getenv("IMUBENCH_HOME"); h && *h) return h;
  return IMUBENCH_HOME;
}

std::string modelPath(const Scenario& s) {
  return imubenchHome() + "/models/" + findSetup(s.setup)->model_file;
}

const std::vector<std::string>& truthColumns() {
  static const std::vector<std::string> cols = {
      "t_s",        "q_w",        "q_x",        "q_y",          "q_z",           "roll_deg",
      "pitch_deg",  "yaw_deg",    "gyro_x_dps", "gyro_y_dps",   "gyro_z_dps",    "acc_x_g",
      "acc_y_g",    "acc_z_g",    "joint_yaw_deg", "joint_roll_deg", "joint_pitch_deg", "temp_c"};
  return cols;
}

SimStats simulate(const Scenario& s, const std::function<void(const TruthSample&)>& on_sample) {
  const auto t_start = std::chrono::steady_clock::now();
  World w = loadWorld(modelPath(s));
  mjModel* m = w.m.get();
  mjData* d = w.d.get();
  m->opt.timestep = s.timestep_s;

  for (const auto& v : s.start) setJointPosition(w, v.joint, v.si);
  for (const auto& l : s.locked) lockJoint(w, l + "_lock", l);
  if (s.setup == "wedge")
    placeBodyAtSite(w, "board", "rest_" + std::to_string(s.wedge_deg), 0.0003);  // 0.3 mm above the face: it settles

  MotionDriver driver(w, s.segments(), s.blend_s, s.velocityJoints(), s.locked);
  const TruthJoints tj = truthJoints(w);

  SimStats stats;
  if (driver.duration() > s.duration_s + 1e-9) {
    char msg[160];
    std::snprintf(msg, sizeof(msg), "the motion lasts %.3f s but the run stops at duration_s = %.3f s", driver.duration(),
                  s.duration_s);
    stats.warnings.emplace_back(msg);
  }
  const long long n = std::llround(s.duration_s / s.timestep_s);
  TruthSample sample;
  for (long long i = 0; i < n; ++i) {
    mj_step1(m, d);
    driver.apply(w, d->time);
    readTruthKinematics(w, tj, sample);
    mj_step2(m, d);
    readTruthAcceleration(w, sample);
    sample.temp_c = s.temperatureAt(sample.t);
    if (d->warning[mjWARN_BADQACC].number > 0)
      throw SimError(w.model_path + ": the simulation became unstable at t = " + std::to_string(sample.t) + " s");
    on_sample(sample);
    if ((i & 1023) == 0 && stopRequested()) throw Interrupted("interrupted");
  }
  stats.steps = n;
  for (auto& msg : takeMujocoWarnings()) stats.warnings.push_back("MuJoCo: " + msg);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return stats;
}

namespace {

std::string defaultOut(const Scenario& s) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%dT%H%M%SZ", &tm);
  return "runs/" + s.name + "-" + stamp;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": write error");
}

}  // namespace

RunResult runScenario(const Scenario& s, const RunOptions& o) {
  RunDir dir(o.out.empty() ? defaultOut(s) : o.out, o.force);
  writeText(dir.file("scenario.yaml"), toYaml(s));

  CsvWriter truth(dir.file("truth.csv"), truthColumns());
  const double r2d = 1.0 / kDeg, g = kStandardGravity;
  long long step = 0;
  RunResult res;
  res.stats = simulate(s, [&](const TruthSample& t) {
    if (step++ % s.truth_every != 0) return;
    const Euler e = eulerFromQuat(t.q);
    truth.field(t.t, 6);
    truth.field(t.q.w(), 9);
    truth.field(t.q.x(), 9);
    truth.field(t.q.y(), 9);
    truth.field(t.q.z(), 9);
    truth.field(e.roll * r2d, 6);
    truth.field(e.pitch * r2d, 6);
    truth.field(e.yaw * r2d, 6);
    for (int k = 0; k < 3; ++k) truth.field(t.omega_body[k] * r2d, 6);
    for (int k = 0; k < 3; ++k) truth.field(t.f_body[k] / g, 7);
    for (int k = 0; k < 3; ++k) {
      if (t.has_joint[k])
        truth.field(t.joints[k] * r2d, 6);
      else
        truth.empty();
    }
    truth.field(t.temp_c, 4);
    truth.endRow();
  });
  truth.close();
  res.truth_rows = truth.rows();
  dir.commit();
  res.dir = dir.finalPath();
  return res;
}

}  // namespace imubench
