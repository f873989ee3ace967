// imubench worksheet: a class lab's worksheets and answer keys, one device per student (the work is runWorksheet's,
// app/verbs/worksheet.cc).
#include <memory>
#include <sstream>

#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/verbs/worksheet.h"

namespace imubench {

Verb addWorksheetVerb(CLI::App& app) {
  auto w = std::make_shared<WorksheetOptions>();
  auto sheets = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "worksheet", msgText("A class lab (TP): each student's worksheet (blank cells, their own device seeded from their name) and the teacher's answer key, from one scenario",
              "Un TP : la fiche de chaque élève (cases vides, son propre composant tiré d'après son nom) et le corrigé de l'enseignant, à partir d'un scénario"));
  cmd->add_option("scenario", w->scenario, msgText("Scenario file (e.g. scenarios/tp/s8_5_1_verification.yaml)",
              "Fichier de scénario (par exemple scenarios/tp/s8_5_1_verification.yaml)"))->required();
  cmd->add_option("--student", w->students, msgText("A student's name (repeatable); it seeds their device",
              "Le nom d'un élève (répétable) ; il donne la graine de son composant"));
  cmd->add_option("--class", w->class_file, msgText("The class list: one student name a line ('#' comments)",
              "La liste de la classe : un nom d'élève par ligne (commentaires après '#')"));
  cmd->add_option("--sheets", *sheets, msgText("The tables asked, comma-separated: verification, segments, calibration, range (default: every table of the run that has answer cells)",
              "Les tableaux demandés, séparés par des virgules : `verification`, `segments`, `calibration`, `range` (par défaut : chaque tableau de la simulation qui a des cases à remplir)"));
  cmd->add_option("--set", w->sets, msgText("Override a scenario key: key.path=value (not seed: it is each student's)",
              "Remplace une clé du scénario : chemin.de.la.clé=valeur (pas `seed` : la graine est celle de chaque élève)"));
  cmd->add_option("--lang", w->lang, msgText("en or fr: the worksheets', the runs' and the messages' language (default: the scenario's)",
              "en ou fr : la langue des fiches, des simulations et des messages (par défaut : celle du scénario)"));
  cmd->add_option("--jobs", w->jobs, msgText("Parallel runs (default: all cores)",
              "Simulations en parallèle (par défaut : tous les cœurs)"));
  cmd->add_option("--out", w->out, msgText("Output directory (class.csv, students/NAME/, key/NAME/)",
              "Dossier de sortie (class.csv, students/NOM/, key/NOM/)"))->required();
  cmd->add_flag("--force", w->force, msgText("Replace an existing non-empty output directory that imubench wrote",
              "Remplace un dossier de sortie existant et non vide écrit par imubench"));
  auto no_video = std::make_shared<bool>(false);
  cmd->add_flag("--no-video", *no_video, msgText("No video.mp4 for anyone, whatever the scenario says",
              "Pas de video.mp4, pour personne, quoi que dise le scénario"));
  return {cmd, [w, sheets, no_video] {
            std::istringstream in(*sheets);
            for (std::string s; std::getline(in, s, ',');)
              if (!s.empty()) w->sheets.push_back(s);
            w->video = !*no_video;
            return runWorksheet(*w);
          }};
}

}  // namespace imubench
