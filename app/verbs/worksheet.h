// imubench worksheet: a class lab (TP) from one scenario, one device per student.
//
// For every student (--student NAME ... or --class FILE) the scenario runs with the chip's error draw seeded from the
// student's name (studentSeed: FNV-1a 64 of the name's UTF-8 bytes, top bit cleared; stated on the worksheet), so two
// neighbours get two devices and the teacher's key matches each one. OUT (one RunDir, complete or absent) holds
//   class.csv               student, seed: the devices handed out
//   index.html              the teacher's page: each student's seed, worksheet and key, the grading command
//   students/NAME/          what the student receives, and nothing that gives an answer away: worksheet.csv
//                           (`cell,value`, one row per answer cell, value empty), worksheet.xlsx (the sheet
//                           protected, the answer cells unlocked, a sheet that is worksheet.csv once filled),
//                           worksheet.html (a form whose button saves the filled worksheet.csv), measurements.csv (the
//                           chip's samples as the driver converted them, before any calibration: the serial monitor's
//                           values), measurements.png (the same, without the truth and without the full scale on an
//                           axis), video.mp4 (when the scenario has one: the rig without angle, warning or LCD panel);
//   key/NAME/               the whole run (imubench run's output contract) with key.csv (`cell,value,tolerance,unit`)
//                           and key.xlsx: the same cells filled with the run's own values.
// An answer cell's id is "table.row.column", language-free (verification.pitch_p45.Ax): the course's tables
// (app/outputs/course_tables.h) give the table and its row and column names; `range` is the worksheet's own table of
// the accelerometer's extremes and full scale (§5.1's full-scale exercise, only when the accelerometer saturated).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/outputs/course_tables.h"
#include "app/util/lang.h"

namespace imubench {

struct WorksheetOptions {
  std::string scenario;               // the scenario file
  std::vector<std::string> students;  // --student NAME (repeatable)
  std::string class_file;             // --class FILE: one name a line
  std::vector<std::string> sets;      // --set key.path=value, as for run (not seed: the seed is each student's)
  std::vector<std::string> sheets;    // --sheets: the tables asked (verification, segments, calibration, range); empty: all
  std::string lang;                   // --lang en|fr (empty: the scenario's outputs.lang)
  std::string out;                    // OUT
  bool force = false;
  bool video = true;  // --no-video
  int jobs = 0;       // parallel runs (0: all cores)
};

// The chip's seed of a student: FNV-1a 64 (offset basis 14695981039346656037, prime 1099511628211) of the name's UTF-8
// bytes, its top bit cleared (a scenario's seed is at most 2^63 - 1).
uint64_t studentSeed(const std::string& name);

// Refuses (ScenarioError "where: ...") a name that cannot be a folder of its own: empty, ".", "..", a leading '.', a '/'
// or a control character, more than 100 bytes, or bytes that are not UTF-8.
void checkStudentName(const std::string& name, const std::string& where);

// The class list: one name a line (UTF-8, spaces around it trimmed, a BOM and CRLF accepted); blank lines and lines
// starting with '#' skipped. ScenarioError "FILE:LINE: ..." for a bad or repeated name, or a file without any name.
std::vector<std::string> readClassFile(const std::string& path);

// What a cell holds and so how far an answer may be from the key (docs/tp.en.md, "Grading"):
//   accel_g      an accelerometer reading [g]: ±(0.01 g + 2 % of the key)
//   angle_deg    an angle [°]: ±1°
//   rate_dps     a mean angular rate [°/s]: ±(0.2 °/s + 2 % of the key)
//   offset_lsb   a calibration offset [LSB]: ±(3 LSB + 2 % of the key)
//   offset_unit  the same offset in °/s or mg: ±(3 LSB + 2 %) in that unit
//   full_scale_g the accelerometer's full scale [g]: exactly one of the chip's ranges (±0)
struct AnswerCell {
  std::string id;    // table.row.column
  std::string kind;  // accel_g, angle_deg, rate_dps, offset_lsb, offset_unit, full_scale_g
  std::string unit;  // g, °, °/s, LSB, mg
  double value = 0;  // the run's value
  int decimals = 0;  // as the course's table prints it
  double tolerance = 0;
  size_t table = 0, row = 0, col = 0;  // where it is in the worksheet's tables
};

// The answer cells of a run's tables (those of `sheets`, all when empty): verification (Ax, Ay, Az and the defined
// ROULIS/TANGAGE of every visited row), segments (the turned axis's mean rate and the angle the gyro turned, for every
// constant-rate turn), calibration (every computed offset, in LSB and in its unit), range (min/max per axis, full
// scale). `tables` is what the cells were taken from, in order, with the student's context columns.
std::vector<AnswerCell> answerCells(const std::vector<CourseTableData>& tables, const std::vector<std::string>& sheets);

// The accelerometer's extremes over a run, from its imu.csv (`ax_g` ... and `raw_ax_lsb` ...): a table `range`, or
// nothing when no accelerometer sample reached the int16 limits (no full-scale exercise in the run).
bool rangeTable(const std::string& imu_csv, double accel_fs_g, Lang l, CourseTableData& out);

// A number as a student types it: spaces trimmed, a decimal comma or point, a leading '+' or '±', a trailing unit
// (the cell's, or g, °, °/s, dps, LSB, mg) allowed. False with the reason when it is not one.
bool parseStudentNumber(const std::string& text, double& value, std::string& why);

// One line of a CSV file (RFC 4180 quotes; ',' or ';' as `sep`) split into fields; false when a quote is left open.
bool splitCsvLine(const std::string& line, char sep, std::vector<std::string>& fields);

struct KeyCell {
  std::string cell, unit;
  double value = 0, tolerance = 0;
};
// key.csv: `cell,value,tolerance,unit`. ScenarioError "FILE:LINE: ..." when it is missing or malformed.
std::vector<KeyCell> readKeyCsv(const std::string& path);

struct HandedCell {
  std::string cell, value;  // the value as typed
  int line = 0;
};
// A student's worksheet.csv: header `cell,value` (or `cell;value`, as a French spreadsheet saves it), one row per cell;
// everything after the first separator is the value (an unquoted decimal comma: "id,0,71" is 0,71). ScenarioError
// "FILE:LINE: ..." for a wrong header, a row without a separator, a cell the key does not have, a cell given twice, a
// quote left open. A value left empty is kept (graded as not answered).
std::vector<HandedCell> readWorksheetCsv(const std::string& path, const std::vector<KeyCell>& key);

// The whole verb: exit 0 when every student's worksheet and key were written.
int runWorksheet(const WorksheetOptions& o);

}  // namespace imubench
