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

// What a report says of the chip after a run, as data only (sensors/ holds no text a person reads: app/pipeline/
// chip_reader.h words it in the report's language): the control registers as the firmware wrote them, their decoding,
// and this device's error-model draw.
struct ChipSummary {
  bool known = false;  // false: no chip was summarised (nothing to describe)
  // CTRL1_XL, CTRL2_G, CTRL3_C, CTRL4_C, CTRL6_C, CTRL7_G, CTRL8_XL, CTRL9_XL, CTRL10_C, ORIENT_CFG_G as written
  uint8_t ctrl[10] = {};
  ChipConfig config;
  TriadDraw gyro, accel;     // this device's draw (sensors/error_model.h)
  double temp_offset_c = 0;  // its temperature sensor's offset
};

// The registers and configuration part of a ChipSummary (the draw left at its defaults); known = true.
ChipSummary summariseConfig(const Lsm6ds3Registers& r, const ChipConfig& c);

}  // namespace imubench
