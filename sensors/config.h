// The chip's configuration, decoded from the control registers the firmware wrote (never from a side channel), with the
// datasheet's and AN4650's tables: output data rates, full scales and sensitivities, power modes, filter bandwidths,
// axis enables and the gyro's axis orientation.
#pragma once

#include <cstdint>
#include <string>

#include "sensors/error_model.h"
#include "sensors/registers.h"

namespace imubench {

struct ChipConfig {
  // Accelerometer
  double odr_xl_hz = 0;        // 0: power-down
  double fs_xl_g = 2;          // +-2, 4, 8, 16 g
  double sens_xl_g = 0.061e-3; // g/LSB
  bool xl_high_performance = true;
  double aa_xl_hz = 400;       // analogue anti-aliasing bandwidth
  bool lpf2_xl = false;
  double lpf2_xl_hz = 0;
  bool hp_xl = false;          // HP_SLOPE_XL_EN
  double hp_xl_hz = 0;
  bool xl_axis[3] = {true, true, true};
  // Gyroscope
  double odr_g_hz = 0;
  double fs_g_dps = 245;
  double sens_g_dps = 8.75e-3; // dps/LSB
  bool g_high_performance = true;
  bool g_sleep = false;
  double lpf_g_hz = 0;         // digital low-pass bandwidth (0: none below Nyquist)
  bool hp_g = false;
  double hp_g_hz = 0;
  bool g_axis[3] = {true, true, true};
  int orient_perm[3] = {0, 1, 2};  // output axis i shows sensor axis orient_perm[i]
  int orient_sign[3] = {1, 1, 1};
  // Interface
  bool bdu = false, ble = false, if_inc = true;
};

ChipConfig decodeConfig(const Lsm6ds3Registers& r);

// One line per setting, for reports: "CTRL1_XL 0x64: accel 416 Hz, +-16 g (0.488 mg/LSB), anti-alias 400 Hz", ...
std::string describeConfig(const Lsm6ds3Registers& r, const ChipConfig& c);

// This device's error-model draw, one line per term, for reports: "gyro turn-on bias (X, Y, Z): +0.123, ... dps;
// sensitivity error ... %", the same for the accelerometer, their bias drifts, the temperature sensor's offset.
std::string describeDraw(const TriadDraw& gyro, const TriadDraw& accel, double temp_offset_c);

}  // namespace imubench
