// report.md: what a teacher reads after a run. The scenario, the chip configuration decoded from the registers the
// firmware wrote, this device's error draw, the calibration, the metrics table, the course's tables filled in
// (app/outputs/course_tables.h), the plots, the warnings; in English or French (outputs.lang).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "app/outputs/course_tables.h"
#include "app/outputs/metrics.h"
#include "app/pipeline/simulate.h"
#include "app/config/scenario.h"

namespace imubench {

struct ReportExtras {
  bool has_allan = false;
  std::vector<std::string> plots;  // the PNGs drawn
  bool has_video = false;
  // The course's tables (app/outputs/course_tables.h), in the run's language.
  std::vector<CourseTableData> tables;
};

std::string reportMarkdown(const Scenario& s, const SimStats& st, const std::vector<EstimatorMetrics>& m,
                           const ReportExtras& x);
// Unscored figures are null; `warnings` are the run's (the printed ones, IF_INC off first).
// `sketch`: a student's sketch's section (app/outputs/sketch_score.h), null when none ran.
std::string metricsJson(const Scenario& s, const std::vector<EstimatorMetrics>& m,
                        const std::vector<std::string>& warnings = {},
                        const nlohmann::ordered_json& sketch = nullptr);

}  // namespace imubench
