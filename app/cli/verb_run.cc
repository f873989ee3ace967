// imubench run: a scenario through the whole pipeline into its run directory, and the summary printed.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/cli/verbs.h"
#include "app/pipeline/chip_reader.h"
#include "app/config/scenario.h"
#include "app/verbs/run.h"
#include "app/util/lang.h"

namespace imubench {

namespace {

struct RunArgs {
  std::string file, out, seed, duration, estimators, lang, sketch;
  std::vector<std::string> sets;
  bool force = false, no_video = false;
};

// A student's sketch: what it printed and how its mapped angles compare with the truth.
void sketchSummary(const Scenario& s, const RunResult& r) {
  const Lang L = s.lang;
  auto num = [L](double v, int d) { return std::isfinite(v) ? number(L, v, d) : std::string("—"); };
  const SimStats& st = r.stats;
  std::printf(tr(L, "  sketch         %s: %lld bytes of flash, %lld of RAM%s\n",
                 "  programme      %s : %lld octets de flash, %lld de RAM%s\n"),
              st.sketch_name.c_str(), st.sketch_flash_bytes, st.sketch_ram_bytes,
              st.sketch_cached ? tr(L, " (already built)", " (déjà compilé)") : "");
  std::printf(tr(L, "  serial.txt     %lld bytes, %zu lines (%zu with values: serial.csv)\n",
                 "  serial.txt     %lld octets, %zu lignes (%zu avec des valeurs : serial.csv)\n"),
              st.pil_uart_bytes, r.sketch.lines, r.sketch.value_lines);
  std::set<std::string> others;
  for (const auto& e : std::filesystem::directory_iterator(r.dir)) {
    const std::string n = e.path().filename().string();
    if (n[0] != '.' && n != "scenario.yaml" && n != "truth.csv" && n != "imu.csv" && n != "serial.txt") others.insert(n);
  }
  std::string list;
  for (const auto& n : others) list += (list.empty() ? "" : ", ") + n;
  std::printf("  %s\n", list.c_str());
  if (st.pil_period_s > 0)
    std::printf(tr(L, "loop: a pass that read the chip every %s ms (%s Hz)\n",
                   "boucle : un passage qui lit la puce toutes les %s ms (%s Hz)\n"),
                num(st.pil_period_s * 1e3, 2).c_str(), num(1 / st.pil_period_s, 1).c_str());
  if (!r.sketch.mapped) {
    std::printf(tr(L, "no printed label is mapped to an angle: add outputs.serial.angles to score it\n",
                   "aucune étiquette affichée n'est associée à un angle : ajoutez outputs.serial.angles pour l'évaluer\n"));
    return;
  }
  std::printf("%-8s %-16s %8s %10s %10s %12s\n", tr(L, "angle", "angle"), tr(L, "label", "étiquette"),
              tr(L, "lines", "lignes"), tr(L, "RMS", "RMS"), tr(L, "max", "max"), tr(L, "at rest RMS", "RMS au repos"));
  for (const auto& a : r.sketch.angles)
    std::printf("%-8s %-16s %8zu %9s° %9s° %11s°\n", a.axis.c_str(), a.label.c_str(), a.samples, num(a.rms_deg, 2).c_str(),
                num(a.max_deg, 2).c_str(), num(a.still_rms_deg, 2).c_str());
}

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
  for (const auto& w : r.stats.warnings) std::fprintf(stderr, tr(L, "imubench: warning: %s\n", "imubench : avertissement : %s\n"), w.c_str());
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
  const std::string cal = r.stats.calibration_end_s >= 0 ? tr(L, "calibration done at ", "étalonnage terminé à ") +
                                                               num(r.stats.calibration_end_s, 3) + " s"
                                                         : tr(L, "calibration not finished: the run ended first",
                                                              "étalonnage non terminé : la simulation a fini avant");
  if (!s.sketch.empty()) return sketchSummary(s, r), 0;
  std::printf(tr(L, "  estimates.csv  %zu rows (%zu estimators; firmware loop %s Hz on %s, %s)\n",
                 "  estimates.csv  %zu lignes (%zu estimateurs ; boucle du firmware à %s Hz sur %s, %s)\n"),
              r.estimate_rows, s.estimators.size(), num(s.loop_hz, 0).c_str(), loopClockName(s.clock), cal.c_str());
  // The other files as the directory has them (a plot gnuplot could not draw is not there).
  std::set<std::string> others;
  for (const auto& e : std::filesystem::directory_iterator(r.dir)) {
    const std::string n = e.path().filename().string();
    if (n[0] != '.' && n != "scenario.yaml" && n != "truth.csv" && n != "imu.csv" && n != "estimates.csv" &&
        n != "video.mp4")
      others.insert(n);
  }
  std::string list;
  for (const auto& n : others) list += (list.empty() ? "" : ", ") + n;
  std::printf("  %s\n", list.c_str());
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
      std::printf(tr(L, "%-14s not scored: %s\n", "%-14s non noté : %s\n"), e.name.c_str(), e.unscoredIn(L).c_str());
    else
      // No heading: a dash in the column, without the unit (its 3 bytes take one column: padded to 13 bytes).
      std::printf(std::isfinite(e.heading_rms_deg) ? "%-14s %9s° %9s° %11s°\n" : "%-14s %9s° %9s° %13s\n",
                  e.name.c_str(), num(e.tilt_rms_deg, 3).c_str(), num(e.tilt_max_deg, 3).c_str(),
                  num(e.heading_rms_deg, 3).c_str());
  std::printf(tr(L, "chip configuration (decoded from the registers the firmware wrote):\n%s",
                 "configuration de la puce (décodée des registres écrits par le firmware) :\n%s"),
              describeConfig(r.stats.chip, L).c_str());
  return 0;
}

}  // namespace

Verb addRunVerb(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", msgText("Run a scenario and write its run directory",
                                                    "Lancer un scénario et écrire son dossier de simulation"));
  run->add_option("scenario", a->file, msgText("Scenario file (scenarios/*.yaml)",
                                               "Fichier de scénario (scenarios/*.yaml)"))->required();
  run->add_option("--out", a->out, msgText("Run directory (default runs/<name>-<UTC timestamp>)",
                                           "Dossier de la simulation (par défaut runs/<nom>-<horodatage UTC>)"));
  run->add_option("--seed", a->seed, msgText("Override the scenario's seed (same as --set seed=N)",
                                             "Remplace la graine du scénario (comme --set seed=N)"));
  run->add_option("--duration", a->duration, msgText("Override duration_s (same as --set duration_s=S)",
                                                     "Remplace duration_s (comme --set duration_s=S)"));
  run->add_option("--set", a->sets, msgText("Override a scenario key: key.path=value (list items by index: motion.1.for_s=3)",
                                            "Remplace une clé du scénario : chemin.de.la.clé=valeur (éléments d'une liste par leur rang : motion.1.for_s=3)"));
  run->add_option("--estimators", a->estimators, msgText("Comma-separated estimators to run (default: the scenario's)",
                                                         "Estimateurs à faire tourner, séparés par des virgules (par défaut : ceux du scénario)"))
      ->check(estimatorList());
  run->add_option("--sketch", a->sketch, msgText("Run your own Arduino sketch (.ino or sketch folder) on the emulated Uno (same as "
                                                 "--set firmware.sketch=PATH; implies firmware.mode: pil)",
                                                 "Faire tourner votre propre programme Arduino (.ino ou dossier du programme) sur "
                                                 "l'Uno émulé (comme --set firmware.sketch=CHEMIN ; implique firmware.mode: pil)"));
  run->add_flag("--force", a->force, msgText("Replace an existing non-empty run directory",
                                             "Remplace un dossier de simulation existant et non vide"));
  run->add_flag("--no-video", a->no_video, msgText("Skip the video (no GL context is made)",
                                                   "Sans la vidéo (aucun contexte GL n'est créé)"));
  run->add_option("--lang", a->lang, msgText("en or fr: the report, HUD, plots, summary and messages (same as --set outputs.lang=...; "
                                             "default the scenario's, else LC_ALL/LC_MESSAGES/LANG)",
                                             "en ou fr : le rapport, l'incrustation vidéo, les courbes, le résumé et les messages "
                                             "(comme --set outputs.lang=... ; par défaut celle du scénario, sinon "
                                             "LC_ALL/LC_MESSAGES/LANG)"));
  return {run, [a] {
            if (!a->lang.empty()) a->sets.push_back("outputs.lang=" + a->lang);
            if (!a->sketch.empty()) a->sets.push_back(sketchSet(a->sketch));
            return cmdRun(a->file, a->out, a->force, a->no_video, a->sets, a->seed, a->duration, a->estimators);
          }};
}

}  // namespace imubench
