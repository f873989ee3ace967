// One run of a scenario into the run directory of the output contract (docs/outputs.md): simulate()'s
// samples written by the output sinks (CSV files, metrics, plots, report, video).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/outputs/course_tables.h"
#include "app/outputs/metrics.h"
#include "app/outputs/sinks.h"  // the CSV columns
#include "app/outputs/sketch_score.h"
#include "app/pipeline/simulate.h"
#include "app/util/run_dir.h"

namespace imubench {

struct RunOptions {
  std::string out;     // run directory; empty: runs/<name>-<UTC timestamp> under the current directory
  bool force = false;  // replace an existing non-empty directory
  bool video = true;   // false (--no-video): no video.mp4 and no GL context, whatever the scenario says
  bool answer_free_video = false;  // a student's worksheet video: the panel without angles, warnings or LCD
  // More files of the caller's in the directory before it is published (imubench live: what happened live), so the
  // directory still appears whole or not at all.
  std::function<void(const RunDir& dir)> before_commit;
};

struct RunResult {
  std::string dir;
  SimStats stats;
  size_t truth_rows = 0;
  size_t imu_rows = 0;
  size_t estimate_rows = 0;
  std::vector<EstimatorMetrics> metrics;
  long long video_frames = 0;
  double render_fps = 0;  // frames rendered (and encoded) per second of wall time
  double stepping_wall_s = 0;  // from the first physics step until every CSV was written and closed (the bench)
  SketchScore sketch;          // firmware.sketch: its printed angles against the truth
  std::vector<CourseTableData> tables;  // the course's tables of the run (tables.xlsx, report.md)
};

// Runs the scenario and writes every output of the contract (docs/outputs.md) into a run directory
// that appears only when complete.
RunResult runScenario(const Scenario& s, const RunOptions& o);

}  // namespace imubench
