// imubench: the command-line interface. Verbs: run, replay, score, simreal, bench, sweep, report-all, list.
// Exit codes: 0 done, 2 bad input (scenario, --set, output directory, usage), 1 a failure inside the run, 128 + signal
// when stopped by SIGINT/SIGTERM.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/outputs/batch.h"
#include "app/cli/bench.h"
#include "app/outputs/replay.h"
#include "app/util/run_dir.h"
#include "app/outputs/score.h"
#include "app/outputs/simreal.h"
#include "app/outputs/run.h"
#include "app/config/scenario.h"
#include "app/util/lang.h"
#include "sim/world.h"

namespace fs = std::filesystem;
using namespace imubench;

namespace {

int cmdRun(const std::string& file, const std::string& out, bool force, bool no_video, const std::vector<std::string>& sets_in,
           const std::string& seed, const std::string& duration, const std::string& estimators) {
  // --estimators selects (keeping the file's parameters), then --set tunes, then --seed and --duration.
  std::vector<std::string> sets = sets_in;
  if (!seed.empty()) sets.push_back("seed=" + seed);
  if (!duration.empty()) sets.push_back("duration_s=" + duration);
  const Scenario s = loadScenario(file, sets, estimators);
  RunOptions o;
  o.out = out;
  o.force = force;
  o.video = !no_video;
  const RunResult r = runScenario(s, o);
  // The summary in the run's language (outputs.lang, --lang); numbers with the decimal comma under fr.
  const Lang L = s.lang;
  auto num = [L](double v, int d) { return number(L, v, d); };
  for (const auto& w : r.stats.warnings) std::fprintf(stderr, "imubench: warning: %s\n", w.c_str());
  std::printf(tr(L, "%s: %s s simulated, %lld physics steps in %s s wall (%s steps/s)\n",
                 "%s : %s s simulées, %lld pas de physique en %s s de temps réel (%s pas/s)\n"),
              s.name.c_str(), num(s.duration_s, 3).c_str(), r.stats.steps, num(r.stats.wall_s, 2).c_str(),
              num(r.stats.wall_s > 0 ? r.stats.steps / r.stats.wall_s : 0.0, 0).c_str());
  std::printf(tr(L, "run directory: %s\n", "dossier de la simulation : %s\n"), r.dir.c_str());
  std::printf(tr(L, "  scenario.yaml  the scenario as resolved (seed %llu)\n",
                 "  scenario.yaml  le scénario tel qu'il a été résolu (graine %llu)\n"),
              static_cast<unsigned long long>(s.seed));
  std::printf(tr(L, "  truth.csv      %zu rows\n", "  truth.csv      %zu lignes\n"), r.truth_rows);
  std::printf(tr(L, "  imu.csv        %zu rows (%lld gyro, %lld accel samples read from the registers)\n",
                 "  imu.csv        %zu lignes (%lld échantillons du gyromètre, %lld de l'accéléromètre lus dans les "
                 "registres)\n"),
              r.imu_rows, r.stats.gyro_samples, r.stats.accel_samples);
  std::printf(tr(L, "  estimates.csv  %zu rows (%zu estimators; firmware loop %s Hz on %s, calibration done at %s s)\n",
                 "  estimates.csv  %zu lignes (%zu estimateurs ; boucle du firmware à %s Hz sur %s, étalonnage "
                 "terminé à %s s)\n"),
              r.estimate_rows, s.estimators.size(), num(s.loop_hz, 0).c_str(), loopClockName(s.clock),
              num(r.stats.calibration_end_s, 3).c_str());
  std::printf("  metrics.json, errors.csv%s%s\n", s.plots ? tr(L, ", plots (PNG)", ", graphiques (PNG)") : "",
              s.report ? ", report.md" : "");
  if (r.video_frames)
    std::printf(tr(L, "  video.mp4      %lld frames %dx%d at %d fps (rendered at %s fps)\n",
                   "  video.mp4      %lld images %dx%d à %d images/s (rendu à %s images/s)\n"),
                r.video_frames, s.video.width, s.video.height, s.video.fps, num(r.render_fps, 0).c_str());
  if (L == Lang::fr)
    std::printf("inclinaison : l'erreur de ROULIS et de TANGAGE ensemble (angle entre les verticales vraie et estimée) ; "
                "cap : l'erreur de LACET\n");
  std::printf("%-14s %10s %10s %12s\n", tr(L, "estimator", "estimateur"), tr(L, "tilt RMS", "incl. RMS"),
              tr(L, "tilt max", "incl. max"), tr(L, "heading RMS", "cap RMS"));
  for (const auto& e : r.metrics)
    if (!e.scored())
      std::printf(tr(L, "%-14s not scored: %s\n", "%-14s non évalué : %s\n"), e.name.c_str(), e.unscored.c_str());
    else
      std::printf("%-14s %9s° %9s° %11s°\n", e.name.c_str(), num(e.tilt_rms_deg, 3).c_str(),
                  num(e.tilt_max_deg, 3).c_str(), num(e.heading_rms_deg, 3).c_str());
  std::printf(tr(L, "chip configuration (decoded from the registers the firmware wrote):\n%s",
                 "configuration de la puce (décodée des registres écrits par le firmware) :\n%s"),
              r.stats.chip_config.c_str());
  return 0;
}

int cmdReplay(const std::string& input, double rate, const std::string& estimators, const std::vector<std::string>& sets_in,
              const std::string& out, bool force, const ReplayOptions& ro) {
  // The estimators' settings use the scenario schema: a minimal scenario carries them through the same validation.
  if (!std::isfinite(rate) || rate < 0.1 || rate > 100000)
    throw ScenarioError("--rate " + std::to_string(rate) + ": expected a sample rate from 0.1 to 100000 Hz");
  std::vector<std::string> sets;
  for (const auto& s : sets_in) {
    if (s.rfind("estimators", 0) != 0)
      throw ScenarioError("--set " + s + ": replay takes only estimators.* keys (e.g. estimators.madgwick.beta=0.05)");
    sets.push_back(s);
  }
  const Scenario sc = parseScenario("name: replay\ndescription: replay\nduration_s: 1\nsetup: table\nmotion: []\n",
                                    "replay", sets, estimators);
  std::string yaml = "input: " + input + "\nrate_hz: " + std::to_string(rate) + "\n";
  const std::string full = toYaml(sc);
  const auto at = full.find("estimators:");
  yaml += full.substr(at, full.find("\noutputs:") - at + 1);
  const ReplayResult r = runReplay(input, rate, sc.estimators, yaml, out, force, ro);
  std::printf("replay: %zu samples at %.3f Hz through %zu estimators\nrun directory: %s\n  estimates.csv\n  replay.yaml\n", r.rows,
              rate, sc.estimators.size(), r.dir.c_str());
  if (r.scored) {
    std::printf("  errors.csv, metrics.json: %lld rows scored against the truth (%lld without a truth, %lld outside the mask%s%s)\n",
                r.truth.scored_rows, r.truth.nan_rows, r.truth.masked_rows, r.truth.mask_column.empty() ? "" : " ",
                r.truth.mask_column.c_str());
    std::printf("%-14s %10s %10s\n", "estimator", "tilt RMS", "tilt max");
    for (const auto& e : r.scores) std::printf("%-14s %9.3f° %9.3f°\n", e.name.c_str(), e.tilt_rms_deg, e.tilt_max_deg);
  }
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
      std::printf("%-26s %-12s %7.1f s  %s\n", f.filename().string().c_str(), setupName(s.setup), s.duration_s,
                  s.description.c_str());
    } catch (const ScenarioError& e) {
      std::printf("%-26s INVALID: %s\n", f.filename().string().c_str(), e.what());
      ++bad;
    }
  }
  return bad ? 2 : 0;
}

}  // namespace

// Exit code and message when something stopped the command: our own stop flag decides, whatever the failure it caused
// (a child killed by the same Ctrl-C, a pipe read interrupted).
int failure(int code, const char* what) {
  if (stopRequested()) {
    std::fprintf(stderr, "imubench: stopped by signal %d; no run directory was written\n", stopSignal());
    return 128 + stopSignal();
  }
  std::fprintf(stderr, "imubench: %s%s\n", code == 1 ? "error: " : "", what);
  return code;
}

// Everything printed reached stdout (a full disk or /dev/full is an error, not a silent loss).
int flushed(int rc) {
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "imubench: stdout: write error: %s\n", std::strerror(errno));
    return rc ? rc : 1;
  }
  return rc;
}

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
  run->add_flag("--no-video", no_video, "Skip the video (no GL context is made)");
  std::string lang;
  run->add_option("--lang", lang, "en or fr: the report, HUD, plots and summary (same as --set outputs.lang=...; default "
                                  "the scenario's, else LC_ALL/LC_MESSAGES/LANG)");

  std::string replay_in, replay_out, replay_est;
  double replay_rate = 0;
  std::vector<std::string> replay_sets;
  bool replay_force = false;
  std::string replay_align = "none";
  ReplayOptions replay_opt;
  CLI::App* replay = app.add_subcommand("replay", "Run logged samples (CSV) through the firmware estimators");
  replay->add_option("--input", replay_in, "CSV with t_s, gyro_x_dps, gyro_y_dps, gyro_z_dps, acc_x_g, acc_y_g, acc_z_g")
      ->required();
  replay->add_option("--rate", replay_rate, "Sample rate of the log [Hz] (dt = 1 / rate)")->required()->check(CLI::Range(0.1, 100000.0));
  replay->add_option("--estimators", replay_est, "Comma-separated estimators (default: all)");
  replay->add_option("--set", replay_sets, "An estimator parameter: estimators.NAME.KEY=value");
  replay->add_option("--out", replay_out, "Output directory")->required();
  replay->add_flag("--force", replay_force, "Replace an existing non-empty output directory");
  replay->add_option("--mask", replay_opt.mask, "Truth rows scored where this 0/1 column is 1 (default: movement if present; none)");
  replay->add_option("--heading-align", replay_align, "Score heading/total too, after aligning it: none (default), first, mean");

  ScoreOptions sc;
  CLI::App* score = app.add_subcommand("score", "Score every replay CSV (.csv/.csv.gz with a truth) of a folder: one row per file");
  score->add_option("dir", sc.dir, "Folder of CSV or .csv.gz files with true_q_w..true_q_z")->required();
  score->add_option("--rate", sc.rate_hz, "Sample rate of the logs [Hz]")->required()->check(CLI::Range(0.1, 100000.0));
  score->add_option("--estimators", sc.estimators, "Comma-separated estimators (default: all)");
  score->add_option("--set", sc.sets, "An estimator parameter: estimators.NAME.KEY=value");
  score->add_option("--mask", sc.mask, "As replay's --mask");
  score->add_option("--heading-align", sc.heading_align, "As replay's --heading-align");
  score->add_option("--jobs", sc.jobs, "Files scored in parallel")->check(CLI::Range(1, 64));
  score->add_option("--out", sc.out, "Also write score.csv, score.md, score.yaml here");
  score->add_flag("--force", sc.force, "Replace an existing non-empty output directory");

  SimRealOptions sr;
  CLI::App* simreal = app.add_subcommand(
      "simreal", "Sim vs real: every recording of a folder replayed and its trajectory run through the bench, side by side");
  simreal->add_option("dir", sr.dir, "Folder of recordings (.csv/.csv.gz with t_s, gyro, acc, true_q_*, true_pos_*, movement)")
      ->required();
  simreal->add_option("--estimators", sr.estimators, "Comma-separated estimators (default: all)");
  simreal->add_option("--set", sr.sets, "estimators.NAME.KEY=value, or a key of the simulated runs (chip.errors.*, physics.*)");
  simreal->add_option("--kinds", sr.kinds, "CSV of file,kind (default: DIR/kinds.csv if present)");
  simreal->add_option("--cutoff", sr.cutoff_hz, "Smoothing of the recorded trajectory [Hz]")->check(CLI::Range(0.0, 1000.0));
  simreal->add_option("--jobs", sr.jobs, "Recordings in parallel")->check(CLI::Range(1, 64));
  simreal->add_option("--out", sr.out, "Also write simreal.csv and simreal.md here");
  simreal->add_flag("--force", sr.force, "Replace an existing non-empty output directory");
  bool no_synthetic = false;
  simreal->add_flag("--no-synthetic", no_synthetic, "Skip the synthetic hand_*.yaml scenarios' ranking");

  std::string bench_json;
  double bench_long = 3600;
  CLI::App* bench = app.add_subcommand("bench", "Performance: AVR cycles (simavr), host ns/update, pipeline, memory, render");
  bench->add_option("--json", bench_json, "Also write the figures as JSON");
  bench->add_option("--long-s", bench_long, "Duration of the flat-memory run (0: skip it)")->check(CLI::Range(0.0, 86400.0));
  std::string bench_only;  // issue 16
  bench->add_option("--only", bench_only, "Only this section: end_to_end")->check(CLI::IsMember({"end_to_end"}));
  CLI::Validator finite([](std::string& v) {
    double x = 0;
    return parseNumber(v, x) == NumberParse::Ok ? std::string() : "expected a finite number, got '" + v + "'";
  }, "NUMBER");
  bench->get_option("--long-s")->check(finite);
  replay->get_option("--rate")->check(finite);

  SweepOptions sw;
  CLI::App* sweep = app.add_subcommand("sweep", "Run a parameter grid over seeds in parallel; sweep.csv, sweep.png, best value");
  sweep->add_option("scenario", sw.scenario, "Scenario file")->required();
  sweep->add_option("--param", sw.param, "key.path=lo:hi:n (e.g. estimators.complementary.alpha=0.90:0.999:20)")->required();
  sweep->add_option("--seeds", sw.seeds, "Seeds per value (1..N)");
  sweep->add_option("--jobs", sw.jobs, "Parallel runs (default: all cores)");
  sweep->add_option("--metric", sw.metric, "tilt_rms_deg (default), tilt_max_deg, heading_rms_deg, total_rms_deg, final_tilt_deg");
  sweep->add_option("--out", sw.out, "Output directory (default runs/sweep-<name>-<UTC timestamp>)");
  sweep->add_flag("--force", sw.force, "Replace an existing non-empty output directory");
  sweep->add_option("--lang", sw.lang, "en or fr: every run's outputs.lang (default: the scenario's)");

  CatalogueOptions cat;
  cat.dir = imubenchHome() + "/scenarios";
  CLI::App* report_all = app.add_subcommand("report-all", "Run the whole catalogue: estimator x scenario tilt RMS table");
  report_all->add_option("--dir", cat.dir, "Scenario folder");
  report_all->add_option("--jobs", cat.jobs, "Parallel runs (default: all cores)");
  report_all->add_option("--out", cat.out, "Also write the Markdown table to this file");
  report_all->add_option("--runs", cat.runs, "Also keep every run's directory (no video) here, with index.html");  // issue 16
  report_all->add_flag("--force", cat.force, "Replace an existing non-empty --runs directory");  // issue 16
  report_all->add_option("--lang", cat.lang, "en or fr: every run's outputs.lang (default: the scenario's)");

  std::string resolve_file;
  std::vector<std::string> resolve_sets;
  std::string resolve_estimators;
  CLI::App* resolve = app.add_subcommand("resolve", "Check a scenario and print it resolved (every default filled in), as a run's scenario.yaml");
  resolve->add_option("scenario", resolve_file, "Scenario file")->required();
  resolve->add_option("--set", resolve_sets, "As run's --set");
  resolve->add_option("--estimators", resolve_estimators, "As run's --estimators");

  CLI::App* schema = app.add_subcommand("schema", "Print every scenario key (type, range, default, what it does) as a Markdown table");

  std::string list_dir = imubenchHome() + "/scenarios";
  CLI::App* list = app.add_subcommand("list", "List the scenarios with their descriptions");
  list->add_option("--dir", list_dir, "Scenario folder");

  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string verbs;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known |= sub->get_name() == argv[1];
      verbs += (verbs.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "imubench: unknown verb '%s' (expected one of: %s; see --help)\n", argv[1], verbs.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "imubench: %s (see --help)\n", e.what());
    return 2;
  }

  installStopSignals();
  try {
    if (*run) {
      if (!lang.empty()) sets.push_back("outputs.lang=" + lang);
      return flushed(cmdRun(file, out, force, no_video, sets, seed, duration, estimators));
    }
    if (*list) return flushed(cmdList(list_dir));
    if (*schema) {
      std::fputs(schemaMarkdown().c_str(), stdout);
      return flushed(0);
    }
    if (*resolve) {
      std::fputs(toYaml(loadScenario(resolve_file, resolve_sets, resolve_estimators)).c_str(), stdout);
      return flushed(0);
    }
    if (*bench) return flushed(runBench(bench_json, bench_long, std::filesystem::read_symlink("/proc/self/exe").string(), bench_only));
    if (*sweep) return flushed(runSweep(sw));
    if (*report_all) return flushed(runCatalogue(cat));
    if (*replay) {
      replay_opt.align = parseHeadingAlign(replay_align);
      return flushed(cmdReplay(replay_in, replay_rate, replay_est, replay_sets, replay_out, replay_force, replay_opt));
    }
    if (*score) return flushed(runScore(sc));
    if (*simreal) {
      sr.synthetic = !no_synthetic;
      return flushed(runSimReal(sr));
    }
  } catch (const ScenarioError& e) {
    return failure(2, e.what());
  } catch (const ModelError& e) {
    return failure(2, e.what());
  } catch (const ReplayError& e) {
    return failure(2, e.what());
  } catch (const OutputError& e) {
    return failure(2, e.what());
  } catch (const Interrupted&) {
    return failure(1, "interrupted");
  } catch (const std::exception& e) {
    return failure(1, e.what());
  }
  return 0;
}
