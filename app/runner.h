// One run of a scenario: the MuJoCo world set up as the scenario says, the motion driver, truth every physics step,
// and the run directory of the output contract (README "Output of imubench run").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "sim/truth.h"

namespace imubench {

// The project's root (models/, scenarios/): $IMUBENCH_HOME, else the source tree the binary was built from.
std::string imubenchHome();
std::string modelPath(const Scenario& s);

struct SimStats {
  long long steps = 0;
  double wall_s = 0;
  std::vector<std::string> warnings;
};

// Runs the physics of `s` and hands every step's truth to `on_sample`. Throws SimError, Interrupted.
SimStats simulate(const Scenario& s, const std::function<void(const TruthSample&)>& on_sample);

struct RunOptions {
  std::string out;     // run directory; empty: runs/<name>-<UTC timestamp> under the current directory
  bool force = false;  // replace an existing non-empty directory
};

struct RunResult {
  std::string dir;
  SimStats stats;
  size_t truth_rows = 0;
};

// Writes scenario.yaml and truth.csv into a run directory that appears only when complete.
RunResult runScenario(const Scenario& s, const RunOptions& o);

// truth.csv's columns, in order (the output contract).
const std::vector<std::string>& truthColumns();

}  // namespace imubench
