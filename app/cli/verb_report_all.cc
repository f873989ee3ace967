// imubench report-all: the whole catalogue, the estimator x scenario table (the work is runCatalogue's).
#include <memory>

#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/verbs/batch.h"
#include "app/pipeline/simulate.h"

namespace imubench {

Verb addReportAllVerb(CLI::App& app) {
  auto cat = std::make_shared<CatalogueOptions>();
  cat->dir = imubenchHome() + "/scenarios";
  CLI::App* report_all = app.add_subcommand("report-all", msgText("Run the whole catalogue: estimator x scenario tilt RMS table",
                                                                  "Lancer tout le catalogue : tableau des RMS d'inclinaison, estimateur × scénario"));
  report_all->add_option("--dir", cat->dir, msgText("Scenario folder", "Dossier des scénarios"));
  report_all->add_option("--jobs", cat->jobs, msgText("Parallel runs (default: all cores)",
                                                      "Simulations en parallèle (par défaut : tous les cœurs)"));
  report_all->add_option("--out", cat->out, msgText("Also write the Markdown table to this file",
                                                    "Écrit aussi le tableau Markdown dans ce fichier"));
  report_all->add_option("--runs", cat->runs, msgText("Also keep every run's directory (no video) here, with index.html",
                                                      "Garde aussi le dossier de chaque simulation (sans vidéo) ici, avec index.html"));  // issue 16
  report_all->add_flag("--force", cat->force, msgText("Replace an existing non-empty --runs directory",
                                                      "Remplace un dossier --runs existant et non vide"));  // issue 16
  report_all->add_option("--sketch", cat->sketch, msgText("Every run runs this Arduino sketch (.ino or folder) on the emulated Uno "
                  "(--set firmware.sketch=PATH); it is compiled once",
                  "Chaque simulation fait tourner ce programme Arduino (.ino ou dossier) sur l'Uno émulé "
                  "(--set firmware.sketch=CHEMIN) ; il est compilé une seule fois"));
  report_all->add_option("--lang", cat->lang, msgText("en or fr: every run's outputs.lang, and the messages (default: the scenario's)",
                                                      "en ou fr : outputs.lang de chaque simulation, et les messages (par défaut : celle du scénario)"));
  return {report_all, [cat] { return runCatalogue(*cat); }};
}

}  // namespace imubench
