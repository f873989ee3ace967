// The run's PNG plots, drawn by gnuplot from the run's own CSV files: angles.png (roll, pitch, yaw: truth and every
// estimator, course convention), errors.png (tilt and heading error per estimator), raw.png (the six raw register
// streams with the int16 limits), allan.png (static scenarios: Allan deviation with the datasheet density lines).
#pragma once

#include <string>
#include <vector>

#include "app/scenario.h"

namespace imubench {

// Writes allan.csv (tau_s, gyro_{x,y,z}_dps, acc_{x,y,z}_g) from imu.csv's converted columns; false if too short.
bool writeAllanCsv(const std::string& imu_csv, double odr_hz, const std::string& out_csv);

// Runs gnuplot in `dir` (which holds truth.csv, estimates.csv, errors.csv, imu.csv and, if `allan`, allan.csv).
// Throws std::runtime_error if gnuplot fails.
// Without estimates (calibration never finished) angles.png shows the truth alone and errors.png is not drawn; without
// chip samples (power-down) raw.png is not drawn. Returns the PNG files written.
std::vector<std::string> drawPlots(const std::string& dir, const Scenario& s, bool allan, double gyro_fs_dps,
                                   double accel_fs_g, bool has_estimates, bool has_imu);

}  // namespace imubench
