#include "app/verbs/campaign.h"

#include <sys/stat.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "app/config/estimators.h"
#include "app/config/scenario.h"
#include "app/config/yaml_check.h"
#include "app/outputs/gnuplot.h"
#include "app/outputs/markdown_html.h"
#include "app/outputs/metrics.h"
#include "app/outputs/report_html.h"
#include "app/pipeline/simulate.h"
#include "app/util/lang.h"
#include "app/util/parallel.h"
#include "app/util/progress.h"
#include "app/util/run_dir.h"
#include "app/util/text.h"
#include "app/verbs/batch.h"

namespace fs = std::filesystem;

namespace imubench {

long long CampaignSpec::gridSize() const {
  long long n = 1;
  for (const auto& p : params) n *= static_cast<long long>(p.second.size());
  return n;
}

namespace {

constexpr long long kMaxRuns = 10000000;  // 10^7 runs: jobs.txt stays under a gigabyte

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
// A grid value as the runs' --set and the CSVs print it: the shortest text that reads back as the same double.
std::string gridText(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (std::strtod(b, nullptr) == v) return b;
  }
  return fmt("%.17g", v);
}
// A metric value in the CSVs: 6 decimals (a micro-degree), "nan" where the run is not scored.
std::string valueText(double v) { return std::isfinite(v) ? fmt("%.6f", v) : "nan"; }

// A path of the spec: absolute, else relative to the spec's folder, else to IMUBENCH_HOME (the catalogue).
std::string resolvePath(const std::string& p, const std::string& spec) {
  if (!p.empty() && p[0] == '/') return p;
  const fs::path beside = fs::absolute(fs::path(spec).parent_path() / p).lexically_normal();
  if (fs::exists(beside)) return beside.string();
  const fs::path home = fs::path(imubenchHome()) / p;
  if (fs::exists(home)) return fs::absolute(home).lexically_normal().string();
  return beside.string();
}

// "lo:hi:n" -> n values, as sweep's --param.
bool gridRange(const std::string& text, std::vector<double>& out) {
  std::vector<std::string> part;
  std::stringstream ss(text);
  for (std::string x; std::getline(ss, x, ':');) part.push_back(x);
  double lo = 0, hi = 0;
  long long n = 0;
  if (part.size() != 3 || parseNumber(part[0], lo) != NumberParse::Ok || parseNumber(part[1], hi) != NumberParse::Ok ||
      parseInteger(part[2], n) != NumberParse::Ok || n < 1 || n > 10000 || !(hi >= lo))
    return false;
  for (long long i = 0; i < n; ++i) out.push_back(n == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / (n - 1));
  return true;
}

// Flattens `set:` (nested mappings or dotted keys) into key.path=value, each with its node for messages.
void flattenSets(const Ctx& c, const YAML::Node& n, const std::string& path,
                 std::vector<std::pair<std::string, YAML::Node>>& out) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) flattenSets(c, it->second, joinPath(path, it->first.Scalar()), out);
    return;
  }
  if (!n.IsScalar())
    fail(c, n, "set." + path, msgText("expected a value (a list or mapping is given key by key: a.b.0=...)",
                                      "une valeur est attendue (une liste ou un dictionnaire se donne clé par clé : a.b.0=...)"));
  out.push_back({path, n});
}

// The grid point's values, as the CSVs and the runs' --set print them; the last axis varies fastest.
std::vector<std::string> gridValues(const CampaignSpec& s, long long grid_point) {
  std::vector<std::string> v(s.params.size());
  for (size_t a = s.params.size(); a-- > 0;) {
    const auto& values = s.params[a].second;
    v[a] = gridText(values[static_cast<size_t>(grid_point % static_cast<long long>(values.size()))]);
    grid_point /= static_cast<long long>(values.size());
  }
  return v;
}

// One run's overrides: the spec's, the grid point's, the device's seed.
std::vector<std::string> runSets(const CampaignSpec& s, long long grid_point, int device) {
  std::vector<std::string> sets = s.sets;
  const std::vector<std::string> values = gridValues(s, grid_point);
  for (size_t a = 0; a < values.size(); ++a) sets.push_back(s.params[a].first + "=" + values[a]);
  sets.push_back("seed=" + std::to_string(device));
  return sets;
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string o;
  for (const auto& x : v) o += (o.empty() ? "" : sep) + x;
  return o;
}

struct RunIndex {
  size_t scenario;
  long long grid;
  int device;
};
RunIndex decompose(const CampaignSpec& s, long long k) {
  RunIndex r;
  r.device = static_cast<int>(k % s.devices) + 1;
  k /= s.devices;
  r.grid = k % s.gridSize();
  r.scenario = static_cast<size_t>(k / s.gridSize());
  return r;
}

std::string csvHeader(const CampaignSpec& s) {
  std::string h = "scenario";
  for (const auto& p : s.params) h += "," + p.first;
  return h + ",seed,estimator," + s.metric + "\n";
}

// Run K: its rows of campaign.csv (one per estimator, in the scenario's order).
std::string runRows(const CampaignSpec& s, long long k) {
  const RunIndex r = decompose(s, k);
  const Scenario sc = loadScenario(s.scenarios[r.scenario], runSets(s, r.grid, r.device), joined(s.estimators, ","));
  const std::vector<EstimatorMetrics> m = metricsOf(sc);
  std::string prefix = s.scenario_names[r.scenario];
  for (const auto& v : gridValues(s, r.grid)) prefix += "," + v;
  prefix += "," + std::to_string(r.device) + ",";
  std::string rows;
  for (const auto& e : m) rows += prefix + e.name + "," + valueText(metricByName(e, s.metric)) + "\n";
  return rows;
}

bool passes(const CampaignSpec& s, double v) {
  if (!std::isfinite(v)) return false;
  if (s.pass_op == "<") return v < s.pass_value;
  if (s.pass_op == "<=") return v <= s.pass_value;
  if (s.pass_op == ">") return v > s.pass_value;
  return v >= s.pass_value;
}

// One group of campaign_stats.csv: a scenario, a grid point, an estimator, and its runs' values in run order.
struct Group {
  std::string key;  // scenario,params...,estimator as in the CSV
  std::string scenario, estimator;
  std::vector<std::string> grid;
  std::vector<double> values;
};

// The groups, in the order their first row comes in campaign.csv (scenario, grid point, estimator).
std::vector<Group> groupRows(const CampaignSpec& s, const std::string& csv_rows) {
  std::vector<Group> groups;
  std::map<std::string, size_t> at;
  std::istringstream in(csv_rows);
  const size_t np = s.params.size();
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> f = splitCsvLine(line);
    if (f.size() != np + 4) continue;  // checked when read
    std::string key = f[0];
    for (size_t a = 0; a < np; ++a) key += "," + f[1 + a];
    key += "," + f[np + 2];
    auto it = at.find(key);
    if (it == at.end()) {
      Group g;
      g.key = key;
      g.scenario = f[0];
      g.estimator = f[np + 2];
      g.grid.assign(f.begin() + 1, f.begin() + 1 + static_cast<long>(np));
      it = at.emplace(key, groups.size()).first;
      groups.push_back(g);
    }
    groups[it->second].values.push_back(f[np + 3] == "nan" ? NAN : std::strtod(f[np + 3].c_str(), nullptr));
  }
  return groups;
}

struct Stats {
  long long runs = 0, scored = 0;
  double mean = NAN, sd = NAN, p50 = NAN, p95 = NAN, p99 = NAN, min = NAN, max = NAN, yield = NAN;
};
Stats statsOf(const CampaignSpec& s, const Group& g) {
  Stats st;
  st.runs = static_cast<long long>(g.values.size());
  std::vector<double> x;
  long long pass = 0;
  for (double v : g.values) {
    if (std::isfinite(v)) x.push_back(v);
    if (!s.pass_op.empty() && passes(s, v)) ++pass;
  }
  st.scored = static_cast<long long>(x.size());
  if (!s.pass_op.empty() && st.runs > 0) st.yield = static_cast<double>(pass) / static_cast<double>(st.runs);
  if (x.empty()) return st;
  std::sort(x.begin(), x.end());
  double sum = 0;
  for (double v : x) sum += v;
  st.mean = sum / static_cast<double>(x.size());
  if (x.size() > 1) {
    double ss = 0;
    for (double v : x) ss += (v - st.mean) * (v - st.mean);
    st.sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  }
  st.p50 = quantileSorted(x, 0.50);
  st.p95 = quantileSorted(x, 0.95);
  st.p99 = quantileSorted(x, 0.99);
  st.min = x.front();
  st.max = x.back();
  return st;
}

std::string passText(const CampaignSpec& s) { return s.metric + " " + s.pass_op + " " + gridText(s.pass_value); }

// campaign.csv, campaign_stats.csv, campaign.md, index.html and one ECDF plot per scenario, from the runs' rows.
void writeResults(RunDir& dir, const CampaignSpec& s, const std::string& rows, Lang L) {
  writeFile(dir.file("campaign.csv"), csvHeader(s) + rows);
  const std::vector<Group> groups = groupRows(s, rows);
  std::string stats = "scenario";
  for (const auto& p : s.params) stats += "," + p.first;
  const std::string& m = s.metric;
  stats += ",estimator,runs,scored_runs,mean_" + m + ",sd_" + m + ",p50_" + m + ",p95_" + m + ",p99_" + m + ",min_" + m +
           ",max_" + m + ",yield_fraction\n";
  std::ostringstream md;
  md << "| " << tr(L, "scenario", "scénario");
  for (const auto& p : s.params) md << " | `" << p.first << "`";
  md << " | " << tr(L, "estimator", "estimateur") << " | " << tr(L, "runs", "simulations") << " | "
     << tr(L, "mean", "moyenne") << " | p50 | p95 | p99 | max | " << tr(L, "yield", "rendement") << " |\n|---";
  for (size_t a = 0; a < s.params.size() + 8; ++a) md << "|---";
  md << "|\n";
  for (const Group& g : groups) {
    const Stats st = statsOf(s, g);
    if (st.scored < st.runs)  // a run with no estimate (shorter than the calibration, IF_INC off, ...): said, never a 0
      std::fprintf(stderr,
                   msgText("imubench: warning: %s, %s: %lld of %lld runs not scored (no estimate: see one with imubench "
                           "run); left out of the statistics, counted as failing the yield\n",
                           "imubench : avertissement : %s, %s : %lld simulations sur %lld non notées (aucune estimation : "
                           "en lancer une avec imubench run) ; exclues des statistiques, comptées en échec dans le "
                           "rendement\n"),
                   g.key.substr(0, g.key.rfind(',')).c_str(), g.estimator.c_str(), st.runs - st.scored, st.runs);
    stats += g.scenario;
    for (const auto& v : g.grid) stats += "," + v;
    stats += "," + g.estimator + "," + std::to_string(st.runs) + "," + std::to_string(st.scored) + "," +
             valueText(st.mean) + "," + valueText(st.sd) + "," + valueText(st.p50) + "," + valueText(st.p95) + "," +
             valueText(st.p99) + "," + valueText(st.min) + "," + valueText(st.max) + "," +
             (std::isfinite(st.yield) ? fmt("%.6f", st.yield) : "") + "\n";
    md << "| " << markdownCell(g.scenario);
    for (const auto& v : g.grid) md << " | " << number(L, std::strtod(v.c_str(), nullptr), 4);
    md << " | " << g.estimator << " | " << st.runs << " | " << number(L, st.mean, 3) << " | " << number(L, st.p50, 3)
       << " | " << number(L, st.p95, 3) << " | " << number(L, st.p99, 3) << " | " << number(L, st.max, 3) << " | "
       << (std::isfinite(st.yield) ? number(L, 100 * st.yield, 1) + " %" : "—") << " |\n";
  }
  writeFile(dir.file("campaign_stats.csv"), stats);
  std::ostringstream intro;
  intro << tr(L, "A campaign of ", "Une campagne de ") << s.runs() << tr(L, " runs: ", " simulations : ")
        << s.scenarios.size() << tr(L, " scenario(s) × ", " scénario(s) × ") << s.gridSize()
        << tr(L, " grid point(s) × ", " point(s) de la grille × ") << s.devices
        << tr(L, " devices (seeds 1..", " composants (graines 1..") << s.devices << tr(L, ", each its own chip error draw). ", ", chacun avec ses propres défauts tirés). ")
        << tr(L, "Metric: `", "Mesure : `") << m << "`"
        << tr(L, "; percentiles by linear interpolation between closest ranks (type 7)",
              " ; centiles par interpolation linéaire entre les rangs voisins (type 7)");
  if (!s.pass_op.empty())
    intro << tr(L, "; yield: the share of runs with `", " ; rendement : la part des simulations où `") << passText(s)
          << tr(L, "` (an unscored run fails)", "` (une simulation non notée échoue)");
  intro << ".";
  writeFile(dir.file("campaign.md"), "# " + std::string(tr(L, "imubench campaign", "Campagne imubench")) + "\n\n" +
                                         intro.str() + "\n\n" + md.str());
  std::vector<std::pair<std::string, std::string>> links = {{"campaign.csv", "campaign.csv"},
                                                            {"campaign_stats.csv", "campaign_stats.csv"},
                                                            {"campaign.md", "campaign.md"}};
  // The ECDF of each group, one plot per scenario.
  for (size_t i = 0; i < s.scenarios.size(); ++i) {
    const std::string& name = s.scenario_names[i];
    std::ostringstream p;
    p << "set terminal pngcairo size 1000,600 font 'DejaVu Sans,10' noenhanced\n"
      << (L == Lang::fr ? "set decimalsign ','\n" : "") << "set output 'ecdf_" << name << ".png'\nset grid\nset key bottom right\n"
      << "set yrange [0:1]\nset xlabel " << gnuplotQuoted(m) << "\nset ylabel "
      << gnuplotQuoted(tr(L, "share of devices at or below", "part des composants en dessous ou égale"))
      << "\nset title " << gnuplotQuoted(name + tr(L, ": the distribution over ", " : la distribution sur ") +
                                         std::to_string(s.devices) + tr(L, " devices", " composants"))
      << "\nplot ";
    int curve = 0;
    std::vector<std::string> data_files;
    for (const Group& g : groups) {
      if (g.scenario != name) continue;
      std::vector<double> x;
      for (double v : g.values)
        if (std::isfinite(v)) x.push_back(v);
      if (x.empty()) continue;
      std::sort(x.begin(), x.end());
      std::string data;
      for (size_t k = 0; k < x.size(); ++k)
        data += fmt("%.9g", x[k]) + " " + fmt("%.9g", static_cast<double>(k + 1) / static_cast<double>(x.size())) + "\n";
      const std::string file = ".ecdf-" + std::to_string(i) + "-" + std::to_string(curve) + ".dat";
      writeFile(dir.file(file), data);
      data_files.push_back(file);
      std::string title = g.estimator;
      for (size_t a = 0; a < s.params.size(); ++a) title += " " + s.params[a].first + "=" + g.grid[a];
      p << (curve++ ? ", " : "") << "'" << file << "' using 1:2 with steps lw 2 title " << gnuplotQuoted(title);
    }
    if (curve == 0) continue;
    p << "\n";
    // The criterion's threshold, a dashed vertical line (set before the plot command).
    const std::string threshold = s.pass_op.empty() ? "" : "set arrow from " + gridText(s.pass_value) + ", graph 0 to " +
                                                               gridText(s.pass_value) + ", graph 1 nohead dt 2 lc rgb '#888888'\n";
    std::string error;
    const bool drawn = runGnuplot(dir.file(""), threshold + p.str(), error);
    for (const auto& f : data_files) std::remove(dir.file(f).c_str());
    if (drawn)
      links.push_back({"ecdf_" + name + ".png", "ecdf_" + name + ".png"});
    else
      std::fprintf(stderr, "%s%s\n", msgText("imubench: warning: an ECDF plot was not drawn: ",
                                             "imubench : avertissement : une courbe de répartition n'a pas été tracée : "),
                   error.c_str());
  }
  writeFile(dir.file("index.html"),
            indexHtml(L, tr(L, "imubench campaign", "Campagne imubench"), intro.str(), md.str(), links));
}

// A shell word: single-quoted, ' as '\''.
std::string shellWord(const std::string& w) {
  std::string o = "'";
  for (char ch : w) o += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return o + "'";
}

// The spec with every path absolute, as --plan keeps it in DIR/campaign.yaml for the runs and --collect.
std::string resolvedSpecYaml(const CampaignSpec& s) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "scenarios" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : s.scenarios) e << YAML::DoubleQuoted << f;
  e << YAML::EndSeq;
  if (!s.sets.empty()) {
    e << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
    for (const auto& kv : s.sets) {
      const size_t eq = kv.find('=');
      e << YAML::Key << kv.substr(0, eq) << YAML::Value << YAML::DoubleQuoted << kv.substr(eq + 1);
    }
    e << YAML::EndMap;
  }
  if (!s.params.empty()) {
    e << YAML::Key << "param" << YAML::Value << YAML::BeginMap;
    for (const auto& p : s.params) {
      e << YAML::Key << p.first << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (double v : p.second) e << gridText(v);
      e << YAML::EndSeq;
    }
    e << YAML::EndMap;
  }
  if (!s.estimators.empty()) {
    e << YAML::Key << "estimators" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& n : s.estimators) e << n;
    e << YAML::EndSeq;
  }
  e << YAML::Key << "devices" << YAML::Value << s.devices << YAML::Key << "metric" << YAML::Value << s.metric;
  if (!s.pass_op.empty()) e << YAML::Key << "pass" << YAML::Value << YAML::DoubleQuoted << passText(s);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string selfExe() { return fs::read_symlink("/proc/self/exe").string(); }

// jobs.txt's line for run K.
std::string jobLine(const std::string& spec, const std::string& dir, long long k) {
  return shellWord(selfExe()) + " campaign " + shellWord(spec) + " --run " + std::to_string(k) + " --out " +
         shellWord(dir + "/runs/" + std::to_string(k));
}

int planCampaign(const CampaignSpec& s, const CampaignOptions& o) {
  const std::string final_dir = fs::absolute(o.plan).lexically_normal().string();
  RunDir dir(final_dir, o.force);
  const std::string spec = final_dir + "/campaign.yaml";
  writeFile(dir.file("campaign.yaml"), resolvedSpecYaml(s));
  std::string jobs;
  for (long long k = 0; k < s.runs(); ++k) jobs += jobLine(spec, final_dir, k) + "\n";
  writeFile(dir.file("jobs.txt"), jobs);
  const long long chunk = o.chunk > 0 ? o.chunk : std::max<long long>(1, (s.runs() + 999) / 1000);
  const long long tasks = (s.runs() + chunk - 1) / chunk;
  const int throttle = o.jobs > 0 ? o.jobs : 64;
  std::ostringstream sb;
  sb << "#!/bin/bash\n"
     << "# imubench campaign: " << s.runs() << " runs in " << tasks << " array tasks of " << chunk
     << " (the lines of jobs.txt). Submit with: sbatch " << final_dir << "/slurm.sbatch\n"
     << "#SBATCH --job-name=imubench-campaign\n#SBATCH --array=0-" << tasks - 1 << "%" << throttle << "\n"
     << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --output=" << final_dir << "/slurm/%A_%a.out\n"
     << "first=$((SLURM_ARRAY_TASK_ID * " << chunk << " + 1))\nlast=$((first + " << chunk - 1 << "))\n"
     << "status=0\n"
     << "# Every line runs even if another fails; a failed run leaves no runs/K/ and --collect lists it in retry.txt.\n"
     << "while IFS= read -r line; do bash -c \"$line\" || status=1; done < <(sed -n \"${first},${last}p\" "
     << shellWord(final_dir + "/jobs.txt") << ")\nexit $status\n";
  writeFile(dir.file("slurm.sbatch"), sb.str());
  ::chmod(dir.file("slurm.sbatch").c_str(), 0755);
  std::ostringstream readme;
  readme << "imubench campaign plan: " << s.runs() << " runs, one line each in jobs.txt; each writes runs/K/.\n"
         << "GNU parallel, on this machine:  parallel --jobs N < " << final_dir << "/jobs.txt\n"
         << "GNU parallel, on several:       parallel --jobs N --sshloginfile nodes.txt < " << final_dir << "/jobs.txt\n"
         << "Slurm:                          sbatch " << final_dir << "/slurm.sbatch\n"
         << "Then:                           imubench campaign --collect " << final_dir << " --out RESULTS\n";
  writeFile(dir.file("README.txt"), readme.str());
  fs::create_directory(dir.file("runs"));
  fs::create_directory(dir.file("slurm"));
  dir.commit();
  std::printf(msgText("campaign plan: %lld runs in %s (jobs.txt, slurm.sbatch: %lld array tasks of %lld; README.txt)\n",
                      "plan de campagne : %lld simulations dans %s (jobs.txt, slurm.sbatch : %lld tâches de %lld ; README.txt)\n"),
              s.runs(), final_dir.c_str(), tasks, chunk);
  return 0;
}

int oneRun(const CampaignSpec& s, const CampaignOptions& o) {
  if (o.run < 0 || o.run >= s.runs())
    throw ScenarioError("--run " + std::to_string(o.run) + msgText(": the campaign has runs 0..", " : la campagne a les simulations 0..") +
                        std::to_string(s.runs() - 1));
  if (o.out.empty()) throw ScenarioError(msgText("--run needs --out (the run's folder, runs/K)", "--run demande --out (le dossier de la simulation, runs/K)"));
  RunDir dir(o.out, o.force);
  writeFile(dir.file("run.csv"), csvHeader(s) + runRows(s, o.run));
  dir.commit();
  return 0;
}

int localCampaign(const CampaignSpec& s, const CampaignOptions& o, Lang L) {
  RunDir dir(o.out.empty() ? defaultOutPath("campaign") : o.out, o.force, o.out.empty());
  std::vector<std::string> rows(static_cast<size_t>(s.runs()));
  std::atomic<long long> done{0};
  const ProgressLine progress(stderr);
  parallelFor(rows.size(), o.jobs, [&](size_t k) {
    if (stopRequested()) throw Interrupted("interrupted");
    rows[k] = runRows(s, static_cast<long long>(k));
    progress.show(msgText("campaign: %lld/%lld runs", "campagne : %lld/%lld simulations"), ++done, s.runs());
  });
  progress.done();
  std::string all;
  for (const auto& r : rows) all += r;
  writeResults(dir, s, all, L);
  dir.commit();
  std::printf(msgText("campaign: %lld runs; campaign directory: %s (campaign.csv, campaign_stats.csv, campaign.md, index.html)\n",
                      "campagne : %lld simulations ; dossier : %s (campaign.csv, campaign_stats.csv, campaign.md, index.html)\n"),
              s.runs(), dir.finalPath().c_str());
  return 0;
}

int collectCampaign(const CampaignOptions& o, Lang L) {
  const std::string plan = fs::absolute(o.collect).lexically_normal().string();
  const std::string spec_file = plan + "/campaign.yaml";
  struct stat st{};
  if (::stat(spec_file.c_str(), &st) != 0)
    throw ScenarioError(spec_file + msgText(": not a campaign plan (no campaign.yaml; make one with --plan DIR)",
                                            " : pas un plan de campagne (pas de campaign.yaml ; créez-le avec --plan DIR)"));
  const CampaignSpec s = loadCampaignSpec(spec_file, false);  // checked by --plan
  if (o.out.empty()) throw ScenarioError(msgText("--collect needs --out (where the merged results go)", "--collect demande --out (où écrire les résultats réunis)"));
  RunDir dir(o.out, o.force);
  const std::string header = csvHeader(s);
  std::string rows, retry;
  std::vector<long long> missing;
  for (long long k = 0; k < s.runs(); ++k) {
    const std::string file = plan + "/runs/" + std::to_string(k) + "/run.csv";
    std::string text;
    if (::stat(file.c_str(), &st) == 0) text = readTextFile(file, msgText("a campaign run", "une simulation de la campagne"));
    // A finished run is its folder, complete (written whole by RunDir), with the header of this campaign.
    if (text.empty() || text.compare(0, header.size(), header) != 0) {
      missing.push_back(k);
      retry += jobLine(spec_file, plan, k) + "\n";
      continue;
    }
    rows += text.substr(header.size());
  }
  writeResults(dir, s, rows, L);
  if (!missing.empty()) writeFile(dir.file("retry.txt"), retry);
  dir.commit();
  if (missing.empty()) {
    std::printf(msgText("campaign: %lld of %lld runs collected into %s\n", "campagne : %lld simulations sur %lld réunies dans %s\n"),
                s.runs(), s.runs(), dir.finalPath().c_str());
    return 0;
  }
  std::string list;
  for (size_t i = 0; i < missing.size() && i < 20; ++i) list += (i ? ", " : "") + std::to_string(missing[i]);
  if (missing.size() > 20) list += ", ...";
  std::fprintf(stderr,
               msgText("imubench: %zu of %lld runs missing or failed (%s): what has finished is in %s; their lines are in "
                       "retry.txt (run them, then --collect again)\n",
                       "imubench : %zu simulations sur %lld manquent ou ont échoué (%s) : ce qui est fini est dans %s ; "
                       "leurs lignes sont dans retry.txt (lancez-les, puis --collect à nouveau)\n"),
               missing.size(), s.runs(), list.c_str(), dir.finalPath().c_str());
  return 1;
}

}  // namespace

CampaignSpec loadCampaignSpec(const std::string& path, bool check_scenarios) {
  CampaignSpec s;
  s.file = path;
  Ctx c;
  c.file = path;
  const std::string text = readScenarioFile(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        msgText(": not valid YAML: ", " : YAML invalide : ") + e.msg);
  }
  if (!root.IsMap())
    throw ScenarioError(path + msgText(": a campaign is a YAML mapping (scenarios, devices, ...)",
                                       " : une campagne est un dictionnaire YAML (scenarios, devices, ...)"));
  checkKeys(c, root, "", {"scenarios", "set", "param", "estimators", "devices", "metric", "pass"});
  const YAML::Node scen = required(c, root, "scenarios", "");
  if (!scen.IsSequence() || scen.size() == 0)
    fail(c, scen, "scenarios", msgText("expected a list of scenario files", "une liste de fichiers de scénario est attendue"));
  for (size_t i = 0; i < scen.size(); ++i) {
    const std::string p = resolvePath(asString(c, scen[i], "scenarios." + std::to_string(i)), path);
    s.scenarios.push_back(p);
    s.scenario_names.push_back(fs::path(p).stem().string());
  }
  std::vector<std::pair<std::string, YAML::Node>> set_nodes;
  if (root["set"]) flattenSets(c, requireMap(c, root["set"], "set"), "", set_nodes);
  for (const auto& [key, node] : set_nodes) {
    if (key == "seed")
      fail(c, node, "set.seed", msgText("the seeds are the devices (devices: N runs seeds 1..N)",
                                        "les graines sont les composants (devices: N fait tourner les graines 1..N)"));
    s.sets.push_back(key + "=" + node.Scalar());
  }
  std::vector<YAML::Node> param_nodes;
  if (root["param"]) {
    const YAML::Node p = requireMap(c, root["param"], "param");
    for (auto it = p.begin(); it != p.end(); ++it) {
      const std::string key = it->first.Scalar();
      const std::string kp = "param." + key;
      if (key == "seed") fail(c, it->first, kp, msgText("the seeds are the devices", "les graines sont les composants"));
      std::vector<double> values;
      if (it->second.IsSequence() && it->second.size() > 0) {
        for (size_t i = 0; i < it->second.size(); ++i)
          values.push_back(asNumber(c, it->second[i], kp + "." + std::to_string(i), -1e300, 1e300));
      } else if (!it->second.IsScalar() || !gridRange(it->second.Scalar(), values)) {
        fail(c, it->second, kp, msgText("expected a list of numbers or \"lo:hi:n\" (lo <= hi, 1 <= n <= 10000)",
                                        "une liste de nombres ou \"min:max:n\" est attendue (min <= max, 1 <= n <= 10000)"));
      }
      s.params.push_back({key, values});
      param_nodes.push_back(it->first);
    }
  }
  if (root["estimators"]) {
    const YAML::Node e = root["estimators"];
    if (!e.IsSequence() || e.size() == 0)
      fail(c, e, "estimators", msgText("expected a list of estimator names", "une liste de noms d'estimateurs est attendue"));
    std::vector<std::string> names;
    for (const auto& info : estimatorCatalogue()) names.push_back(info.name);
    for (size_t i = 0; i < e.size(); ++i) {
      const std::string n = asString(c, e[i], "estimators." + std::to_string(i));
      if (!findEstimator(n))
        fail(c, e[i], "estimators." + std::to_string(i),
             msgText("unknown estimator '", "estimateur inconnu « ") + n + msgText("'; ", " » ; ") + suggestion(n, names) +
                 msgText("(expected one of: ", "(possibles : ") + joinNames(names) + ")");
      s.estimators.push_back(n);
    }
  }
  s.devices = static_cast<int>(asInteger(c, required(c, root, "devices", ""), "devices", 1, 1000000));
  if (root["metric"]) {
    s.metric = asString(c, root["metric"], "metric");
    if (!isMetricName(s.metric))
      fail(c, root["metric"], "metric", msgText("expected one of: ", "possibles : ") + joinNames(metricNames()));
  }
  if (root["pass"]) {
    const std::string p = asString(c, root["pass"], "pass");
    std::istringstream in(p);
    std::string name, op, value, rest;
    in >> name >> op >> value >> rest;
    double v = 0;
    if (name != s.metric || (op != "<" && op != "<=" && op != ">" && op != ">=") || !rest.empty() ||
        parseNumber(value, v) != NumberParse::Ok)
      fail(c, root["pass"], "pass",
           msgText("expected \"", "\"") + s.metric + msgText(" < X\" (or <=, >, >=) on the campaign's metric",
                                                            " < X\" (ou <=, >, >=) est attendu, sur la mesure de la campagne"));
    s.pass_op = op;
    s.pass_value = v;
  }
  if (s.runs() > kMaxRuns)
    fail(c, root["devices"], "devices",
         std::to_string(s.runs()) + msgText(" runs; a campaign is at most 10,000,000 runs", " simulations ; une campagne en compte au plus 10 000 000"));
  // Every scenario with the spec's overrides and the grid's first and last values: a bad key is refused now, at its
  // line in the spec (the scenario's own errors name the scenario file).
  for (size_t i = 0; check_scenarios && i < s.scenarios.size(); ++i) {
    for (long long g : {0LL, s.gridSize() - 1}) {
      try {
        (void)loadScenario(s.scenarios[i], runSets(s, g, 1), joined(s.estimators, ","));
      } catch (const ScenarioError& e) {
        const std::string what = e.what();
        for (size_t k = 0; k < set_nodes.size(); ++k)
          if (what.rfind("--set " + s.sets[k] + ":", 0) == 0) fail(c, set_nodes[k].second, "set." + set_nodes[k].first, what);
        for (size_t a = 0; a < s.params.size(); ++a)
          if (what.rfind("--set " + s.params[a].first + "=", 0) == 0) fail(c, param_nodes[a], "param." + s.params[a].first, what);
        fail(c, scen[i], "scenarios." + std::to_string(i), what);
      }
    }
  }
  return s;
}

int runCampaign(const CampaignOptions& o) {
  Lang L = messageLang();
  if (!o.lang.empty() && !parseLang(o.lang, L)) throw ScenarioError("--lang " + o.lang + msgText(": expected en or fr", " : en ou fr est attendu"));
  const int modes = !o.plan.empty() + !o.collect.empty() + (o.run >= 0);
  if (modes > 1) throw ScenarioError(msgText("--plan, --collect and --run are used one at a time", "--plan, --collect et --run s'emploient un seul à la fois"));
  if (!o.collect.empty()) return collectCampaign(o, L);
  if (o.spec.empty()) throw ScenarioError(msgText("a campaign needs its SPEC file", "une campagne a besoin de son fichier SPEC"));
  // A plan's runs skip the scenarios' check (--plan made it once, not once per run).
  const CampaignSpec s = loadCampaignSpec(o.spec, o.run < 0);
  if (!o.plan.empty()) return planCampaign(s, o);
  if (o.run >= 0) return oneRun(s, o);
  return localCampaign(s, o, L);
}

}  // namespace imubench
