#include "app/outputs/simreal.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "app/outputs/batch.h"
#include "app/outputs/metrics.h"
#include "app/outputs/replay.h"
#include "app/outputs/replay_truth.h"
#include "app/util/parallel.h"
#include "app/util/run_dir.h"
#include "app/outputs/run.h"
#include "app/config/scenario.h"
#include "app/outputs/score.h"

namespace fs = std::filesystem;

namespace imubench {

const std::vector<std::string>& fusedEstimators() {
  static const std::vector<std::string> names = {"madgwick", "mahony", "complementary", "kalman", "adaptive", "vqf"};
  return names;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2 || b.size() != n) return std::nan("");
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<size_t> idx(n);
    for (size_t i = 0; i < n; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](size_t x, size_t y) { return v[x] < v[y]; });
    std::vector<double> r(n);
    for (size_t i = 0; i < n;) {
      size_t j = i;
      while (j + 1 < n && v[idx[j + 1]] == v[idx[i]]) ++j;
      for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * static_cast<double>(i + j) + 1;  // mean rank of the ties
      i = j + 1;
    }
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) ma += ra[i] / static_cast<double>(n), mb += rb[i] / static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  if (saa <= 0 || sbb <= 0) return std::nan("");
  return sab / std::sqrt(saa * sbb);
}

namespace {

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "—";
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", decimals, v);
  return b;
}

struct FileResult {
  std::string file, kind;
  double rate_hz = 0, duration_s = 0;
  long long scored_rows = 0, rest_rows = 0;
  std::vector<TruthScore> real, sim;
  double signal_rms[6] = {}, signal_real_rms[6] = {};  // gyro x y z [dps], accel x y z [g]
};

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
  if (!truth.present) throw ReplayError(p + ": no truth (true_q_w, true_q_x, true_q_y, true_q_z columns)");
  if (real.size() < 3) throw ReplayError(p + ": fewer than three samples");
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
  if (chip.empty() || sim_truth.empty()) throw std::runtime_error(p + ": the simulated chip gave no sample");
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

std::map<std::string, std::string> readKinds(const std::string& path) {
  std::map<std::string, std::string> kinds;
  std::ifstream in(path);
  if (!in) throw ReplayError(path + ": cannot read the kinds file");
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#' || (n == 1 && line.rfind("file,", 0) == 0)) continue;
    const size_t comma = line.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 >= line.size())
      throw ReplayError(path + ":" + std::to_string(n) + ": expected 'file,kind'");
    kinds[line.substr(0, comma)] = line.substr(comma + 1);
  }
  return kinds;
}

// The catalogue's synthetic hand scenarios with these estimators: the mean tilt RMS (after calibration) per estimator.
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

}  // namespace

namespace {

struct Prepared {
  std::vector<std::string> est_sets, scenario_sets;
  std::vector<EstimatorSpec> specs;
  std::vector<fs::path> files;
  std::map<std::string, std::string> kinds;
};

Prepared prepare(const SimRealOptions& o) {
  Prepared p;
  for (const auto& s : o.sets) (s.rfind("estimators", 0) == 0 ? p.est_sets : p.scenario_sets).push_back(s);
  std::string yaml;
  p.specs = resolveEstimatorList(o.estimators, p.est_sets, &yaml);
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec)) throw ReplayError(o.dir + ": not a directory");
  for (const auto& e : fs::directory_iterator(o.dir, ec)) {
    const std::string n = e.path().filename().string();
    auto ends = [&](const char* s) { return n.size() > std::strlen(s) && n.compare(n.size() - std::strlen(s), std::strlen(s), s) == 0; };
    if (e.is_regular_file() && (ends(".csv") || ends(".csv.gz")) && n != "kinds.csv") p.files.push_back(e.path());
  }
  if (p.files.empty()) throw ReplayError(o.dir + ": no .csv or .csv.gz recording");
  std::sort(p.files.begin(), p.files.end());
  const std::string kinds_file = !o.kinds.empty() ? o.kinds : (fs::path(o.dir) / "kinds.csv").string();
  if (!o.kinds.empty() || fs::exists(kinds_file)) p.kinds = readKinds(kinds_file);
  return p;
}

std::vector<FileResult> scoreAll(const SimRealOptions& o, const Prepared& p) {
  std::vector<FileResult> rows(p.files.size());
  parallelFor(p.files.size(), o.jobs, [&](size_t i) {
    rows[i] = scoreOne(p.files[i], static_cast<unsigned>(i + 1), o, p.specs, p.scenario_sets);
    const std::string stem = rows[i].file.substr(0, rows[i].file.find('.'));
    const auto it = p.kinds.count(rows[i].file) ? p.kinds.find(rows[i].file) : p.kinds.find(stem);
    rows[i].kind = it == p.kinds.end() ? "unknown" : it->second;
    std::fprintf(stderr, "imubench: simreal %s done\n", rows[i].file.c_str());
  });
  return rows;
}

}  // namespace

std::vector<SimRealFile> simRealFiles(const SimRealOptions& o) {
  const Prepared p = prepare(o);
  std::vector<SimRealFile> out;
  for (const FileResult& r : scoreAll(o, p)) {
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

namespace {

bool isFused(const std::string& name) {
  return std::find(fusedEstimators().begin(), fusedEstimators().end(), name) != fusedEstimators().end();
}

// One row per recording: real / sim inclination RMS of every estimator.
void perFileTable(std::ostream& md, const std::vector<FileResult>& rows, const std::vector<EstimatorSpec>& specs) {
  const size_t n = specs.size();
  md << "Sim vs real: inclination RMS [deg] over the movement rows, real recording / its trajectory through the virtual "
        "LSM6DS3 (gyro offsets from the leading rest in both)\n\n| file | kind |";
  for (const auto& s : specs) md << " " << s.name << " real / sim |";
  md << "\n|---|---|";
  for (size_t k = 0; k < n; ++k) md << "---|";
  md << "\n";
  for (const auto& r : rows) {
    md << "| " << r.file << " | " << r.kind << " |";
    for (size_t k = 0; k < n; ++k) md << " " << fmt(r.real[k].tilt_rms_deg, 2) << " / " << fmt(r.sim[k].tilt_rms_deg, 2) << " |";
    md << "\n";
  }
}

// Per motion kind and overall: means, ratios, rank correlation of the fused estimators; returns the overall rho.
double perKindTable(std::ostream& md, const std::vector<FileResult>& rows, const std::vector<EstimatorSpec>& specs) {
  const size_t n = specs.size();
  std::vector<std::string> groups;
  for (const auto& r : rows)
    if (std::find(groups.begin(), groups.end(), r.kind) == groups.end()) groups.push_back(r.kind);
  groups.push_back("all");
  md << "\nMeans per motion kind (real / sim, ratio sim/real) and Spearman's rho of the fused estimators ("
     << "madgwick, mahony, complementary, kalman, adaptive, vqf) between sim and real\n\n| kind | files | rho |";
  for (const auto& s : specs) md << " " << s.name << " |";
  md << "\n|---|---|---|";
  for (size_t k = 0; k < n; ++k) md << "---|";
  md << "\n";
  double rho_all = std::nan("");
  for (const auto& g : groups) {
    std::vector<double> real(n, 0), sim(n, 0);
    size_t count = 0;
    for (const auto& r : rows)
      if (g == "all" || r.kind == g) {
        ++count;
        for (size_t k = 0; k < n; ++k) real[k] += r.real[k].tilt_rms_deg, sim[k] += r.sim[k].tilt_rms_deg;
      }
    std::vector<double> fr, fs_;
    for (size_t k = 0; k < n; ++k) {
      real[k] /= static_cast<double>(count), sim[k] /= static_cast<double>(count);
      if (isFused(specs[k].name)) fr.push_back(real[k]), fs_.push_back(sim[k]);
    }
    const double rho = spearman(fs_, fr);
    if (g == "all") rho_all = rho;
    md << "| " << g << " | " << count << " | " << fmt(rho, 2) << " |";
    for (size_t k = 0; k < n; ++k)
      md << " " << fmt(real[k], 2) << " / " << fmt(sim[k], 2) << " (" << fmt(sim[k] / real[k], 2) << ") |";
    md << "\n";
  }
  return rho_all;
}

// The signals on the same trajectory: RMS of real - sim per axis.
void signalTable(std::ostream& md, const std::vector<FileResult>& rows) {
  md << "\nSignals on the same trajectory: RMS of real - sim per axis after removing each sensor's constant offset "
        "(and the real signal's RMS), movement rows\n\n| file | gyro x, y, z [dps] | accel x, y, z [g] |\n|---|---|---|\n";
  for (const auto& r : rows) {
    md << "| " << r.file << " |";
    for (int a = 0; a < 6; ++a) {
      md << (a % 3 ? ", " : " ") << fmt(r.signal_rms[a], a < 3 ? 1 : 3) << " (" << fmt(r.signal_real_rms[a], a < 3 ? 1 : 3) << ")";
      if (a % 3 == 2) md << " |";
    }
    md << "\n";
  }
}

// Without a recording: the synthetic hand_*.yaml scenarios' means against the real means.
void syntheticTable(std::ostream& md, const std::vector<FileResult>& rows, const Prepared& p, int jobs) {
  const std::vector<EstimatorSpec>& specs = p.specs;
  std::vector<std::string> hand_names;
  const std::vector<double> syn = syntheticMeans(specs, p.est_sets, p.scenario_sets, jobs, &hand_names);
  std::vector<double> fr, fs_;
  md << "\nWithout a recording: the synthetic scenarios (";
  for (size_t i = 0; i < hand_names.size(); ++i) md << (i ? ", " : "") << hand_names[i];
  md << "), mean tilt RMS after calibration, against the real mean over the recordings\n\n| estimator | real | synthetic |\n|---|---|---|\n";
  for (size_t k = 0; k < specs.size(); ++k) {
    double real = 0;
    for (const auto& r : rows) real += r.real[k].tilt_rms_deg / static_cast<double>(rows.size());
    md << "| " << specs[k].name << " | " << fmt(real, 2) << " | " << fmt(syn[k], 2) << " |\n";
    if (isFused(specs[k].name)) fr.push_back(real), fs_.push_back(syn[k]);
  }
  md << "\nRank correlation of the fused estimators, synthetic hand scenarios vs real: rho = " << fmt(spearman(fs_, fr), 3)
     << "\n";
}

void writeSimRealFiles(RunDir& dir, const std::vector<FileResult>& rows, const std::vector<EstimatorSpec>& specs,
                       const std::string& md) {
  std::ofstream csv(dir.file("simreal.csv"), std::ios::binary);
  csv << "file,kind,estimator,real_tilt_rms_deg,sim_tilt_rms_deg,real_tilt_max_deg,sim_tilt_max_deg\n";
  for (const auto& r : rows)
    for (size_t k = 0; k < specs.size(); ++k)
      csv << r.file << "," << r.kind << "," << specs[k].name << "," << fmt(r.real[k].tilt_rms_deg, 4) << ","
          << fmt(r.sim[k].tilt_rms_deg, 4) << "," << fmt(r.real[k].tilt_max_deg, 4) << "," << fmt(r.sim[k].tilt_max_deg, 4)
          << "\n";
  csv.close();
  if (!csv) throw std::runtime_error(dir.file("simreal.csv") + ": write error");
  std::ofstream m(dir.file("simreal.md"), std::ios::binary);
  m << md;
  m.close();
  if (!m) throw std::runtime_error(dir.file("simreal.md") + ": write error");
}

}  // namespace

int runSimReal(const SimRealOptions& o) {
  const Prepared p = prepare(o);
  std::unique_ptr<RunDir> dir;  // refused before the work if it exists and is not empty
  if (!o.out.empty()) dir = std::make_unique<RunDir>(o.out, o.force);
  const std::vector<FileResult> rows = scoreAll(o, p);
  std::ostringstream md;
  perFileTable(md, rows, p.specs);
  const double rho_all = perKindTable(md, rows, p.specs);
  signalTable(md, rows);
  md << "\nOverall rank correlation of the fused estimators, sim vs real: rho = " << fmt(rho_all, 3) << "\n";
  if (o.synthetic) syntheticTable(md, rows, p, o.jobs);
  std::fputs(md.str().c_str(), stdout);
  if (!dir) return 0;
  writeSimRealFiles(*dir, rows, p.specs, md.str());
  dir->commit();
  std::printf("written: %s/simreal.csv, simreal.md\n", dir->finalPath().c_str());
  return 0;
}

}  // namespace imubench
