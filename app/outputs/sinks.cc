#include "app/outputs/sinks.h"

#include <Eigen/Geometry>

#include "estimators/rig_pots.h"
#include "sim/attitude.h"

namespace imubench {

const std::vector<std::string>& truthColumns() {
  static const std::vector<std::string> cols = {
      "t_s",        "q_w",        "q_x",        "q_y",          "q_z",           "roll_deg",
      "pitch_deg",  "yaw_deg",    "gyro_x_dps", "gyro_y_dps",   "gyro_z_dps",    "acc_x_g",
      "acc_y_g",    "acc_z_g",    "pos_x_m",    "pos_y_m",      "pos_z_m",       "joint_yaw_deg",
      "joint_roll_deg", "joint_pitch_deg", "temp_c"};
  return cols;
}

void TruthCsv::add(const TruthSample& t) {
  if (step_++ % every_ != 0) return;
  const double r2d = 1.0 / kDeg, g = kStandardGravity;
  const Euler e = eulerFromQuat(t.q);
  csv_.field(t.t, 6);
  csv_.field(t.q.w(), 9);
  csv_.field(t.q.x(), 9);
  csv_.field(t.q.y(), 9);
  csv_.field(t.q.z(), 9);
  csv_.field(e.roll * r2d, 6);
  csv_.angle(e.pitch * r2d, 6);
  csv_.angle(e.yaw * r2d, 6);
  for (int k = 0; k < 3; ++k) csv_.field(t.omega_body[k] * r2d, 6);
  for (int k = 0; k < 3; ++k) csv_.field(t.f_body[k] / g, 7);
  for (int k = 0; k < 3; ++k) csv_.field(t.pos[k], 7);
  for (int k = 0; k < 3; ++k) {
    if (t.has_joint[k])
      csv_.field(t.joints[k] * r2d, 6);
    else
      csv_.empty();
  }
  csv_.field(t.temp_c, 4);
  csv_.endRow();
}

const std::vector<std::string>& imuColumns() {
  static const std::vector<std::string> cols = {
      "t_s",    "raw_gx_lsb", "raw_gy_lsb", "raw_gz_lsb", "raw_ax_lsb", "raw_ay_lsb", "raw_az_lsb", "raw_temp_lsb",
      "gx_dps", "gy_dps",     "gz_dps",     "ax_g",       "ay_g",       "az_g",       "temp_c",     "pot_roll_adc",
      "pot_pitch_adc", "new_g_bit", "new_xl_bit",
      // issue 15: after the firmware's offsets (empty until its calibration is done), and the rig sketch's pot angles
      "cal_gx_dps", "cal_gy_dps", "cal_gz_dps", "cal_ax_g", "cal_ay_g", "cal_az_g", "pot_roll_deg", "pot_pitch_deg"};
  return cols;
}

void ImuCsv::add(const ImuRow& r) {
  csv_.field(r.t, 9);
  for (int k = 0; k < 3; ++k) csv_.field(static_cast<long long>(r.raw_g[k]));
  for (int k = 0; k < 3; ++k) csv_.field(static_cast<long long>(r.raw_a[k]));
  csv_.field(static_cast<long long>(r.raw_temp));
  for (int k = 0; k < 3; ++k) csv_.field(static_cast<double>(r.g_dps[k]), 5);
  for (int k = 0; k < 3; ++k) csv_.field(static_cast<double>(r.a_g[k]), 6);
  csv_.field(static_cast<double>(r.temp_c), 4);
  if (r.has_pots) {
    csv_.field(static_cast<long long>(r.pot_roll));
    csv_.field(static_cast<long long>(r.pot_pitch));
  } else {
    csv_.empty();
    csv_.empty();
  }
  csv_.field(static_cast<long long>(r.new_g));
  csv_.field(static_cast<long long>(r.new_xl));
  for (int k = 0; k < 6; ++k) {
    if (r.calibrated)
      csv_.field(static_cast<double>(k < 3 ? r.cal_g_dps[k] : r.cal_a_g[k - 3]), k < 3 ? 5 : 6);
    else
      csv_.empty();
  }
  if (r.has_pots) {
    csv_.field(static_cast<double>(rigPotRollDeg(r.pot_roll)), 3);
    csv_.field(static_cast<double>(rigPotPitchDeg(r.pot_pitch)), 3);
  } else {
    csv_.empty();
    csv_.empty();
  }
  csv_.endRow();
}

std::vector<std::string> estimateColumns(const std::vector<EstimatorSpec>& estimators) {
  std::vector<std::string> cols = {"t_s"};
  for (const auto& e : estimators)
    for (const char* suffix : {"_q_w", "_q_x", "_q_y", "_q_z", "_roll_deg", "_pitch_deg", "_yaw_deg"})
      cols.push_back(e.name + suffix);
  // issue 15: each estimator's own angles after every estimator's quaternion columns (the quaternion's keep their place)
  for (const auto& e : estimators)
    for (const char* suffix : {"_own_roll_deg", "_own_pitch_deg", "_own_yaw_deg", "_own_singular_bit"})
      cols.push_back(e.name + suffix);
  return cols;
}

void writeEstimateRow(CsvWriter& csv, const EstimateRow& row) {
  csv.field(row.t, 6);
  for (const auto& qf : row.q) {
    const Eigen::Quaterniond q = canonical(toEigen(qf));
    const Euler e = eulerFromQuat(q);
    csv.field(q.w(), 7);
    csv.field(q.x(), 7);
    csv.field(q.y(), 7);
    csv.field(q.z(), 7);
    csv.field(e.roll / kDeg, 4);
    csv.angle(e.pitch / kDeg, 4);
    csv.angle(e.yaw / kDeg, 4);
  }
  for (size_t k = 0; k < row.q.size(); ++k) {
    if (k >= row.own.size()) {  // not known (pil, replay)
      for (int i = 0; i < 4; ++i) csv.empty();
      continue;
    }
    const ImuOwnAngles& o = row.own[k];
    csv.field(static_cast<double>(o.roll), 4);
    csv.field(static_cast<double>(o.pitch), 4);
    if (o.hasYaw)
      csv.field(static_cast<double>(o.yaw), 4);
    else
      csv.empty();
    csv.field(static_cast<long long>(o.singular));
  }
  csv.endRow();
}

std::vector<std::string> ErrorsCsv::columns(const std::vector<EstimatorSpec>& estimators) {
  std::vector<std::string> cols = {"t_s"};
  for (const auto& e : estimators) {
    cols.push_back(e.name + "_tilt_err_deg");
    cols.push_back(e.name + "_heading_err_deg");
  }
  return cols;
}

std::vector<std::string> ErrorsCsv::names(const std::vector<EstimatorSpec>& estimators) {
  std::vector<std::string> n;
  for (const auto& e : estimators) n.push_back(e.name);
  return n;
}

ErrorsCsv::ErrorsCsv(const std::string& path, const std::vector<EstimatorSpec>& estimators)
    : csv_(path, columns(estimators)), metrics_(names(estimators)) {}

void ErrorsCsv::add(const EstimateRow& r) {
  metrics_.add(r.t, r.q, r.truth.q, &row_errors_);
  csv_.field(r.t, 6);
  for (const AttitudeError& e : row_errors_) {
    csv_.field(e.tilt, 4);
    csv_.angle(e.heading, 4);
  }
  csv_.endRow();
}

}  // namespace imubench
