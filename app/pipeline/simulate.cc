#include "app/pipeline/simulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

#include "app/pipeline/chip_reader.h"
#include "app/pipeline/firmware_loop.h"
#include "app/pipeline/handoff.h"
#include "app/pipeline/pil_run.h"
#include "app/pipeline/virtual_bus.h"
#include "app/util/lang.h"
#include "app/util/run_dir.h"
#include "sim/attitude.h"
#include "sim/motion.h"

namespace imubench {

std::string imubenchHome() {
  if (const char* h = std::getenv("IMUBENCH_HOME"); h && *h) return h;
  return IMUBENCH_HOME;
}

std::string modelPath(const Scenario& s) {
  return imubenchHome() + "/models/" + setupInfo(s.setup).model_file;
}

ChipParams chipParams(const Scenario& s) { return s.chipParams(); }

World scenarioWorld(const Scenario& s) {
  World w = loadWorld(modelPath(s));
  w.m->opt.timestep = s.timestep_s;
  for (const auto& v : s.start) setJointPosition(w, v.joint, v.si);
  for (const auto& l : s.locked) lockJoint(w, l + "_lock", l);
  if (s.setup == SetupKind::wedge)
    placeBodyAtSite(w, "board", "rest_" + std::to_string(s.wedge_deg), 0.0003);  // 0.3 mm above the face: it settles
  if (s.setup == SetupKind::hand)  // at its first pose, moving as the motion does there (a recording that starts moving)
    PoseServo(w, "hand").place(w, MotionDriver::startPose(s.segments()),
                               MotionDriver::startVelocity(s.segments(), s.timestep_s));
  return w;
}

MotionDriver scenarioDriver(const World& w, const Scenario& s) {
  return MotionDriver(w, s.segments(), s.blend_s, s.velocityJoints(), s.locked);
}

SimStats simulate(const Scenario& s, const std::function<void(const TruthSample&)>& on_truth) {
  SimHooks h;
  h.truth = on_truth;
  return simulate(s, h);
}

namespace {

// What the physics thread hands the sensing thread: consecutive steps' truth, and the video's frames among them.
struct Batch {
  std::vector<TruthSample> truth;
  std::vector<size_t> frame_at;    // a frame after truth[frame_at[k]] ...
  std::vector<mjtNum> frame_qpos;  // ... with these nq positions
  void clear() {
    truth.clear();
    frame_at.clear();
    frame_qpos.clear();
  }
};

// The video's copy of the world: positions set per frame, never stepped.
void copyForDrawing(const World& w, World& view) {
  view.model_path = w.model_path;
  view.m.reset(mj_copyModel(nullptr, w.m.get()));
  view.d.reset(mj_makeData(view.m.get()));
  view.acc_adr = w.acc_adr;
  view.gyro_adr = w.gyro_adr;
  view.quat_adr = w.quat_adr;
}

// Frame k of batch b: the copy posed with the positions of its step, at the truth of that step.
void drawFrame(World& view, const Batch& b, size_t k, const TruthSample& truth, const SimHooks& hooks) {
  const int nq = view.m->nq;
  mjData* vd = view.d.get();
  std::copy_n(b.frame_qpos.begin() + static_cast<std::ptrdiff_t>(k * nq), nq, vd->qpos);
  vd->time = truth.t;
  mj_forward(view.m.get(), vd);
  hooks.frame(view, truth);
}

ChipInput chipInput(const TruthSample& truth) {
  ChipInput in;
  in.t = truth.t;
  in.omega = truth.omega_body;
  in.f = truth.f_body;
  in.temp_c = truth.temp_c;
  return in;
}

}  // namespace

SimStats simulate(const Scenario& s, const SimHooks& hooks) {
  const auto t_start = std::chrono::steady_clock::now();
  World w = scenarioWorld(s);
  mjModel* m = w.m.get();
  mjData* d = w.d.get();
  MotionDriver driver = scenarioDriver(w, s);
  const TruthJoints tj = truthJoints(w);
  SimStats stats;
  const Lang L = s.lang;
  auto num = [L](double v, int d) { return number(L, v, d); };
  auto g3 = [L](double v, int d) { return significant(L, v, d); };
  if (driver.duration() > s.duration_s + 1e-9)
    stats.warnings.push_back(tr(L, "the motion lasts ", "le mouvement dure ") + num(driver.duration(), 3) +
                             tr(L, " s but the run stops at duration_s = ", " s mais la simulation s'arrête à duration_s = ") +
                             num(s.duration_s, 3) + " s");
  // A pose the body must leave or reach at another speed within one step: a spike of dv / h that no hand makes.
  for (const auto& st : driver.poseVelocitySteps(s.timestep_s, 1.0 * kStandardGravity * s.timestep_s, 10 * kDeg)) {
    if (st.t >= s.duration_s - 0.5 * s.timestep_s) continue;  // the run ends there
    const std::string where = st.segment < s.motion.size()
                                  ? tr(L, "the start of motion.", "le début de motion.") + std::to_string(st.segment)
                                  : std::string(tr(L, "the end of the motion", "la fin du mouvement"));
    stats.warnings.push_back(
        tr(L, "motion: at t = ", "motion : à t = ") + g3(st.t, 4) + " s (" + where +
        tr(L, ") the hand's pose changes speed within one step by ", ") la pose de la main change de vitesse en un seul pas de ") +
        g3(st.dv, 3) + tr(L, " m/s and ", " m/s et de ") + g3(st.dw / kDeg, 3) +
        tr(L, " deg/s (an acceleration spike of ", " °/s (un pic d'accélération de ") +
        g3(st.dv / s.timestep_s / kStandardGravity, 3) +
        tr(L, " g): a recording that starts or ends moving next to a hold",
           " g) : un enregistrement qui commence ou finit en mouvement à côté d'un palier"));
  }
  if (s.firmware_mode == FirmwareMode::host && !s.presses.empty())  // host mode's firmware has no buttons
    stats.warnings.emplace_back(tr(L, "firmware.press: the buttons are the sketch's (firmware.mode: pil); host mode ignores them",
                                   "firmware.press : les boutons sont ceux du programme Arduino (firmware.mode: pil) ; le "
                                   "mode hôte les ignore"));
  if (s.firmware_mode == FirmwareMode::host && s.madgwick_fixed_step)  // a build option of the example sketch
    stats.warnings.emplace_back(tr(
        L,
        "firmware.madgwick_fixed_step: a build of the example sketch (firmware.mode: pil); host mode ignores it "
        "(its madgwick steps begin(loop_hz)'s fixed 1/loop_hz unless estimators.madgwick.measured_dt)",
        "firmware.madgwick_fixed_step : une option de compilation du programme d'exemple (firmware.mode: pil) ; le mode "
        "hôte l'ignore (son madgwick avance du pas fixe 1/loop_hz de begin(loop_hz), sauf avec "
        "estimators.madgwick.measured_dt)"));
  for (size_t k = 0; k < s.motion.size(); ++k) {  // a hand's translation that its reach cannot carry
    if (s.motion[k].kind != MotionKind::hand) continue;
    const HandTranslationInfo& h = s.motion[k].hand_info;  // made when the scenario was read
    if (h.acc_rms_g < s.motion[k].hand.acc_rms_g * (1 - 1e-6)) {
      const std::string key = "motion." + std::to_string(k) + ".hand.acc_rms_g";
      stats.warnings.push_back(
          key + tr(L, ": ", " : ") + g3(s.motion[k].hand.acc_rms_g, 3) +
          tr(L, " g within the hand's reach of ", " g dans la portée de la main de ") + num(kHandReachM, 2) +
          tr(L, " m needs more than bandwidth_hz allows; the motion carries ",
             " m demandent plus que bandwidth_hz ne le permet ; le mouvement en porte ") +
          g3(h.acc_rms_g, 3) + " g RMS");
    }
  }
  // The virtual chip on its bus; the firmware: the sketch's ELF on the emulated Uno (pil), or the library on the host.
  Lsm6ds3Chip chip(chipParams(s), s.seed, 1.0 / s.timestep_s);
  VirtualBus vbus{&chip, static_cast<uint8_t>(s.chip_address)};
  std::unique_ptr<PilFirmware> pil;
  if (s.firmware_mode == FirmwareMode::pil) pil = std::make_unique<PilFirmware>(s, chip, hooks);
  FirmwareLoop firmware(s, vbus.bus(), hooks.estimate);
  ChipReader reader(s, firmware.driver(), pil.get());
  stats.loop_start = std::chrono::steady_clock::now();
  // Two stages on two threads. This one steps the physics and reads the truth; a worker thread takes the truth in
  // batches, in order, and runs everything that only senses it: the hooks, the chip, the firmware and the video's
  // frames (drawn from a copy of the model posed with the joint positions of their step). Nothing the worker does acts
  // back on the physics, so the outputs are the bytes a single thread would write.
  World view;
  if (hooks.frame) copyForDrawing(w, view);
  TruthSample sample;
  auto on_event = [&](const ChipEvent& ev) {
    if (!ev.gyro && !ev.accel) return;  // a temperature refresh alone
    ImuRow row = reader.read(ev, sample);  // a copy: the calibrated columns are the firmware's, not the reader's
    firmware.applyCalibration(row);
    if (hooks.imu) hooks.imu(row);
  };
  const LiveHooks* live = hooks.live;
  std::vector<Scenario::Press> presses;
  Handoff<Batch> sensing([&](Batch& b) {
    for (size_t i = 0, f = 0; i < b.truth.size(); ++i) {
      sample = b.truth[i];
      if (hooks.truth) hooks.truth(sample);
      if (live && live->presses && pil) {
        presses.clear();
        live->presses(sample.t, presses);
        for (const auto& p : presses) pil->press(p);
      }
      if (pil) pil->step(sample);
      chip.feed(chipInput(sample), on_event);
      firmware.step(sample.t, sample);
      for (; f < b.frame_at.size() && b.frame_at[f] == i; ++f) drawFrame(view, b, f, sample, hooks);
    }
  });
  long long n = std::llround(s.duration_s / s.timestep_s);
  const long long batch_steps = live ? std::max(1LL, live->batch_steps) : 256;
  if (live) n = std::numeric_limits<long long>::max();
  double next_frame = 0;
  TruthSample truth;
  for (long long i = 0; i < n; ++i) {
    if (live && !live->step(d->time, w, driver)) {
      n = i;
      break;
    }
    mj_step1(m, d);
    driver.apply(w, d->time);
    readTruthKinematics(w, tj, truth);
    stepWithTruthAcceleration(w, truth);
    truth.temp_c = s.temperatureAt(truth.t);
    if (d->warning[mjWARN_BADQACC].number > 0)
      throw SimError(
          w.model_path +
          msgText(": the simulation became unstable at t = ", ": la simulation est devenue instable à t = ") +
          std::to_string(truth.t) + " s");
    Batch& b = sensing.filling();
    b.truth.push_back(truth);
    for (; hooks.frame && truth.t + 1e-9 >= next_frame; next_frame += 1.0 / hooks.frame_hz) {
      b.frame_at.push_back(b.truth.size() - 1);
      b.frame_qpos.insert(b.frame_qpos.end(), d->qpos, d->qpos + m->nq);
    }
    if ((i + 1) % batch_steps == 0) sensing.handOver();
    if ((i & 1023) == 0 && stopRequested()) throw Interrupted("interrupted");
  }
  sensing.finish();
  if (!firmware.busOk() || !reader.busOk())
    throw SimError(msgText("a bus read of the chip was not acknowledged",
                           "une lecture de la puce sur le bus n'a pas été acquittée"));
  stats.steps = n;
  firmware.finish(stats);
  if (pil) pil->finish(stats);
  summariseChip(chip, reader.last(), firmware.booted() ? &firmware.driver() : nullptr, s.lang, stats);
  for (auto& msg : takeMujocoWarnings()) stats.warnings.push_back("MuJoCo: " + msg);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return stats;
}

}  // namespace imubench
