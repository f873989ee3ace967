// imubench score: every replay CSV with a truth in a folder scored, one row per file.
#include <memory>

#include "app/cli/cli_lang.h"
#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/verbs/score.h"

namespace imubench {

Verb addScoreVerb(CLI::App& app) {
  auto sc = std::make_shared<ScoreOptions>();
  CLI::App* score = app.add_subcommand("score", msgText("Score every replay CSV (.csv/.csv.gz with a truth) of a folder: one row per file",
                                                        "Noter chaque enregistrement CSV (.csv/.csv.gz avec une vérité) d'un dossier : une ligne par fichier"));
  score->add_option("dir", sc->dir, msgText("Folder of CSV or .csv.gz files with true_q_w..true_q_z",
                                            "Dossier de fichiers CSV ou .csv.gz avec true_q_w..true_q_z"))->required();
  score->add_option("--rate", sc->rate_hz, msgText("Sample rate of the logs [Hz]",
                                                   "Fréquence d'échantillonnage des enregistrements [Hz]"))->required()->check(CLI::Range(0.1, 100000.0));
  score->add_option("--estimators", sc->estimators, msgText("Comma-separated estimators (default: all)",
                                                            "Estimateurs séparés par des virgules (par défaut : tous)"))
      ->check(estimatorList());
  score->add_option("--set", sc->sets, msgText("An estimator parameter: estimators.NAME.KEY=value",
                                               "Un paramètre d'estimateur : estimators.NOM.CLÉ=valeur"));
  score->add_option("--mask", sc->mask, msgText("As replay's --mask", "Comme --mask de replay"));
  score->add_option("--heading-align", sc->heading_align, msgText("As replay's --heading-align",
                                                                  "Comme --heading-align de replay"));
  score->add_option("--jobs", sc->jobs, msgText("Files scored in parallel",
                                                "Fichiers notés en parallèle"))->check(CLI::Range(1, 64));
  score->add_option("--out", sc->out, msgText("Also write score.csv, score.md, score.yaml here",
                                              "Écrit aussi score.csv, score.md et score.yaml dans ce dossier"));
  score->add_flag("--force", sc->force, msgText("Replace an existing non-empty output directory",
                                                "Remplace un dossier de sortie existant et non vide"));
  addMessageLangOption(score);
  return {score, [sc] { return runScore(*sc); }};
}

}  // namespace imubench
