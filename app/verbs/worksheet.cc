// imubench worksheet: the students' worksheets and the teacher's keys (worksheet.h). The files are written by
// worksheet_files.cc; this file holds the cells, the class list and the verb.
#include "app/verbs/worksheet.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "app/config/scenario.h"
#include "app/outputs/markdown_html.h"  // htmlEscape, urlSegment
#include "app/outputs/report_page.h"    // the pages' style sheet and CSP
#include "app/util/parallel.h"
#include "app/util/progress.h"
#include "app/util/run_dir.h"
#include "app/verbs/run.h"
#include "app/verbs/worksheet_files.h"

namespace fs = std::filesystem;

namespace imubench {

uint64_t studentSeed(const std::string& name) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return h & 0x7FFFFFFFFFFFFFFFull;
}

namespace {

// Whether `s` is well-formed UTF-8 (no overlong form, no surrogate, at most U+10FFFF).
bool validUtf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    uint32_t cp = n == 1 ? c : c & (0x7F >> n);
    for (size_t k = 1; k < n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    if ((n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return false;
    i += n;
  }
  return true;
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r' || s[a] == '\n')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r' || s[b - 1] == '\n')) --b;
  return s.substr(a, b - a);
}

}  // namespace

void checkStudentName(const std::string& name, const std::string& where) {
  auto bad = [&](const std::string& why) {
    throw ScenarioError(where + ": the student name '" + name + "' " + why +
                        " (a student's name is the name of a folder: letters, digits, spaces, '-', '_' ...)");
  };
  if (name.empty()) throw ScenarioError(where + ": an empty student name");
  if (name == "." || name == ".." || name[0] == '.') bad("starts with '.'");
  if (name.size() > 100) bad("is longer than 100 bytes");
  if (!validUtf8(name)) bad("is not UTF-8");
  for (unsigned char c : name) {
    if (c == '/' || c == '\\') bad("holds a '/' or '\\'");
    if (c < 0x20 || c == 0x7F) bad("holds a control character");
  }
  if (name != trim(name)) bad("starts or ends with a space");
}

std::vector<std::string> readClassFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec))
    throw ScenarioError(path + ": cannot read the class list (expected a text file, one student name a line)");
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (n == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // a BOM, as Windows editors save
    const std::string name = trim(line);
    if (name.empty() || name[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(n);
    checkStudentName(name, where);
    const auto it = seen.find(name);
    if (it != seen.end())
      throw ScenarioError(where + ": the student '" + name + "' is already on line " + std::to_string(it->second) +
                          " (each student once: the name seeds their device)");
    seen[name] = n;
    names.push_back(name);
  }
  if (names.empty()) throw ScenarioError(path + ": no student name in the class list (one name a line; '#' comments)");
  return names;
}

namespace {

// The key's cell as the table prints it: a Number cell.
bool numberAt(const CourseTableData& t, size_t r, size_t c) {
  return r < t.rows.size() && c < t.rows[r].size() && t.rows[r][c].kind == TableCell::Kind::Number;
}

size_t colIndex(const CourseTableData& t, const std::string& id) {
  const auto it = std::find(t.col_ids.begin(), t.col_ids.end(), id);
  return it == t.col_ids.end() ? SIZE_MAX : static_cast<size_t>(it - t.col_ids.begin());
}

double tolerance(const std::string& kind, double v, double lsb_unit) {
  const double a = std::fabs(v);
  if (kind == "accel_g") return 0.01 + 0.02 * a;
  if (kind == "angle_deg") return 1.0;
  if (kind == "rate_dps") return 0.2 + 0.02 * a;
  if (kind == "offset_lsb") return 3 + 0.02 * a;
  if (kind == "offset_unit") return 3 * lsb_unit + 0.02 * a;
  return 0;  // full_scale_g
}

// A tolerance as key.csv writes it: rounded up at the cell's decimals + 1, so what the file says is what is applied.
double roundedTolerance(double t, int decimals) {
  const double f = std::pow(10.0, decimals + 1);
  return std::ceil(t * f - 1e-9) / f;
}

void addCell(std::vector<AnswerCell>& out, const CourseTableData& t, size_t ti, size_t r, size_t c, const std::string& kind,
             const std::string& unit, double lsb_unit = 0) {
  AnswerCell a;
  a.id = t.id + "." + t.row_ids[r] + "." + t.col_ids[c];
  a.kind = kind;
  a.unit = unit;
  a.value = t.rows[r][c].value;
  a.decimals = t.rows[r][c].decimals;
  a.tolerance = roundedTolerance(tolerance(kind, a.value, lsb_unit), a.decimals);
  a.table = ti, a.row = r, a.col = c;
  out.push_back(a);
}

}  // namespace

std::vector<AnswerCell> answerCells(const std::vector<CourseTableData>& tables, const std::vector<std::string>& sheets) {
  std::vector<AnswerCell> out;
  // In the order of the work: the offsets first (the other tables' values are after them), then the readings.
  std::vector<size_t> order;
  for (const char* id : {"calibration", "verification", "segments", "range"})
    for (size_t ti = 0; ti < tables.size(); ++ti)
      if (tables[ti].id == id) order.push_back(ti);
  for (size_t ti : order) {
    const CourseTableData& t = tables[ti];
    if (!sheets.empty() && std::find(sheets.begin(), sheets.end(), t.id) == sheets.end()) continue;
    if (t.row_ids.size() != t.rows.size() || t.col_ids.empty()) continue;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (t.id == "verification") {
        if (t.row_ids[r] == "rms") continue;
        for (const char* c : {"Ax", "Ay", "Az"}) {
          const size_t k = colIndex(t, c);
          if (numberAt(t, r, k)) addCell(out, t, ti, r, k, "accel_g", "g");
        }
        // An angle only where it is defined (its error column is a number): at ROULIS ±90° the TANGAGE is no answer.
        for (const char* c : {"roll", "pitch"}) {
          const size_t k = colIndex(t, c), e = colIndex(t, std::string(c) + "_error");
          if (numberAt(t, r, k) && numberAt(t, r, e)) addCell(out, t, ti, r, k, "angle_deg", "°");
        }
      } else if (t.id == "segments") {
        // A constant-rate turn (§5.2, §9.4): the turned axis's mean rate and the angle the calibrated gyro turned.
        if (t.row_ids[r].find("_rate") == std::string::npos) continue;
        const size_t ax = colIndex(t, "axis");
        if (ax >= t.rows[r].size() || t.rows[r][ax].kind != TableCell::Kind::Text) continue;
        const std::string axis(1, static_cast<char>(std::tolower(static_cast<unsigned char>(t.rows[r][ax].text[0]))));
        const size_t mean = colIndex(t, "G" + axis + "_mean");
        if (numberAt(t, r, mean)) addCell(out, t, ti, r, mean, "rate_dps", "°/s");
        const size_t turned = colIndex(t, "turned_gyro");
        if (numberAt(t, r, turned)) addCell(out, t, ti, r, turned, "angle_deg", "°");
      } else if (t.id == "calibration") {
        const size_t lsb = colIndex(t, "offset_lsb"), unit = colIndex(t, "offset"), uc = colIndex(t, "unit");
        if (!numberAt(t, r, lsb) || !numberAt(t, r, unit) || uc >= t.rows[r].size()) continue;
        addCell(out, t, ti, r, lsb, "offset_lsb", "LSB");
        const double l = t.rows[r][lsb].value, u = t.rows[r][unit].value;
        const double per_lsb = std::fabs(l) > 1e-9 ? std::fabs(u / l) : 0;
        addCell(out, t, ti, r, unit, "offset_unit", t.rows[r][uc].text, per_lsb);
      } else if (t.id == "range") {
        for (size_t c = 1; c < t.col_ids.size(); ++c)
          if (numberAt(t, r, c)) addCell(out, t, ti, r, c, t.col_ids[c] == "full_scale" ? "full_scale_g" : "accel_g", "g");
      }
    }
  }
  return out;
}

bool splitCsvLine(const std::string& line, char sep, std::vector<std::string>& fields) {
  fields.clear();
  std::string f;
  bool quoted = false, was_quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') f += '"', ++i;
      else if (c == '"') quoted = false;
      else f += c;
    } else if (c == '"' && f.empty() && !was_quoted) {
      quoted = was_quoted = true;
    } else if (c == sep) {
      fields.push_back(f);
      f.clear();
      was_quoted = false;
    } else if (c != '\r' || i + 1 != line.size()) {
      f += c;
    }
  }
  fields.push_back(f);
  return !quoted;
}

bool rangeTable(const std::string& imu_csv, double accel_fs_g, Lang l, CourseTableData& out) {
  std::ifstream in(imu_csv);
  std::string line;
  if (!std::getline(in, line)) return false;
  std::vector<std::string> head, f;
  splitCsvLine(line, ',', head);
  const char* names[3] = {"ax_g", "ay_g", "az_g"};
  const char* raws[3] = {"raw_ax_lsb", "raw_ay_lsb", "raw_az_lsb"};
  size_t col[3], raw[3];
  for (int k = 0; k < 3; ++k) {
    col[k] = static_cast<size_t>(std::find(head.begin(), head.end(), names[k]) - head.begin());
    raw[k] = static_cast<size_t>(std::find(head.begin(), head.end(), raws[k]) - head.begin());
    if (col[k] >= head.size() || raw[k] >= head.size()) return false;
  }
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  bool clipped = false;
  while (std::getline(in, line)) {
    splitCsvLine(line, ',', f);
    if (f.size() < head.size()) continue;
    for (int k = 0; k < 3; ++k) {
      const double v = std::strtod(f[col[k]].c_str(), nullptr);
      lo[k] = std::min(lo[k], v), hi[k] = std::max(hi[k], v);
      const long r = std::strtol(f[raw[k]].c_str(), nullptr, 10);
      clipped |= r >= 32767 || r <= -32768;
    }
  }
  if (!clipped || !std::isfinite(lo[0])) return false;
  out = CourseTableData();
  out.id = "range";
  out.title = tr(l, "The accelerometer's extremes and its full scale (§5.1)",
                 "Valeurs extrêmes de l'accéléromètre et pleine échelle (§5.1)");
  out.header = {tr(l, "axis", "axe"), tr(l, "min [g]", "min [g]"), tr(l, "max [g]", "max [g]"),
                tr(l, "full scale ±[g]", "pleine échelle ±[g]")};
  out.col_ids = {"axis", "min", "max", "full_scale"};
  const char* axes[3] = {"Ax", "Ay", "Az"};
  const char* ids[3] = {"ax", "ay", "az"};
  for (int k = 0; k < 3; ++k) {
    out.rows.push_back({TableCell::txt(axes[k]), TableCell::num(lo[k], 3), TableCell::num(hi[k], 3), TableCell::none()});
    out.row_ids.push_back(ids[k]);
  }
  // The full scale set in the chip, ±FS g: range.accel.full_scale.
  out.rows.push_back({TableCell::txt(tr(l, "accelerometer", "accéléromètre")), TableCell::none(), TableCell::none(),
                      TableCell::num(accel_fs_g, 0)});
  out.row_ids.push_back("accel");
  out.note = tr(l, "Minimum and maximum of each axis over the run, as the driver converted the chip's samples "
                   "(measurements.csv); the full scale set in the chip (CTRL1_XL FS_XL).",
                "Minimum et maximum de chaque axe sur tout l'enregistrement, tels que le pilote convertit les "
                "échantillons de la puce (measurements.csv) ; la pleine échelle réglée dans la puce (FS_XL de CTRL1_XL).");
  return true;
}

bool parseStudentNumber(const std::string& text, double& value, std::string& why) {
  std::string s = trim(text);
  if (s.empty()) {
    why = "empty";
    return false;
  }
  // A leading sign or ±, a unit after the number (the student may copy it from the header).
  if (s.compare(0, 2, "\xC2\xB1") == 0) s = trim(s.substr(2));
  static const char* units[] = {"°/s", "dps", "LSB", "lsb", "mg", "g", "°", "deg"};
  for (const char* u : units) {
    const size_t n = std::strlen(u);
    if (s.size() > n && s.compare(s.size() - n, n, u) == 0) {
      s = trim(s.substr(0, s.size() - n));
      break;
    }
  }
  if (s.compare(0, 3, "\xE2\x88\x92") == 0) s.replace(0, 3, "-");  // U+2212 MINUS SIGN, as a word processor types it
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  std::string t;
  int seps = 0;
  for (char c : s) {
    if (c == ',' || c == '.') {
      ++seps;
      t += '.';
    } else if ((c == '-' && t.empty()) || (c >= '0' && c <= '9')) {
      t += c;
    } else {
      why = "not a number: '" + text + "'";
      return false;
    }
  }
  bool digit = false;
  for (char c : t) digit |= c >= '0' && c <= '9';
  if (seps > 1 || !digit) {
    why = "not a number: '" + text + "'";
    return false;
  }
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  if (!end || *end != '\0' || !std::isfinite(value)) {
    why = "not a number: '" + text + "'";
    return false;
  }
  return true;
}

namespace {

// The lines of a CSV file (a BOM dropped); ScenarioError when it cannot be read.
std::vector<std::string> csvLines(const std::string& path, const std::string& what) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path, ec)) throw ScenarioError(path + ": cannot read " + what);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (lines.empty() && l.compare(0, 3, "\xEF\xBB\xBF") == 0) l.erase(0, 3);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

}  // namespace

std::vector<KeyCell> readKeyCsv(const std::string& path) {
  const std::vector<std::string> lines = csvLines(path, "the answer key (key.csv, written by imubench worksheet)");
  if (lines.empty() || lines[0] != "cell,value,tolerance,unit")
    throw ScenarioError(path + ":1: expected the header 'cell,value,tolerance,unit' (an answer key written by imubench "
                                "worksheet)");
  std::vector<KeyCell> out;
  std::set<std::string> seen;
  std::vector<std::string> f;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 1);
    if (lines[i].empty()) continue;
    if (!splitCsvLine(lines[i], ',', f) || f.size() != 4)
      throw ScenarioError(where + ": expected 4 fields (cell,value,tolerance,unit)");
    KeyCell k;
    k.cell = f[0];
    k.unit = f[3];
    char* e1 = nullptr;
    char* e2 = nullptr;
    k.value = std::strtod(f[1].c_str(), &e1);
    k.tolerance = std::strtod(f[2].c_str(), &e2);
    if (f[1].empty() || *e1 || !std::isfinite(k.value))
      throw ScenarioError(where + ": key 'value': '" + f[1] + "' is not a number");
    if (f[2].empty() || *e2 || !(k.tolerance >= 0))
      throw ScenarioError(where + ": key 'tolerance': '" + f[2] + "' is not a number >= 0");
    if (k.cell.empty() || !seen.insert(k.cell).second)
      throw ScenarioError(where + ": key 'cell': '" + k.cell + "' is empty or given twice");
    out.push_back(k);
  }
  if (out.empty()) throw ScenarioError(path + ": the answer key has no cell");
  return out;
}

std::vector<HandedCell> readWorksheetCsv(const std::string& path, const std::vector<KeyCell>& key) {
  const std::vector<std::string> lines = csvLines(path, "the student's worksheet");
  char sep = ',';
  if (!lines.empty() && (lines[0] == "cell;value" || lines[0] == "\"cell\";\"value\"")) sep = ';';
  else if (lines.empty() || (lines[0] != "cell,value" && lines[0] != "\"cell\",\"value\""))
    throw ScenarioError(path + ":1: expected the header 'cell,value' (the worksheet.csv imubench worksheet handed out)");
  std::set<std::string> known;
  for (const auto& k : key) known.insert(k.cell);
  std::map<std::string, int> seen;
  std::vector<HandedCell> out;
  std::vector<std::string> f;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 1);
    if (trim(lines[i]).empty()) continue;
    if (!splitCsvLine(lines[i], sep, f)) throw ScenarioError(where + ": a quote is not closed");
    // A spreadsheet may add empty columns: "a,b,,". A cell's id holds no separator, so what follows the first one is
    // the value: "verification.flat.Ax,0,031" is the decimal comma a student types in a text editor, unquoted.
    while (f.size() > 2 && trim(f.back()).empty()) f.pop_back();
    if (f.size() < 2)
      throw ScenarioError(where + ": expected 'cell" + std::string(1, sep) + "value' (the cell's id, a '" +
                          std::string(1, sep) + "', the value), found '" + lines[i] + "'");
    HandedCell h;
    h.cell = trim(f[0]);
    for (size_t k = 1; k < f.size(); ++k) h.value += (k > 1 ? std::string(1, sep) : std::string()) + f[k];
    h.line = static_cast<int>(i + 1);
    if (!known.count(h.cell))
      throw ScenarioError(where + ": key 'cell': '" + h.cell + "' is not a cell of this worksheet's key");
    const auto it = seen.find(h.cell);
    if (it != seen.end())
      throw ScenarioError(where + ": key 'cell': '" + h.cell + "' is already on line " + std::to_string(it->second));
    seen[h.cell] = h.line;
    out.push_back(h);
  }
  return out;
}

namespace {

// OUT/index.html, the teacher's page: every student's device, worksheet and key, and how to grade.
std::string teacherIndex(const Scenario& base, const WorksheetOptions& o, const std::vector<std::string>& names,
                         const std::vector<size_t>& cells) {
  const Lang l = base.lang;
  std::ostringstream h;
  const std::string title = std::string(tr(l, "imubench worksheet: ", "imubench worksheet : ")) + base.name;
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(l) << "\">\n<head>\n<meta charset=\"utf-8\">\n"
    << report_page::kNoScriptCsp << "<title>" << htmlEscape(title) << "</title>\n<style>" << report_page::kStyle
    << "</style>\n</head>\n<body>\n<h1>" << htmlEscape(title) << "</h1>\n<p>" << htmlEscape(scenarioDescription(base, l))
    << "</p>\n<p>"
    << tr(l, "Hand out each student's folder students/NAME/ only: key/ holds the answers. Grading, once the worksheet.csv "
             "files are collected one folder per student in HANDIN:",
          "Ne distribuez que le dossier students/NOM/ de chaque élève : key/ contient les réponses. Correction, une fois "
          "les fichiers worksheet.csv rangés dans un dossier par élève dans RENDUS :")
    << "</p>\n<pre>imubench grade " << tr(l, "HANDIN", "RENDUS") << " --worksheets --key " << htmlEscape(o.out)
    << "/key --out " << tr(l, "GRADES", "NOTES") << "</pre>\n<table>\n<thead><tr><th>" << tr(l, "student", "élève")
    << "</th><th>" << tr(l, "seed (FNV-1a of the name)", "graine (FNV-1a du nom)") << "</th><th>"
    << tr(l, "cells", "cases") << "</th><th>" << tr(l, "worksheet", "fiche") << "</th><th>"
    << tr(l, "key", "corrigé") << "</th></tr></thead>\n<tbody>\n";
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string u = urlSegment(names[i]);
    h << "<tr><td>" << htmlEscape(names[i]) << "</td><td>" << studentSeed(names[i]) << "</td><td>" << cells[i]
      << "</td><td><a href=\"students/" << u << "/worksheet.html\">worksheet.html</a></td><td><a href=\"key/" << u
      << "/key.csv\">key.csv</a>" << (base.report ? " · <a href=\"key/" + u + "/report.html\">report.html</a>" : "")
      << "</td></tr>\n";
  }
  h << "</tbody>\n</table>\n</body>\n</html>\n";
  return h.str();
}

const std::vector<std::string>& knownSheets() {
  static const std::vector<std::string> v = {"verification", "segments", "calibration", "range"};
  return v;
}

}  // namespace

int runWorksheet(const WorksheetOptions& o) {
  if (o.out.empty()) throw ScenarioError("worksheet: --out DIR is required");
  // The class: --student names, then the class file's, each once.
  std::vector<std::string> names;
  for (const auto& n : o.students) {
    checkStudentName(n, "--student");
    if (std::find(names.begin(), names.end(), n) != names.end())
      throw ScenarioError("--student: '" + n + "' is given twice (each student once: the name seeds their device)");
    names.push_back(n);
  }
  if (!o.class_file.empty())
    for (const auto& n : readClassFile(o.class_file)) {
      if (std::find(names.begin(), names.end(), n) != names.end())
        throw ScenarioError(o.class_file + ": '" + n + "' is also given by --student");
      names.push_back(n);
    }
  if (names.empty()) throw ScenarioError("worksheet: no student (--student NAME ... or --class FILE)");
  for (const auto& s : o.sets)
    if (s.compare(0, 5, "seed=") == 0)
      throw ScenarioError("--set " + s + ": the seed is each student's own (FNV-1a of the name), not the class's");
  for (const auto& sh : o.sheets)
    if (std::find(knownSheets().begin(), knownSheets().end(), sh) == knownSheets().end())
      throw ScenarioError("--sheets: unknown table '" + sh + "' (expected some of: verification, segments, calibration, "
                          "range)");
  const std::string text = readScenarioFile(o.scenario);
  auto setsFor = [&](const std::string& name) {
    std::vector<std::string> sets = o.sets;
    if (!o.lang.empty()) sets.push_back("outputs.lang=" + o.lang);
    sets.push_back("seed=" + std::to_string(studentSeed(name)));
    if (!o.video) sets.push_back("outputs.video=false");
    return sets;
  };
  const Scenario base = parseScenario(text, o.scenario, setsFor(names.front()));  // every --set checked before any work
  if (!base.sketch.empty())
    throw ScenarioError(o.scenario + ": key 'firmware.sketch': a worksheet runs the bench's firmware (a student's sketch "
                        "is graded by imubench grade DIR --scenario)");
  const Lang lang = base.lang;

  RunDir dir(o.out, o.force);
  fs::create_directories(dir.file("students"));
  fs::create_directories(dir.file("key"));
  std::vector<size_t> cell_counts(names.size(), 0);
  std::vector<std::vector<std::string>> warnings(names.size());  // each run's own warnings
  std::atomic<size_t> done{0};
  const ProgressLine line(stderr);
  parallelFor(names.size(), o.jobs, [&](size_t i) {
    if (stopRequested()) throw Interrupted("interrupted");
    const std::string& name = names[i];
    const Scenario s = parseScenario(text, o.scenario, setsFor(name));
    RunOptions ro;
    ro.out = dir.file("key/" + name);
    ro.video = o.video;
    RunResult res = runScenario(s, ro);
    warnings[i] = res.stats.warnings;
    std::vector<CourseTableData> tables = res.tables;
    CourseTableData range;
    if ((o.sheets.empty() || std::find(o.sheets.begin(), o.sheets.end(), "range") != o.sheets.end()) &&
        rangeTable(res.dir + "/imu.csv", res.stats.accel_fs_g, lang, range))
      tables.push_back(range);
    const std::vector<AnswerCell> cells = answerCells(tables, o.sheets);
    if (cells.empty())
      throw ScenarioError(o.scenario + ": the run has no answer cell" +
                          (o.sheets.empty() ? std::string() : " in the tables of --sheets") +
                          " (a worksheet asks the verification table's holds, the constant-rate turns, the calibration "
                          "or a saturated accelerometer's range)");
    cell_counts[i] = cells.size();
    const StudentSheet sheet{name, studentSeed(name), s, tables, cells, res.stats};
    writeKeyFiles(res.dir, sheet);
    const std::string student_dir = dir.file("students/" + name);
    fs::create_directories(student_dir);
    if (res.video_frames > 0) {
      // The student's video: the same device (same seed, same bytes of data), its panel without any answer.
      RunOptions so;
      so.out = dir.file(".video-" + std::to_string(i));
      so.answer_free_video = true;
      Scenario sv = s;
      sv.plots = false;
      sv.report = false;
      const RunResult vr = runScenario(sv, so);
      fs::rename(vr.dir + "/video.mp4", student_dir + "/video.mp4");
      fs::remove_all(vr.dir);
    }
    writeStudentFiles(student_dir, res.dir, sheet, res.video_frames > 0);
    const size_t d = ++done;
    line.show("worksheet: %zu/%zu students", d, names.size());
  });
  line.done();
  std::string cls = "student,seed\n";
  for (const auto& n : names) cls += csvCell(n) + "," + std::to_string(studentSeed(n)) + "\n";
  writeFile(dir.file("class.csv"), cls);
  writeFile(dir.file("index.html"), teacherIndex(base, o, names, cell_counts));
  dir.commit();
  // The runs' warnings (a missing ffmpeg, a plot not drawn), once each with the students who had them.
  std::vector<std::pair<std::string, std::string>> seen;
  for (size_t i = 0; i < names.size(); ++i)
    for (const auto& w : warnings[i]) {
      auto it = std::find_if(seen.begin(), seen.end(), [&](const auto& p) { return p.first == w; });
      if (it == seen.end()) seen.emplace_back(w, names[i]);
      else it->second += ", " + names[i];
    }
  for (const auto& w : seen) std::fprintf(stderr, "imubench: warning: %s (%s)\n", w.first.c_str(), w.second.c_str());
  std::printf(tr(lang, "%s: %zu students, %zu answer cells each\n", "%s : %zu élèves, %zu cases à remplir chacun\n"),
              base.name.c_str(), names.size(), cell_counts.front());
  std::printf(tr(lang, "hand out %s/students/NAME/ (worksheet.html, worksheet.xlsx, worksheet.csv, measurements.csv); "
                       "keep %s/key/ for grading: imubench grade HANDIN --worksheets --key %s/key --out OUT\n",
                 "à distribuer : %s/students/NOM/ (worksheet.html, worksheet.xlsx, worksheet.csv, measurements.csv) ; "
                 "à garder pour la correction : %s/key/ (imubench grade RENDUS --worksheets --key %s/key --out SORTIE)\n"),
              dir.finalPath().c_str(), dir.finalPath().c_str(), dir.finalPath().c_str());
  return 0;
}

}  // namespace imubench
