#include "app/verbs/worksheet_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/outputs/gnuplot.h"
#include "app/outputs/markdown_html.h"  // htmlEscape
#include "app/outputs/report_page.h"    // the pages' style sheet
#include "app/outputs/xlsx.h"
#include "app/util/run_dir.h"

namespace imubench {

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string keyNumber(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", std::max(0, decimals), v);
  std::string s = b;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // "-0.000": 0.000
  return s;
}

namespace {

// The student's columns of a table: what places a row (its label, the segment's times and axis, the offset's unit),
// then every column that holds an answer cell.
std::vector<size_t> studentColumns(const CourseTableData& t, const std::vector<AnswerCell>& cells, size_t ti) {
  static const std::map<std::string, std::vector<std::string>> context = {
      {"verification", {"position"}},
      {"segments", {"index", "motion", "from", "to", "axis"}},
      {"calibration", {"axis", "unit"}},
      {"range", {"axis"}}};
  std::vector<size_t> cols;
  const auto it = context.find(t.id);
  if (it != context.end())
    for (const auto& id : it->second) {
      const auto c = std::find(t.col_ids.begin(), t.col_ids.end(), id);
      if (c != t.col_ids.end()) cols.push_back(static_cast<size_t>(c - t.col_ids.begin()));
    }
  std::vector<size_t> answer;
  for (const auto& a : cells)
    if (a.table == ti && std::find(answer.begin(), answer.end(), a.col) == answer.end()) answer.push_back(a.col);
  std::sort(answer.begin(), answer.end());
  for (size_t c : answer)
    if (std::find(cols.begin(), cols.end(), c) == cols.end()) cols.push_back(c);
  std::sort(cols.begin(), cols.end());
  return cols;
}

const AnswerCell* answerAt(const std::vector<AnswerCell>& cells, size_t ti, size_t r, size_t c) {
  for (const auto& a : cells)
    if (a.table == ti && a.row == r && a.col == c) return &a;
  return nullptr;
}

// Whether row r of table ti holds an answer cell (the others, e.g. positions the run did not visit, are left out).
bool rowHasAnswer(const std::vector<AnswerCell>& cells, size_t ti, size_t r) {
  return std::any_of(cells.begin(), cells.end(), [&](const AnswerCell& a) { return a.table == ti && a.row == r; });
}

// The tables that hold answer cells, in order.
std::vector<size_t> sheetTables(const StudentSheet& sh) {
  std::vector<size_t> out;
  for (const auto& a : sh.cells)
    if (std::find(out.begin(), out.end(), a.table) == out.end()) out.push_back(a.table);
  return out;
}

std::string plain(std::string s) {  // the Markdown backquotes are the report's
  s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
  return s;
}

// A context cell as the student reads it (never an answer: a number there is the scenario's, e.g. a segment's times).
// In an answer column, a cell that is no answer shows why (not visited, undefined) or a dash.
std::string contextText(const TableCell& c, Lang l, bool answer_column) {
  if (c.kind == TableCell::Kind::Text) return plain(c.text);
  if (c.kind == TableCell::Kind::Number) return answer_column ? "—" : number(l, c.value, c.decimals);
  return c.text.empty() || c.text == " " ? "—" : c.text;
}

// What the student is asked for a table, in the run's language.
std::string instructions(const CourseTableData& t, const StudentSheet& sh) {
  const Lang l = sh.s.lang;
  if (t.id == "verification") {
    std::string calib;
    if (sh.s.calibration_samples > 0 && sh.s.calibrate_accel)
      calib = tr(l, ", after your calibration offsets (§6.4: real value = (raw − offset) × sensitivity)",
                 ", après vos offsets d'étalonnage (§6.4 : valeur réelle = (brute − offset) × sensibilité)");
    else
      calib = tr(l, ", as the driver converted them (the accelerometer is not calibrated)",
                 ", valeurs telles que le pilote les convertit (accéléromètre non étalonné)");
    return tr(l, "For each position the rig held: the mean of Ax, Ay, Az [g] over the last second of the hold",
              "Pour chaque position tenue par le banc : la moyenne de Ax, Ay, Az [g] sur la dernière seconde de l'arrêt") +
           calib +
           tr(l, "; then ROULIS and TANGAGE [°] computed from these means with the course's formulas (§8.5, choice 1: "
                 "ROULIS then TANGAGE). A dash: nothing to fill in (the angle is undefined in that position, §8.4).",
              " ; puis ROULIS et TANGAGE [°] calculés à partir de ces moyennes avec les formules du cours (§8.5, choix "
              "n°1 : ROULIS puis TANGAGE). Un tiret : rien à remplir (angle indéfini dans cette position, §8.4).");
  }
  if (t.id == "segments")
    return tr(l, "For each turn at constant rate: the mean angular rate [°/s] about the axis that turns, over the turn, "
                 "after your gyro offsets (§6.4), and the angle turned [°]: the sum of G·Δt over the whole turn (§9.2, "
                 "§9.4), the rests before and after included.",
              "Pour chaque rotation à vitesse constante : la vitesse angulaire moyenne [°/s] autour de l'axe qui "
              "tourne, pendant la rotation, après vos offsets du gyromètre (§6.4), et l'angle parcouru [°] : la somme "
              "des G·Δt sur toute la rotation (§9.2, §9.4), repos avant et après compris.");
  if (t.id == "calibration") {
    char b[640];
    std::snprintf(b, sizeof(b),
                  tr(l, "The offsets etalonnage() computes (§6.4): the mean of the %d samples read at rest at the start "
                        "(the firmware had read them by t = %s s)%s; in LSB, then in the unit (offset × the sensitivity "
                        "of the full scale set, §6.2).",
                     "Les offsets que calcule etalonnage() (§6.4) : la moyenne des %d échantillons lus au repos au "
                     "démarrage (le firmware les a lus avant t = %s s)%s ; en LSB, puis dans l'unité (offset × la "
                     "sensibilité de la pleine échelle réglée, §6.2)."),
                  sh.s.calibration_samples, number(l, sh.stats.calibration_end_s, 2).c_str(),
                  sh.s.calibrate_accel ? tr(l, ", Az's rectified so that the chip reads +1 g at rest",
                                            ", celui de Az rectifié pour que la puce indique +1 g au repos")
                                       : tr(l, ", the gyro's only (the accelerometer is not calibrated here)",
                                            ", ceux du gyromètre seulement (l'accéléromètre n'est pas étalonné ici)"));
    return b;
  }
  if (t.id == "range")
    return tr(l, "Shake record (§5.1): the smallest and largest value of each accelerometer axis [g] over the whole "
                 "record, then the full scale set in the chip, ±FS [g], that you deduce from them.",
              "Enregistrement de la secousse (§5.1) : la plus petite et la plus grande valeur de chaque axe de "
              "l'accéléromètre [g] sur tout l'enregistrement, puis la pleine échelle réglée dans la puce, ±PE [g], "
              "que vous en déduisez.");
  return "";
}

std::string seedText(const StudentSheet& sh) {
  const Lang l = sh.s.lang;
  return std::string(tr(l, "Your device: seed ", "Votre capteur : graine ")) + std::to_string(sh.seed) +
         tr(l, " (FNV-1a 64 of your name's UTF-8 bytes, top bit cleared). Each student has a device of their own: "
               "its offsets are not your neighbour's.",
            " (FNV-1a 64 bits des octets UTF-8 de votre nom, bit de poids fort à 0). Chaque élève a son propre "
            "capteur : ses offsets ne sont pas ceux de votre voisin.");
}

std::string handInText(Lang l) {
  return tr(l, "Fill in worksheet.html (its button saves worksheet.csv) or worksheet.xlsx (then save its sheet "
               "\"worksheet.csv\" as CSV under that name), and hand in worksheet.csv. A decimal comma or point, a "
               "unit after the number: both accepted.",
            "Remplissez worksheet.html (son bouton enregistre worksheet.csv) ou worksheet.xlsx (puis enregistrez sa "
            "feuille « worksheet.csv » au format CSV sous ce nom), et rendez worksheet.csv. Virgule ou point "
            "décimal, unité après le nombre : les deux sont acceptés.");
}

// "A1" notation of (row, col), both from 0.
std::string a1(size_t row, size_t col) {
  std::string c;
  for (size_t n = col + 1; n > 0; n = (n - 1) / 26) c.insert(c.begin(), static_cast<char>('A' + (n - 1) % 26));
  return c + std::to_string(row + 1);
}

void closeWorkbook(lxw_workbook* wb, const std::string& path) {
  const lxw_error e = workbook_close(wb);
  if (e != LXW_NO_ERROR) throw std::runtime_error(path + ": write error (" + lxw_strerror(e) + ")");
}

lxw_worksheet* addSheet(lxw_workbook* wb, const std::string& name, const std::string& path) {
  lxw_worksheet* ws = workbook_add_worksheet(wb, name.substr(0, 31).c_str());
  if (!ws) {
    workbook_close(wb);
    throw std::runtime_error(path + ": cannot add the sheet " + name);
  }
  return ws;
}

// One table's sheet: title, header of the student's columns, rows; answer cells blank and unlocked (student) or
// filled (key). `where` receives each answer cell's place for the worksheet.csv sheet's formulas.
void tableSheet(lxw_workbook* wb, lxw_worksheet* ws, const StudentSheet& sh, size_t ti, bool key, lxw_format* bold,
                lxw_format* input, std::map<std::string, std::string>* where) {
  const CourseTableData& t = sh.tables[ti];
  const Lang l = sh.s.lang;
  const std::vector<size_t> cols = studentColumns(t, sh.cells, ti);
  worksheet_write_string(ws, 0, 0, plain(t.title).c_str(), bold);
  worksheet_write_string(ws, 1, 0, instructions(t, sh).c_str(), nullptr);
  for (size_t j = 0; j < cols.size(); ++j)
    worksheet_write_string(ws, 3, static_cast<lxw_col_t>(j), plain(t.header[cols[j]]).c_str(), bold);
  std::map<int, lxw_format*> formats;
  lxw_row_t row = 3;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (!rowHasAnswer(sh.cells, ti, r)) continue;
    ++row;
    for (size_t j = 0; j < cols.size(); ++j) {
      const size_t c = cols[j];
      const auto col = static_cast<lxw_col_t>(j);
      const AnswerCell* a = answerAt(sh.cells, ti, r, c);
      if (a && key) {
        auto& f = formats[a->decimals];
        if (!f) {
          f = workbook_add_format(wb);
          format_set_num_format(f, a->decimals <= 0 ? "0" : ("0." + std::string(static_cast<size_t>(a->decimals), '0')).c_str());
        }
        worksheet_write_number(ws, row, col, a->value, f);
      } else if (a) {
        worksheet_write_blank(ws, row, col, input);
        if (where) (*where)[a->id] = a1(row, col);
      } else if (c < t.rows[r].size()) {
        const bool answer_column = std::any_of(sh.cells.begin(), sh.cells.end(),
                                               [&](const AnswerCell& x) { return x.table == ti && x.col == c; });
        worksheet_write_string(ws, row, col, contextText(t.rows[r][c], l, answer_column).c_str(), nullptr);
      }
    }
  }
  worksheet_set_column(ws, 0, 0, 30, nullptr);
  worksheet_set_column(ws, 1, static_cast<lxw_col_t>(std::max<size_t>(1, cols.size())), 16, nullptr);
}

void writeKeyCsv(const std::string& path, const StudentSheet& sh) {
  std::string s = "cell,value,tolerance,unit\n";
  for (const auto& a : sh.cells)
    s += a.id + "," + keyNumber(a.value, a.decimals) + "," + keyNumber(a.tolerance, a.decimals + 1) + "," +
         csvCell(a.unit) + "\n";
  writeFile(path, s);
}

void writeKeyXlsx(const std::string& path, const StudentSheet& sh) {
  const Lang l = sh.s.lang;
  lxw_workbook* wb = newWorkbook(path, "imubench worksheet key");
  lxw_format* bold = workbook_add_format(wb);
  format_set_bold(bold);
  lxw_worksheet* ws = addSheet(wb, "key", path);
  worksheet_write_string(ws, 0, 0, (std::string(tr(l, "Answer key: ", "Corrigé : ")) + sh.name).c_str(), bold);
  worksheet_write_string(ws, 1, 0, seedText(sh).c_str(), nullptr);
  const char* head[4] = {"cell", "value", "tolerance", "unit"};
  for (int c = 0; c < 4; ++c) worksheet_write_string(ws, 3, static_cast<lxw_col_t>(c), head[c], bold);
  for (size_t i = 0; i < sh.cells.size(); ++i) {
    const auto row = static_cast<lxw_row_t>(4 + i);
    worksheet_write_string(ws, row, 0, sh.cells[i].id.c_str(), nullptr);
    worksheet_write_number(ws, row, 1, std::stod(keyNumber(sh.cells[i].value, sh.cells[i].decimals)), nullptr);
    worksheet_write_number(ws, row, 2, sh.cells[i].tolerance, nullptr);
    worksheet_write_string(ws, row, 3, sh.cells[i].unit.c_str(), nullptr);
  }
  worksheet_set_column(ws, 0, 0, 34, nullptr);
  for (size_t ti : sheetTables(sh)) tableSheet(wb, addSheet(wb, sh.tables[ti].id, path), sh, ti, true, bold, nullptr, nullptr);
  closeWorkbook(wb, path);
}

void writeWorksheetXlsx(const std::string& path, const StudentSheet& sh) {
  const Lang l = sh.s.lang;
  lxw_workbook* wb = newWorkbook(path, "imubench worksheet");
  lxw_format* bold = workbook_add_format(wb);
  format_set_bold(bold);
  lxw_format* input = workbook_add_format(wb);
  format_set_unlocked(input);
  format_set_bg_color(input, 0xFFF3B0);
  format_set_border(input, LXW_BORDER_THIN);
  lxw_worksheet* intro = addSheet(wb, tr(l, "instructions", "consignes"), path);
  worksheet_write_string(intro, 0, 0, (sh.s.name + " — " + sh.name).c_str(), bold);
  worksheet_write_string(intro, 1, 0, plain(scenarioDescription(sh.s, l)).c_str(), nullptr);
  worksheet_write_string(intro, 2, 0, seedText(sh).c_str(), nullptr);
  worksheet_write_string(intro, 3, 0,
                         tr(l, "Your data: measurements.csv (the chip's samples as the driver converted them), "
                               "measurements.png, and the video when there is one.",
                            "Vos données : measurements.csv (les échantillons de la puce convertis par le pilote), "
                            "measurements.png, et la vidéo s'il y en a une."),
                         nullptr);
  worksheet_write_string(intro, 4, 0,
                         tr(l, "Fill the yellow cells of each sheet (the sheets are protected: only those can be "
                               "written).",
                            "Remplissez les cases jaunes de chaque feuille (les feuilles sont protégées : seules "
                            "celles-ci s'écrivent)."),
                         nullptr);
  worksheet_write_string(intro, 5, 0, handInText(l).c_str(), nullptr);
  worksheet_set_column(intro, 0, 0, 120, nullptr);
  worksheet_protect(intro, nullptr, nullptr);
  std::map<std::string, std::string> where;
  for (size_t ti : sheetTables(sh)) {
    lxw_worksheet* ws = addSheet(wb, sh.tables[ti].id, path);
    tableSheet(wb, ws, sh, ti, false, bold, input, &where);
    worksheet_protect(ws, nullptr, nullptr);
  }
  // The sheet that is worksheet.csv: each cell's id and what its yellow cell holds (empty while empty).
  lxw_worksheet* out = addSheet(wb, "worksheet.csv", path);
  worksheet_write_string(out, 0, 0, "cell", nullptr);
  worksheet_write_string(out, 0, 1, "value", nullptr);
  for (size_t i = 0; i < sh.cells.size(); ++i) {
    const AnswerCell& a = sh.cells[i];
    const auto row = static_cast<lxw_row_t>(1 + i);
    worksheet_write_string(out, row, 0, a.id.c_str(), nullptr);
    const std::string ref = sh.tables[a.table].id + "!" + where[a.id];
    worksheet_write_formula_str(out, row, 1, ("=IF(" + ref + "=\"\",\"\"," + ref + ")").c_str(), nullptr, "");
  }
  worksheet_set_column(out, 0, 0, 40, nullptr);
  worksheet_protect(out, nullptr, nullptr);
  closeWorkbook(wb, path);
}

// The page's script: the filled cells kept in the browser while the student works, and saved as worksheet.csv.
const char* kWorksheetJs = R"JS(
(function () {
  var inputs = document.querySelectorAll('input[data-cell]');
  var store = 'imubench-worksheet:' + document.body.dataset.student + ':' + document.body.dataset.scenario;
  var kept = {};
  try { kept = JSON.parse(localStorage.getItem(store) || '{}'); } catch (e) { kept = {}; }
  inputs.forEach(function (i) {
    if (kept[i.dataset.cell] !== undefined) i.value = kept[i.dataset.cell];
    i.addEventListener('input', function () {
      kept[i.dataset.cell] = i.value;
      try { localStorage.setItem(store, JSON.stringify(kept)); } catch (e) {}
    });
  });
  function field(v) {
    v = v.trim();
    return /[",\r\n]/.test(v) ? '"' + v.replace(/"/g, '""') + '"' : v;
  }
  document.getElementById('save').addEventListener('click', function () {
    var rows = ['cell,value'];
    inputs.forEach(function (i) { rows.push(i.dataset.cell + ',' + field(i.value)); });
    var blob = new Blob([rows.join('\n') + '\n'], {type: 'text/csv'});
    var a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'worksheet.csv';
    document.body.appendChild(a);
    a.click();
    a.remove();
  });
})();
)JS";

std::string worksheetHtml(const StudentSheet& sh, bool has_plot, bool has_video) {
  const Lang l = sh.s.lang;
  std::ostringstream body;
  const std::string title = std::string(tr(l, "Worksheet: ", "Fiche de TP : ")) + sh.s.name + " — " + sh.name;
  body << "<h1>" << htmlEscape(title) << "</h1>\n<p>" << htmlEscape(plain(scenarioDescription(sh.s, l))) << "</p>\n<p><b>"
       << htmlEscape(seedText(sh)) << "</b></p>\n<p>" << htmlEscape(handInText(l)) << "</p>\n<p>"
       << tr(l, "Your data: ", "Vos données : ") << "<a href=\"measurements.csv\">measurements.csv</a> "
       << tr(l, "(the chip's samples as the driver converted them)", "(les échantillons de la puce convertis par le pilote)")
       << (has_video ? ", <a href=\"video.mp4\">video.mp4</a>" : "") << ".</p>\n";
  if (has_video) body << "<video src=\"video.mp4\" controls width=\"640\"></video>\n";
  if (has_plot) body << "<p><img src=\"measurements.png\" alt=\"measurements\" style=\"max-width:100%\"></p>\n";
  for (size_t ti : sheetTables(sh)) {
    const CourseTableData& t = sh.tables[ti];
    const std::vector<size_t> cols = studentColumns(t, sh.cells, ti);
    body << "<h2>" << htmlEscape(plain(t.title)) << "</h2>\n<p>" << htmlEscape(instructions(t, sh))
         << "</p>\n<table>\n<thead><tr>";
    for (size_t c : cols) body << "<th>" << htmlEscape(plain(t.header[c])) << "</th>";
    body << "</tr></thead>\n<tbody>\n";
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (!rowHasAnswer(sh.cells, ti, r)) continue;
      body << "<tr>";
      for (size_t c : cols) {
        const AnswerCell* a = answerAt(sh.cells, ti, r, c);
        if (a) {
          body << "<td><input type=\"text\" inputmode=\"decimal\" size=\"8\" data-cell=\"" << htmlEscape(a->id)
               << "\" title=\"" << htmlEscape(a->id) << " [" << htmlEscape(a->unit) << "]\"></td>";
        } else {
          const bool answer_column = std::any_of(sh.cells.begin(), sh.cells.end(),
                                                 [&](const AnswerCell& x) { return x.table == ti && x.col == c; });
          body << "<td>" << htmlEscape(c < t.rows[r].size() ? contextText(t.rows[r][c], l, answer_column) : "") << "</td>";
        }
      }
      body << "</tr>\n";
    }
    body << "</tbody>\n</table>\n";
  }
  body << "<p><button id=\"save\" type=\"button\">" << tr(l, "Save worksheet.csv", "Enregistrer worksheet.csv")
       << "</button></p>\n";
  // The script runs under a nonce (the same bytes for the same worksheet): nothing inline, no handler attribute,
  // no network.
  const std::string page = body.str();
  uint64_t fnv = 1469598103934665603ull;
  for (unsigned char c : page + kWorksheetJs) fnv = (fnv ^ c) * 1099511628211ull;
  char nonce[17];
  std::snprintf(nonce, sizeof(nonce), "%016llx", static_cast<unsigned long long>(fnv));
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(l) << "\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'nonce-" << nonce
    << "'; style-src 'unsafe-inline'; img-src 'self'; media-src 'self'; base-uri 'none'; form-action 'none'\">\n"
    << "<title>" << htmlEscape(title) << "</title>\n<style>" << report_page::kStyle
    << "input{font:inherit;text-align:right}</style>\n</head>\n<body data-student=\"" << htmlEscape(sh.name)
    << "\" data-scenario=\"" << htmlEscape(sh.s.name) << "\">\n"
    << page << "<script nonce=\"" << nonce << "\">" << kWorksheetJs << "</script>\n</body>\n</html>\n";
  return h.str();
}

// measurements.csv: the run's imu.csv columns a student's serial monitor would show (the raw registers and the
// driver's conversion), without the firmware's calibrated columns (they hold the offsets of §6.4).
void writeMeasurements(const std::string& path, const std::string& imu_csv) {
  std::ifstream in(imu_csv);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(imu_csv + ": empty");
  std::vector<std::string> head, f;
  splitCsvLine(line, ',', head);
  static const char* keep[] = {"t_s",    "raw_gx_lsb", "raw_gy_lsb", "raw_gz_lsb", "raw_ax_lsb", "raw_ay_lsb", "raw_az_lsb",
                               "gx_dps", "gy_dps",     "gz_dps",     "ax_g",       "ay_g",       "az_g"};
  std::vector<size_t> idx;
  std::string out;
  for (const char* k : keep) {
    const auto it = std::find(head.begin(), head.end(), k);
    if (it == head.end()) throw std::runtime_error(imu_csv + ": no column " + k);
    idx.push_back(static_cast<size_t>(it - head.begin()));
    out += (out.empty() ? "" : ",") + std::string(k);
  }
  out += "\n";
  while (std::getline(in, line)) {
    splitCsvLine(line, ',', f);
    if (f.size() < head.size()) continue;
    for (size_t i = 0; i < idx.size(); ++i) out += (i ? "," : "") + f[idx[i]];
    out += "\n";
  }
  writeFile(path, out);
}

// measurements.png: the accelerometer and the gyro as the driver converted them, against time: no truth, and no full
// scale on any axis (§5.1 asks for it).
bool drawMeasurements(const std::string& dir, Lang l, std::string& error) {
  std::ostringstream g;
  g << "set terminal pngcairo size 1400,900 font 'DejaVu Sans,11'\nset output 'measurements.png'\n"
    << (l == Lang::fr ? "set decimalsign ','\n" : "")  // the tick labels only: the CSV keeps its points
    << "set datafile separator ','\nset key outside right\nset grid\nset multiplot layout 2,1 title "
    << gnuplotQuoted(tr(l, "measurements.csv: the chip's samples as the driver converted them",
                        "measurements.csv : les échantillons de la puce convertis par le pilote"))
    << "\nset xlabel " << gnuplotQuoted(tr(l, "time [s]", "temps [s]")) << "\n"
    << "set ylabel " << gnuplotQuoted(tr(l, "accelerometer [g]", "accéléromètre [g]")) << "\n"
    << "plot 'measurements.csv' every ::1 using 1:11 with lines lc rgb '#d62728' title 'ax', '' every ::1 using 1:12 "
       "with lines lc rgb '#2ca02c' title 'ay', '' every ::1 using 1:13 with lines lc rgb '#1f77b4' title 'az'\n"
    << "set ylabel " << gnuplotQuoted(tr(l, "gyroscope [°/s]", "gyromètre [°/s]")) << "\n"
    << "plot 'measurements.csv' every ::1 using 1:8 with lines lc rgb '#d62728' title 'gx', '' every ::1 using 1:9 "
       "with lines lc rgb '#2ca02c' title 'gy', '' every ::1 using 1:10 with lines lc rgb '#1f77b4' title 'gz'\n"
    << "unset multiplot\n";
  return runGnuplot(dir, g.str(), error);
}

}  // namespace

void writeKeyFiles(const std::string& run_dir, const StudentSheet& sh) {
  writeKeyCsv(run_dir + "/key.csv", sh);
  writeKeyXlsx(run_dir + "/key.xlsx", sh);
}

void writeStudentFiles(const std::string& dir, const std::string& run_dir, const StudentSheet& sh, bool video) {
  std::string csv = "cell,value\n";
  for (const auto& a : sh.cells) csv += a.id + ",\n";
  writeFile(dir + "/worksheet.csv", csv);
  writeMeasurements(dir + "/measurements.csv", run_dir + "/imu.csv");
  std::string error;
  const bool plot = sh.s.plots && drawMeasurements(dir, sh.s.lang, error);
  if (sh.s.plots && !plot) {
    std::remove((dir + "/measurements.png").c_str());
    std::fprintf(stderr, "imubench: warning: %s: measurements.png not drawn: %s\n", sh.name.c_str(), error.c_str());
  }
  writeWorksheetXlsx(dir + "/worksheet.xlsx", sh);
  writeFile(dir + "/worksheet.html", worksheetHtml(sh, plot, video));
}

}  // namespace imubench
