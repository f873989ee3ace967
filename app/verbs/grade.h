// imubench grade: a class of students' Arduino sketches built and run on one scenario, one row per student.
//
// DIR holds one folder per student (DIR/alice/alice.ino, DIR/bob/bob.ino, ...): a folder with an .ino named like it
// is a sketch folder (its tabs and sources with it, as the IDE keeps them); a folder whose single .ino has another name
// is taken as that .ino; a folder with no .ino (or several, none named like the folder) is listed as "no sketch".
// Files directly in DIR, hidden entries and imubench output folders are ignored with a note.
//
// Each student, in parallel (--jobs), results in folder-name order whatever the jobs: the sketch is built
// (buildSketch, through the scenario's firmware.sketch; a build error is the student's row, not a failure of the
// verb), then the scenario runs (runScenario, no video) into OUT/runs/NAME/. OUT holds grade.csv (RFC 4180, cells
// neutralised for spreadsheets), grade.md, grade.xlsx, index.html and runs/, and appears only when complete (RunDir).
// The same inputs give the same bytes of grade.csv and grade.md.
#pragma once

#include <string>
#include <vector>

namespace imubench {

struct GradeOptions {
  std::string dir;                // the class: one folder per student
  std::string scenario;           // the scenario file every sketch runs on
  std::vector<std::string> sets;  // --set key.path=value, as for run
  int jobs = 0;                   // 0: all cores
  std::string lang;               // --lang: every run's outputs.lang and the tables' language (empty: the scenario's)
  std::string out;                // the output folder
  bool force = false;             // replace an existing non-empty OUT that imubench wrote
  // --worksheets: DIR holds the students' filled worksheet.csv (DIR/NAME/worksheet.csv), graded against the answer
  // keys imubench worksheet wrote in `key` (KEY/NAME/key.csv) instead of building sketches (worksheet_grade.cc).
  bool worksheets = false;
  std::string key;
};

// One student folder of the class, as found.
struct GradeStudent {
  std::string name;    // the folder's name
  std::string sketch;  // what buildSketch takes: the folder (NAME/NAME.ino) or its single .ino; empty: no sketch
  std::string why;     // no sketch: why (no .ino, several)
};

// The student folders of `dir` in name order (byte order); what was ignored goes to `notes`. Throws ScenarioError
// when `dir` is missing or not a folder, or holds no student folder at all.
std::vector<GradeStudent> listClass(const std::string& dir, std::vector<std::string>& notes);

// The compiler's first error line of a build failure's message: the first line holding ": error:" (or ": fatal
// error:", a missing header) other than collect2's "ld returned 1 exit status"; else the linker's first "undefined
// reference to" / "multiple definition of"; else collect2's line; else the first line after the message's own.
// `strip` (a folder with its trailing '/') is removed wherever it occurs, so the line names DIR-relative paths
// (alice/alice.ino:12:5: error: ...).
std::string firstBuildError(const std::string& message, const std::string& strip);

// The whole verb: exit code 0 when the class was graded (even if sketches failed to build). Throws ScenarioError
// (bad DIR, bad scenario or --set) or OutputError (OUT refused) before any work.
int runGrade(const GradeOptions& o);
// The --worksheets mode: OUT/grade.csv (student, cell, value, expected, tolerance, ok, unit, reason), grade.md,
// grade.xlsx, index.html. Throws ScenarioError naming the file (and line) for a missing key, a hand-in folder no key
// has, a malformed key.csv or worksheet.csv, before anything is written.
int runWorksheetGrade(const GradeOptions& o);

}  // namespace imubench
