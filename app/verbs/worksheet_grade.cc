// imubench grade HANDIN --worksheets --key DIR/key --out OUT: the class's filled worksheets against their keys
// (worksheet.h). One row per student and cell in grade.csv; grade.md, grade.xlsx and index.html a row per student.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "app/config/scenario.h"
#include "app/outputs/markdown_html.h"
#include "app/outputs/report_page.h"
#include "app/outputs/xlsx.h"
#include "app/util/lang.h"
#include "app/util/run_dir.h"
#include "app/verbs/grade.h"
#include "app/verbs/worksheet.h"
#include "app/verbs/worksheet_files.h"

namespace fs = std::filesystem;

namespace imubench {

namespace {

struct CellGrade {
  std::string cell, value, unit, reason;
  double expected = 0, tolerance = 0;
  bool ok = false;
};

struct StudentGrade {
  std::string name;
  bool handed_in = false;
  std::vector<CellGrade> cells;
  size_t ok = 0;
};

// The folders of `dir` (hidden entries and imubench's output folders skipped), sorted.
std::vector<std::string> folders(const std::string& dir, std::vector<std::string>* files) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.empty() || n[0] == '.') continue;
    std::error_code e;
    if (!fs::is_directory(it->path(), e)) {
      if (files) files->push_back(n);
      continue;
    }
    if (fs::exists(it->path() / kOutputMarker, e) && !fs::exists(it->path() / "key.csv", e)) continue;
    out.push_back(n);
  }
  if (ec) throw ScenarioError(dir + ": cannot list the folder: " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

void requireFolder(const std::string& path, const std::string& what) {
  struct stat st {};
  if (path.empty()) throw ScenarioError("grade --worksheets: an empty path for " + what);
  if (::stat(path.c_str(), &st) != 0) throw ScenarioError(path + ": no such folder (expected " + what + ")");
  if (!S_ISDIR(st.st_mode)) throw ScenarioError(path + ": not a folder (expected " + what + ")");
}

CellGrade gradeCell(const KeyCell& k, const HandedCell* h, bool handed_in, Lang l) {
  CellGrade g;
  g.cell = k.cell;
  g.expected = k.value;
  g.tolerance = k.tolerance;
  g.unit = k.unit;
  if (!handed_in) {
    g.reason = tr(l, "no worksheet.csv handed in", "pas de worksheet.csv rendu");
    return g;
  }
  g.value = h ? h->value : "";
  const size_t a = g.value.find_first_not_of(" \t"), b = g.value.find_last_not_of(" \t");
  g.value = a == std::string::npos ? "" : g.value.substr(a, b - a + 1);
  if (g.value.empty()) {
    g.reason = tr(l, "left empty", "non rempli");
    return g;
  }
  double v;
  std::string why;
  if (!parseStudentNumber(g.value, v, why)) {
    g.reason = std::string(tr(l, "unreadable: not a number", "illisible : pas un nombre"));
    return g;
  }
  const double err = v - k.value;
  g.ok = std::fabs(err) <= k.tolerance + 1e-9 * std::max(1.0, std::fabs(k.value));
  if (!g.ok) {
    char b2[160];
    std::snprintf(b2, sizeof(b2), tr(l, "off by %s %s, beyond the tolerance", "écart de %s %s, au-delà de la tolérance"),
                  number(l, err, 4).c_str(), k.unit.c_str());
    g.reason = b2;
  }
  return g;
}

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

std::string gradeCsv(const std::vector<StudentGrade>& students) {
  std::string s = "student,cell,value,expected,tolerance,ok,unit,reason\n";
  for (const auto& st : students)
    for (const auto& c : st.cells)
      s += csvCell(st.name) + "," + c.cell + "," + csvCell(c.value) + "," + num(c.expected) + "," + num(c.tolerance) +
           "," + (c.ok ? "1" : "0") + "," + csvCell(c.unit) + "," + csvCell(c.reason) + "\n";
  return s;
}

std::string percent(Lang l, const StudentGrade& st) {
  return st.cells.empty() ? "—" : number(l, 100.0 * static_cast<double>(st.ok) / static_cast<double>(st.cells.size()), 0) + " %";
}

std::string wrongList(const StudentGrade& st) {
  std::string w;
  for (const auto& c : st.cells)
    if (!c.ok) w += (w.empty() ? "" : ", ") + c.cell;
  return w;
}

std::string gradeMd(const GradeOptions& o, const std::vector<StudentGrade>& students, Lang l) {
  std::ostringstream md;
  md << "# " << tr(l, "imubench grade: worksheets", "imubench grade : fiches de TP") << "\n\n"
     << tr(l, "Hand-ins", "Rendus") << " `" << o.dir << "`, " << tr(l, "keys", "corrigés") << " `" << o.key << "`. "
     << tr(l, "A cell is right when it differs from the key's value by no more than its tolerance (key.csv).",
           "Une case est juste quand son écart à la valeur du corrigé ne dépasse pas sa tolérance (key.csv).")
     << "\n\n| " << tr(l, "student", "élève") << " | " << tr(l, "right", "justes") << " | "
     << tr(l, "score", "score") << " | " << tr(l, "wrong or missing cells", "cases fausses ou manquantes") << " |\n|---|---|---|---|\n";
  for (const auto& st : students)
    md << "| " << markdownCell(st.name) << " | " << st.ok << "/" << st.cells.size() << " | " << percent(l, st) << " | "
       << markdownCell(st.handed_in ? wrongList(st) : tr(l, "not handed in", "non rendu")) << " |\n";
  for (const auto& st : students) {
    if (st.ok == st.cells.size() || !st.handed_in) continue;
    md << "\n## " << markdownCell(st.name) << "\n\n| " << tr(l, "cell", "case") << " | "
       << tr(l, "value", "valeur") << " | " << tr(l, "expected", "attendu") << " | " << tr(l, "tolerance", "tolérance")
       << " | " << tr(l, "why", "motif") << " |\n|---|---|---|---|---|\n";
    for (const auto& c : st.cells)
      if (!c.ok)
        md << "| `" << c.cell << "` | " << markdownCell(c.value) << " | " << number(l, c.expected, 4) << " " << c.unit
           << " | ±" << number(l, c.tolerance, 4) << " | " << markdownCell(c.reason) << " |\n";
  }
  return md.str();
}

void gradeXlsx(const std::string& path, const std::vector<StudentGrade>& students, Lang l) {
  lxw_workbook* wb = newWorkbook(path, "imubench grade (worksheets)");
  lxw_format* bold = workbook_add_format(wb);
  format_set_bold(bold);
  lxw_worksheet* a = workbook_add_worksheet(wb, tr(l, "students", "eleves"));
  lxw_worksheet* b = workbook_add_worksheet(wb, tr(l, "cells", "cases"));
  if (!a || !b) {
    workbook_close(wb);
    throw std::runtime_error(path + ": cannot add the sheets");
  }
  const char* ha[4] = {tr(l, "student", "élève"), tr(l, "right", "justes"), tr(l, "cells", "cases"),
                       tr(l, "wrong or missing", "fausses ou manquantes")};
  for (int c = 0; c < 4; ++c) worksheet_write_string(a, 0, static_cast<lxw_col_t>(c), ha[c], bold);
  for (size_t r = 0; r < students.size(); ++r) {
    const auto row = static_cast<lxw_row_t>(r + 1);
    worksheet_write_string(a, row, 0, students[r].name.c_str(), nullptr);
    worksheet_write_number(a, row, 1, static_cast<double>(students[r].ok), nullptr);
    worksheet_write_number(a, row, 2, static_cast<double>(students[r].cells.size()), nullptr);
    worksheet_write_string(a, row, 3, wrongList(students[r]).c_str(), nullptr);
  }
  const char* hb[8] = {"student", "cell", "value", "expected", "tolerance", "ok", "unit", "reason"};
  for (int c = 0; c < 8; ++c) worksheet_write_string(b, 0, static_cast<lxw_col_t>(c), hb[c], bold);
  lxw_row_t row = 1;
  for (const auto& st : students)
    for (const auto& c : st.cells) {
      worksheet_write_string(b, row, 0, st.name.c_str(), nullptr);
      worksheet_write_string(b, row, 1, c.cell.c_str(), nullptr);
      worksheet_write_string(b, row, 2, c.value.c_str(), nullptr);  // as typed: text, never a formula
      worksheet_write_number(b, row, 3, c.expected, nullptr);
      worksheet_write_number(b, row, 4, c.tolerance, nullptr);
      worksheet_write_number(b, row, 5, c.ok ? 1 : 0, nullptr);
      worksheet_write_string(b, row, 6, c.unit.c_str(), nullptr);
      worksheet_write_string(b, row, 7, c.reason.c_str(), nullptr);
      ++row;
    }
  worksheet_set_column(a, 0, 0, 24, nullptr);
  worksheet_set_column(b, 1, 1, 36, nullptr);
  const lxw_error e = workbook_close(wb);
  if (e != LXW_NO_ERROR) throw std::runtime_error(path + ": write error (" + lxw_strerror(e) + ")");
}

std::string gradeHtml(const GradeOptions& o, const std::vector<StudentGrade>& students, Lang l) {
  std::ostringstream h;
  const std::string title = tr(l, "imubench grade: worksheets", "imubench grade : fiches de TP");
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(l) << "\">\n<head>\n<meta charset=\"utf-8\">\n"
    << report_page::kNoScriptCsp << "<title>" << htmlEscape(title) << "</title>\n<style>" << report_page::kStyle
    << "td.text{text-align:left}</style>\n</head>\n<body>\n<h1>" << htmlEscape(title) << "</h1>\n<p>"
    << tr(l, "Hand-ins", "Rendus") << " <code>" << htmlEscape(o.dir) << "</code>, " << tr(l, "keys", "corrigés")
    << " <code>" << htmlEscape(o.key) << "</code>.</p>\n<table>\n<thead><tr><th>" << tr(l, "student", "élève")
    << "</th><th>" << tr(l, "right", "justes") << "</th><th>" << tr(l, "score", "score") << "</th><th>"
    << tr(l, "wrong or missing cells", "cases fausses ou manquantes") << "</th></tr></thead>\n<tbody>\n";
  for (const auto& st : students)
    h << "<tr><td>" << htmlEscape(st.name) << "</td><td>" << st.ok << "/" << st.cells.size() << "</td><td>"
      << htmlEscape(percent(l, st)) << "</td><td class=\"text\">"
      << htmlEscape(st.handed_in ? wrongList(st) : tr(l, "not handed in", "non rendu")) << "</td></tr>\n";
  h << "</tbody>\n</table>\n<h2>" << tr(l, "Files", "Fichiers") << "</h2>\n<ul>\n";
  for (const char* f : {"grade.csv", "grade.md", "grade.xlsx"}) h << "<li><a href=\"" << f << "\">" << f << "</a></li>\n";
  h << "</ul>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace

int runWorksheetGrade(const GradeOptions& o) {
  if (!o.scenario.empty())
    throw ScenarioError("grade --worksheets: --scenario is for sketches; the worksheets are graded against --key");
  if (o.key.empty()) throw ScenarioError("grade --worksheets: --key DIR/key is required (imubench worksheet's key folder)");
  if (o.out.empty()) throw ScenarioError("grade --worksheets: --out OUT is required");
  Lang lang = langFromEnvironment();
  if (!o.lang.empty() && !parseLang(o.lang, lang)) throw ScenarioError("--lang: '" + o.lang + "': expected en or fr");
  requireFolder(o.dir, "the hand-ins: one folder per student holding their worksheet.csv");
  requireFolder(o.key, "the answer keys imubench worksheet wrote: DIR/key/NAME/key.csv");
  // Every key and every hand-in read (and refused with file:line) before anything is written.
  std::map<std::string, std::vector<KeyCell>> keys;
  for (const auto& n : folders(o.key, nullptr)) {
    const std::string k = (fs::path(o.key) / n / "key.csv").string();
    std::error_code ec;
    if (!fs::exists(k, ec)) {
      const bool whole = fs::exists(fs::path(o.key) / "key", ec) && fs::exists(fs::path(o.key) / "students", ec);
      throw ScenarioError(k + ": missing (expected the answer key imubench worksheet wrote" +
                          (whole ? "; --key names the worksheet's key folder: --key " + (fs::path(o.key) / "key").string()
                                 : std::string()) +
                          ")");
    }
    keys[n] = readKeyCsv(k);
  }
  if (keys.empty()) throw ScenarioError(o.key + ": no student's key in it (expected DIR/key/NAME/key.csv)");
  std::vector<std::string> files;
  std::map<std::string, std::vector<HandedCell>> handed;
  std::map<std::string, bool> has_file;
  for (const auto& n : folders(o.dir, &files)) {
    const auto it = keys.find(n);
    if (it == keys.end())
      throw ScenarioError((fs::path(o.dir) / n).string() + ": no key for the student '" + n + "' in " + o.key +
                          " (the hand-in folder is named as the student was on the worksheet's class list)");
    const std::string w = (fs::path(o.dir) / n / "worksheet.csv").string();
    std::error_code ec;
    has_file[n] = fs::exists(w, ec);
    if (has_file[n]) handed[n] = readWorksheetCsv(w, it->second);
  }
  for (const auto& f : files)
    if (f.size() > 4 && f.compare(f.size() - 4, 4, ".csv") == 0)
      throw ScenarioError((fs::path(o.dir) / f).string() +
                          ": a file directly in the hand-in folder (each student's worksheet.csv goes in a folder "
                          "named as the student: " + o.dir + "/NAME/worksheet.csv)");
  std::vector<StudentGrade> students;
  for (const auto& kv : keys) {
    StudentGrade st;
    st.name = kv.first;
    st.handed_in = has_file.count(kv.first) && has_file[kv.first];
    const auto& h = handed[kv.first];
    for (const auto& k : kv.second) {
      const HandedCell* found = nullptr;
      for (const auto& c : h)
        if (c.cell == k.cell) found = &c;
      st.cells.push_back(gradeCell(k, found, st.handed_in, lang));
      st.ok += st.cells.back().ok;
    }
    students.push_back(st);
  }
  RunDir dir(o.out, o.force);
  writeFile(dir.file("grade.csv"), gradeCsv(students));
  writeFile(dir.file("grade.md"), gradeMd(o, students, lang));
  gradeXlsx(dir.file("grade.xlsx"), students, lang);
  writeFile(dir.file("index.html"), gradeHtml(o, students, lang));
  dir.commit();
  size_t width = 7;
  auto columns = [](const std::string& s) {  // a name's width on a terminal: its UTF-8 characters
    size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  for (const auto& st : students) width = std::max(width, columns(st.name));
  for (const auto& st : students)
    std::printf("%s%s  %zu/%zu%s\n", st.name.c_str(), std::string(width - columns(st.name), ' ').c_str(), st.ok,
                st.cells.size(), st.handed_in ? "" : tr(lang, "  (not handed in)", "  (non rendu)"));
  std::printf(tr(lang, "grade directory: %s (grade.csv, grade.md, grade.xlsx, index.html)\n",
                 "dossier des notes : %s (grade.csv, grade.md, grade.xlsx, index.html)\n"),
              dir.finalPath().c_str());
  return 0;
}

}  // namespace imubench
