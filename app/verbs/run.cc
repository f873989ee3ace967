#include "app/verbs/run.h"

#include <chrono>
#include <sstream>
#include <cstdlib>
#include <ctime>
#include <fstream>

#include "app/outputs/course_tables.h"
#include "app/outputs/decimate.h"
#include "app/outputs/metrics.h"
#include "app/outputs/plots.h"
#include "app/outputs/report.h"
#include "app/outputs/report_html.h"
#include "app/outputs/sinks.h"
#include "app/outputs/sketch_score.h"
#include "app/outputs/video.h"
#include "app/pipeline/pil_run.h"
#include "app/pipeline/serial_table.h"
#include "app/pipeline/sketch_build.h"
#include "app/util/process.h"
#include "app/util/run_dir.h"
#include "sim/world.h"

namespace imubench {

namespace {

// What only the model can tell, checked before any work: the video's camera is one of the model's.
void checkAgainstModel(const Scenario& s, bool video) {
  if (!video || s.video.track || s.video.camera == "free") return;
  const World w = loadWorld(modelPath(s));
  if (mj_name2id(w.m.get(), mjOBJ_CAMERA, s.video.camera.c_str()) >= 0) return;
  std::string names;
  for (int i = 0; i < w.m->ncam; ++i) names += std::string(mj_id2name(w.m.get(), mjOBJ_CAMERA, i)) + ", ";
  throw ScenarioError(s.source +
                      msgText(": key 'outputs.video.camera': the model ", ": clé 'outputs.video.camera' : le modèle ") +
                      setupInfo(s.setup).model_file + msgText(" has no camera '", " n'a pas de caméra « ") +
                      s.video.camera + msgText("' (cameras: ", " » (caméras : ") + names +
                      msgText("free; or outputs.video.track)", "free ; ou outputs.video.track)"));
}

// The PNGs (and allan.csv when the whole run is at rest), from the series kept in memory: the warnings go into the
// stats, after metrics.json.
void drawRunPlots(const RunDir& dir, const Scenario& s, const PlotSeries& series, ReportExtras& extras, SimStats& stats) {
  extras.has_allan = writeAllanCsv(series, stats.odr_xl_hz, dir.file("allan.csv"));
  PlotResult pr = drawPlots(dir.file(""), s, series, stats, extras.has_allan);
  extras.plots = pr.files;
  stats.warnings.insert(stats.warnings.end(), pr.warnings.begin(), pr.warnings.end());
}

// Every sink of a run, each fed by the simulation's hooks: the CSVs, the course's tables, the plotted series, the video.
struct RunSinks {
  RunSinks(const Scenario& s, const RunDir& dir)
      : truth(dir.file("truth.csv"), s.truth_every),
        imu(dir.file("imu.csv")),
        estimates(dir.file("estimates.csv"), s.estimators),
        errors(dir.file("errors.csv"), s.estimators),
        table(s),
        series(s),
        keep(s.plots || s.report),
        video(s, dir.file("video.mp4")) {}

  SimHooks hooks(const Scenario& s, bool with_video) {
    SimHooks h;
    h.truth = [this](const TruthSample& t) {
      truth.add(t);
      table.addTruth(t);
      if (keep) series.addTruth(t);
    };
    h.imu = [this](const ImuRow& r) {
      video.onImu(r);
      table.addImu(r);
      imu.add(r);
      if (keep) series.addImu(r);
    };
    h.estimate = [this](const EstimateRow& r) {
      video.onEstimate(r);
      estimates.add(r);
      errors.add(r);
      table.addEstimate(r);
      if (keep) series.addEstimate(r, &errors.lastErrors());
    };
    h.lcd = [this](const std::string& text) { video.onLcd(text); };
    if (with_video) {
      h.frame_hz = s.video.fps;
      h.frame = [this](World& w, const TruthSample& t) { video.frame(w, t); };
    }
    return h;
  }

  // The video, then the CSVs; the video's frames and rate into `res`.
  void close(RunResult& res) {
    video.close();
    res.video_frames = video.frames();
    if (res.video_frames > 0) res.render_fps = video.fps();
    truth.close();
    imu.close();
    estimates.close();
    errors.close();
  }

  TruthCsv truth;
  ImuCsv imu;
  EstimatesCsv estimates;
  ErrorsCsv errors;
  CourseTables table;
  PlotSeries series;  // every plotted series, decimated in memory (the PNGs and report.html are drawn from it)
  const bool keep;
  VideoRecorder video;
};

// PIL: serial.txt (every byte), serial.csv (the values of every printed line, docs/your-sketch.en.md) and lcd.csv
// (the Grove LCD at each change).
void writeSerialFiles(const RunDir& dir, const SimStats& st) {
  writeFile(dir.file("serial.txt"), st.serial);
  const SerialTable table = serialTable(st);
  std::ostringstream csv;
  table.writeCsv(csv);
  writeFile(dir.file("serial.csv"), csv.str());
  LcdLog lcd;
  for (const auto& l : st.lcd_states) lcd.update(l.t, l.line0, l.line1, l.r, l.g, l.b);
  std::ostringstream lc;
  lcd.writeCsv(lc);
  writeFile(dir.file("lcd.csv"), lc.str());
}

// After the run: metrics.json, the PNGs, tables.xlsx, report.md and report.html.
void writeRunReports(const RunDir& dir, const Scenario& s, RunSinks& sinks, RunResult& res) {
  const bool sketch = !s.sketch.empty();
  if (sketch) {
    const SerialTable table = serialTable(res.stats);
    res.sketch = scoreSketch(s, res.stats, table);
    for (const auto& w : sketchWarnings(res.sketch, table)) res.stats.warnings.push_back(w);
  }
  const SketchScore& sc = res.sketch;
  writeFile(dir.file("metrics.json"), metricsJson(s, res.metrics, res.stats.warnings,
                                                  sketch ? sketchJson(s, res.stats, sc) : nlohmann::ordered_json()));
  ReportExtras extras;
  extras.has_video = res.video_frames > 0;
  if (s.plots) drawRunPlots(dir, s, sinks.series, extras, res.stats);
  if (sketch) sinks.table.addSketch(res.sketch);  // the student's printed angles in the course's tables
  extras.tables = sinks.table.tables(res.stats, res.metrics);
  writeTablesXlsx(dir.file("tables.xlsx"), extras.tables, s.lang);
  res.tables = extras.tables;
  if (!s.report) return;
  const std::string md = reportMarkdown(s, res.stats, res.metrics, extras) + pilReport(res.stats) +
                         (sketch ? sketchReport(s, res.stats, sc) : "");
  writeFile(dir.file("report.md"), md);
  // report.html: the same sections (the course's tables among them: markdownToHtml renders every table of
  // report.md), the interactive plots, the video; hin.extra_sections_md takes any section report.md does not hold.
  ReportHtmlInputs hin{md, toYaml(s), extras.has_video, {}, res.stats.pil ? &res.stats : nullptr,
                       sketch ? &res.sketch : nullptr};
  std::string html, error;
  if (reportHtml(s, sinks.series, hin, html, error))
    writeFile(dir.file("report.html"), html);
  else
    res.stats.warnings.push_back(error);
}

}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& o) {
  const Scenario s = pilScenario(scenario);  // pil: the estimators are the sketch's
  checkAgainstModel(s, s.video.enabled && o.video);
  // A build error: exit 2 before anything is written. The run's own build then finds it in the cache.
  const SketchBuild built = s.sketch.empty() ? SketchBuild{} : buildSketch(s.sketch, s.libraries);
  RunDir dir(o.out.empty() ? defaultOutPath(s.name) : o.out, o.force, o.out.empty());
  writeFile(dir.file("scenario.yaml"), toYaml(s));
  RunSinks sinks(s, dir);
  sinks.video.answerFree(o.answer_free_video);
  // Without ffmpeg the run is made without its video (a warning), not thrown away at its first frame.
  const bool ffmpeg = !(s.video.enabled && o.video) || inPath("ffmpeg");
  RunResult res;
  res.stats = simulate(s, sinks.hooks(s, s.video.enabled && o.video && ffmpeg));
  if (!ffmpeg)
    res.stats.warnings.push_back(tr(s.lang, "no video: ffmpeg not found in PATH (install ffmpeg, or --no-video)",
                                    "pas de vidéo : ffmpeg est introuvable dans le PATH (installer ffmpeg, ou --no-video)"));
  if (!s.sketch.empty()) {  // the build as this run met it (cold or cached), not the simulation's second look
    res.stats.sketch_cached = built.cached;
    res.stats.sketch_build_s = built.seconds;
  }
  if (res.stats.pil) writeSerialFiles(dir, res.stats);
  sinks.close(res);
  res.stepping_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - res.stats.loop_start).count();
  res.metrics = sinks.errors.metrics();
  if (!res.stats.unscored.empty()) markUnscored(res.metrics, res.stats.unscored, res.stats.unscored_fr);
  writeRunReports(dir, s, sinks, res);
  res.truth_rows = sinks.truth.rows();
  res.imu_rows = sinks.imu.rows();
  res.estimate_rows = sinks.estimates.rows();
  if (o.before_commit) o.before_commit(dir);
  dir.commit();
  res.dir = dir.finalPath();
  return res;
}

}  // namespace imubench
