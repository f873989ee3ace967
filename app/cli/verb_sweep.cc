// imubench sweep: a parameter grid over seeds, in parallel (the work is runSweep's, app/verbs/batch.cc).
#include <memory>

#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/verbs/batch.h"

namespace imubench {

Verb addSweepVerb(CLI::App& app) {
  auto sw = std::make_shared<SweepOptions>();
  CLI::App* sweep = app.add_subcommand("sweep", msgText("Run a parameter grid over seeds in parallel; sweep.csv, sweep.png, best value",
                                                        "Balayer une grille de valeurs d'un paramètre sur plusieurs graines, en parallèle : sweep.csv, sweep.png, meilleure valeur"));
  sweep->add_option("scenario", sw->scenario, msgText("Scenario file", "Fichier de scénario"))->required();
  sweep->add_option("--param", sw->param, msgText("key.path=lo:hi:n (e.g. estimators.complementary.alpha=0.90:0.999:20)",
                                                  "chemin.de.la.clé=min:max:n (par exemple estimators.complementary.alpha=0.90:0.999:20)"))->required();
  sweep->add_option("--seeds", sw->seeds, msgText("Seeds per value (1..N)", "Graines par valeur (1..N)"));
  sweep->add_option("--jobs", sw->jobs, msgText("Parallel runs (default: all cores)",
                                                "Simulations en parallèle (par défaut : tous les cœurs)"));
  sweep->add_option("--metric", sw->metric, msgText("tilt_rms_deg (default), tilt_max_deg, heading_rms_deg, total_rms_deg, final_tilt_deg; "
                                                  "roll_rms_deg, pitch_rms_deg, yaw_rms_deg (a sketch's printed angles)",
                                                  "tilt_rms_deg (par défaut), tilt_max_deg, heading_rms_deg, total_rms_deg, "
                                                  "final_tilt_deg ; roll_rms_deg, pitch_rms_deg, yaw_rms_deg (les angles "
                                                  "qu'affiche un programme)"));
  sweep->add_option("--out", sw->out, msgText("Output directory (default runs/sweep-<name>-<UTC timestamp>)",
                                              "Dossier de sortie (par défaut runs/sweep-<nom>-<horodatage UTC>)"));
  sweep->add_flag("--force", sw->force, msgText("Replace an existing non-empty output directory",
                                                "Remplace un dossier de sortie existant et non vide"));
  sweep->add_option("--sketch", sw->sketch, msgText("Every run runs this Arduino sketch (.ino or folder) on the emulated Uno "
                  "(--set firmware.sketch=PATH); it is compiled once",
                  "Chaque simulation fait tourner ce programme Arduino (.ino ou dossier) sur l'Uno émulé "
                  "(--set firmware.sketch=CHEMIN) ; il est compilé une seule fois"));
  sweep->add_option("--set", sw->sets, msgText("Override a scenario key in every run: key.path=value (not the swept key)",
                                               "Remplace une clé du scénario dans chaque simulation : chemin.de.la.clé=valeur (pas la clé balayée)"));
  sweep->add_option("--lang", sw->lang, msgText("en or fr: every run's outputs.lang, and the messages (default: the scenario's)",
                                                "en ou fr : outputs.lang de chaque simulation, et les messages (par défaut : celle du scénario)"));
  return {sweep, [sw] { return runSweep(*sw); }};
}

}  // namespace imubench
