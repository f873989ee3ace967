// A student's sketch scored against the truth (docs/your-sketch.en.md): the printed labels that outputs.serial.angles
// maps to roll, pitch and yaw, each compared at its line's instant with the true angle in the mapping's convention:
//   course    R = Rz(yaw) Rx(roll) Ry(pitch), the bench's (truth.csv's roll_deg, pitch_deg, yaw_deg);
//   zyx       the aerospace sequence R = Rz(yaw) Ry(pitch) Rx(roll) (the Arduino Madgwick library's formulas);
//   madgwick  zyx with getYaw()'s +180 deg (0..360);
//   choice1/2/3  the course's accelerometer angles (§8.1-8.3) of the true gravity direction in the body frame: what a
//             perfect accelerometer at rest gives (yaw, if mapped, is the course's).
// An error is wrapped to (-180, 180]. The still figures keep the lines printed while the board was at rest.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/config/scenario.h"
#include "app/pipeline/serial_table.h"
#include "app/pipeline/simulate.h"

namespace imubench {

// serial.csv's table of every line the sketch printed.
SerialTable serialTable(const SimStats& st);

struct SketchAngleScore {
  std::string axis, label;  // roll | pitch | yaw; the printed label
  size_t samples = 0, still_samples = 0;
  // Lines not scored: printed before the chip's first sample (the registers' power-on zeros), or where the angle is
  // undefined in the convention (within 5 deg of its singularity: choice 1's TANGAGE at ROULIS +-90, the middle angle
  // of an Euler sequence at +-90 for the other two, ... as estimators/accel_tilt.h and own_angles.h define them).
  size_t early_samples = 0, undefined_samples = 0;
  double rms_deg = NAN, max_deg = NAN, still_rms_deg = NAN, still_max_deg = NAN, mean_deg = NAN;
  std::vector<double> t, printed, truth;  // every scored line: its instant, the printed value, the true one [deg]
  std::vector<double> truth_course;       // the true angle in the course convention (the course's tables)
  std::vector<bool> still;                // and whether the board was at rest then
  std::vector<bool> scored;               // and whether it is scored (not early, not undefined)
};

struct SketchScore {
  bool mapped = false;
  std::string convention;
  size_t lines = 0, value_lines = 0;
  std::vector<std::string> labels;  // serial.csv's columns after t_s
  std::vector<SketchAngleScore> angles;
};

// The true angle (deg) of `axis` (0 roll, 1 pitch, 2 yaw) in a convention of outputs.serial.angles.
double trueSketchAngle(const Eigen::Quaterniond& q_body_to_world, const std::string& convention, int axis);
// Whether that angle is undefined there (within 5 deg of the convention's singularity).
bool sketchAngleUndefined(const Eigen::Quaterniond& q_body_to_world, const std::string& convention, int axis);
// The run's warnings about the mapping: a mapped label never printed (with the labels that were), labels beyond
// serial.csv's columns.
std::vector<std::string> sketchWarnings(const SketchScore& sc, const SerialTable& table);

SketchScore scoreSketch(const Scenario& s, const SimStats& st, const SerialTable& table);
// metrics.json's "sketch" section.
nlohmann::ordered_json sketchJson(const Scenario& s, const SimStats& st, const SketchScore& sc);
// report.md's section: the sketch, what it printed, the mapped angles' errors.
std::string sketchReport(const Scenario& s, const SimStats& st, const SketchScore& sc);

}  // namespace imubench
