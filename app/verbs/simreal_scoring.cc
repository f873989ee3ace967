#include "app/verbs/simreal_scoring.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "app/verbs/batch.h"
#include "app/outputs/metrics.h"
#include "app/verbs/replay.h"
#include "app/outputs/replay_truth.h"
#include "app/util/parallel.h"
#include "app/util/run_dir.h"
#include "app/util/text.h"
#include "app/verbs/run.h"
#include "app/config/scenario.h"
#include "app/verbs/score.h"

namespace fs = std::filesystem;

namespace imubench {
namespace simreal {

namespace {

// The gyro offsets a firmware calibrating at rest would remove: the mean over the rows before the first scored one.
long long calibrateOnLeadingRest(std::vector<ReplaySample>& s, const ReplayTruth& truth) {
  size_t rest = 0;
  while (rest < s.size() && !truth.scored[rest]) ++rest;
  if (rest < 10) return 0;
  double m[3] = {0, 0, 0};
  for (size_t i = 0; i < rest; ++i) {
    m[0] += s[i].gyro_dps.x / static_cast<double>(rest);
    m[1] += s[i].gyro_dps.y / static_cast<double>(rest);
    m[2] += s[i].gyro_dps.z / static_cast<double>(rest);
  }
  for (auto& x : s) {
    x.gyro_dps.x -= static_cast<float>(m[0]);
    x.gyro_dps.y -= static_cast<float>(m[1]);
    x.gyro_dps.z -= static_cast<float>(m[2]);
  }
  return static_cast<long long>(rest);
}

std::string scenarioText(const std::string& name, const std::string& file, double duration, double cutoff, unsigned seed) {
  std::ostringstream y;
  y.precision(17);
  y << "name: simreal_" << name << "\ndescription: the recording's trajectory through the virtual LSM6DS3\n"
    << "duration_s: " << duration << "\nseed: " << seed << "\nsetup: hand\nmotion:\n"
    << "  - { trajectory: { file: \"" << file << "\", frame: enu, cutoff_hz: " << cutoff << " } }\n"
    << "estimators: [gyro_naive]\noutputs: { video: false, plots: false, report: false }\n";
  return y.str();
}

FileResult scoreOne(const fs::path& path, unsigned seed, const SimRealOptions& o, const std::vector<EstimatorSpec>& specs,
                    const std::vector<std::string>& scenario_sets) {
  FileResult r;
  r.file = path.filename().string();
  const std::string p = fs::absolute(path).string();
  std::vector<ReplaySample> real = readReplaySamples(p);
  const ReplayTruth truth = readReplayTruth(p, "");
  if (!truth.present)
    throw ReplayError(p + msgText(": no truth (true_q_w, true_q_x, true_q_y, true_q_z columns)",
                                  ": pas de vérité (colonnes true_q_w, true_q_x, true_q_y, true_q_z)"));
  if (real.size() < 3) throw ReplayError(p + msgText(": fewer than three samples", ": moins de trois échantillons"));
  std::vector<double> dts;
  for (size_t i = 1; i < real.size(); ++i) dts.push_back(real[i].t - real[i - 1].t);
  std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
  r.rate_hz = 1.0 / dts[dts.size() / 2];
  const double t0 = real.front().t;
  r.duration_s = real.back().t - t0;
  r.scored_rows = truth.scored_rows;
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);

  // The simulated board: the recording's trajectory on the hand, the chip sampled as a firmware polling it at the
  // recording's rate would see it (its latest output), and the simulation's own truth.
  std::string stem = r.file.substr(0, r.file.find('.'));
  for (auto& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  const Scenario sc = parseScenario(scenarioText(stem, p, r.duration_s, o.cutoff_hz, seed), p, scenario_sets);
  struct Chip {
    double t;
    float g[3], a[3];
  };
  std::vector<Chip> chip;
  std::vector<std::pair<double, Eigen::Quaterniond>> sim_truth;
  SimHooks hooks;
  hooks.imu = [&](const ImuRow& row) {
    chip.push_back({row.t, {row.g_dps[0], row.g_dps[1], row.g_dps[2]}, {row.a_g[0], row.a_g[1], row.a_g[2]}});
  };
  hooks.truth = [&](const TruthSample& t) { sim_truth.emplace_back(t.t, t.q); };
  simulate(sc, hooks);
  if (chip.empty() || sim_truth.empty())
    throw std::runtime_error(
        p + msgText(": the simulated chip gave no sample", ": la puce simulée n'a donné aucun échantillon"));
  std::vector<ReplaySample> sim(real.size());
  ReplayTruth st = truth;
  size_t c = 0, k = 0;
  for (size_t i = 0; i < real.size(); ++i) {
    const double t = real[i].t - t0;
    while (c + 1 < chip.size() && chip[c + 1].t <= t + 1e-12) ++c;
    while (k + 1 < sim_truth.size() && sim_truth[k + 1].first <= t + 1e-12) ++k;
    sim[i].t = real[i].t;
    sim[i].gyro_dps = {chip[c].g[0], chip[c].g[1], chip[c].g[2]};
    sim[i].acc_g = {chip[c].a[0], chip[c].a[1], chip[c].a[2]};
    const Eigen::Quaterniond& q = sim_truth[k].second;
    st.q[i] = {q.w(), q.x(), q.y(), q.z()};
  }
  // The signals on the same trajectory, each sensor's constant offset removed (before any calibration).
  for (int a = 0; a < 6; ++a) {
    double mean = 0, n = 0;
    auto value = [&](const ReplaySample& s) {
      const ImuVector& v = a < 3 ? s.gyro_dps : s.acc_g;
      return static_cast<double>(a % 3 == 0 ? v.x : a % 3 == 1 ? v.y : v.z);
    };
    for (size_t i = 0; i < real.size(); ++i)
      if (truth.scored[i]) mean += value(real[i]) - value(sim[i]), n += 1;
    if (n == 0) continue;
    mean /= n;
    double ss = 0, rr = 0;
    for (size_t i = 0; i < real.size(); ++i)
      if (truth.scored[i]) {
        const double d = value(real[i]) - value(sim[i]) - mean;
        ss += d * d;
        rr += value(real[i]) * value(real[i]);
      }
    r.signal_rms[a] = std::sqrt(ss / n);
    r.signal_real_rms[a] = std::sqrt(rr / n);
  }
  r.rest_rows = calibrateOnLeadingRest(real, truth);
  calibrateOnLeadingRest(sim, truth);
  r.real = scoreAgainstTruth(real, runEstimators(real, specs, r.rate_hz), names, truth, HeadingAlign::kNone, nullptr);
  r.sim = scoreAgainstTruth(sim, runEstimators(sim, specs, r.rate_hz), names, st, HeadingAlign::kNone, nullptr);
  return r;
}

// A kinds file: "file,kind" lines (a "file,..." header, blank lines and # comments skipped). An entry given twice is
// warned of with both lines (the later is used).
std::map<std::string, std::string> readKinds(const std::string& path) {
  std::map<std::string, std::pair<std::string, uint64_t>> kinds;  // entry -> kind, line
  try {
    LineReader in(path, msgText("kinds file", "fichier des types"));
    std::string line;
    while (in.next(line)) {
      const uint64_t n = in.lineNumber();
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#' || (n == 1 && line.rfind("file,", 0) == 0)) continue;
      const size_t comma = line.find(',');
      if (comma == std::string::npos || comma == 0 || comma + 1 >= line.size())
        throw ReplayError(path + ":" + std::to_string(n) +
                          msgText(": expected 'file,kind'", ": forme attendue : « file,kind »"));
      const std::string file = line.substr(0, comma), kind = line.substr(comma + 1);
      auto it = kinds.find(file);
      if (it != kinds.end()) {
        std::fprintf(
            stderr,
            msgText("imubench: warning: %s:%llu: '%s' is given a kind again (first at line %llu, '%s'): '%s' is "
                    "used\n",
                    "imubench : avertissement : %s:%llu: « %s » reçoit un type une seconde fois (d'abord ligne "
                    "%llu, « %s ») : « %s » est retenu\n"),
            path.c_str(), static_cast<unsigned long long>(n), file.c_str(),
            static_cast<unsigned long long>(it->second.second), it->second.first.c_str(), kind.c_str());
        it->second = {kind, n};
      } else {
        kinds.emplace(file, std::make_pair(kind, n));
      }
    }
  } catch (const TextFileError& e) {
    throw ReplayError(e.what());
  }
  std::map<std::string, std::string> out;
  for (const auto& k : kinds) out.emplace(k.first, k.second.first);
  return out;
}

// The kind of recording `file` (its name, else its stem before the first '.'); nullptr when the kinds have neither.
const std::string* kindOf(const std::map<std::string, std::string>& kinds, const std::string& file) {
  auto it = kinds.find(file);
  if (it == kinds.end()) it = kinds.find(file.substr(0, file.find('.')));
  return it == kinds.end() ? nullptr : &it->second;
}

}  // namespace

std::vector<double> syntheticMeans(const std::vector<EstimatorSpec>& specs, const std::vector<std::string>& est_sets,
                                   const std::vector<std::string>& scenario_sets, int jobs,
                                   std::vector<std::string>* names_out) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(imubenchHome() + "/scenarios", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("hand_", 0) == 0 && n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::string list;
  for (const auto& sp : specs) list += (list.empty() ? "" : ",") + sp.name;
  std::vector<std::vector<EstimatorMetrics>> m(files.size());
  parallelFor(files.size(), jobs, [&](size_t i) {
    std::vector<std::string> sets = {"estimators=[" + list + "]", "outputs.video=false"};
    sets.insert(sets.end(), est_sets.begin(), est_sets.end());
    sets.insert(sets.end(), scenario_sets.begin(), scenario_sets.end());
    m[i] = metricsOf(loadScenario(files[i].string(), sets));
  });
  std::vector<double> mean(specs.size(), 0);
  for (size_t i = 0; i < files.size(); ++i) {
    for (size_t k = 0; k < specs.size(); ++k) mean[k] += m[i][k].tilt_rms_deg / static_cast<double>(files.size());
    if (names_out) names_out->push_back(files[i].stem().string());
  }
  return mean;
}

Prepared prepare(const SimRealOptions& o) {
  Prepared p;
  for (const auto& s : o.sets) (s.rfind("estimators", 0) == 0 ? p.est_sets : p.scenario_sets).push_back(s);
  std::string yaml;
  p.specs = resolveEstimatorList(o.estimators, p.est_sets, &yaml);
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec)) throw ReplayError(o.dir + msgText(": not a directory", ": n'est pas un dossier"));
  // Every .csv and .csv.gz is a recording: one that is not a regular file (a FIFO, a directory) is refused, never
  // skipped, as score does (a mean over fewer recordings than the folder holds would be reported as the folder's).
  for (const auto& e : fs::directory_iterator(o.dir, ec)) {
    const std::string n = e.path().filename().string();
    auto ends = [&](const char* s) { return n.size() > std::strlen(s) && n.compare(n.size() - std::strlen(s), std::strlen(s), s) == 0; };
    if (!(ends(".csv") || ends(".csv.gz")) || n == "kinds.csv") continue;
    try {
      requireRegularFile(e.path().string(), msgText("CSV log", "journal CSV"));
    } catch (const TextFileError& err) {
      throw ReplayError(std::string(err.what()) + msgText("; simreal reads every .csv and .csv.gz of the folder",
                                                          " ; simreal lit chaque .csv et .csv.gz du dossier"));
    }
    p.files.push_back(e.path());
  }
  if (ec)
    throw ReplayError(o.dir + msgText(": cannot list: ", ": impossible d'en lister le contenu : ") + ec.message());
  if (p.files.empty())
    throw ReplayError(o.dir + msgText(": no .csv or .csv.gz recording", ": aucun enregistrement .csv ou .csv.gz"));
  std::sort(p.files.begin(), p.files.end());
  const std::string kinds_file = !o.kinds.empty() ? o.kinds : (fs::path(o.dir) / "kinds.csv").string();
  std::error_code kec;
  if (!o.kinds.empty() || fs::symlink_status(kinds_file, kec).type() != fs::file_type::not_found) {
    p.kinds = readKinds(kinds_file);
    std::string missing;
    size_t n_missing = 0;
    for (const auto& f : p.files)
      if (!kindOf(p.kinds, f.filename().string())) missing += (n_missing++ ? ", " : "") + f.filename().string();
    if (n_missing)
      std::fprintf(stderr,
                   msgText("imubench: warning: %s: no kind for %zu recording%s of %s (counted as 'unknown'): %s\n",
                           "imubench : avertissement : %s: aucun type pour %zu enregistrement%s de %s (type "
                           "« unknown » retenu) : %s\n"),
                   kinds_file.c_str(), n_missing, n_missing == 1 ? "" : "s", o.dir.c_str(), missing.c_str());
  }
  return p;
}

std::vector<FileResult> scoreAll(const SimRealOptions& o, const Prepared& p) {
  std::vector<FileResult> rows(p.files.size());
  parallelFor(p.files.size(), o.jobs, [&](size_t i) {
    rows[i] = scoreOne(p.files[i], static_cast<unsigned>(i + 1), o, p.specs, p.scenario_sets);
    const std::string* kind = kindOf(p.kinds, rows[i].file);
    rows[i].kind = kind ? *kind : "unknown";
    std::fprintf(stderr, msgText("imubench: simreal %s done\n", "imubench: simreal %s terminé\n"),
                 rows[i].file.c_str());
  });
  return rows;
}

}  // namespace simreal

std::vector<SimRealFile> simRealFiles(const SimRealOptions& o) {
  const simreal::Prepared p = simreal::prepare(o);
  std::vector<SimRealFile> out;
  for (const simreal::FileResult& r : simreal::scoreAll(o, p)) {
    SimRealFile f;
    f.file = r.file, f.kind = r.kind, f.rate_hz = r.rate_hz, f.duration_s = r.duration_s;
    f.scored_rows = r.scored_rows, f.rest_rows = r.rest_rows;
    for (size_t k = 0; k < p.specs.size(); ++k) {
      f.estimators.push_back(p.specs[k].name);
      f.real_rms_deg.push_back(r.real[k].tilt_rms_deg), f.sim_rms_deg.push_back(r.sim[k].tilt_rms_deg);
      f.real_max_deg.push_back(r.real[k].tilt_max_deg), f.sim_max_deg.push_back(r.sim[k].tilt_max_deg);
    }
    std::copy(r.signal_rms, r.signal_rms + 6, f.signal_rms);
    std::copy(r.signal_real_rms, r.signal_real_rms + 6, f.signal_real_rms);
    out.push_back(f);
  }
  return out;
}

}  // namespace imubench
