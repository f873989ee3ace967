// imubench campaign: a Monte Carlo over devices (the chip's seeded draws), scenarios and a parameter grid, each run
// keeping its metrics only — "what share of the boards we build meet 1° of tilt on this motion with this setting?".
//
// Every run is independent and byte-deterministic from (scenario, overrides, seed), so the campaign is a list of runs
// that any engine can take: run here on --jobs threads, or planned (--plan DIR: jobs.txt, one self-contained command
// per run, and slurm.sbatch, a job array that runs chunks of those lines) for GNU parallel or Slurm, each run writing
// DIR/runs/K/ (written whole or not at all, as every output directory), then merged with --collect. The merged outputs
// are byte-identical to a local run of the same campaign once every run has finished.
//
// SPEC (a YAML file, checked like a scenario: errors at file:line:col and key):
//   scenarios: [scenarios/shake.yaml, ...]       # relative to the spec's folder, else to IMUBENCH_HOME
//   set: { duration_s: 20 }                      # optional: overrides for every run (key.path: value)
//   param: { estimators.NAME.KEY: [0.05, 0.2, 1.0] }  # optional grid: lists or "lo:hi:n" (docs/campaign.md)
//   estimators: [NAME, ...]                      # optional (default: each scenario's)
//   devices: 50                                  # seeds 1..50: each a chip error draw (and its noise)
//   metric: tilt_rms_deg                         # optional (default tilt_rms_deg)
//   pass: "tilt_rms_deg < 1"                     # optional: the yield's criterion (< <= > >=, on `metric`)
// Run K (0-based) is scenario i, grid point j, device d with K = (i * grid + j) * devices + (d - 1).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace imubench {

struct CampaignSpec {
  std::string file;                    // the spec as given
  std::vector<std::string> scenarios;  // absolute paths
  std::vector<std::string> scenario_names;
  std::vector<std::string> sets;       // key.path=value, every run
  std::vector<std::pair<std::string, std::vector<double>>> params;  // the grid's axes, in the file's order
  std::vector<std::string> estimators;  // empty: each scenario's
  int devices = 0;
  std::string metric = "tilt_rms_deg";
  std::string pass_op;  // "", "<", "<=", ">", ">="
  double pass_value = 0;
  long long gridSize() const;  // product of the axes' lengths (1 without param)
  long long runs() const { return static_cast<long long>(scenarios.size()) * gridSize() * devices; }
};

// Reads and checks SPEC (every scenario loaded once with the spec's overrides and grid values, so a bad key is refused
// before any run; `check_scenarios` false skips that, for a planned run). Throws ScenarioError naming the file, line,
// column and key.
CampaignSpec loadCampaignSpec(const std::string& path, bool check_scenarios = true);

struct CampaignOptions {
  std::string spec;
  int jobs = 0;          // local runs in parallel (0: all cores); in --plan, Slurm's array throttle (%M, 0: 64)
  std::string out;       // local / --collect: the output folder
  bool force = false;
  std::string plan;      // --plan DIR: write the runs for an engine, run nothing
  int chunk = 0;         // --plan: runs per Slurm array task (0: enough that the array has at most 1000 tasks)
  std::string collect;   // --collect DIR: merge DIR/runs/*
  long long run = -1;    // --run K (with --out DIR/runs/K): one run of the spec, as jobs.txt's lines call it
  std::string lang;      // the pages' language (campaign.md, index.html, the plots)
};

// The verb: 0 when done; --collect with runs missing or failed writes what has finished and retry.txt, and returns 1.
int runCampaign(const CampaignOptions& o);

}  // namespace imubench
