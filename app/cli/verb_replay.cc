// imubench replay: logged samples (CSV) through the firmware estimators, scored when the log has a truth.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/verbs.h"
#include "app/config/scenario.h"
#include "app/util/lang.h"
#include "app/verbs/replay.h"

namespace imubench {

namespace {

struct ReplayArgs {
  std::string in, out, estimators;
  double rate = 0;
  std::vector<std::string> sets;
  bool force = false;
  std::string align = "none";
  std::string lang;
  ReplayOptions opt;
};

int cmdReplay(const std::string& input, double rate, const std::string& estimators, const std::vector<std::string>& sets_in,
              const std::string& out, bool force, const ReplayOptions& ro, const std::string& lang_arg) {
  Lang L = langFromEnvironment();
  if (!lang_arg.empty() && !parseLang(lang_arg, L)) throw ScenarioError("--lang " + lang_arg + ": expected en or fr");
  auto num = [L](double v, int d) { return number(L, v, d); };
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
  std::printf(tr(L, "replay: %zu samples at %s Hz through %zu estimators\nrun directory: %s\n  estimates.csv\n  replay.yaml\n",
                 "replay : %zu échantillons à %s Hz passés dans %zu estimateurs\ndossier du rejeu : %s\n  estimates.csv\n"
                 "  replay.yaml\n"),
              r.rows, (L == Lang::fr ? significant(L, rate, 9) : num(rate, 3)).c_str(), sc.estimators.size(), r.dir.c_str());
  if (r.scored) {
    const std::string mask = r.truth.mask_column.empty() ? "" : " " + r.truth.mask_column;
    std::printf(tr(L, "  errors.csv, metrics.json: %lld rows scored against the truth (%lld without a truth, %lld outside the mask%s)\n",
                   "  errors.csv, metrics.json : %lld lignes comparées aux angles vrais (%lld sans valeur vraie, %lld hors du "
                   "masque%s)\n"),
                r.truth.scored_rows, r.truth.nan_rows, r.truth.masked_rows, mask.c_str());
    std::printf("%-14s %10s %10s\n", tr(L, "estimator", "estimateur"), tr(L, "tilt RMS", "incl. RMS"),
                tr(L, "tilt max", "incl. max"));
    const bool masked = !r.truth.mask_column.empty();
    for (const auto& e : r.scores)
      if (e.samples == 0)
        std::printf(tr(L, "%-14s not scored: no row with a truth%s and a finite estimate\n",
                       "%-14s non évalué : aucune ligne avec une valeur vraie%s et une estimation finie\n"),
                    e.name.c_str(), masked ? tr(L, " inside the mask", " dans le masque") : "");
      else
        std::printf("%-14s %9s° %9s°\n", e.name.c_str(), num(e.tilt_rms_deg, 3).c_str(), num(e.tilt_max_deg, 3).c_str());
    for (const auto& e : r.scores)
      if (e.samples == 0) {
        std::fprintf(stderr, tr(L, "imubench: warning: nothing scored: no row of %s has a truth%s\n",
                                "imubench : avertissement : rien n'est évalué : aucune ligne de %s n'a de valeur vraie%s\n"),
                     input.c_str(), masked ? tr(L, " inside the mask", " dans le masque") : "");
        break;
      }
  }
  return 0;
}

}  // namespace

Verb addReplayVerb(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* replay = app.add_subcommand("replay", msgText("Run logged samples (CSV) through the firmware estimators",
              "Rejouer des échantillons enregistrés (CSV) dans les estimateurs du firmware"));
  replay->add_option("--input", a->in, msgText("CSV with t_s, gyro_x_dps, gyro_y_dps, gyro_z_dps, acc_x_g, acc_y_g, acc_z_g",
              "CSV avec t_s, gyro_x_dps, gyro_y_dps, gyro_z_dps, acc_x_g, acc_y_g, acc_z_g"))
      ->required();
  replay->add_option("--rate", a->rate, msgText("Sample rate of the log [Hz] (dt = 1 / rate)",
              "Fréquence d'échantillonnage de l'enregistrement [Hz] (dt = 1 / fréquence)"))->required()->check(CLI::Range(0.1, 100000.0));
  replay->add_option("--estimators", a->estimators, msgText("Comma-separated estimators (default: all)",
              "Estimateurs séparés par des virgules (par défaut : tous)"))
      ->check(estimatorList());
  replay->add_option("--set", a->sets, msgText("An estimator parameter: estimators.NAME.KEY=value",
              "Un paramètre d'estimateur : estimators.NOM.CLÉ=valeur"));
  replay->add_option("--out", a->out, msgText("Output directory",
              "Dossier de sortie"))->required();
  replay->add_flag("--force", a->force, msgText("Replace an existing non-empty output directory",
              "Remplace un dossier de sortie existant et non vide"));
  replay->add_option("--mask", a->opt.mask, msgText("Truth rows scored where this 0/1 column is 1 (default: movement if present; none)",
              "Lignes de vérité notées là où cette colonne 0/1 vaut 1 (par défaut : movement s'il existe ; none : toutes)"));
  replay->add_option("--heading-align", a->align, msgText("Score heading/total too, after aligning it: none (default), first, mean",
              "Note aussi le cap et l'erreur totale, après alignement du cap : none (par défaut), first, mean"));
  replay->add_option("--lang", a->lang, msgText("en or fr: what it prints (default LC_ALL/LC_MESSAGES/LANG)",
              "en ou fr : ce qu'il affiche (par défaut LC_ALL/LC_MESSAGES/LANG)"))
      ->check(CLI::IsMember({"en", "fr"}));
  replay->get_option("--rate")->check(finiteNumber());
  return {replay, [a] {
            a->opt.align = parseHeadingAlign(a->align);
            return cmdReplay(a->in, a->rate, a->estimators, a->sets, a->out, a->force, a->opt, a->lang);
          }};
}

}  // namespace imubench
