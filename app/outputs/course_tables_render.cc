// The course's tables rendered: GitHub Markdown for report.md (and, through it, report.html) and tables.xlsx.
#include "app/outputs/xlsx.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "app/outputs/course_tables.h"
#include "app/util/lang.h"

namespace imubench {

std::string tableMarkdown(const CourseTableData& t, Lang lang) {
  std::string r = "### " + t.title + "\n\n|";
  for (const auto& h : t.header) r += " " + h + " |";
  r += "\n|";
  for (size_t i = 0; i < t.header.size(); ++i) r += "---|";
  r += "\n";
  for (const auto& row : t.rows) {
    r += "|";
    for (const auto& c : row) {
      switch (c.kind) {
      case TableCell::Kind::Text: r += " " + c.text + " |"; break;
      case TableCell::Kind::Number: r += " " + number(lang, c.value, c.decimals) + " |"; break;
      case TableCell::Kind::None:
        r += c.text == " " ? std::string(" |") : " " + (c.text.empty() ? std::string("—") : "*" + c.text + "*") + " |";
        break;
      }
    }
    r += "\n";
  }
  if (!t.note.empty()) r += "\n" + t.note + "\n";
  return r + "\n";
}

lxw_workbook* newWorkbook(const std::string& path, const char* title) {
  lxw_workbook* wb = workbook_new(path.c_str());
  if (!wb)
    throw std::runtime_error(path + msgText(": cannot create the workbook", ": impossible de créer le classeur"));
  lxw_doc_properties props{};
  props.title = const_cast<char*>(title);
  props.created = 946684800;  // 2000-01-01: a fixed date, so the same input gives the same bytes
  workbook_set_properties(wb, &props);
  return wb;
}

std::string sheetName(const std::string& id, Lang lang) {
  static const std::pair<const char*, const char*> kFrench[] = {
      {"verification", "vérification"},   {"segments", "segments du mouvement"}, {"calibration", "étalonnage"},
      {"alpha", "coefficient alpha"},     {"sensitivity", "sensibilité"},        {"loop_rate", "fréquence f_ech"},
      {"potentiometers", "potentiomètres"}, {"own_angles", "angles propres"}};
  if (lang == Lang::fr)
    for (const auto& [en, fr] : kFrench)
      if (id == en) return fr;
  return id.substr(0, 31);
}

void writeTablesXlsx(const std::string& path, const std::vector<CourseTableData>& tables, Lang lang) {
  lxw_workbook* wb = newWorkbook(path, "imubench course tables");
  lxw_format* bold = workbook_add_format(wb);
  format_set_bold(bold);
  std::map<int, lxw_format*> formats;
  auto numberFormat = [&](int d) {
    auto it = formats.find(d);
    if (it != formats.end()) return it->second;
    lxw_format* f = workbook_add_format(wb);
    format_set_num_format(f, d <= 0 ? "0" : ("0." + std::string(static_cast<size_t>(d), '0')).c_str());
    formats[d] = f;
    return f;
  };
  auto plain = [](std::string s) {  // the Markdown backquotes are the report's, not the spreadsheet's
    s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
    return s;
  };
  for (const auto& t : tables) {
    lxw_worksheet* ws = workbook_add_worksheet(wb, sheetName(t.id, lang).c_str());
    if (!ws) {
      workbook_close(wb);
      throw std::runtime_error(path + msgText(": cannot add the sheet ", ": impossible d'ajouter la feuille ") + t.id);
    }
    worksheet_write_string(ws, 0, 0, plain(t.title).c_str(), bold);
    for (size_t c = 0; c < t.header.size(); ++c)
      worksheet_write_string(ws, 1, static_cast<lxw_col_t>(c), plain(t.header[c]).c_str(), bold);
    for (size_t r = 0; r < t.rows.size(); ++r)
      for (size_t c = 0; c < t.rows[r].size(); ++c) {
        const TableCell& cell = t.rows[r][c];
        const auto row = static_cast<lxw_row_t>(r + 2);
        const auto col = static_cast<lxw_col_t>(c);
        if (cell.kind == TableCell::Kind::Number)
          worksheet_write_number(ws, row, col, cell.value, numberFormat(cell.decimals));
        else if (cell.kind == TableCell::Kind::Text)
          worksheet_write_string(ws, row, col, plain(cell.text).c_str(), nullptr);
        else if (!cell.text.empty() && cell.text != " ")
          worksheet_write_string(ws, row, col, cell.text.c_str(), nullptr);
      }
    worksheet_write_string(ws, static_cast<lxw_row_t>(t.rows.size() + 3), 0, plain(t.note).c_str(), nullptr);
    worksheet_set_column(ws, 0, 0, 34, nullptr);
    worksheet_set_column(ws, 1, static_cast<lxw_col_t>(std::max<size_t>(1, t.header.size())), 16, nullptr);
  }
  const lxw_error e = workbook_close(wb);
  if (e != LXW_NO_ERROR)
    throw std::runtime_error(path + msgText(": write error (", ": erreur d'écriture (") + lxw_strerror(e) + ")");
}

}  // namespace imubench
