#include "app/verbs/score.h"

#include <nlohmann/json.hpp>

#include "app/outputs/markdown_html.h"
#include "app/pipeline/serial_table.h"  // csvTextField

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/outputs/csv.h"
#include "app/verbs/replay.h"
#include "app/util/parallel.h"
#include "app/util/run_dir.h"
#include "app/util/text.h"
#include "app/config/scenario.h"

namespace fs = std::filesystem;

namespace imubench {

std::vector<EstimatorSpec> resolveEstimatorList(const std::string& estimators, const std::vector<std::string>& sets_in,
                                                std::string* yaml) {
  std::vector<std::string> sets;
  if (!estimators.empty()) sets.push_back("estimators=[" + estimators + "]");
  for (const auto& s : sets_in) {
    if (s.rfind("estimators", 0) != 0)
      throw ScenarioError("--set " + s +
                          msgText(": only estimators.* keys apply here (e.g. estimators.madgwick.beta=0.05)",
                                  ": seules les clés estimators.* s'appliquent ici (par ex. "
                                  "estimators.madgwick.beta=0.05)"));
    sets.push_back(s);
  }
  const Scenario sc = parseScenario("name: score\ndescription: score\nduration_s: 1\nsetup: table\nmotion: []\n", "score", sets);
  if (yaml) {
    const std::string full = toYaml(sc);
    const auto at = full.find("estimators:");
    *yaml = full.substr(at, full.find("\noutputs:") - at + 1);
  }
  return sc.estimators;
}

namespace {

bool isReplayFile(const fs::path& p) {
  const std::string n = p.filename().string();
  auto ends = [&](const char* s) {
    const size_t k = std::strlen(s);
    return n.size() > k && n.compare(n.size() - k, k, s) == 0;
  };
  return ends(".csv") || ends(".csv.gz");
}

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "not scored";  // never a perfect 0.00
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", decimals, v);
  return b;
}

}  // namespace

std::vector<ScoreRow> scoreFolder(const ScoreOptions& o, std::vector<EstimatorSpec>* specs_out, std::string* yaml) {
  const std::vector<EstimatorSpec> specs = resolveEstimatorList(o.estimators, o.sets, yaml);
  const HeadingAlign align = parseHeadingAlign(o.heading_align);
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec)) throw ReplayError(o.dir + msgText(": not a directory", ": n'est pas un dossier"));
  // Every .csv and .csv.gz of the folder is scored: one that is not a regular file (a FIFO, a directory, a link to
  // nothing) is refused with exit 2, never skipped, so that the mean is always over every file the folder holds.
  for (const auto& e : fs::directory_iterator(o.dir, ec)) {
    if (!isReplayFile(e.path())) continue;
    try {
      requireRegularFile(e.path().string(), msgText("CSV log", "journal CSV"));
    } catch (const TextFileError& err) {
      throw ReplayError(std::string(err.what()) + msgText("; score reads every .csv and .csv.gz of the folder",
                                                          " ; score lit chaque .csv et .csv.gz du dossier"));
    }
    files.push_back(e.path());
  }
  if (ec)
    throw ReplayError(o.dir + msgText(": cannot list: ", ": impossible d'en lister le contenu : ") + ec.message());
  if (files.empty()) throw ReplayError(o.dir + msgText(": no .csv or .csv.gz file", ": aucun fichier .csv ou .csv.gz"));
  std::sort(files.begin(), files.end());
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);

  std::vector<ScoreRow> rows(files.size());
  parallelFor(files.size(), o.jobs, [&](size_t i) {
    const std::string path = files[i].string();
    const std::vector<ReplaySample> samples = readReplaySamples(path);
    const ReplayTruth truth = readReplayTruth(path, o.mask);
    if (!truth.present)
      throw ReplayError(path + msgText(": no truth (true_q_w, true_q_x, true_q_y, true_q_z columns)",
                                       ": pas de vérité (colonnes true_q_w, true_q_x, true_q_y, true_q_z)"));
    if (truth.q.size() != samples.size()) throw std::logic_error(path + ": truth and sample rows differ");
    const std::vector<ImuQuaternion> q = runEstimators(samples, specs, o.rate_hz);
    ScoreRow& r = rows[i];
    r.file = files[i].filename().string();
    r.scored_rows = truth.scored_rows;
    r.truth_nan_rows = truth.nan_rows;
    r.scores = scoreAgainstTruth(samples, q, names, truth, align, nullptr);
  });
  if (specs_out) *specs_out = specs;
  return rows;
}

int runScore(const ScoreOptions& o) {
  std::vector<EstimatorSpec> specs;
  std::string yaml;
  std::unique_ptr<RunDir> out;  // refused before the work if it exists and is not empty
  if (!o.out.empty()) out = std::make_unique<RunDir>(o.out, o.force);
  const std::vector<ScoreRow> rows = scoreFolder(o, &specs, &yaml);
  const size_t n = specs.size();
  const bool heading = parseHeadingAlign(o.heading_align) != HeadingAlign::kNone;
  // The means and the worst over the files that were scored (a file with nothing scored is left out, and said).
  std::vector<double> mean(n, 0), worst(n, 0), hmean(n, 0);
  std::vector<size_t> scored(n, 0);
  for (const auto& r : rows)
    for (size_t k = 0; k < n; ++k) {
      if (!std::isfinite(r.scores[k].tilt_rms_deg)) continue;
      ++scored[k];
      mean[k] += r.scores[k].tilt_rms_deg;
      hmean[k] += r.scores[k].heading_rms_deg;
      worst[k] = std::max(worst[k], r.scores[k].tilt_rms_deg);
    }
  for (size_t k = 0; k < n; ++k) {
    mean[k] = scored[k] ? mean[k] / static_cast<double>(scored[k]) : NAN;
    hmean[k] = scored[k] ? hmean[k] / static_cast<double>(scored[k]) : NAN;
    if (!scored[k]) worst[k] = NAN;
  }
  for (const auto& r : rows)
    if (!rows.empty() && n > 0 && !std::isfinite(r.scores[0].tilt_rms_deg))
      std::fprintf(stderr,
                   msgText("imubench: warning: %s: nothing scored (no row with a truth%s): left out of the means\n",
                           "imubench : avertissement : %s: rien n'est noté (aucune ligne avec une vérité%s) : fichier "
                           "exclu des moyennes\n"),
                   r.file.c_str(), o.mask == "none" ? "" : msgText(" inside the mask", " dans le masque"));
  // Markdown (also printed).
  std::ostringstream md;
  // In the messages' language (score has no run of its own): under French the words and the decimal comma.
  const Lang L = messageLang();
  auto num = [L](double v, int d) { return L == Lang::fr ? number(L, v, d) : fmt(v, d); };
  md << tr(L, "Inclination RMS [deg] per file (rows with a finite truth", "Inclinaison RMS [°] par fichier (lignes avec une vérité finie")
     << (rows.empty() || o.mask == "none" ? "" : tr(L, " and the mask", " et le masque"))
     << tr(L, "), replay at ", "), rejouées à ") << num(o.rate_hz, 3) << " Hz\n\n| " << tr(L, "file", "fichier") << " | "
     << tr(L, "scored rows", "lignes notées") << " |";
  for (const auto& s : specs) md << " " << s.name << " |";
  md << "\n|---|---|";
  for (size_t k = 0; k < n; ++k) md << "---|";
  md << "\n";
  for (const auto& r : rows) {
    md << "| " << markdownCell(r.file) << " | " << r.scored_rows << " |";
    for (size_t k = 0; k < n; ++k) md << " " << num(r.scores[k].tilt_rms_deg, 2) << " |";
    md << "\n";
  }
  md << "| **" << tr(L, "mean", "moyenne") << "** | |";
  for (size_t k = 0; k < n; ++k) md << " **" << num(mean[k], 2) << "** |";
  md << "\n| " << tr(L, "worst", "pire") << " | |";
  for (size_t k = 0; k < n; ++k) md << " " << num(worst[k], 2) << " |";
  md << "\n";
  if (heading) {
    md << "| " << tr(L, "heading RMS, mean (", "cap RMS, moyenne (alignement ") << o.heading_align
       << tr(L, " alignment) | |", ") | |");
    for (size_t k = 0; k < n; ++k) md << " " << num(hmean[k], 2) << " |";
    md << "\n";
  }
  std::fputs(md.str().c_str(), stdout);
  if (!out) return 0;
  RunDir& dir = *out;
  {
    std::vector<std::string> cols = {"file", "scored_rows", "truth_nan_rows"};
    for (const auto& s : specs) {
      cols.push_back(s.name + "_tilt_rms_deg");
      cols.push_back(s.name + "_tilt_max_deg");
      if (heading) cols.push_back(s.name + "_heading_rms_deg");
    }
    std::ostringstream csv;
    for (size_t c = 0; c < cols.size(); ++c) csv << (c ? "," : "") << cols[c];
    csv << "\n";
    for (const auto& r : rows) {
      csv << csvTextField(r.file) << "," << r.scored_rows << "," << r.truth_nan_rows;  // RFC 4180, no formula
      auto cell = [](double v) { return std::isfinite(v) ? fmt(v, 4) : std::string(); };  // not scored: empty
      for (const auto& s : r.scores) {
        csv << "," << cell(s.tilt_rms_deg) << "," << cell(s.tilt_max_deg);
        if (heading) csv << "," << cell(s.heading_rms_deg);
      }
      csv << "\n";
    }
    writeFile(dir.file("score.csv"), csv.str());
    writeFile(dir.file("score.md"), md.str());
    std::ostringstream y;
    y << "dir: " << o.dir << "\nrate_hz: " << fmt(o.rate_hz, 6) << "\nmask: " << (o.mask.empty() ? "auto" : o.mask)
      << "\nheading_align: " << o.heading_align << "\nfiles:\n";
    for (const auto& r : rows) y << "  - " << nlohmann::json(r.file).dump() << "\n";  // a JSON string is YAML
    y << yaml;
    writeFile(dir.file("score.yaml"), y.str());
  }
  dir.commit();
  std::printf(msgText("written: %s/score.csv, score.md, score.yaml\n", "écrits : %s/score.csv, score.md, score.yaml\n"),
              dir.finalPath().c_str());
  return 0;
}

}  // namespace imubench
