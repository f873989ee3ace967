#include "app/verbs/grade.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "app/config/scenario.h"
#include "app/outputs/markdown_html.h"  // htmlEscape, urlSegment
#include "app/outputs/report_page.h"    // the pages' style sheet
#include "app/outputs/xlsx.h"
#include "app/verbs/run.h"
#include "app/pipeline/serial_table.h"  // csvTextField
#include "app/pipeline/sketch_build.h"
#include "app/util/lang.h"
#include "app/util/parallel.h"
#include "app/util/progress.h"
#include "app/util/run_dir.h"

namespace fs = std::filesystem;

namespace imubench {

std::vector<GradeStudent> listClass(const std::string& dir, std::vector<std::string>& notes) {
  const char* expected = " (expected the class: one folder per student, each holding its sketch, e.g. alice/alice.ino)";
  if (dir.empty()) throw ScenarioError(std::string("grade: an empty class folder path") + expected);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) throw ScenarioError(dir + ": no such folder" + expected);
  if (!S_ISDIR(st.st_mode)) throw ScenarioError(dir + ": not a folder" + expected);
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) names.push_back(it->path().filename().string());
  if (ec) throw ScenarioError(dir + ": cannot list the folder: " + ec.message());
  std::sort(names.begin(), names.end());
  std::vector<GradeStudent> out;
  for (const auto& name : names) {
    if (name.empty() || name[0] == '.') continue;  // hidden (.git, .DS_Store, a run's partial folder), as ls does
    const fs::path p = fs::path(dir) / name;
    std::error_code e;
    if (!fs::is_directory(p, e)) {
      notes.push_back(name + ": " +
                      (p.extension() == ".ino" ? "an .ino directly in the class folder, ignored (each student's sketch "
                                                 "goes in a folder of its own: NAME/NAME.ino)"
                                               : "a file directly in the class folder, ignored"));
      continue;
    }
    if (fs::exists(p / kOutputMarker, e)) {
      notes.push_back(name + ": an imubench output folder, ignored");
      continue;
    }
    GradeStudent g;
    g.name = name;
    std::vector<std::string> inos;
    for (fs::directory_iterator it(p, e), end; !e && it != end; it.increment(e)) {
      std::error_code r;
      if (it->path().extension() == ".ino" && fs::is_regular_file(it->path(), r))
        inos.push_back(it->path().filename().string());
    }
    std::sort(inos.begin(), inos.end());
    if (e)
      g.why = "no sketch: the folder cannot be listed (" + e.message() + ")";
    else if (std::find(inos.begin(), inos.end(), name + ".ino") != inos.end())
      g.sketch = p.string();  // a sketch folder: NAME/NAME.ino with its tabs and sources
    else if (inos.size() == 1)
      g.sketch = (p / inos.front()).string();
    else if (inos.empty())
      g.why = "no sketch: no .ino file in the folder";
    else
      g.why = "no sketch: " + std::to_string(inos.size()) + " .ino files and none named " + name +
              ".ino (the Arduino IDE's sketch folder)";
    out.push_back(g);
  }
  if (out.empty()) throw ScenarioError(dir + ": no student folder" + expected);
  return out;
}

namespace {

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

}  // namespace

std::string firstBuildError(const std::string& message, const std::string& strip) {
  std::vector<std::string> lines;
  std::istringstream in(message);
  for (std::string l; std::getline(in, l);) {
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
    replaceAll(l, strip, "");
    lines.push_back(l);
  }
  // The compiler's error (collect2's "ld returned 1" only says that the link failed: the linker's reason comes first,
  // or the bench's own line on the memory that does not fit).
  for (const auto& l : lines)
    if ((l.find(": error:") != std::string::npos || l.find(": fatal error:") != std::string::npos) &&
        l.rfind("collect2:", 0) != 0)
      return l;
  for (const auto& l : lines)
    if (l.find("undefined reference to") != std::string::npos || l.find("multiple definition of") != std::string::npos)
      return l;
  for (const auto& l : lines)
    if (l.find(": error:") != std::string::npos) return l;
  for (size_t i = 1; i < lines.size(); ++i)
    if (!lines[i].empty()) return lines[i];
  return lines.empty() ? std::string() : lines.front();
}

namespace {

// One cell of the class's table: a text, a number with its decimals, or nothing.
struct Cell {
  enum class Kind { Empty, Text, Number } kind = Kind::Empty;
  std::string text;
  double value = 0;
  int decimals = 0;
};

Cell textCell(const std::string& s) {
  Cell c;
  if (!s.empty()) c.kind = Cell::Kind::Text, c.text = s;
  return c;
}

Cell numberCell(double v, int decimals) {
  Cell c;
  if (std::isfinite(v)) c.kind = Cell::Kind::Number, c.value = v, c.decimals = decimals;
  return c;
}

struct Column {
  std::string csv, en, fr;
  bool yesno = false;  // 1/0 in the CSV, yes/no where a person reads it
};

struct StudentResult {
  GradeStudent student;
  bool compiled = false, ran = false;
  std::string error;  // the first compiler error line, or why there is no sketch
  std::string log;    // the build's whole message (index.html)
  long long flash = 0, ram = 0;
  SketchScore sketch;
  double period_s = 0;
  std::string run_dir;  // the run's directory (inside OUT's temporary folder)
  std::vector<std::string> sketch_warnings, other_warnings;
};

const char* kAxes[3] = {"roll", "pitch", "yaw"};
const char* kAxesFr[3] = {"ROULIS", "TANGAGE", "LACET"};

std::vector<Column> gradeColumns(const Scenario::SerialAngles& map) {
  std::vector<Column> c = {{"student", "student", "élève"},
                           {"compiled", "compiled", "compilé", true},
                           {"error", "error", "erreur"},
                           {"flash_bytes", "flash [bytes]", "flash [octets]"},
                           {"ram_bytes", "RAM [bytes]", "RAM [octets]"},
                           {"lines", "lines", "lignes"},
                           {"value_lines", "value lines", "lignes avec valeurs"},
                           {"labels", "labels", "étiquettes"},
                           {"loop_hz", "loop [Hz]", "boucle [Hz]"}};
  const std::string* labels[3] = {&map.roll, &map.pitch, &map.yaw};
  for (int k = 0; k < 3; ++k) {
    if (labels[k]->empty()) continue;
    const std::string a = kAxes[k], f = kAxesFr[k];
    c.push_back({a + "_label", a + " label", f + " étiquette"});
    c.push_back({a + "_samples", a + " lines", f + " lignes"});
    c.push_back({a + "_rms_deg", a + " RMS [°]", f + " RMS [°]"});
    c.push_back({a + "_max_deg", a + " max [°]", f + " max [°]"});
    c.push_back({a + "_still_rms_deg", a + " RMS at rest [°]", f + " RMS au repos [°]"});
  }
  c.push_back({"warnings", "warnings", "avertissements"});
  return c;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string r;
  for (size_t i = 0; i < v.size(); ++i) r += (i ? sep : "") + v[i];
  return r;
}

std::vector<Cell> gradeRow(const StudentResult& r, const Scenario::SerialAngles& map) {
  std::vector<Cell> row = {textCell(r.student.name), numberCell(r.compiled ? 1 : 0, 0), textCell(r.error)};
  if (r.compiled) {
    row.push_back(numberCell(static_cast<double>(r.flash), 0));
    row.push_back(numberCell(static_cast<double>(r.ram), 0));
  } else {
    row.resize(row.size() + 2);
  }
  if (r.ran) {
    row.push_back(numberCell(static_cast<double>(r.sketch.lines), 0));
    row.push_back(numberCell(static_cast<double>(r.sketch.value_lines), 0));
    row.push_back(textCell(join(r.sketch.labels, "|")));
    row.push_back(numberCell(r.period_s > 0 ? 1 / r.period_s : NAN, 2));
  } else {
    row.resize(row.size() + 4);
  }
  const std::string* labels[3] = {&map.roll, &map.pitch, &map.yaw};
  for (int k = 0; k < 3; ++k) {
    if (labels[k]->empty()) continue;
    const SketchAngleScore* a = nullptr;
    for (const auto& s : r.sketch.angles)
      if (s.axis == kAxes[k]) a = &s;
    if (!r.ran || !a) {
      row.resize(row.size() + 5);
      continue;
    }
    row.push_back(textCell(a->label));
    row.push_back(numberCell(static_cast<double>(a->samples), 0));
    row.push_back(numberCell(a->rms_deg, 3));
    row.push_back(numberCell(a->max_deg, 3));
    row.push_back(numberCell(a->still_rms_deg, 3));
  }
  row.push_back(textCell(join(r.sketch_warnings, " | ")));
  return row;
}

std::string csvNumber(const Cell& c) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", c.decimals, c.value);
  return b;
}

std::string gradeCsv(const std::vector<Column>& cols, const std::vector<std::vector<Cell>>& rows) {
  std::string s;
  for (size_t i = 0; i < cols.size(); ++i) s += (i ? "," : "") + csvTextField(cols[i].csv);
  s += "\n";
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) s += ",";
      if (row[i].kind == Cell::Kind::Text) s += csvTextField(row[i].text);
      else if (row[i].kind == Cell::Kind::Number) s += csvNumber(row[i]);
    }
    s += "\n";
  }
  return s;
}

std::string mdCell(const std::string& s) { return markdownCell(s); }

// A cell as a person reads it (grade.md, index.html, grade.xlsx's text): numbers in the language's format.
std::string personText(const Column& col, const Cell& c, Lang lang) {
  if (c.kind == Cell::Kind::Empty) return "";
  if (c.kind == Cell::Kind::Text) return c.text;
  if (col.yesno) return c.value != 0 ? tr(lang, "yes", "oui") : tr(lang, "no", "non");
  return number(lang, c.value, c.decimals);
}

const std::string& header(const Column& c, Lang lang) { return lang == Lang::fr ? c.fr : c.en; }

// The intro a person reads first (grade.md, index.html): which scenario, how many students, what happened.
struct ClassCounts {
  size_t students = 0, compiled = 0, failed = 0, no_sketch = 0;
};

ClassCounts countClass(const std::vector<StudentResult>& results) {
  ClassCounts n;
  n.students = results.size();
  for (const auto& r : results) {
    if (r.compiled) ++n.compiled;
    else if (r.student.sketch.empty()) ++n.no_sketch;
    else ++n.failed;
  }
  return n;
}

std::string countsText(const ClassCounts& n, Lang lang) {
  char b[256];
  std::snprintf(b, sizeof(b), tr(lang, "%zu students: %zu compiled, %zu did not build, %zu without a sketch",
                                 "%zu élèves : %zu compilés, %zu en erreur de compilation, %zu sans programme"),
                n.students, n.compiled, n.failed, n.no_sketch);
  return b;
}

std::string gradeMarkdown(const Scenario& s, const GradeOptions& o, const std::vector<Column>& cols,
                          const std::vector<std::vector<Cell>>& rows, const ClassCounts& n,
                          const std::vector<std::string>& notes, Lang lang) {
  std::ostringstream md;
  md << "# " << tr(lang, "imubench grade: ", "imubench grade : ") << mdCell(s.name) << "\n\n";
  md << tr(lang, "Scenario", "Scénario") << " `" << o.scenario << "`";
  for (const auto& set : o.sets) md << " `--set " << set << "`";
  md << tr(lang, ", without video. ", ", sans vidéo. ") << countsText(n, lang) << ".";
  if (!s.serial_angles.any())
    md << " " << tr(lang, "No printed label is mapped to an angle (outputs.serial.angles): no angle is scored.",
                    "Aucune étiquette affichée n'est associée à un angle (outputs.serial.angles) : aucun angle n'est "
                    "évalué.");
  else
    md << " " << tr(lang, "Angles compared with the truth in the convention", "Angles comparés à la vérité dans la convention")
       << " `" << s.serial_angles.convention << "`.";
  md << "\n\n|";
  for (const auto& c : cols) md << " " << mdCell(header(c, lang)) << " |";
  md << "\n|";
  for (size_t i = 0; i < cols.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& row : rows) {
    md << "|";
    for (size_t i = 0; i < row.size(); ++i) {
      const std::string t = mdCell(personText(cols[i], row[i], lang));
      md << (t.empty() ? " |" : " " + t + " |");
    }
    md << "\n";
  }
  if (!notes.empty()) {
    md << "\n" << tr(lang, "Ignored in the class folder:", "Ignorés dans le dossier de la classe :") << "\n\n";
    for (const auto& note : notes) md << "- " << note << "\n";
  }
  return md.str();
}

void writeGradeXlsx(const std::string& path, const std::vector<Column>& cols, const std::vector<std::vector<Cell>>& rows,
                    Lang lang) {
  lxw_workbook* wb = newWorkbook(path, "imubench grade");
  lxw_format* bold = workbook_add_format(wb);
  format_set_bold(bold);
  lxw_format* formats[4];
  for (int d = 0; d < 4; ++d) {
    formats[d] = workbook_add_format(wb);
    format_set_num_format(formats[d], d == 0 ? "0" : ("0." + std::string(static_cast<size_t>(d), '0')).c_str());
  }
  lxw_worksheet* ws = workbook_add_worksheet(wb, "grade");
  if (!ws) {
    workbook_close(wb);
    throw std::runtime_error(path + ": cannot add the sheet");
  }
  for (size_t c = 0; c < cols.size(); ++c)
    worksheet_write_string(ws, 0, static_cast<lxw_col_t>(c), header(cols[c], lang).c_str(), bold);
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) {
      const Cell& cell = rows[r][c];
      const auto row = static_cast<lxw_row_t>(r + 1);
      const auto col = static_cast<lxw_col_t>(c);
      if (cell.kind == Cell::Kind::Number)  // a string is never a formula: worksheet_write_string writes it as text
        worksheet_write_number(ws, row, col, cell.value, formats[std::min(3, std::max(0, cell.decimals))]);
      else if (cell.kind == Cell::Kind::Text)
        worksheet_write_string(ws, row, col, cell.text.c_str(), nullptr);
    }
  worksheet_freeze_panes(ws, 1, 1);
  worksheet_set_column(ws, 0, 0, 20, nullptr);
  worksheet_set_column(ws, 1, static_cast<lxw_col_t>(cols.size() - 1), 14, nullptr);
  const lxw_error e = workbook_close(wb);
  if (e != LXW_NO_ERROR) throw std::runtime_error(path + ": write error (" + lxw_strerror(e) + ")");
}

std::string gradeIndexHtml(const Scenario& s, const GradeOptions& o, const std::vector<Column>& cols,
                           const std::vector<std::vector<Cell>>& rows, const std::vector<StudentResult>& results,
                           const std::vector<std::string>& report_links, const ClassCounts& n,
                           const std::vector<std::string>& notes, Lang lang) {
  std::ostringstream h;
  const std::string title = tr(lang, "imubench grade: ", "imubench grade : ") + s.name;
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(lang) << "\">\n<head>\n<meta charset=\"utf-8\">\n"
    << report_page::kNoScriptCsp << "<title>"
    << htmlEscape(title) << "</title>\n<style>" << report_page::kStyle
    << "td.text{text-align:left}</style>\n</head>\n<body>\n<h1>" << htmlEscape(title) << "</h1>\n<p>"
    << tr(lang, "Scenario", "Scénario") << " <code>" << htmlEscape(o.scenario) << "</code>";
  for (const auto& set : o.sets) h << " <code>--set " << htmlEscape(set) << "</code>";
  h << tr(lang, ", without video. ", ", sans vidéo. ") << htmlEscape(countsText(n, lang)) << ". "
    << tr(lang, "Each student's name links to the report of its run.",
          "Le nom de chaque élève mène au rapport de sa simulation.")
    << "</p>\n<table>\n<thead><tr>";
  for (const auto& c : cols) h << "<th>" << htmlEscape(header(c, lang)) << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    h << "<tr>";
    for (size_t i = 0; i < rows[r].size(); ++i) {
      const std::string t = htmlEscape(personText(cols[i], rows[r][i], lang));
      if (i == 0 && !report_links[r].empty())
        h << "<td><a href=\"" << htmlEscape(report_links[r]) << "\">" << t << "</a></td>";
      else
        h << (rows[r][i].kind == Cell::Kind::Text ? "<td class=\"text\">" : "<td>") << t << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody>\n</table>\n";
  bool any_error = false;
  for (const auto& r : results) any_error |= !r.log.empty();
  if (any_error) {
    h << "<h2>" << tr(lang, "Build errors", "Erreurs de compilation") << "</h2>\n";
    for (const auto& r : results)
      if (!r.log.empty()) h << "<h3>" << htmlEscape(r.student.name) << "</h3>\n<pre>" << htmlEscape(r.log) << "</pre>\n";
  }
  if (!notes.empty()) {
    h << "<h2>" << tr(lang, "Ignored in the class folder", "Ignorés dans le dossier de la classe") << "</h2>\n<ul>\n";
    for (const auto& note : notes) h << "<li>" << htmlEscape(note) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<h2>" << tr(lang, "Files", "Fichiers") << "</h2>\n<ul>\n";
  for (const char* f : {"grade.csv", "grade.md", "grade.xlsx"}) h << "<li><a href=\"" << f << "\">" << f << "</a></li>\n";
  h << "</ul>\n</body>\n</html>\n";
  return h.str();
}

// The width of a text on a terminal: its UTF-8 characters.
size_t columns(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string pad(const std::string& s, size_t width) {
  const size_t n = columns(s);
  return n >= width ? s : s + std::string(width - n, ' ');
}

// The builds are serialised: buildSketch's cache folders are made in a temporary named after the process, so two
// threads building the same library at once would share it.
std::mutex build_mutex;

}  // namespace

int runGrade(const GradeOptions& o) {
  if (o.worksheets) return runWorksheetGrade(o);
  if (!o.key.empty()) throw ScenarioError("grade: --key is for --worksheets (the students' filled worksheets)");
  if (o.scenario.empty()) throw ScenarioError("grade: --scenario FILE is required (or --worksheets --key DIR/key)");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> notes;
  const std::vector<GradeStudent> students = listClass(o.dir, notes);
  if (o.out.empty()) throw ScenarioError("grade: --out OUT is required (the folder for grade.csv, grade.md, ...)");
  // Compiler messages name the sketch by its absolute path (firmware.sketch is resolved so): shown relative to DIR.
  std::string strip = fs::absolute(fs::path(o.dir)).lexically_normal().string();
  if (strip.empty() || strip.back() != '/') strip += '/';
  const std::string text = readScenarioFile(o.scenario);
  auto setsFor = [&](const std::string& sketch) {
    std::vector<std::string> sets = o.sets;
    if (!o.lang.empty()) sets.push_back("outputs.lang=" + o.lang);
    if (!sketch.empty()) sets.push_back(sketchSet(sketch));  // relative to the current folder, made absolute
    sets.push_back("outputs.video=false");
    return sets;
  };
  // The scenario and every --set checked before any work (with a student's sketch when there is one).
  std::string first_sketch;
  for (const auto& st : students)
    if (first_sketch.empty()) first_sketch = st.sketch;
  const Scenario base = parseScenario(text, o.scenario, setsFor(first_sketch));
  const Lang lang = base.lang;

  RunDir dir(o.out, o.force);
  fs::create_directory(dir.file("runs"));
  std::vector<StudentResult> results(students.size());
  std::atomic<size_t> done{0};
  const ProgressLine line(stderr);
  parallelFor(students.size(), o.jobs, [&](size_t i) {
    if (stopRequested()) throw Interrupted("interrupted");
    StudentResult& r = results[i];
    r.student = students[i];
    if (r.student.sketch.empty()) {
      r.error = r.student.why;
    } else {
      Scenario s;
      bool ok = true;
      try {
        s = parseScenario(text, o.scenario, setsFor(r.student.sketch));
        std::lock_guard<std::mutex> lock(build_mutex);
        const SketchBuild b = buildSketch(s.sketch, s.libraries);
        r.flash = b.flash_bytes;
        r.ram = b.ram_bytes;
      } catch (const ScenarioError& e) {  // the student's build error: its row, not the verb's failure
        if (stopRequested()) throw Interrupted("interrupted");  // a compiler stopped by Ctrl-C
        ok = false;
        r.error = firstBuildError(e.what(), strip);
        std::string log = e.what();
        replaceAll(log, strip, "");
        r.log = log;
      }
      if (ok) {
        r.compiled = true;
        RunOptions ro;
        ro.out = dir.file("runs/" + r.student.name);
        ro.video = false;
        RunResult res = runScenario(s, ro);
        r.ran = true;
        r.run_dir = res.dir;
        r.sketch = std::move(res.sketch);
        r.period_s = res.stats.pil_period_s;
        for (const auto& w : res.stats.warnings)
          (w.rfind("sketch:", 0) == 0 ? r.sketch_warnings : r.other_warnings).push_back(w);
      }
    }
    const size_t d = ++done;
    line.show("grade: %zu/%zu students", d, students.size());
    if (stopRequested()) throw Interrupted("interrupted");
  });
  line.done();

  const std::vector<Column> cols = gradeColumns(base.serial_angles);
  std::vector<std::vector<Cell>> rows;
  std::vector<std::string> links;
  for (const auto& r : results) {
    rows.push_back(gradeRow(r, base.serial_angles));
    std::string link;
    if (r.ran) {
      std::error_code ec;
      const std::string run = "runs/" + urlSegment(r.student.name) + "/";
      if (fs::exists(fs::path(r.run_dir) / "report.html", ec)) link = run + "report.html";
      else if (fs::exists(fs::path(r.run_dir) / "report.md", ec)) link = run + "report.md";
      else link = run;
    }
    links.push_back(link);
  }
  const ClassCounts n = countClass(results);
  writeFile(dir.file("grade.csv"), gradeCsv(cols, rows));
  writeFile(dir.file("grade.md"), gradeMarkdown(base, o, cols, rows, n, notes, lang));
  writeGradeXlsx(dir.file("grade.xlsx"), cols, rows, lang);
  writeFile(dir.file("index.html"), gradeIndexHtml(base, o, cols, rows, results, links, n, notes, lang));
  dir.commit();

  // What the teacher reads: the notes and the runs' own warnings (once each), then the summary table.
  for (const auto& note : notes) std::fprintf(stderr, "imubench: note: %s\n", note.c_str());
  std::vector<std::pair<std::string, std::string>> warnings;  // (warning, the students who had it)
  for (const auto& r : results)
    for (const auto& w : r.other_warnings) {
      auto it = std::find_if(warnings.begin(), warnings.end(), [&](const auto& p) { return p.first == w; });
      if (it == warnings.end()) warnings.emplace_back(w, r.student.name);
      else it->second += ", " + r.student.name;
    }
  for (const auto& w : warnings) std::fprintf(stderr, "imubench: warning: %s (%s)\n", w.first.c_str(), w.second.c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(tr(lang, "%s: %s, in %s s wall\n", "%s : %s, en %s s\n"), base.name.c_str(), countsText(n, lang).c_str(),
              number(lang, wall, 1).c_str());
  size_t w = 7;
  for (const auto& r : results) w = std::max(w, columns(r.student.name));
  std::printf("%s  %s", pad(tr(lang, "student", "élève"), w).c_str(), pad(tr(lang, "compiled", "compilé"), 8).c_str());
  const std::string* labels[3] = {&base.serial_angles.roll, &base.serial_angles.pitch, &base.serial_angles.yaw};
  for (int k = 0; k < 3; ++k)
    if (!labels[k]->empty())
      std::printf(" %12s", (std::string(lang == Lang::fr ? kAxesFr[k] : kAxes[k]) + " RMS").c_str());
  std::printf("\n");
  for (const auto& r : results) {
    std::printf("%s  %s", pad(r.student.name, w).c_str(), pad(r.compiled ? tr(lang, "yes", "oui") : tr(lang, "no", "non"), 8).c_str());
    if (!r.compiled) {
      std::printf(" %s\n", r.error.c_str());
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      if (labels[k]->empty()) continue;
      double rms = NAN;
      for (const auto& a : r.sketch.angles)
        if (a.axis == kAxes[k]) rms = a.rms_deg;
      if (std::isfinite(rms)) std::printf(" %11s°", number(lang, rms, 2).c_str());
      else std::printf(" %13s ", "—");
    }
    std::printf("\n");
  }
  if (!base.serial_angles.any())
    std::printf(tr(lang, "no printed label is mapped to an angle: add outputs.serial.angles to score them\n",
                   "aucune étiquette affichée n'est associée à un angle : ajoutez outputs.serial.angles pour les évaluer\n"));
  std::printf(tr(lang, "grade directory: %s (grade.csv, grade.md, grade.xlsx, index.html, runs/)\n",
                 "dossier des notes : %s (grade.csv, grade.md, grade.xlsx, index.html, runs/)\n"),
              dir.finalPath().c_str());
  return 0;
}

}  // namespace imubench
