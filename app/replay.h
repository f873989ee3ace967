// imubench replay: logged samples (a real board's serial log, or a run's truth.csv) through the same firmware estimators.
// Input: a CSV with a header naming at least t_s, gyro_x_dps, gyro_y_dps, gyro_z_dps, acc_x_g, acc_y_g, acc_z_g (extra
// columns are ignored); one estimator update per row with dt = 1 / rate. Bad input (a missing column, text, NaN or Inf
// in a used column, a short row, time not increasing) is one ReplayError naming the file, line and column.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "app/estimator_bank.h"
#include "app/replay_csv.h"

namespace imubench {

struct ReplayResult {
  std::string dir;
  size_t rows = 0;
};

// Runs `estimators` over the samples at `rate_hz` and writes estimates.csv (and replay.yaml: the input, the rate and the
// estimators as resolved) into `out` (refused if it exists and is not empty, unless force).
ReplayResult runReplay(const std::string& input, double rate_hz, const std::vector<EstimatorSpec>& estimators,
                       const std::string& resolved_yaml, const std::string& out, bool force);

}  // namespace imubench
