// report.html: the run's report a person opens, one self-contained page (no network: Debian's libjs-dygraphs is inlined
// from its installed file when the page is made; the video is video.mp4 beside it, the run directory being the unit).
// The run's summary and every section of report.md (chip configuration, error draw, calibration, metrics, the course's
// tables, warnings) rendered from its Markdown, interactive time plots of the series decimated in memory (decimate.h):
// angles, errors, the gyroscope's rate and the accelerometer's g as converted, the raw registers, the quaternion (zoom by
// dragging, pan with shift, double-click to reset, a checkbox per estimator, the values under the cursor); the video
// with the plots' time cursor following its playback and a click on a plot seeking it; the scenario as resolved. en/fr.
//
// Opened with the URL hash #selftest the page checks itself (tests/report_html_test.sh runs it in headless Chromium):
// no script error, every plot drawn (a canvas of its box's size with ink on it), hiding an estimator changes the plot,
// the video's duration is the run's; the verdict is written into the element #selftest ("SELFTEST PASS" / "FAIL ...").
#pragma once

#include <string>
#include <vector>

#include "app/config/scenario.h"
#include "app/outputs/decimate.h"
#include "app/outputs/markdown_html.h"  // markdownToHtml: the pages' Markdown
#include "app/outputs/metrics.h"
#include "app/outputs/report.h"
#include "app/outputs/sketch_score.h"
#include "app/pipeline/simulate.h"

namespace imubench {

// Where dygraphs is read from (IMUBENCH_DYGRAPHS_DIR overrides it, for the test of its absence).
std::string dygraphsDir();

struct ReportHtmlInputs {
  std::string report_md;      // the run's report.md: every section of it is rendered (the course's tables included)
  std::string scenario_yaml;  // scenario.yaml as written
  bool has_video = false;     // video.mp4 is beside the page
  // More sections (Markdown) after report.md's: the place for tables a run has that report.md does not show.
  std::vector<std::string> extra_sections_md;
  // PIL: what the sketch printed (the serial monitor pane, following the video) and the LCD; a student's sketch's
  // mapped angles, plotted as printed against the truth.
  const SimStats* pil = nullptr;
  const SketchScore* sketch = nullptr;
};

// The page; false with `error` set when dygraphs is not installed (the run then has no report.html and a warning).
bool reportHtml(const Scenario& s, const PlotSeries& series, const ReportHtmlInputs& in, std::string& html,
                std::string& error);

// index.html for a batch (report-all, sweep): a title, a paragraph, the summary table (Markdown) and a link per run.
std::string indexHtml(Lang lang, const std::string& title, const std::string& intro_md, const std::string& table_md,
                      const std::vector<std::pair<std::string, std::string>>& links);  // (text, href)

}  // namespace imubench
