// imubench campaign: devices x scenarios x a parameter grid, run here, planned for GNU parallel or Slurm, or collected.
#include <memory>

#include "app/cli/cli_lang.h"
#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/verbs/campaign.h"

namespace imubench {

Verb addCampaignVerb(CLI::App& app) {
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* c = app.add_subcommand(
      "campaign", msgText("Devices x scenarios x parameters: percentiles and yield; run here, or planned for GNU parallel "
                          "or Slurm and collected",
                          "Composants × scénarios × paramètres : centiles et rendement ; lancée ici, ou planifiée pour "
                          "GNU parallel ou Slurm puis réunie"));
  c->add_option("spec", o->spec, msgText("The campaign's YAML file (scenarios, set, param, estimators, devices, metric, pass)",
                                         "Le fichier YAML de la campagne (scenarios, set, param, estimators, devices, metric, pass)"));
  c->add_option("--jobs", o->jobs, msgText("Runs in parallel here (default: all cores); with --plan, Slurm's running tasks at once (default 64)",
                                           "Simulations en parallèle ici (par défaut : tous les cœurs) ; avec --plan, tâches Slurm simultanées (64 par défaut)"))
      ->check(CLI::Range(1, 100000));
  c->add_option("--out", o->out, msgText("The results' folder (default runs/campaign-<UTC timestamp>)",
                                         "Le dossier des résultats (par défaut runs/campaign-<horodatage UTC>)"));
  c->add_flag("--force", o->force, msgText("Replace an existing non-empty output folder", "Remplace un dossier de sortie existant et non vide"));
  c->add_option("--plan", o->plan, msgText("Write the runs for an engine into this folder (jobs.txt, slurm.sbatch), run nothing",
                                           "Écrit les simulations pour un ordonnanceur dans ce dossier (jobs.txt, slurm.sbatch), sans rien lancer"));
  c->add_option("--chunk", o->chunk, msgText("With --plan: runs per Slurm array task (default: at most 1000 tasks)",
                                             "Avec --plan : simulations par tâche Slurm (par défaut : au plus 1000 tâches)"))
      ->check(CLI::Range(1, 10000000));
  c->add_option("--collect", o->collect, msgText("Merge a plan's finished runs (DIR/runs/K) into --out; retry.txt lists the others",
                                                 "Réunit les simulations finies d'un plan (DIR/runs/K) dans --out ; retry.txt liste les autres"));
  c->add_option("--run", o->run, msgText("One run of the spec (jobs.txt's lines), into --out", "Une simulation de la campagne (les lignes de jobs.txt), dans --out"))
      ->check(CLI::Range(0LL, 100000000LL));
  c->add_option("--lang", o->lang, msgText("en or fr: campaign.md, index.html, the plots and the messages",
                                           "en ou fr : campaign.md, index.html, les courbes et les messages"))
      ->check(CLI::IsMember({"en", "fr"}));
  return {c, [o] { return runCampaign(*o); }};
}

}  // namespace imubench
