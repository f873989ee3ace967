// imubench worksheet: a class lab's worksheets and answer keys, one device per student (the work is runWorksheet's,
// app/verbs/worksheet.cc).
#include <memory>
#include <sstream>

#include "app/cli/verbs.h"
#include "app/verbs/worksheet.h"

namespace imubench {

Verb addWorksheetVerb(CLI::App& app) {
  auto w = std::make_shared<WorksheetOptions>();
  auto sheets = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "worksheet", "A class lab (TP): each student's worksheet (blank cells, their own device seeded from their name) "
                   "and the teacher's answer key, from one scenario");
  cmd->add_option("scenario", w->scenario, "Scenario file (e.g. scenarios/tp/s8_5_1_verification.yaml)")->required();
  cmd->add_option("--student", w->students, "A student's name (repeatable); it seeds their device");
  cmd->add_option("--class", w->class_file, "The class list: one student name a line ('#' comments)");
  cmd->add_option("--sheets", *sheets, "The tables asked, comma-separated: verification, segments, calibration, range "
                                       "(default: every table of the run that has answer cells)");
  cmd->add_option("--set", w->sets, "Override a scenario key: key.path=value (not seed: it is each student's)");
  cmd->add_option("--lang", w->lang, "en or fr: the worksheets' and the runs' language (default: the scenario's)");
  cmd->add_option("--jobs", w->jobs, "Parallel runs (default: all cores)");
  cmd->add_option("--out", w->out, "Output directory (class.csv, students/NAME/, key/NAME/)")->required();
  cmd->add_flag("--force", w->force, "Replace an existing non-empty output directory that imubench wrote");
  auto no_video = std::make_shared<bool>(false);
  cmd->add_flag("--no-video", *no_video, "No video.mp4 for anyone, whatever the scenario says");
  return {cmd, [w, sheets, no_video] {
            std::istringstream in(*sheets);
            for (std::string s; std::getline(in, s, ',');)
              if (!s.empty()) w->sheets.push_back(s);
            w->video = !*no_video;
            return runWorksheet(*w);
          }};
}

}  // namespace imubench
