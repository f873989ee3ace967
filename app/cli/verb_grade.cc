// imubench grade: a class of students' sketches built and run on one scenario (the work is runGrade's,
// app/verbs/grade.cc).
#include <memory>

#include "app/cli/verbs.h"
#include "app/verbs/grade.h"

namespace imubench {

Verb addGradeVerb(CLI::App& app) {
  auto g = std::make_shared<GradeOptions>();
  CLI::App* grade = app.add_subcommand("grade", "Build and run every student's sketch of a class folder on a scenario; "
                                                "grade.csv, grade.md, grade.xlsx, index.html");
  grade->add_option("dir", g->dir, "The class: one folder per student (DIR/alice/alice.ino, DIR/bob/bob.ino, ...)")
      ->required();
  grade->add_option("--scenario", g->scenario, "Scenario file every sketch runs on (required without --worksheets)");
  grade->add_option("--set", g->sets, "Override a scenario key: key.path=value (e.g. 'outputs.serial={angles: {roll: "
                                      "roulis, pitch: tangage}}')");
  grade->add_option("--jobs", g->jobs, "Parallel runs (default: all cores)");
  grade->add_option("--lang", g->lang, "en or fr: every run's outputs.lang and the tables' headers (default: the "
                                       "scenario's)");
  grade->add_option("--out", g->out, "Output directory (grade.csv, grade.md, grade.xlsx, index.html, runs/NAME/)")
      ->required();
  grade->add_flag("--force", g->force, "Replace an existing non-empty output directory that imubench wrote");
  grade->add_flag("--worksheets", g->worksheets, "DIR holds the students' filled worksheets (DIR/NAME/worksheet.csv): "
                                                 "grade them against --key instead of building sketches");
  grade->add_option("--key", g->key, "With --worksheets: the answer keys imubench worksheet wrote (OUT/key)");
  return {grade, [g] { return runGrade(*g); }};
}

}  // namespace imubench
