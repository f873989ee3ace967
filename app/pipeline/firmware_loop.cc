#include "app/pipeline/firmware_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "app/util/lang.h"
#include "sim/attitude.h"
#include "app/util/lang.h"

namespace imubench {

namespace {

// The driver setting each writable CTRL register of firmware.registers sets (estimators/lsm6ds3_driver.h).
struct DriverReg {
  const char* name;
  uint8_t Lsm6ds3Settings::*member;
};
constexpr DriverReg kDriverRegs[] = {
    {"CTRL1_XL", &Lsm6ds3Settings::ctrl1_xl}, {"CTRL2_G", &Lsm6ds3Settings::ctrl2_g},
    {"CTRL3_C", &Lsm6ds3Settings::ctrl3_c},   {"CTRL4_C", &Lsm6ds3Settings::ctrl4_c},
    {"CTRL5_C", &Lsm6ds3Settings::ctrl5_c},   {"CTRL6_C", &Lsm6ds3Settings::ctrl6_c},
    {"CTRL7_G", &Lsm6ds3Settings::ctrl7_g},   {"CTRL8_XL", &Lsm6ds3Settings::ctrl8_xl},
    {"CTRL9_XL", &Lsm6ds3Settings::ctrl9_xl}, {"CTRL10_C", &Lsm6ds3Settings::ctrl10_c},
    {"ORIENT_CFG_G", &Lsm6ds3Settings::orient_cfg_g},
};

}  // namespace

Lsm6ds3Settings firmwareSettings(const Scenario& s) {
  Lsm6ds3Settings f = lsm6ds3DefaultSettings;
  f.address = static_cast<uint8_t>(s.firmware_address);
  f.gyroSensitivityMdpsLsb = static_cast<float>(s.gyro_sensitivity_mdps_lsb);  // 0: the datasheet's for FS_G
  for (const auto& kv : s.registers) {
    const DriverReg* r = std::find_if(std::begin(kDriverRegs), std::end(kDriverRegs),
                                      [&](const DriverReg& d) { return kv.first == d.name; });
    if (r == std::end(kDriverRegs)) throw std::logic_error("firmware register " + kv.first + " has no driver setting");
    f.*(r->member) = static_cast<uint8_t>(kv.second);
  }
  return f;
}

namespace {

// millis() and micros() (4 us resolution on a 16 MHz Uno) at simulated time t.
uint32_t millisAt(double t) { return static_cast<uint32_t>(std::floor(t * 1000.0 + 1e-6)); }
uint32_t microsAt(double t) { return 4u * static_cast<uint32_t>(std::floor(t * 250000.0 + 1e-6)); }

ImuCalibrationSettings calibrationSettings(const Scenario& s) {
  ImuCalibrationSettings c = imuCalibrationDefaultSettings;
  c.samples = static_cast<uint16_t>(s.calibration_samples);
  c.calibrateAccel = s.calibrate_accel;
  return c;
}

}  // namespace

FirmwareLoop::FirmwareLoop(const Scenario& s, const ImuBus& bus, std::function<void(const EstimateRow&)> on_estimate)
    : s_(s),
      host_(s.firmware_mode != FirmwareMode::pil),
      bus_(bus),
      settings_(firmwareSettings(s)),
      on_estimate_(std::move(on_estimate)),
      bank_(s.estimators, s.loop_hz),
      cal_settings_(calibrationSettings(s)),
      loop_hz_int_(std::max(1LL, static_cast<long long>(s.loop_hz))) {
  imuCalibrationInit(&cal_, &cal_settings_);
  if (cal_.done) calibration_end_s_ = 0;
  est_.q.resize(bank_.size());
  est_.own.resize(bank_.size());
  if (host_ && s.boot_s <= 0) boot(0);
}

void FirmwareLoop::boot(double t) {
  const Lsm6ds3Result begun = lsm6ds3Begin(&dev_, &bus_, &settings_);
  if (begun == LSM6DS3_ERROR_BUS) {
    char msg[200];
    std::snprintf(msg, sizeof(msg),
                  msgText("%s: firmware.address 0x%02X: lsm6ds3Begin() got no acknowledge (the chip is at chip.address "
                          "0x%02X)",
                          "%s: firmware.address 0x%02X: lsm6ds3Begin() n'a reçu aucun acquittement (la puce est à "
                          "chip.address 0x%02X)"),
                  s_.source.c_str(), s_.firmware_address, s_.chip_address);
    throw ScenarioError(msg);
  }
  if (begun != LSM6DS3_OK)
    throw SimError(msgText("lsm6ds3Begin() failed: WHO_AM_I ", "lsm6ds3Begin() a échoué : WHO_AM_I ") +
                   std::to_string(dev_.whoAmI));
  booted_ = true;
  loop_t0_ = s_.clock == LoopClock::micros ? microsAt(t) : millisAt(t);
  loop_t0_exact_ = t;
}

bool FirmwareLoop::due(double t, float* dt) {
  if (s_.clock == LoopClock::exact) {
    if (t - loop_t0_exact_ < 1.0 / s_.loop_hz - 1e-9) return false;
    *dt = static_cast<float>(t - loop_t0_exact_);
    loop_t0_exact_ = t;
    return true;
  }
  const bool ms = s_.clock == LoopClock::millis;
  const uint32_t now = ms ? millisAt(t) : microsAt(t);
  const uint32_t elapsed = now - loop_t0_;
  const long long unit = ms ? 1000 : 1000000;  // clock ticks per second
  if (elapsed < static_cast<uint32_t>(unit / loop_hz_int_)) return false;
  *dt = static_cast<float>(elapsed) / (ms ? 1000.0f : 1000000.0f);
  loop_t0_ = now;
  return true;
}

void FirmwareLoop::step(double t, const TruthSample& truth) {
  if (!host_) return;
  if (!booted_) {
    if (t + 1e-9 >= s_.boot_s) boot(t);
    return;
  }
  float dt = 0;
  if (t + 1e-9 < busy_until_ || !due(t, &dt)) return;
  busy_until_ = t + s_.loop_cost_us * 1e-6;
  int16_t g[3], a[3];
  bus_ok_ &= lsm6ds3ReadGyroRaw(&dev_, g) == LSM6DS3_OK;
  bus_ok_ &= lsm6ds3ReadAccelRaw(&dev_, a) == LSM6DS3_OK;
  if (!cal_.done) {
    if (imuCalibrationAdd(&cal_, g, a, 1.0f / dev_.accelGPerLsb)) calibration_end_s_ = t;
    cal_rate_sum_ += truth.omega_body.norm();
    ++cal_rate_n_;
    return;
  }
  float gl[3], al[3];
  imuCalibrationApply(&cal_, g, a, gl, al);
  const float gs = dev_.gyroDpsPerLsb, as = dev_.accelGPerLsb;
  bank_.update(ImuVector{gl[0] * gs, gl[1] * gs, gl[2] * gs}, ImuVector{al[0] * as, al[1] * as, al[2] * as}, dt);
  est_.t = t;
  est_.truth = truth;
  for (size_t k = 0; k < bank_.size(); ++k) est_.q[k] = bank_.quaternion(k);
  for (size_t k = 0; k < bank_.size(); ++k) est_.own[k] = bank_.ownAngles(k);
  if (on_estimate_) on_estimate_(est_);
}

void FirmwareLoop::applyCalibration(ImuRow& row) const {
  row.calibrated = host_ && booted_ && cal_.done;  // pil: the sketch's own calibration, not seen here
  if (!row.calibrated) return;
  float gl[3], al[3];
  imuCalibrationApply(&cal_, row.raw_g, row.raw_a, gl, al);
  for (int k = 0; k < 3; ++k) row.cal_g_dps[k] = gl[k] * dev_.gyroDpsPerLsb, row.cal_a_g[k] = al[k] * dev_.accelGPerLsb;
}

void FirmwareLoop::finish(SimStats& stats) const {
  stats.calibration_end_s = calibration_end_s_;
  for (int k = 0; k < 6; ++k) stats.offsets_lsb[k] = cal_.offset[k];
  if (!host_) return;
  const double cal_mean_rate = cal_rate_n_ ? cal_rate_sum_ / cal_rate_n_ : 0;
  const Lang L = s_.lang;
  if (cal_mean_rate > 0.1 * kDeg)
    stats.warnings.push_back(
        tr(L, "the board moved during the firmware's calibration (mean rate ",
           "la carte a bougé pendant l'étalonnage du firmware (vitesse moyenne de ") +
        number(L, cal_mean_rate / kDeg, 2) + tr(L, " deg/s before t = ", " °/s avant t = ") +
        number(L, stats.calibration_end_s, 2) +
        tr(L, " s): its offsets are wrong; hold the board still for firmware.calibration_samples / loop_hz seconds first",
           " s) : ses offsets sont faux ; tenir la carte immobile pendant firmware.calibration_samples / loop_hz "
           "secondes d'abord"));
  if (!cal_.done)
    stats.warnings.push_back(tr(L, "the firmware's calibration (", "l'étalonnage du firmware (") +
                             std::to_string(s_.calibration_samples) +
                             tr(L, " samples) did not finish: no estimates",
                                " échantillons) ne s'est pas terminé : aucune estimation"));
}

}  // namespace imubench
