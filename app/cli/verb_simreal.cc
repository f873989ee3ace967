// imubench simreal: sim vs real, every recording of a folder replayed and its trajectory run through the bench.
#include <memory>

#include "app/cli/cli_lang.h"
#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/verbs/simreal.h"

namespace imubench {

namespace {

struct SimRealArgs {
  SimRealOptions sr;
  bool no_synthetic = false;
};

}  // namespace

Verb addSimRealVerb(CLI::App& app) {
  auto a = std::make_shared<SimRealArgs>();
  SimRealOptions& sr = a->sr;
  CLI::App* simreal = app.add_subcommand(
      "simreal", msgText("Sim vs real: every recording of a folder replayed and its trajectory run through the bench, side by side",
                         "Simulation et réalité : chaque enregistrement d'un dossier rejoué, et sa trajectoire simulée par le banc, côte à côte"));
  simreal->add_option("dir", sr.dir, msgText("Folder of recordings (.csv/.csv.gz with t_s, gyro, acc, true_q_*, true_pos_*, movement)",
                                             "Dossier d'enregistrements (.csv/.csv.gz avec t_s, gyro, acc, true_q_*, true_pos_*, movement)"))
      ->required();
  simreal->add_option("--estimators", sr.estimators, msgText("Comma-separated estimators (default: all)",
                                                             "Estimateurs séparés par des virgules (par défaut : tous)"))
      ->check(estimatorList());
  simreal->add_option("--set", sr.sets, msgText("estimators.NAME.KEY=value, or a key of the simulated runs (chip.errors.*, physics.*)",
                                                "estimators.NOM.CLÉ=valeur, ou une clé des simulations (chip.errors.*, physics.*)"));
  simreal->add_option("--kinds", sr.kinds, msgText("CSV of file,kind (default: DIR/kinds.csv if present)",
                                                   "CSV file,kind (par défaut : DIR/kinds.csv s'il existe)"));
  simreal->add_option("--cutoff", sr.cutoff_hz, msgText("Smoothing of the recorded trajectory [Hz]",
                                                        "Lissage de la trajectoire enregistrée [Hz]"))->check(CLI::Range(0.0, 1000.0));
  simreal->add_option("--jobs", sr.jobs, msgText("Recordings in parallel",
                                                 "Enregistrements traités en parallèle"))->check(CLI::Range(1, 64));
  simreal->add_option("--out", sr.out, msgText("Also write simreal.csv and simreal.md here",
                                               "Écrit aussi simreal.csv et simreal.md dans ce dossier"));
  simreal->add_flag("--force", sr.force, msgText("Replace an existing non-empty output directory",
                                                 "Remplace un dossier de sortie existant et non vide"));
  simreal->add_flag("--no-synthetic", a->no_synthetic, msgText("Skip the synthetic hand_*.yaml scenarios' ranking",
                                                               "Sans le classement sur les scénarios synthétiques hand_*.yaml"));
  addMessageLangOption(simreal);
  return {simreal, [a] {
            a->sr.synthetic = !a->no_synthetic;
            return runSimReal(a->sr);
          }};
}

}  // namespace imubench
