// imubench: the command-line interface. Verbs: run, list. Exit codes: 0 done, 2 bad input (scenario, --set, output
// directory, usage), 1 a failure inside the run, 128 + signal when stopped by SIGINT/SIGTERM.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/run_dir.h"
#include "app/runner.h"
#include "app/scenario.h"

namespace fs = std::filesystem;
using namespace imubench;

namespace {

int cmdRun(const std::string& file, const std::string& out, bool force, const std::vector<std::string>& sets_in,
           const std::string& seed, const std::string& duration, const std::string& estimators) {
  std::vector<std::string> sets = sets_in;
  if (!estimators.empty()) sets.push_back("estimators=[" + estimators + "]");
  if (!seed.empty()) sets.push_back("seed=" + seed);
  if (!duration.empty()) sets.push_back("duration_s=" + duration);
  const Scenario s = loadScenario(file, sets);
  RunOptions o;
  o.out = out;
  o.force = force;
  const RunResult r = runScenario(s, o);
  for (const auto& w : r.stats.warnings) std::fprintf(stderr, "imubench: warning: %s\n", w.c_str());
  std::printf("%s: %.3f s simulated, %lld physics steps in %.2f s wall (%.0f steps/s)\n", s.name.c_str(), s.duration_s,
              r.stats.steps, r.stats.wall_s, r.stats.wall_s > 0 ? r.stats.steps / r.stats.wall_s : 0.0);
  std::printf("run directory: %s\n", r.dir.c_str());
  std::printf("  scenario.yaml  the scenario as resolved (seed %llu)\n", static_cast<unsigned long long>(s.seed));
  std::printf("  truth.csv      %zu rows\n", r.truth_rows);
  std::printf("  imu.csv        %zu rows (%lld gyro, %lld accel samples read from the registers)\n", r.imu_rows,
              r.stats.gyro_samples, r.stats.accel_samples);
  std::printf("  estimates.csv  %zu rows (%zu estimators; firmware loop %.0f Hz on %s, calibration done at %.3f s)\n",
              r.estimate_rows, s.estimators.size(), s.loop_hz, s.clock.c_str(), r.stats.calibration_end_s);
  std::printf("chip configuration (decoded from the registers the firmware wrote):\n%s", r.stats.chip_config.c_str());
  return 0;
}

int cmdList(const std::string& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  if (ec) {
    std::fprintf(stderr, "imubench: %s: cannot list scenarios: %s\n", dir.c_str(), ec.message().c_str());
    return 2;
  }
  std::sort(files.begin(), files.end());
  int bad = 0;
  for (const auto& f : files) {
    try {
      const Scenario s = loadScenario(f.string());
      std::printf("%-22s %-12s %7.1f s  %s\n", f.filename().string().c_str(), s.setup.c_str(), s.duration_s,
                  s.description.c_str());
    } catch (const ScenarioError& e) {
      std::printf("%-22s INVALID: %s\n", f.filename().string().c_str(), e.what());
      ++bad;
    }
  }
  return bad ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"imubench: a physics-simulated virtual LSM6DS3 testbench for the inertial-sensor course"};
  app.require_subcommand(1);

  std::string file, out, seed, duration, estimators;
  std::vector<std::string> sets;
  bool force = false, no_video = false;
  CLI::App* run = app.add_subcommand("run", "Run a scenario and write its run directory");
  run->add_option("scenario", file, "Scenario file (scenarios/*.yaml)")->required();
  run->add_option("--out", out, "Run directory (default runs/<name>-<UTC timestamp>)");
  run->add_option("--seed", seed, "Override the scenario's seed (same as --set seed=N)");
  run->add_option("--duration", duration, "Override duration_s (same as --set duration_s=S)");
  run->add_option("--set", sets, "Override a scenario key: key.path=value (list items by index: motion.1.for_s=3)");
  run->add_option("--estimators", estimators, "Comma-separated estimators to run (default: the scenario's)");
  run->add_flag("--force", force, "Replace an existing non-empty run directory");
  run->add_flag("--no-video", no_video, "Skip the video (the renderer is not built yet: no run writes one)");

  std::string list_dir = imubenchHome() + "/scenarios";
  CLI::App* list = app.add_subcommand("list", "List the scenarios with their descriptions");
  list->add_option("--dir", list_dir, "Scenario folder");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  installStopSignals();
  try {
    if (*run) return cmdRun(file, out, force, sets, seed, duration, estimators);
    if (*list) return cmdList(list_dir);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "imubench: %s\n", e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "imubench: %s\n", e.what());
    return 2;
  } catch (const Interrupted&) {
    std::fprintf(stderr, "imubench: stopped by signal %d; no run directory was written\n", stopSignal());
    return 128 + stopSignal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imubench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
