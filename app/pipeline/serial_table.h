// What a student's sketch prints on the serial port, turned into data: parseSerialLine() reads the values one printed
// line carries, SerialTable accumulates them into a table (one column per label), LcdLog keeps the LCD's text and
// backlight colour when they change. Both write RFC 4180 CSV.
//
// ---------------------------------------------------------------------------------------------------------------
// How a printed line is read (parseSerialLine)
// ---------------------------------------------------------------------------------------------------------------
// The input is one line without its '\n'; one trailing '\r' is dropped. Text is bytes (UTF-8 as the sketch sent it):
// labels keep their bytes exactly (`X_réel`, `°`), letter case included. Blanks are space and tab.
//
// Numbers. A number is: an optional sign (`+` or `-`); digits, optionally followed by `.` and more digits, or `.` and
// at least one digit (`161`, `-3.2`, `1.`, `.5`, `-.5`, `+2`); then optionally an exponent `e`/`E`, an optional sign
// and at least one digit (`1e3`, `2.5E-4`; an `e` not followed by a digit is not part of the number). Arduino's
// Print writes three words instead of digits; they are numbers too (any letter case, not followed by an ASCII
// letter, digit or `_`): `nan` -> NaN, `inf` -> +infinity (`-inf` -> -infinity), `ovf` -> NaN (Arduino prints
// `ovf` for any |value| > 4294967040, so its sign and size are lost). Magnitudes beyond the double range read as
// +-infinity (`1e400`), below the smallest subnormal as 0 (`1e-400`). A decimal comma is not a decimal point: `,`
// separates fields, so `X = 10,78` reads X = 10.
//
// A line is read in the first of these forms that fits:
//
// 1. Serial Plotter form, labelled (the Arduino IDE 2 Serial Plotter's format). Split the line into tokens on runs
//    of `,`, space and tab. If there is at least one token and every token is `label:value` -- split at the token's
//    first `:`, the label non-empty, the value a whole number as above with nothing after it -- each token gives
//    (label, value), in order. Example: `roulis:1.25,tangage:-0.50,lacet:179.80`.
// 2. Serial Plotter form, unlabelled. Otherwise, if there is at least one token and every token is a number, the
//    values are named `value 1`, `value 2`, ... by position. Example: `12.5 7.25` -> value 1 = 12.5, value 2 = 7.25.
//    (The IDE plots at most 8 series; this reader keeps them all.)
// 3. Course form (`LABEL = value unit`, `LABEL: value`). Otherwise the line is scanned from left to right:
//    a. The next label ends at the next `=` or `:`. Its text is what lies between the end of the previous field (the
//       start of the line, the end of the previous value's unit, or the end of a skipped label's `=`/`:` run) and that
//       `=`/`:`, cut as follows: blanks, `|`, `;`, `,` and runs of `-` preceded by a blank (or by nothing) are
//       removed from its end (`X -` -> `X`); then only the text after its last field separator is kept -- the field
//       separators are `|`, `;`, `,`, tab, and a run of `-` with a blank on both sides (` - `, ` -- `); then blanks
//       and `-` are removed from its start. So `| ROULIS Acc =` gives `ROULIS Acc`, ` - X_réel =` gives `X_réel`,
//       `-- Accéléromètre :` gives `Accéléromètre`, and text before the first `=`/`:` that is not part of a label is
//       ignored (`Centrale prête | X = 5` gives X). Inside a label, spaces, digits and dashes that are not field
//       separators stay (`Angle X`, `X1`, `a-b`).
//    b. After the `=` or `:`, every further blank, `=` and `:` is skipped (`X == 5` and `X := 5` read as X = 5),
//       then a number must start. If none does (`x = `, `Accéléromètre : --`), the label is skipped and the scan goes
//       on from there (`Mesure : X = 5` gives X = 5). If the label is empty (`=5`), the value is skipped.
//    c. The value's unit is the rest of the number's word, up to a blank, `|`, `;`, `,`, or a `-` that is not the
//       sign of a following number (not followed by a digit or by `.` and a digit); it is dropped (`45.0°`, `0.01g`,
//       `10.78°/s`). One following word after spaces is part of the unit too when it begins with `°`, `º`, `%`, `µ`
//       or `μ` (`10.78 °/s`, `25 %`). The next label's text starts after the unit, so a `-` directly after a value's
//       unit separates fields (`X_raw=161-X_réel=0.01g` gives X_raw = 161 and X_réel = 0.01) while a `-` directly
//       before a digit is a sign (`X = -16.00`).
//    d. Consequence to know: a unit word that is not glued to its number and does not start with one of the signs
//       above becomes part of the next label when no separator follows it: `Roll = 12 deg Pitch = 5` gives `Roll` =
//       12 and `deg Pitch` = 5; `Roll = 12 deg | Pitch = 5` or `Roll = 12deg Pitch = 5` give `Pitch`. A word after the
//       last value (`temp: 25.5 C`) is ignored.
//    Examples: ` | ROULIS Acc = 45.0° | TANGAGE Acc = -3.2°` -> ROULIS Acc = 45, TANGAGE Acc = -3.2;
//    ` - X_raw = 161 - X_réel = 10.78 °/s - X_calc = 11.27 °/s` -> X_raw, X_réel, X_calc; `Roll: 12.34 Pitch: 5.67`
//    -> Roll, Pitch (the space after `:` takes it out of the Plotter form); `Angle X: -12.5°  Angle Y: 3.0°` ->
//    Angle X, Angle Y; `a=1;b=2` -> a, b.
//
// A line with no value (empty, only separators, `Centrale prête à fonctionner ! `, ` -- Accéléromètre : --`, `t\t1.5`)
// gives no values. Values come out in the order printed; a label printed twice in a line comes out twice (the table
// keeps the first). A label is never empty. parseSerialLine never throws (except std::bad_alloc), never reads outside
// the string, takes time linear in the line's length, and is a pure function of its argument (no locale).
//
// ---------------------------------------------------------------------------------------------------------------
// The CSV files (SerialTable::writeCsv, LcdLog::writeCsv)
// ---------------------------------------------------------------------------------------------------------------
// RFC 4180 with "\n" line ends. A text cell (a label in the header, an LCD line) containing `,`, `"`, CR or LF is
// quoted, with `"` doubled. Because a spreadsheet opens these files and would run a cell beginning with `=`, `+`,
// `-`, `@`, tab or CR as a formula, such a text cell is neutralised: written quoted with a single quote `'` first
// inside the quotes (a label `=cmd` is written `"'=cmd"`; the `'` is not part of the label). Number cells are never
// neutralised (a negative value stays a number). t_s is written with 6 decimals; a value with the fewest digits that
// read back as the same double (std::to_chars' shortest form: `10.78`, `161`, `-32768`, `1e+21`), so what the sketch
// printed is kept to its last digit; NaN as `nan`, infinities as `inf` / `-inf`, -0 as `0`. Locale-free: the same
// data give the same bytes. Write errors are left in the stream's state for the caller to check.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace imubench {

struct SerialValue {
  std::string label;
  double value;
};

// The values one printed line carries (rules above).
std::vector<SerialValue> parseSerialLine(const std::string& line);

// A text cell as written to the CSV files: quoted and neutralised as described above, else as is.
std::string csvTextField(const std::string& text);

// The values of a run's printed lines as a table. Columns: `t_s`, then the labels in order of first appearance.
// A row per line that carried at least one value; a label the line did not print is an empty cell. When a line
// prints the same label twice, the first value is kept. At most kMaxLabels label columns: a value whose label would
// need a new column beyond that is dropped and counted by droppedLabels() (a flood of distinct labels cannot grow
// memory without bound); a line whose values were all dropped still gives a row (t_s only). A sketch label `t_s` is
// a column of its own (the first column is always the emulator's time).
class SerialTable {
 public:
  static constexpr size_t kMaxLabels = 64;

  struct Row {
    double t_s;
    // cells[k] is the value of column k + 1 (columns()[0] is t_s). A row is shorter than the column list when later
    // lines added columns: missing cells are empty.
    std::vector<std::optional<double>> cells;
  };

  // t_s: the emulated time [s] at which the line's last byte left the UART.
  void addLine(double t_s, const std::string& line);

  const std::vector<std::string>& columns() const { return columns_; }  // "t_s", then the labels
  const std::vector<Row>& rows() const { return rows_; }
  size_t lineCount() const { return lines_; }         // lines added
  size_t valueLines() const { return rows_.size(); }  // lines that carried at least one value (= rows)
  size_t droppedLabels() const { return dropped_; }   // values dropped by the column cap

  // The value of `label` in row `row`; nullopt when the row or label does not exist or the cell is empty.
  std::optional<double> value(size_t row, const std::string& label) const;
  // (t_s, value) of every row that has `label`, in row order; NaN and infinite values included as printed.
  std::vector<std::pair<double, double>> series(const std::string& label) const;

  void writeCsv(std::ostream& os) const;

 private:
  std::vector<std::string> columns_{"t_s"};
  std::unordered_map<std::string, size_t> index_;  // label -> index into Row::cells
  std::vector<Row> rows_;
  size_t lines_ = 0, dropped_ = 0;
};

// The LCD as the student saw it: a row each time its two text lines or its backlight colour changed.
class LcdLog {
 public:
  struct Row {
    double t_s;
    std::string line0, line1;
    int r, g, b;
  };

  // Appends a row when this is the first call or any of the text or colour differs from the last row.
  void update(double t_s, const std::string& line0, const std::string& line1, int r, int g, int b);

  const std::vector<Row>& rows() const { return rows_; }

  // Header `t_s,line0,line1,r,g,b`; the text cells quoted and neutralised as described above.
  void writeCsv(std::ostream& os) const;

 private:
  std::vector<Row> rows_;
};

}  // namespace imubench
