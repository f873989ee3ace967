#include "app/verbs/simreal.h"

#include "app/outputs/markdown_html.h"
#include "app/util/lang.h"
#include "app/pipeline/serial_table.h"  // csvTextField
#include "app/verbs/simreal_scoring.h"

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

#include "app/verbs/batch.h"
#include "app/outputs/metrics.h"
#include "app/verbs/replay.h"
#include "app/outputs/replay_truth.h"
#include "app/util/parallel.h"
#include "app/util/run_dir.h"
#include "app/verbs/run.h"
#include "app/config/scenario.h"
#include "app/verbs/score.h"

namespace fs = std::filesystem;

namespace imubench {

using simreal::FileResult;
using simreal::Prepared;
using simreal::prepare;
using simreal::scoreAll;
using simreal::syntheticMeans;

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2 || b.size() != n) return std::nan("");
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) return std::nan("");  // a figure not scored: no ranking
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

bool isFused(const std::string& name) {  // a ranked filter (the registry's ranked_filter)
  const EstimatorInfo* e = findEstimator(name);
  return e && e->ranked_filter;
}

// The tables in the messages' language (simreal has no run of its own): under French the words and the decimal comma;
// English exactly as before.
std::string num(double v, int d) { return messageLang() == Lang::fr ? number(Lang::fr, v, d) : fmt(v, d); }

// One row per recording: real / sim inclination RMS of every estimator.
void perFileTable(std::ostream& md, const std::vector<FileResult>& rows, const std::vector<EstimatorSpec>& specs) {
  const size_t n = specs.size();
  md << msgText("Sim vs real: inclination RMS [deg] over the movement rows, real recording / its trajectory through the "
                "virtual LSM6DS3 (gyro offsets from the leading rest in both)\n\n| file | kind |",
                "Simulation et réalité : inclinaison RMS [°] sur les lignes en mouvement, enregistrement réel / sa "
                "trajectoire à travers le LSM6DS3 virtuel (offsets du gyromètre pris sur le repos initial des deux)\n\n"
                "| fichier | type |");
  for (const auto& s : specs) md << " " << s.name << msgText(" real / sim |", " réel / simulé |");
  md << "\n|---|---|";
  for (size_t k = 0; k < n; ++k) md << "---|";
  md << "\n";
  for (const auto& r : rows) {
    md << "| " << markdownCell(r.file) << " | " << markdownCell(r.kind) << " |";
    for (size_t k = 0; k < n; ++k) md << " " << num(r.real[k].tilt_rms_deg, 2) << " / " << num(r.sim[k].tilt_rms_deg, 2) << " |";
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
  std::string ranked;
  for (const auto& n : rankedFilters()) ranked += (ranked.empty() ? "" : ", ") + n;
  md << msgText("\nMeans per motion kind (real / sim, ratio sim/real) and Spearman's rho of the fused estimators (",
                "\nMoyennes par type de mouvement (réel / simulé, rapport simulé/réel) et rho de Spearman des filtres de "
                "fusion (")
     << ranked << msgText(") between sim and real\n\n| kind | files | rho |",
                          ") entre simulation et réalité\n\n| type | fichiers | rho |");
  for (const auto& s : specs) md << " " << s.name << " |";
  md << "\n|---|---|---|";
  for (size_t k = 0; k < n; ++k) md << "---|";
  md << "\n";
  double rho_all = std::nan("");
  for (const auto& g : groups) {
    // Means over the files scored on both sides (a recording with nothing scored is left out, never a 0).
    std::vector<double> real(n, 0), sim(n, 0);
    std::vector<size_t> scored(n, 0);
    size_t count = 0;
    for (const auto& r : rows)
      if (g == "all" || r.kind == g) {
        ++count;
        for (size_t k = 0; k < n; ++k)
          if (std::isfinite(r.real[k].tilt_rms_deg) && std::isfinite(r.sim[k].tilt_rms_deg))
            real[k] += r.real[k].tilt_rms_deg, sim[k] += r.sim[k].tilt_rms_deg, ++scored[k];
      }
    std::vector<double> fr, fs_;
    for (size_t k = 0; k < n; ++k) {
      const double c = scored[k] ? static_cast<double>(scored[k]) : NAN;
      real[k] /= c, sim[k] /= c;
      if (isFused(specs[k].name)) fr.push_back(real[k]), fs_.push_back(sim[k]);
    }
    const double rho = spearman(fs_, fr);
    if (g == "all") rho_all = rho;
    md << "| " << (g == "all" ? std::string(msgText("all", "tous")) : markdownCell(g)) << " | " << count << " | " << num(rho, 2)
       << " |";
    for (size_t k = 0; k < n; ++k)
      md << " " << num(real[k], 2) << " / " << num(sim[k], 2) << " (" << num(sim[k] / real[k], 2) << ") |";
    md << "\n";
  }
  return rho_all;
}

// The signals on the same trajectory: RMS of real - sim per axis.
void signalTable(std::ostream& md, const std::vector<FileResult>& rows) {
  md << msgText("\nSignals on the same trajectory: RMS of real - sim per axis after removing each sensor's constant offset "
                "(and the real signal's RMS), movement rows\n\n| file | gyro x, y, z [dps] | accel x, y, z [g] |\n|---|---|---|\n",
                "\nSignaux sur la même trajectoire : RMS de réel - simulé par axe, une fois retiré le décalage constant de "
                "chaque capteur (et RMS du signal réel), lignes en mouvement\n\n| fichier | gyromètre x ; y ; z [°/s] | "
                "accéléromètre x ; y ; z [g] |\n|---|---|---|\n");
  for (const auto& r : rows) {
    md << "| " << markdownCell(r.file) << " |";
    for (int a = 0; a < 6; ++a) {
      md << (a % 3 ? msgText(", ", " ; ") : " ") << num(r.signal_rms[a], a < 3 ? 1 : 3) << " ("
         << num(r.signal_real_rms[a], a < 3 ? 1 : 3) << ")";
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
  md << msgText("\nWithout a recording: the synthetic scenarios (", "\nSans enregistrement : les scénarios synthétiques (");
  for (size_t i = 0; i < hand_names.size(); ++i) md << (i ? ", " : "") << hand_names[i];
  md << msgText("), mean tilt RMS after calibration, against the real mean over the recordings\n\n| estimator | real | synthetic |\n|---|---|---|\n",
                "), inclinaison RMS moyenne après étalonnage, face à la moyenne réelle sur les enregistrements\n\n"
                "| estimateur | réel | synthétique |\n|---|---|---|\n");
  for (size_t k = 0; k < specs.size(); ++k) {
    double real = 0, scored = 0;
    for (const auto& r : rows)
      if (std::isfinite(r.real[k].tilt_rms_deg)) real += r.real[k].tilt_rms_deg, ++scored;
    real = scored > 0 ? real / scored : NAN;
    md << "| " << specs[k].name << " | " << num(real, 2) << " | " << num(syn[k], 2) << " |\n";
    if (isFused(specs[k].name)) fr.push_back(real), fs_.push_back(syn[k]);
  }
  md << msgText("\nRank correlation of the fused estimators, synthetic hand scenarios vs real: rho = ",
                "\nCorrélation des rangs des filtres de fusion, scénarios synthétiques de la main face au réel : rho = ")
     << num(spearman(fs_, fr), 3) << "\n";
}

void writeSimRealFiles(RunDir& dir, const std::vector<FileResult>& rows, const std::vector<EstimatorSpec>& specs,
                       const std::string& md) {
  std::ostringstream csv;
  csv << "file,kind,estimator,real_tilt_rms_deg,sim_tilt_rms_deg,real_tilt_max_deg,sim_tilt_max_deg\n";
  for (const auto& r : rows)
    for (size_t k = 0; k < specs.size(); ++k)
      csv << csvTextField(r.file) << "," << csvTextField(r.kind) << "," << specs[k].name << "," << fmt(r.real[k].tilt_rms_deg, 4) << ","
          << fmt(r.sim[k].tilt_rms_deg, 4) << "," << fmt(r.real[k].tilt_max_deg, 4) << "," << fmt(r.sim[k].tilt_max_deg, 4)
          << "\n";
  writeFile(dir.file("simreal.csv"), csv.str());
  writeFile(dir.file("simreal.md"), md);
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
  md << msgText("\nOverall rank correlation of the fused estimators, sim vs real: rho = ",
                "\nCorrélation des rangs des filtres de fusion sur l'ensemble, simulation et réalité : rho = ")
     << num(rho_all, 3) << "\n";
  if (o.synthetic) syntheticTable(md, rows, p, o.jobs);
  std::fputs(md.str().c_str(), stdout);
  if (!dir) return 0;
  writeSimRealFiles(*dir, rows, p.specs, md.str());
  dir->commit();
  std::printf(msgText("written: %s/simreal.csv, simreal.md\n", "écrits : %s/simreal.csv, simreal.md\n"),
              dir->finalPath().c_str());
  return 0;
}

}  // namespace imubench
