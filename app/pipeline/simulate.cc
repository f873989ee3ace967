#include "app/pipeline/simulate.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>

#include "app/pipeline/estimator_bank.h"
#include "app/pipeline/handoff.h"
#include "app/pipeline/pil_run.h"
#include "app/util/process.h"
#include "app/util/run_dir.h"
#include "app/pipeline/virtual_bus.h"
#include "sim/render.h"

#include <unistd.h>
#include "estimators/calibration.h"
#include "estimators/lsm6ds3_driver.h"
#include "sensors/potentiometer.h"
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

namespace {

Lsm6ds3Settings firmwareSettings(const Scenario& s) {
  Lsm6ds3Settings f = lsm6ds3DefaultSettings;
  f.address = static_cast<uint8_t>(s.firmware_address);
  f.gyroSensitivityMdpsLsb = static_cast<float>(s.gyro_sensitivity_mdps_lsb);  // issue 15
  for (const auto& kv : s.registers) {
    const uint8_t v = static_cast<uint8_t>(kv.second);
    const std::string& n = kv.first;
    if (n == "CTRL1_XL") f.ctrl1_xl = v;
    else if (n == "CTRL2_G") f.ctrl2_g = v;
    else if (n == "CTRL3_C") f.ctrl3_c = v;
    else if (n == "CTRL4_C") f.ctrl4_c = v;
    else if (n == "CTRL5_C") f.ctrl5_c = v;
    else if (n == "CTRL6_C") f.ctrl6_c = v;
    else if (n == "CTRL7_G") f.ctrl7_g = v;
    else if (n == "CTRL8_XL") f.ctrl8_xl = v;
    else if (n == "CTRL9_XL") f.ctrl9_xl = v;
    else if (n == "CTRL10_C") f.ctrl10_c = v;
    else if (n == "ORIENT_CFG_G") f.orient_cfg_g = v;
    else throw std::logic_error("firmware register " + n + " has no driver setting");
  }
  return f;
}

}  // namespace

World scenarioWorld(const Scenario& s) {
  World w = loadWorld(modelPath(s));
  w.m->opt.timestep = s.timestep_s;
  for (const auto& v : s.start) setJointPosition(w, v.joint, v.si);
  for (const auto& l : s.locked) lockJoint(w, l + "_lock", l);
  if (s.setup == SetupKind::wedge)
    placeBodyAtSite(w, "board", "rest_" + std::to_string(s.wedge_deg), 0.0003);  // 0.3 mm above the face: it settles
  if (s.setup == SetupKind::hand) PoseServo(w, "hand").place(w, MotionDriver::startPose(s.segments()));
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

SimStats simulate(const Scenario& s, const SimHooks& hooks) {
  const auto t_start = std::chrono::steady_clock::now();
  World w = scenarioWorld(s);
  mjModel* m = w.m.get();
  mjData* d = w.d.get();
  MotionDriver driver = scenarioDriver(w, s);
  const TruthJoints tj = truthJoints(w);

  SimStats stats;
  if (driver.duration() > s.duration_s + 1e-9) {
    char msg[160];
    std::snprintf(msg, sizeof(msg), "the motion lasts %.3f s but the run stops at duration_s = %.3f s", driver.duration(),
                  s.duration_s);
    stats.warnings.emplace_back(msg);
  }
  // The virtual chip on its bus, and the firmware's driver talking to it.
  Lsm6ds3Chip chip(chipParams(s), s.seed, 1.0 / s.timestep_s);
  VirtualBus vbus;
  vbus.chip = &chip;
  vbus.address = static_cast<uint8_t>(s.chip_address);
  const ImuBus bus = vbus.bus();
  const Lsm6ds3Settings settings = firmwareSettings(s);
  Lsm6ds3 dev;
  // setup(): begin() at firmware.boot_s (the board's reset and bootloader; until then the chip is in power-down).
  bool booted = false;
  auto boot = [&]() {
  const Lsm6ds3Result begun = lsm6ds3Begin(&dev, &bus, &settings);
  if (begun == LSM6DS3_ERROR_BUS) {
    char msg[200];
    std::snprintf(msg, sizeof(msg),
                  "%s: firmware.address 0x%02X: lsm6ds3Begin() got no acknowledge (the chip is at chip.address 0x%02X)",
                  s.source.c_str(), s.firmware_address, s.chip_address);
    throw ScenarioError(msg);
  }
  if (begun != LSM6DS3_OK) throw SimError("lsm6ds3Begin() failed: WHO_AM_I " + std::to_string(dev.whoAmI));
  booted = true;
  };
  // firmware.mode: pil: the sketch's ELF on the emulated Uno does all of the firmware's work (app/pipeline/pil_run.h).
  std::unique_ptr<PilFirmware> pil;
  if (s.firmware_mode == FirmwareMode::pil) pil = std::make_unique<PilFirmware>(s, chip, hooks);
  if (s.boot_s <= 0 && !pil) boot();
  const bool rig = s.setup == SetupKind::rig;
  bool bus_ok = true;
  Potentiometer pot_roll(PotentiometerParams::rigRoll(), s.seed, "roll");
  Potentiometer pot_pitch(PotentiometerParams::rigPitch(), s.seed, "pitch");

  // The sketch's loop(): `if (millis() - t0 >= 1000 / f_ech)`, dt from the measured period (course §9.4.1, §10.3).
  EstimatorBank bank(s.estimators, s.loop_hz);
  ImuCalibrationSettings cal_settings = imuCalibrationDefaultSettings;
  cal_settings.samples = static_cast<uint16_t>(s.calibration_samples);
  cal_settings.calibrateAccel = s.calibrate_accel;
  ImuCalibration cal;
  imuCalibrationInit(&cal, &cal_settings);
  if (cal.done) stats.calibration_end_s = 0;
  const long long loop_hz_int = std::max(1LL, static_cast<long long>(s.loop_hz));
  uint32_t loop_t0 = 0;       // the sketch's t0 (ms or us)
  double loop_t0_exact = 0;   // exact clock
  EstimateRow est;
  est.q.resize(bank.size());
  est.own.resize(bank.size());
  double cal_rate_sum = 0;  // the truth's rate while the firmware calibrates: its mean biases the gyro offsets
  long long cal_rate_n = 0;
  TruthSample sample;
  ImuRow row;
  double busy_until = 0;  // the loop is still busy with its previous pass (firmware.loop_cost_us)
  auto firmwareLoop = [&](double t, double true_rate) {
    if (!booted) {
      if (t + 1e-9 < s.boot_s) return;
      boot();
      loop_t0 = static_cast<uint32_t>(std::floor(t * 1000.0 + 1e-6));
      if (s.clock == LoopClock::micros) loop_t0 = 4u * static_cast<uint32_t>(std::floor(t * 250000.0 + 1e-6));
      loop_t0_exact = t;
      return;
    }
    if (t + 1e-9 < busy_until) return;
    float dt = 0;
    if (s.clock == LoopClock::exact) {
      if (t - loop_t0_exact < 1.0 / s.loop_hz - 1e-9) return;
      dt = static_cast<float>(t - loop_t0_exact);
      loop_t0_exact = t;
    } else if (s.clock == LoopClock::millis) {
      const uint32_t now = static_cast<uint32_t>(std::floor(t * 1000.0 + 1e-6));
      const uint32_t elapsed = now - loop_t0;
      if (elapsed < static_cast<uint32_t>(1000 / loop_hz_int)) return;
      dt = static_cast<float>(elapsed) / 1000.0f;
      loop_t0 = now;
    } else {  // micros: 4 us resolution on a 16 MHz Uno
      const uint32_t now = 4u * static_cast<uint32_t>(std::floor(t * 250000.0 + 1e-6));
      const uint32_t elapsed = now - loop_t0;
      if (elapsed < static_cast<uint32_t>(1000000 / loop_hz_int)) return;
      dt = static_cast<float>(elapsed) / 1000000.0f;
      loop_t0 = now;
    }
    busy_until = t + s.loop_cost_us * 1e-6;
    int16_t g[3], a[3];
    bus_ok &= lsm6ds3ReadGyroRaw(&dev, g) == LSM6DS3_OK;
    bus_ok &= lsm6ds3ReadAccelRaw(&dev, a) == LSM6DS3_OK;
    if (!cal.done) {
      if (imuCalibrationAdd(&cal, g, a, 1.0f / dev.accelGPerLsb)) stats.calibration_end_s = t;
      cal_rate_sum += true_rate;
      ++cal_rate_n;
      return;
    }
    float gl[3], al[3];
    imuCalibrationApply(&cal, g, a, gl, al);
    const ImuVector gyro = {gl[0] * dev.gyroDpsPerLsb, gl[1] * dev.gyroDpsPerLsb, gl[2] * dev.gyroDpsPerLsb};
    const ImuVector acc = {al[0] * dev.accelGPerLsb, al[1] * dev.accelGPerLsb, al[2] * dev.accelGPerLsb};
    bank.update(gyro, acc, dt);
    est.t = t;
    est.truth = sample;
    for (size_t k = 0; k < bank.size(); ++k) est.q[k] = bank.quaternion(k);
    for (size_t k = 0; k < bank.size(); ++k) est.own[k] = bank.ownAngles(k);
    if (hooks.estimate) hooks.estimate(est);
  };

  const long long n = std::llround(s.duration_s / s.timestep_s);
  double next_frame = 0;
  stats.loop_start = std::chrono::steady_clock::now();
  auto on_event = [&](const ChipEvent& ev) {
    if (!ev.gyro && !ev.accel) return;  // a temperature refresh alone
    if (pil) {
      pil->imuRow(ev, sample, row);
      if (hooks.imu) hooks.imu(row);
      return;
    }
    uint8_t status = 0;
    bus_ok &= lsm6ds3ReadStatus(&dev, &status) == LSM6DS3_OK;
    bus_ok &= lsm6ds3ReadGyroRaw(&dev, row.raw_g) == LSM6DS3_OK;
    bus_ok &= lsm6ds3ReadAccelRaw(&dev, row.raw_a) == LSM6DS3_OK;
    bus_ok &= lsm6ds3ReadTempRaw(&dev, &row.raw_temp) == LSM6DS3_OK;
    row.t = ev.t;
    row.new_g = status & LSM6DS3_STATUS_GDA;
    row.new_xl = status & LSM6DS3_STATUS_XLDA;
    for (int k = 0; k < 3; ++k) {
      row.g_dps[k] = lsm6ds3GyroDps(&dev, row.raw_g[k]);
      row.a_g[k] = lsm6ds3AccelG(&dev, row.raw_a[k]);
    }
    row.temp_c = lsm6ds3TempC(&dev, row.raw_temp);
    row.calibrated = cal.done;  // the firmware's offsets applied as it applies them (issue 15)
    if (cal.done) {
      float gl[3], al[3];
      imuCalibrationApply(&cal, row.raw_g, row.raw_a, gl, al);
      for (int k = 0; k < 3; ++k) row.cal_g_dps[k] = gl[k] * dev.gyroDpsPerLsb, row.cal_a_g[k] = al[k] * dev.accelGPerLsb;
    }
    row.has_pots = rig;
    if (rig) {
      row.pot_roll = pot_roll.read(sample.joints[1] / kDeg);
      row.pot_pitch = pot_pitch.read(sample.joints[2] / kDeg);
    }
    if (hooks.imu) hooks.imu(row);
  };
  // Two stages on two threads. This one steps the physics and reads the truth; a worker thread takes the truth in
  // batches, in order, and runs everything that only senses it: the hooks, the chip, the firmware loop and the video's
  // frames (drawn from a copy of the model posed with the joint positions of their step). Nothing the worker does acts
  // back on the physics, so the outputs are the bytes a single thread would write.
  struct Batch {
    std::vector<TruthSample> truth;
    std::vector<size_t> frame_at;   // a frame after truth[frame_at[k]] ...
    std::vector<mjtNum> frame_qpos; // ... with these nq positions
    void clear() {
      truth.clear();
      frame_at.clear();
      frame_qpos.clear();
    }
  };
  World view;  // the video's copy: positions set per frame, never stepped
  if (hooks.frame) {
    view.model_path = w.model_path;
    view.m.reset(mj_copyModel(nullptr, m));
    view.d.reset(mj_makeData(view.m.get()));
    view.acc_adr = w.acc_adr;
    view.gyro_adr = w.gyro_adr;
    view.quat_adr = w.quat_adr;
  }
  const int nq = m->nq;
  Handoff<Batch> sensing([&](Batch& b) {
    size_t f = 0;
    for (size_t i = 0; i < b.truth.size(); ++i) {
      sample = b.truth[i];
      if (hooks.truth) hooks.truth(sample);
      ChipInput in;
      in.t = sample.t;
      in.omega = sample.omega_body;
      in.f = sample.f_body;
      in.temp_c = sample.temp_c;
      if (pil) pil->step(sample);
      chip.feed(in, on_event);
      if (!pil) firmwareLoop(sample.t, sample.omega_body.norm());
      for (; f < b.frame_at.size() && b.frame_at[f] == i; ++f) {
        mjData* vd = view.d.get();
        std::copy_n(b.frame_qpos.begin() + static_cast<std::ptrdiff_t>(f * nq), nq, vd->qpos);
        vd->time = sample.t;
        mj_forward(view.m.get(), vd);
        hooks.frame(view, sample);
      }
    }
  });
  const long long batch_steps = 256;
  TruthSample truth;
  for (long long i = 0; i < n; ++i) {
    mj_step1(m, d);
    driver.apply(w, d->time);
    readTruthKinematics(w, tj, truth);
    stepWithTruthAcceleration(w, truth);
    truth.temp_c = s.temperatureAt(truth.t);
    if (d->warning[mjWARN_BADQACC].number > 0)
      throw SimError(w.model_path + ": the simulation became unstable at t = " + std::to_string(truth.t) + " s");
    Batch& b = sensing.filling();
    b.truth.push_back(truth);
    if (hooks.frame) {
      while (truth.t + 1e-9 >= next_frame) {
        b.frame_at.push_back(b.truth.size() - 1);
        b.frame_qpos.insert(b.frame_qpos.end(), d->qpos, d->qpos + nq);
        next_frame += 1.0 / hooks.frame_hz;
      }
    }
    if ((i + 1) % batch_steps == 0) sensing.handOver();
    if ((i & 1023) == 0 && stopRequested()) throw Interrupted("interrupted");
  }
  sensing.finish();
  if (!bus_ok) throw SimError("a bus read of the chip was not acknowledged");
  stats.steps = n;
  for (int k = 0; k < 6; ++k) stats.offsets_lsb[k] = cal.offset[k];
  const double cal_mean_rate = cal_rate_n ? cal_rate_sum / cal_rate_n : 0;
  if (cal_mean_rate > 0.1 * kDeg && !pil) {
    char msg[240];
    std::snprintf(msg, sizeof(msg),
                  "the board moved during the firmware's calibration (mean rate %.2f deg/s before t = %.2f s): its "
                  "offsets are wrong; hold the board still for firmware.calibration_samples / loop_hz seconds first",
                  cal_mean_rate / kDeg, stats.calibration_end_s);
    stats.warnings.emplace_back(msg);
  }
  if (pil) pil->finish(stats);
  if (!cal.done && !pil)
    stats.warnings.push_back("the firmware's calibration (" + std::to_string(s.calibration_samples) +
                             " samples) did not finish: no estimates");
  stats.chip_config = describeConfig(chip.registers(), chip.config());
  stats.gyro_fs_dps = chip.config().fs_g_dps;
  stats.accel_fs_g = chip.config().fs_xl_g;
  stats.odr_xl_hz = chip.config().odr_xl_hz;
  {
    const TriadDraw& g = chip.gyroErrors().draw();
    const TriadDraw& a = chip.accelErrors().draw();
    char buf[600];
    std::snprintf(buf, sizeof(buf),
                  "gyro turn-on bias (X, Y, Z): %+.3f, %+.3f, %+.3f dps; sensitivity error %+.3f, %+.3f, %+.3f %%\n"
                  "accel turn-on bias (X, Y, Z): %+.2f, %+.2f, %+.2f mg; sensitivity error %+.3f, %+.3f, %+.3f %%\n"
                  "gyro bias drift %+.4f, %+.4f, %+.4f dps/degC; accel bias drift %+.3f, %+.3f, %+.3f mg/degC\n"
                  "temperature sensor offset %+.2f degC\n",
                  g.bias[0] / kDeg, g.bias[1] / kDeg, g.bias[2] / kDeg, 100 * (g.gain(0, 0) - 1), 100 * (g.gain(1, 1) - 1),
                  100 * (g.gain(2, 2) - 1), a.bias[0] / kStandardGravity * 1e3, a.bias[1] / kStandardGravity * 1e3,
                  a.bias[2] / kStandardGravity * 1e3, 100 * (a.gain(0, 0) - 1), 100 * (a.gain(1, 1) - 1),
                  100 * (a.gain(2, 2) - 1), g.bias_tempco[0] / kDeg, g.bias_tempco[1] / kDeg, g.bias_tempco[2] / kDeg,
                  a.bias_tempco[0] / kStandardGravity * 1e3, a.bias_tempco[1] / kStandardGravity * 1e3,
                  a.bias_tempco[2] / kStandardGravity * 1e3, chip.tempOffset());
    stats.chip_draw = buf;
  }
  stats.gyro_samples = chip.samplesGyro();
  stats.accel_samples = chip.samplesAccel();
  stats.gyro_clipped = chip.clippedGyro();
  stats.accel_clipped = chip.clippedAccel();
  {
    // IF_INC off: every burst returned its first register repeated. The run says so first, and is not scored.
    const Lsm6ds3Registers& r = chip.registers();
    stats.bursts_without_increment = r.burstsWithoutIncrement();
    if (stats.bursts_without_increment > 0) {
      std::string which;
      for (int a = 0; a < 128; ++a) {
        const long long k = r.burstsWithoutIncrement(static_cast<uint8_t>(a));
        if (k == 0) continue;
        char part[120];
        std::snprintf(part, sizeof(part), "%s%s (0x%02X) %d times in each of %lld", which.empty() ? "" : ", ",
                      registerName(static_cast<uint8_t>(a)), a, r.burstLengthWithoutIncrement(static_cast<uint8_t>(a)), k);
        which += part;
      }
      char temp_note[64] = "";
      if (chip.samplesGyro() + chip.samplesAccel() > 0)  // the data-ready reads happened: `row` is the last
        std::snprintf(temp_note, sizeof(temp_note), " (the last temperature read %.0f degC)", static_cast<double>(row.temp_c));
      char msg[900];
      std::snprintf(msg, sizeof(msg),
                    "IF_INC is off (CTRL3_C 0x%02X): %lld multi-byte reads returned their first register repeated "
                    "instead of consecutive registers (%s), so every int16 is one byte twice and the three axes read "
                    "equal%s; the firmware's driver saw identical bytes in %lu of its %lu bursts. The estimates are "
                    "meaningless and are not scored: set IF_INC (CTRL3_C bit 2)",
                    r.value(reg::CTRL3_C), stats.bursts_without_increment, which.c_str(), temp_note,
                    booted ? static_cast<unsigned long>(dev.identicalBursts) : 0ul,
                    booted ? static_cast<unsigned long>(dev.bursts) : 0ul);
      stats.warnings.insert(stats.warnings.begin(), msg);
      stats.unscored = "IF_INC is off: every burst read returned one register repeated";
    }
  }
  for (const auto& m : chip.registers().misuse()) stats.warnings.push_back("register misuse: " + m.what);
  if (chip.registers().misuseCount() > static_cast<long long>(chip.registers().misuse().size()))
    stats.warnings.push_back("register misuse: " + std::to_string(chip.registers().misuseCount()) + " in all");
  if (stats.gyro_clipped)
    stats.warnings.push_back("gyro saturated (+-" + std::to_string(static_cast<int>(chip.config().fs_g_dps)) +
                             " dps) in " + std::to_string(stats.gyro_clipped) + " of " +
                             std::to_string(stats.gyro_samples) + " samples");
  if (stats.accel_clipped)
    stats.warnings.push_back("accelerometer saturated (+-" + std::to_string(static_cast<int>(chip.config().fs_xl_g)) +
                             " g) in " + std::to_string(stats.accel_clipped) + " of " +
                             std::to_string(stats.accel_samples) + " samples");
  if (stats.gyro_samples == 0 && stats.accel_samples == 0)
    stats.warnings.push_back("the chip produced no sample: both sensors are in power-down (ODR 0000)");
  else if (stats.gyro_samples == 0)
    stats.warnings.push_back(std::string("the gyro produced no sample (") +
                             (chip.config().g_sleep ? "SLEEP_G set in CTRL4_C" : "ODR_G 0000: power-down") +
                             "): its outputs read 0 all run");
  else if (stats.accel_samples == 0)
    stats.warnings.push_back("the accelerometer produced no sample (ODR_XL 0000: power-down): its outputs read 0 all run");
  for (auto& msg : takeMujocoWarnings()) stats.warnings.push_back("MuJoCo: " + msg);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return stats;
}

}  // namespace imubench
