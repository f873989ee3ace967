// The course's tables, filled in from the samples the run's sinks see (never by re-reading a CSV): the verification
// table (§5.1, §8.5.1) in the course's row order, the motion segments' calibrated gyro means and accelerometer angles
// (§5, §6.4), the calibration (§6.4), the complementary filter's alpha (§11.3.1), the sensitivity lesson (§6.2.2), the
// loop rate (§9.4.1, §10.3), the potentiometers as the rig's "real angle" (§10.2) and every estimator's own angles.
//
// A table is data: rows of cells (text, a number with its decimals, or "none" with a reason), a title, a header and a
// note, in the run's language. report.md renders them (tableMarkdown), tables.xlsx holds them with numbers as numbers
// (writeTablesXlsx), and the HTML report can include the same rows.
#pragma once

#include "app/outputs/sketch_score.h"

#include <cstdint>
#include <string>
#include <vector>

#include "app/config/scenario.h"
#include "app/outputs/metrics.h"
#include "app/pipeline/simulate.h"
#include "app/util/lang.h"

namespace imubench {

struct TableCell {
  enum class Kind { Text, Number, None };
  Kind kind = Kind::None;
  std::string text;  // Text: the text; None: why (empty: "—"), e.g. "undefined"
  double value = 0;  // Number
  int decimals = 0;  // Number: digits after the separator
  static TableCell txt(const std::string& t);
  static TableCell num(double v, int decimals);  // a non-finite v is None
  static TableCell none(const std::string& why = "");
};

struct CourseTableData {
  std::string id;                   // stable, language-free: verification, segments, calibration, alpha, sensitivity,
                                    // loop_rate, potentiometers, own_angles
  std::string title;                // in the run's language
  std::vector<std::string> header;  // in the run's language, units in brackets
  std::vector<std::vector<TableCell>> rows;
  std::string note;                 // one paragraph, in the run's language (Markdown allowed: `code`)
  // Language-free names of the rows and columns (empty where a table has none): a worksheet's cell is
  // "id.row_id.col_id", e.g. verification.pitch_p45.Ax (app/verbs/worksheet.h).
  std::vector<std::string> row_ids, col_ids;
};

// One row of the course's verification table (§8.5.1), in its order: the rotation's axis ('X' roll, 'Y' pitch, '0'
// the initial position) and angle.
struct CourseTableRow {
  char axis;
  int angle_deg;
};
const std::vector<CourseTableRow>& courseVerificationRows();
// The accelerometer's expected reading for a true roll and pitch (course convention): g (-cos r sin p, sin r, cos r cos p).
void expectedAccel(double roll_deg, double pitch_deg, double out_g[3]);
// accel_tilt's choice (1, 2, 3) as the course names it, with its section, in the language.
std::string accelTiltChoiceName(Lang l, int choice);

class CourseTables {
 public:
  explicit CourseTables(const Scenario& s);
  void addTruth(const TruthSample& t);  // every physics step (before the chip samples of that step)
  void addImu(const ImuRow& r);
  void addEstimate(const EstimateRow& r);
  // A student's sketch: its printed roll and pitch (outputs.serial.angles) are the verification table's measured angles.
  void addSketch(const SketchScore& sc);
  // Every table that has something to show, in the report's order.
  std::vector<CourseTableData> tables(const SimStats& st, const std::vector<EstimatorMetrics>& m) const;

 private:
  // What every table says the same way: the language, the angle view (and its name), whether the firmware calibrates.
  struct View {
    Lang l;
    bool own, calibrated;
    const char* view;
  };
  View viewOf() const;
  // One table each (appended to `out` when it has something to show), in the report's order: the motion's in
  // course_tables_motion.cc, the firmware's and the rig's in course_tables_firmware.cc.
  void verificationTable(const SimStats& st, std::vector<CourseTableData>& out) const;
  void segmentsTable(const SimStats& st, std::vector<CourseTableData>& out) const;
  void calibrationTable(const SimStats& st, std::vector<CourseTableData>& out) const;
  void sensitivityTable(const SimStats& st, std::vector<CourseTableData>& out) const;
  void loopRateTables(const SimStats& st, std::vector<CourseTableData>& out) const;
  void potentiometerTable(const SimStats& st, std::vector<CourseTableData>& out) const;
  void ownAnglesTable(const SimStats& st, std::vector<CourseTableData>& out) const;
  // The verification table's pieces (course_tables_motion.cc): the holds' means, one row, the note.
  struct Hold;
  struct ErrorSums;
  std::vector<Hold> holds(int& skipped) const;
  std::vector<TableCell> verificationRow(const std::string& label, double roll, double pitch, const Hold* h,
                                         ErrorSums& sums) const;
  std::string verificationNote(const std::vector<Hold>& holds, int skipped) const;
  struct Window {  // a hold of at least 2 s: its last second
    double t0, t1;
    double acc[3] = {}, cal_acc[3] = {}, angles[4] = {};  // angles: measured roll, pitch; true roll, pitch
    long long n_imu = 0, n_cal = 0, n_est = 0;
    long long n_singular = 0;
  };
  struct Segment {
    MotionKind kind;
    double t0, t1;            // the segment
    double m0, m1;            // its steady part (means): without the motion's blend edges
    double a0, a1;            // its whole movement (angle turned): a rate's with the blend edges on either side
    double gyro[3] = {}, cal_acc[3] = {}, true_rate[3] = {};  // sums over the steady part's calibrated imu rows
    long long n_mean = 0, n_uncal = 0;
    // The same over the whole segment, blend edges included: the means of a segment with no steady part (one no
    // longer than its blends, as the motor bench's 2 s steps under a 2 s blend).
    double gyro_all[3] = {}, true_rate_all[3] = {};
    long long n_all = 0, n_uncal_all = 0;
    double turned_gyro[3] = {}, turned_true[3] = {};  // integrals over the movement (deg)
    double last_gyro_t = -1;
    bool turned_complete = true;  // every imu row of the movement was calibrated
  };
  const Scenario& s_;
  std::vector<Window> windows_;
  std::vector<Segment> segments_;
  std::vector<size_t> unheld_moves_;  // moves whose position no hold of 2 s follows: absent from the verification table
  int short_holds_ = 0;               // holds under 2 s: absent too
  size_t accel_tilt_ = SIZE_MAX;
  std::string sketch_angles_;  // a sketch's mapped roll and pitch labels and convention ("": none)
  std::vector<SketchAngleScore> sketch_;  // a sketch's mapped angles as printed (the segments' columns)
  int choice_ = 1;
  TruthSample truth_;
  bool have_truth_ = false;
  double prev_truth_t_ = -1;
  // potentiometers: sums of error and squared error, max |error|
  double pot_sum_[2] = {}, pot_sum2_[2] = {}, pot_max_[2] = {};
  long long pot_n_ = 0;
  // loop rate
  double first_est_t_ = -1, last_est_t_ = -1, min_period_ = 1e9, max_period_ = 0;
  long long n_est_ = 0;
  // own angles: the last row, and how many passes each estimator was singular
  EstimateRow last_;
  std::vector<long long> singular_;
};

// Rendering (course_tables_render.cc). A table as GitHub Markdown: "### title", the table, the note.
std::string tableMarkdown(const CourseTableData& t, Lang lang);
// tables.xlsx: one sheet per table (numbers as numbers). Throws std::runtime_error naming the file on failure.
// Each table a sheet, named in `lang` (sheetName).
void writeTablesXlsx(const std::string& path, const std::vector<CourseTableData>& tables, Lang lang = Lang::en);
// A table's sheet name in the spreadsheet: its id in English, the course's word for it in French (at most 31
// characters, none of []:*?/\ as Excel requires).
std::string sheetName(const std::string& id, Lang lang);

}  // namespace imubench
