// imubench grade: a class of students' sketches built and run on one scenario (the work is runGrade's,
// app/verbs/grade.cc).
#include <memory>

#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/verbs/grade.h"

namespace imubench {

Verb addGradeVerb(CLI::App& app) {
  auto g = std::make_shared<GradeOptions>();
  CLI::App* grade = app.add_subcommand("grade", msgText("Build and run every student's sketch of a class folder on a scenario, or grade their filled worksheets; grade.csv, grade.md, grade.xlsx, index.html",
              "Compiler et lancer le programme de chaque élève d'un dossier de classe sur un scénario, ou noter leurs fiches remplies : grade.csv, grade.md, grade.xlsx, index.html"));
  grade->add_option("dir", g->dir, msgText("The class: one folder per student (DIR/alice/alice.ino, DIR/bob/bob.ino, ...)",
              "La classe : un dossier par élève (DIR/alice/alice.ino, DIR/bob/bob.ino, ...)"))
      ->required();
  grade->add_option("--scenario", g->scenario, msgText("Scenario file every sketch runs on (required without --worksheets)",
              "Fichier de scénario sur lequel tourne chaque programme (obligatoire sans --worksheets)"));
  grade->add_option("--set", g->sets, msgText("Override a scenario key: key.path=value (e.g. 'outputs.serial={angles: {roll: roulis, pitch: tangage}}')",
              "Remplace une clé du scénario : chemin.de.la.clé=valeur (par exemple 'outputs.serial={angles: {roll: roulis, pitch: tangage}}')"));
  grade->add_option("--jobs", g->jobs, msgText("Parallel runs (default: all cores)",
              "Simulations en parallèle (par défaut : tous les cœurs)"));
  grade->add_option("--lang", g->lang, msgText("en or fr: every run's outputs.lang, the tables' headers and the messages (default: the scenario's)",
              "en ou fr : outputs.lang de chaque simulation, les en-têtes des tableaux et les messages (par défaut : celle du scénario)"));
  grade->add_option("--out", g->out, msgText("Output directory (grade.csv, grade.md, grade.xlsx, index.html, runs/NAME/)",
              "Dossier de sortie (grade.csv, grade.md, grade.xlsx, index.html, runs/NOM/)"))
      ->required();
  grade->add_flag("--force", g->force, msgText("Replace an existing non-empty output directory that imubench wrote",
              "Remplace un dossier de sortie existant et non vide écrit par imubench"));
  grade->add_flag("--worksheets", g->worksheets, msgText("DIR holds the students' filled worksheets (DIR/NAME/worksheet.csv): grade them against --key instead of building sketches",
              "DIR contient les fiches remplies des élèves (DIR/NOM/worksheet.csv) : les noter d'après --key au lieu de compiler des programmes"));
  grade->add_option("--key", g->key, msgText("With --worksheets: the answer keys imubench worksheet wrote (OUT/key)",
              "Avec --worksheets : les corrigés écrits par imubench worksheet (OUT/key)"));
  return {grade, [g] { return runGrade(*g); }};
}

}  // namespace imubench
