#include "app/verbs/batch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/outputs/csv.h"
#include "app/outputs/metrics.h"
#include "app/outputs/sketch_score.h"
#include "app/outputs/plots.h"
#include "app/outputs/report_html.h"
#include "app/util/lang.h"
#include "app/util/parallel.h"
#include "app/util/progress.h"
#include "app/util/run_dir.h"
#include "app/verbs/run.h"
#include "app/config/scenario.h"

namespace imubench {

std::vector<EstimatorMetrics> metricsOf(const Scenario& s) {
  std::vector<std::string> names;
  for (const auto& e : s.estimators) names.push_back(e.name);
  MetricsAccumulator acc(names);
  SimHooks h;
  h.estimate = [&](const EstimateRow& r) { acc.add(r.t, r.q, r.truth.q); };
  const SimStats st = simulate(s, h);
  if (!s.sketch.empty()) return {sketchMetrics(s, st)};
  std::vector<EstimatorMetrics> m = acc.result();
  if (!st.unscored.empty()) markUnscored(m, st.unscored, st.unscored_fr);  // NaN: never the best value
  return m;
}

EstimatorMetrics sketchMetrics(const Scenario& s, const SimStats& st) {
  EstimatorMetrics m;
  m.name = "sketch";
  m.tilt_rms_deg = m.tilt_max_deg = m.total_rms_deg = m.heading_rms_deg = m.final_tilt_deg = NAN;
  m.roll_rms_deg = m.pitch_rms_deg = m.yaw_rms_deg = NAN;  // an angle it does not map (or never printed): no score
  const SketchScore sc = scoreSketch(s, st, serialTable(st));
  for (const auto& a : sc.angles) {
    (a.axis == "roll" ? m.roll_rms_deg : a.axis == "pitch" ? m.pitch_rms_deg : m.yaw_rms_deg) = a.rms_deg;
    m.samples = std::max(m.samples, static_cast<long long>(a.samples));
  }
  return m;
}

namespace {

double metricValue(const EstimatorMetrics& m, const std::string& key) {
  if (isMetricName(key)) return metricByName(m, key);
  throw ScenarioError(
      "--metric " + key +
      msgText(": expected tilt_rms_deg, tilt_max_deg, heading_rms_deg, total_rms_deg, "
              "final_tilt_deg, or roll_rms_deg, pitch_rms_deg, yaw_rms_deg (a sketch's printed angles)",
              ": métrique inconnue (au choix : tilt_rms_deg, tilt_max_deg, heading_rms_deg, total_rms_deg, "
              "final_tilt_deg, ou roll_rms_deg, pitch_rms_deg, yaw_rms_deg pour les angles qu'affiche un programme)"));
}

}  // namespace

namespace {

// --param key.path=lo:hi:n and --seeds, checked: the grid of values, the metric's estimator and the runs' selection.
struct SweepGrid {
  std::string key;
  long long n = 0;
  std::vector<double> values;
  std::string estimator;  // whose metric (may be empty until the scenario is read: every estimator's first)
  std::string select;     // the only estimator run ("" = all)
};

SweepGrid parseSweepGrid(const SweepOptions& o) {
  const auto eq = o.param.find('=');
  std::vector<std::string> range;
  if (eq != std::string::npos) {
    std::stringstream ss(o.param.substr(eq + 1));
    for (std::string part; std::getline(ss, part, ':');) range.push_back(part);
  }
  if (eq == std::string::npos || range.size() != 3)
    throw ScenarioError("--param " + o.param +
                        msgText(": expected key.path=lo:hi:n (e.g. estimators.complementary.alpha=0.9:0.999:20)",
                                ": forme attendue : clé.chemin=min:max:n (par ex. "
                                "estimators.complementary.alpha=0.9:0.999:20)"));
  SweepGrid g;
  g.key = o.param.substr(0, eq);
  double lo = 0, hi = 0;
  long long& n = g.n;
  if (parseNumber(range[0], lo) != NumberParse::Ok || parseNumber(range[1], hi) != NumberParse::Ok ||
      parseInteger(range[2], n) != NumberParse::Ok)
    throw ScenarioError("--param " + o.param +
                        msgText(": lo and hi must be numbers and n an integer (e.g. 0.9:0.999:20)",
                                ": min et max doivent être des nombres et n un entier (par ex. 0.9:0.999:20)"));
  if (n < 1 || n > 10000 || !(hi >= lo))
    throw ScenarioError("--param " + o.param +
                        msgText(": need lo <= hi and 1 <= n <= 10000", ": il faut min <= max et 1 <= n <= 10000"));
  if (o.seeds < 1 || o.seeds > 10000) throw ScenarioError("--seeds: 1..10000");
  if (n * o.seeds > 1000000)
    throw ScenarioError(
        "--param " + o.param + " --seeds " + std::to_string(o.seeds) + ": " + std::to_string(n * o.seeds) +
        msgText(" runs; a sweep is at most 1,000,000 runs", " calculs ; un balayage fait au plus 1 000 000 calculs"));
  if (g.key == "seed")
    throw ScenarioError(
        "--param " + o.param +
        msgText(": the seeds are --seeds N (every value runs on seeds 1..N); a --param sweeps another key",
                ": les graines se donnent par --seeds N (chaque valeur tourne sur les graines 1..N) ; un "
                "--param balaie une autre clé"));
  if (g.key == "outputs.video" || g.key.rfind("outputs.video.", 0) == 0)
    throw ScenarioError("--param " + o.param +
                        msgText(": a sweep's runs make no video", ": les calculs d'un balayage ne font pas de vidéo"));
  // The metric belongs to the estimator the parameter tunes (estimators.NAME.KEY), else to every estimator's first.
  if (g.key.rfind("estimators.", 0) == 0) g.estimator = g.key.substr(11, g.key.find('.', 11) - 11);
  // Only the tuned estimator runs (with the file's parameters), when the parameter is a known estimator's.
  g.select = findEstimator(g.estimator) ? g.estimator : "";
  metricValue(EstimatorMetrics{}, o.metric);  // a bad --metric is refused before any work
  g.values.resize(static_cast<size_t>(n));
  for (long long i = 0; i < n; ++i) g.values[i] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
  return g;
}

// The mean, min and max of value i's runs over the seeds.
struct SeedStats {
  double mean, min, max, p50, p95, p99;  // a value with an unscored run (NaN) has NaN figures: it is never best
};

SeedStats seedStats(const std::vector<double>& result, long long i, int seeds) {
  double sum = 0, mn = INFINITY, mx = -INFINITY;
  std::vector<double> sorted;
  for (int s = 0; s < seeds; ++s) {
    const double r = result[i * seeds + s];
    sum += r;
    mn = std::min(mn, r);
    mx = std::max(mx, r);
    sorted.push_back(r);
  }
  std::sort(sorted.begin(), sorted.end());
  const bool scored = std::isfinite(sum);
  return {sum / seeds, mn, mx, scored ? quantileSorted(sorted, 0.50) : NAN, scored ? quantileSorted(sorted, 0.95) : NAN,
          scored ? quantileSorted(sorted, 0.99) : NAN};
}

// sweep.csv (every run) and sweep_stats.csv (per value); returns the best value (lowest finite mean) and its mean.
std::pair<double, double> writeSweepCsvs(RunDir& dir, const SweepGrid& g, const SweepOptions& o,
                                         const std::vector<double>& result) {
  CsvWriter csv(dir.file("sweep.csv"), {g.key, "seed", g.estimator + "_" + o.metric});
  // The percentiles over the seeds as a campaign's (type 7); min and max stay where sweep.png reads them.
  CsvWriter stats(dir.file("sweep_stats.csv"), {g.key, "mean_" + o.metric, "min_" + o.metric, "max_" + o.metric,
                                                "p50_" + o.metric, "p95_" + o.metric, "p99_" + o.metric});
  double best = 0, best_mean = INFINITY;
  for (long long i = 0; i < g.n; ++i) {
    for (int s = 0; s < o.seeds; ++s) {
      csv.field(g.values[i], 8);
      csv.field(static_cast<long long>(s + 1));
      csv.field(result[i * o.seeds + s], 6);
      csv.endRow();
    }
    const SeedStats st = seedStats(result, i, o.seeds);
    stats.field(g.values[i], 8);
    stats.field(st.mean, 6);
    stats.field(st.min, 6);
    stats.field(st.max, 6);
    stats.field(st.p50, 6);
    stats.field(st.p95, 6);
    stats.field(st.p99, 6);
    stats.endRow();
    if (std::isfinite(st.mean) && st.mean < best_mean) {  // a value with a run of no estimate (NaN) is never best
      best_mean = st.mean;
      best = g.values[i];
    }
  }
  csv.close();
  stats.close();
  return {best, best_mean};
}

// Where the best value sits in the grid: "" inside it; at an end of the grid it is no optimum (the metric may go on
// falling beyond it), and the summary says so.
std::string gridEdgeNote(const SweepGrid& g, double best, Lang lang) {
  if (g.values.size() < 2) return "";
  const auto [lo, hi] = std::minmax_element(g.values.begin(), g.values.end());
  if (best == *lo)
    return tr(lang, "at the grid's lower bound, so not an optimum: extend the grid below it",
              "à la borne inférieure de la grille, donc pas un optimum : étendez la grille en dessous");
  if (best == *hi)
    return tr(lang, "at the grid's upper bound, so not an optimum: extend the grid above it",
              "à la borne supérieure de la grille, donc pas un optimum : étendez la grille au-dessus");
  return "";
}

// A metric of metrics.json as a person reads it, with its unit ("tilt RMS [°]"); the key itself if it has no name here.
std::string metricLabel(const std::string& metric, Lang l) {
  static const struct {
    const char *key, *en, *fr;
  } kNames[] = {{"tilt_rms_deg", "tilt RMS [°]", "inclinaison RMS [°]"},
                {"tilt_max_deg", "tilt max [°]", "inclinaison max [°]"},
                {"total_rms_deg", "total error RMS [°]", "erreur totale RMS [°]"},
                {"heading_rms_deg", "heading RMS [°]", "cap RMS [°]"},
                {"roll_rms_deg", "ROULIS RMS [°]", "ROULIS RMS [°]"},
                {"pitch_rms_deg", "TANGAGE RMS [°]", "TANGAGE RMS [°]"},
                {"yaw_rms_deg", "LACET RMS [°]", "LACET RMS [°]"},
                {"final_tilt_deg", "final tilt [°]", "inclinaison finale [°]"},
                {"converge_s", "converged after [s]", "convergence après [s]"}};
  for (const auto& n : kNames)
    if (metric == n.key) return tr(l, n.en, n.fr);
  return metric;
}

// sweep.png from sweep_stats.csv; false (and error) when gnuplot could not draw it.
bool plotSweep(RunDir& dir, const SweepGrid& g, const SweepOptions& o, const std::string& name, Lang lang,
               std::string& error) {
  std::ostringstream p;
  p << "set encoding utf8\nset datafile separator ','\nset terminal pngcairo size 1000,600 font 'DejaVu Sans,10' noenhanced\n"
    << (lang == Lang::fr ? "set decimalsign ','\n" : "") << "set output 'sweep.png'\nset grid\nset offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06\nset yrange [0<*:*]\nset xlabel "
    << gnuplotQuoted(g.key) << "\nset ylabel "
    << gnuplotQuoted(metricLabel(o.metric, lang) + tr(lang, " of ", " de ") + g.estimator) << "\nset title "
    << gnuplotQuoted(name + tr(lang, ": ", " : ") + std::to_string(o.seeds) +
                     tr(lang, " seed(s) per value, mean and min..max", " graine(s) par valeur, moyenne et extrêmes"))
    << "\nplot 'sweep_stats.csv' using 1:2:3:4 with yerrorlines lw 2 title "
    << gnuplotQuoted(tr(lang, "mean (min..max)", "moyenne (min à max)")) << "\n";
  const bool drawn = runGnuplot(dir.file(""), p.str(), error);
  if (!drawn) std::remove(dir.file("sweep.png").c_str());
  return drawn;
}

// index.html: the summary table (mean, min, max per value) and the files; a sweep's runs keep no directory.
void writeSweepIndex(RunDir& dir, const SweepGrid& g, const SweepOptions& o, const std::vector<double>& result, Lang lang,
                     const std::string& name, double best, bool drawn) {
  std::ostringstream t;
  const std::string metric = metricLabel(o.metric, lang);
  t << "| `" << g.key << "` | " << tr(lang, "mean ", "moyenne, ") << metric << " | min | max | |\n|---|---|---|---|---|\n";
  for (long long i = 0; i < g.n; ++i) {
    const SeedStats st = seedStats(result, i, o.seeds);
    t << "| " << significant(lang, g.values[i], 8) << " | " << number(lang, st.mean, 4) << " | " << number(lang, st.min, 4)
      << " | " << number(lang, st.max, 4) << " | " << (g.values[i] == best ? tr(lang, "**best**", "**meilleure**") : "")
      << " |\n";
  }
  const std::string edge = gridEdgeNote(g, best, lang);
  std::ostringstream intro;
  intro << tr(lang, "Scenario `", "Scénario `") << name << tr(lang, "`, parameter `", "`, paramètre `") << g.key
        << tr(lang, "`: ", "` : ") << g.n << tr(lang, " values × ", " valeurs × ") << o.seeds
        << tr(lang, " seed(s), ", " graine(s), ") << metric << tr(lang, " of `", " de `") << g.estimator << "`. "
        << tr(lang, "Best: `", "Meilleure valeur : `") << g.key << "` = " << significant(lang, best, 6)
        << (edge.empty() ? "" : ", ") << edge << ".";
  std::vector<std::pair<std::string, std::string>> links = {{"sweep.csv", "sweep.csv"}, {"sweep_stats.csv", "sweep_stats.csv"}};
  if (drawn) links.emplace_back("sweep.png", "sweep.png");
  writeFile(dir.file("index.html"),
            indexHtml(lang, tr(lang, "imubench sweep: ", "imubench, balayage : ") + name, intro.str() + "\n\n" +
                      tr(lang, "The runs of a sweep keep only their metrics (no run directory).",
                         "Les simulations d'un balayage ne gardent que leurs métriques (pas de dossier de simulation)."),
                      t.str(), links));
}

}  // namespace

int runSweep(const SweepOptions& o) {
  SweepGrid g = parseSweepGrid(o);
  // The grid is streamed: the file is read once, every value is validated up front (a bad value is an error before any
  // work, and a stop request is honoured meanwhile), and each run's scenario is made when a thread takes it.
  const std::string text = readScenarioFile(o.scenario);
  auto scenarioAt = [&](size_t v, int seed) {
    char sv[64];
    std::snprintf(sv, sizeof(sv), "%.10g", g.values[v]);
    std::vector<std::string> sets = o.sets;
    for (const std::string& x : {g.key + "=" + sv, "seed=" + std::to_string(seed), std::string("outputs.video=false")})
      sets.push_back(x);
    if (!o.lang.empty()) sets.push_back("outputs.lang=" + o.lang);  // --lang (issue 15)
    if (!o.sketch.empty()) sets.push_back(sketchSet(o.sketch));
    return parseScenario(text, o.scenario, sets, g.select);
  };
  std::string name;
  for (size_t v = 0; v < g.values.size(); ++v) {
    if (stopRequested()) throw Interrupted("interrupted");
    const Scenario s = scenarioAt(v, 1);
    if (v == 0) {
      name = s.name;
      if (!s.sketch.empty()) {  // a student's sketch: its printed angles are what is scored
        g.estimator = "sketch";
        const std::string axis = o.metric.substr(0, o.metric.find('_'));
        const std::string label = axis == "roll" ? s.serial_angles.roll : axis == "pitch" ? s.serial_angles.pitch
                                : axis == "yaw"  ? s.serial_angles.yaw : "";
        if (label.empty())
          throw ScenarioError(
              "--metric " + o.metric +
              msgText(": a sketch's sweep scores one of its printed angles: --metric roll_rms_deg, "
                      "pitch_rms_deg or yaw_rms_deg, mapped by outputs.serial.angles",
                      ": le balayage d'un sketch note un des angles qu'il imprime : --metric roll_rms_deg, "
                      "pitch_rms_deg ou yaw_rms_deg, associés par outputs.serial.angles"));
      }
      if (g.estimator.empty()) {
        if (s.estimators.empty())
          throw ScenarioError(o.scenario + msgText(": no estimator to sweep", ": aucun estimateur à balayer"));
        g.estimator = s.estimators.front().name;
      }
      if ((o.metric == "heading_rms_deg" || o.metric == "total_rms_deg") && !estimatorHasHeading(g.estimator))
        throw ScenarioError(
            "--metric " + o.metric + ": " + g.estimator +
            msgText(" has no heading (gravity alone says nothing about yaw); sweep tilt_rms_deg or another "
                    "estimator",
                    " n'a pas de cap (la gravité seule ne dit rien du lacet) ; balayez tilt_rms_deg ou un "
                    "autre estimateur"));
    }
  }
  RunDir dir(o.out.empty() ? defaultOutPath("sweep-" + name) : o.out, o.force, o.out.empty());
  const size_t total = g.values.size() * static_cast<size_t>(o.seeds);
  std::vector<double> result(total);
  std::atomic<size_t> done{0};
  const ProgressLine line(stderr);
  parallelFor(total, o.jobs, [&](size_t i) {
    if (stopRequested()) throw Interrupted("interrupted");
    const Scenario s = scenarioAt(i / static_cast<size_t>(o.seeds), static_cast<int>(i % static_cast<size_t>(o.seeds)) + 1);
    for (const auto& m : metricsOf(s))
      if (m.name == g.estimator) result[i] = metricValue(m, o.metric);
    const size_t d = ++done;
    line.show("sweep: %zu/%zu runs", d, total);
    if (stopRequested()) throw Interrupted("interrupted");
  });
  line.done();
  const auto [best, best_mean] = writeSweepCsvs(dir, g, o, result);
  if (!std::isfinite(best_mean))  // every value has a run without a score: none is best (and nothing to plot)
    throw ScenarioError(
        "--param " + o.param + msgText(": no value gave ", ": aucune valeur n'a donné à ") + g.estimator +
        msgText(" a score on every seed (no estimate after calibration, or a bus that returned garbage): no "
                "best value",
                " un score sur chaque graine (pas d'estimation après la calibration, ou un bus qui a "
                "renvoyé des données aberrantes) : pas de meilleure valeur"));
  std::string error;
  const Lang lang = scenarioAt(0, 1).lang;
  const bool drawn = plotSweep(dir, g, o, name, lang, error);
  writeSweepIndex(dir, g, o, result, lang, name, best, drawn);
  dir.commit();
  if (!drawn)
    std::fprintf(stderr, tr(lang, "imubench: warning: sweep.png not drawn: %s\n", "imubench : avertissement : sweep.png non tracé : %s\n"),
                 error.c_str());
  const std::string edge = gridEdgeNote(g, best, lang);
  const std::string files = drawn ? ", sweep.png, index.html" : ", index.html";
  if (lang == Lang::fr)
    std::printf("meilleure valeur : %s = %s%s%s%s ; %s moyenne de %s = %s sur %d graine(s)\ndossier du balayage : %s "
                "(sweep.csv, sweep_stats.csv%s)\n",
                g.key.c_str(), significant(lang, best, 6).c_str(), edge.empty() ? "" : " (", edge.c_str(),
                edge.empty() ? "" : ")", metricLabel(o.metric, lang).c_str(), g.estimator.c_str(),
                number(lang, best_mean, 4).c_str(), o.seeds, dir.finalPath().c_str(), files.c_str());
  else
    std::printf("best %s = %s%s%s: mean %s %s = %s over %d seed(s)\nsweep directory: %s (sweep.csv, sweep_stats.csv%s)\n",
                g.key.c_str(), significant(lang, best, 6).c_str(), edge.empty() ? "" : ", ", edge.c_str(),
                g.estimator.c_str(), o.metric.c_str(), number(lang, best_mean, 4).c_str(), o.seeds,
                dir.finalPath().c_str(), files.c_str());
  return 0;
}

int runCatalogue(const CatalogueOptions& o) {
  if (!o.out.empty()) checkOutputFile(o.out, "--out");  // before the runs, not after
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(o.dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") files.push_back(it->path());
  if (ec)
    throw ScenarioError("--dir " + o.dir +
                        msgText(": cannot list scenarios: ", ": impossible de lister les scénarios : ") + ec.message());
  if (files.empty())
    throw ScenarioError("--dir " + o.dir +
                        msgText(": no scenario files (*.yaml)", ": aucun fichier de scénario (*.yaml)"));
  std::sort(files.begin(), files.end());
  std::vector<Scenario> scenarios;
  std::vector<std::string> sets{"outputs.video=false"};
  if (!o.lang.empty()) sets.push_back("outputs.lang=" + o.lang);  // --lang (issue 15)
  if (!o.sketch.empty()) sets.push_back(sketchSet(o.sketch));
  for (const auto& f : files) scenarios.push_back(loadScenario(f.string(), sets));
  std::vector<std::vector<EstimatorMetrics>> res(scenarios.size());
  std::atomic<size_t> done{0};
  // --runs: every run's own directory (its CSVs, PNGs, report.md, report.html) inside one directory made whole.
  std::unique_ptr<RunDir> runs;
  if (!o.runs.empty()) runs = std::make_unique<RunDir>(o.runs, o.force);
  std::vector<std::string> run_names(scenarios.size());
  for (size_t i = 0; i < scenarios.size(); ++i) run_names[i] = files[i].stem().string();
  const ProgressLine line(stderr);
  parallelFor(scenarios.size(), o.jobs, [&](size_t i) {
    if (stopRequested()) throw Interrupted("interrupted");
    if (runs) {
      RunOptions ro;
      ro.out = runs->file(run_names[i]);
      ro.video = false;
      const RunResult r = runScenario(scenarios[i], ro);
      res[i] = scenarios[i].sketch.empty() ? r.metrics : std::vector<EstimatorMetrics>{sketchMetrics(scenarios[i], r.stats)};
    } else {
      res[i] = metricsOf(scenarios[i]);
    }
    const size_t d = ++done;
    line.show("report-all: %zu/%zu scenarios", d, scenarios.size());
  });
  line.done();
  std::vector<std::string> names;
  for (const auto& e : estimatorCatalogue()) names.push_back(e.name);
  std::ostringstream md;
  const Lang lang = scenarios.empty() ? Lang::en : scenarios.front().lang;
  md << tr(lang, "Tilt RMS [°] after calibration, seed of each scenario file (`./imubench report-all`).\n\n| scenario |",
           "Inclinaison RMS [°] après l'étalonnage, avec la graine de chaque fichier de scénario (`./imubench report-all`)."
           "\n\n| scénario |");
  for (const auto& n : names) md << " `" << n << "` |";
  md << "\n|---|";
  for (size_t k = 0; k < names.size(); ++k) md << "---|";
  md << "\n";
  for (size_t i = 0; i < scenarios.size(); ++i) {
    md << "| `" << scenarios[i].name << "` |";
    for (const auto& n : names) {
      bool found = false;
      for (const auto& m : res[i])
        if (m.name == n) {
          md << " " << (std::isfinite(m.tilt_rms_deg) ? number(lang, m.tilt_rms_deg, 2) : std::string("nan")) << " |";
          found = true;
        }
      if (!found) md << " - |";
    }
    md << "\n";
  }
  // The scenarios that run a student's sketch: its printed angles against the truth.
  bool any_sketch = false;
  for (const auto& sc : scenarios) any_sketch |= !sc.sketch.empty();
  if (any_sketch) {
    md << tr(lang, "\nA student's sketch (`firmware.sketch`): RMS error [°] of its printed angles (`outputs.serial.angles`).\n\n"
                   "| scenario | sketch | roll | pitch | yaw |\n|---|---|---|---|---|\n",
             "\nLe programme d'un élève (`firmware.sketch`) : erreur RMS [°] des angles qu'il affiche (`outputs.serial.angles`)."
             "\n\n| scénario | programme | ROULIS | TANGAGE | LACET |\n|---|---|---|---|---|\n");
    for (size_t i = 0; i < scenarios.size(); ++i) {
      if (scenarios[i].sketch.empty()) continue;
      md << "| `" << scenarios[i].name << "` | `" << std::filesystem::path(scenarios[i].sketch).filename().string() << "` |";
      for (const auto& m : res[i])
        if (m.name == "sketch")
          for (double v : {m.roll_rms_deg, m.pitch_rms_deg, m.yaw_rms_deg})
            md << (std::isfinite(v) ? " " + number(lang, v, 2) + " |" : std::string(" - |"));
      md << "\n";
    }
  }
  std::printf("%s", md.str().c_str());
  if (runs) {
    std::vector<std::pair<std::string, std::string>> links;
    for (size_t i = 0; i < scenarios.size(); ++i)
      links.emplace_back(scenarios[i].name + tr(lang, ": ", " : ") + scenarioDescription(scenarios[i], lang),
                         run_names[i] + "/report.html");
    writeFile(runs->file("index.html"),
              indexHtml(lang, tr(lang, "imubench: the scenario catalogue", "imubench : le catalogue des scénarios"),
                        tr(lang, "Every scenario of the catalogue run with its file's seed, without video; each run's "
                                 "report.html is linked below.",
                           "Chaque scénario du catalogue exécuté avec la graine de son fichier, sans vidéo ; le "
                           "report.html de chaque exécution est lié ci-dessous."),
                        md.str(), links));
    runs->commit();
    std::printf(tr(lang, "runs: %s (index.html)\n", "simulations : %s (index.html)\n"), runs->finalPath().c_str());
  }
  if (!o.out.empty()) writeFile(o.out, md.str());
  return 0;
}

}  // namespace imubench
