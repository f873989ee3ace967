#include "app/outputs/replay_csv.h"

#include "app/util/lang.h"
#include "app/util/text.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace imubench {

std::vector<ReplaySample> readReplayCsv(const std::string& path) {
  try {
    LineReader in(path, msgText("CSV log", "journal CSV"));
    return parseReplayCsv(in);
  } catch (const TextFileError& e) {
    throw ReplayError(e.what());
  }
}

std::vector<ReplaySample> parseReplayCsv(LineReader& in) try {
  static const char* kCols[7] = {"t_s", "gyro_x_dps", "gyro_y_dps", "gyro_z_dps", "acc_x_g", "acc_y_g", "acc_z_g"};
  const std::string& path = in.name();
  std::vector<std::string> header;
  if (!readCsvHeader(in, header))
    throw ReplayError(path + msgText(":1: empty file (expected a header line)",
                                     ":1: fichier vide (une ligne d'en-tête est attendue)"));
  int col[7];
  for (int k = 0; k < 7; ++k) {
    col[k] = -1;
    for (size_t i = 0; i < header.size() && col[k] < 0; ++i)
      if (header[i] == kCols[k]) col[k] = static_cast<int>(i);
    if (col[k] < 0)
      throw ReplayError(path + msgText(":1: missing column '", ":1: colonne « ") + kCols[k] +
                        msgText("' in the header", " » absente de l'en-tête"));
  }
  std::string line;
  std::vector<ReplaySample> out;
  while (in.next(line)) {
    const uint64_t lineno = in.lineNumber();
    if (trimSpaces(line).empty()) continue;
    const std::vector<std::string> f = splitCsvLine(line);
    double v[7];
    for (int k = 0; k < 7; ++k) {
      const std::string where = path + ":" + std::to_string(lineno) + ":" + std::to_string(col[k] + 1) + " (" + kCols[k] + ")";
      if (static_cast<size_t>(col[k]) >= f.size())
        throw ReplayError(where + msgText(": the row has ", ": la ligne n'a que ") + std::to_string(f.size()) +
                          msgText(" fields", " champs"));
      const std::string text = trimSpaces(f[col[k]]);
      char* end = nullptr;
      errno = 0;
      v[k] = std::strtod(text.c_str(), &end);
      // ERANGE with a finite result is an underflow (1e-320, subnormal): the nearest double is accepted.
      if (text.empty() || *end != '\0' || (errno == ERANGE && !std::isfinite(v[k])))
        throw ReplayError(where + msgText(": expected a number, got '", ": un nombre est attendu, pas « ") + text +
                          msgText("'", " »"));
      if (!std::isfinite(v[k]))
        throw ReplayError(where + ": " + text + msgText(" is not a finite number", " n'est pas un nombre fini"));
    }
    if (!out.empty() && !(v[0] > out.back().t))
      throw ReplayError(path + ":" + std::to_string(lineno) + ":" + std::to_string(col[0] + 1) +
                        msgText(" (t_s): time does not increase (", " (t_s): le temps ne croît pas (") +
                        trimSpaces(f[col[0]]) + msgText(" after ", " après ") + std::to_string(out.back().t) + ")");
    ReplaySample s;
    s.t = v[0];
    s.gyro_dps = ImuVector{static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])};
    s.acc_g = ImuVector{static_cast<float>(v[4]), static_cast<float>(v[5]), static_cast<float>(v[6])};
    out.push_back(s);
  }
  if (out.empty())
    throw ReplayError(path + msgText(": no data rows after the header", ": aucune ligne de données après l'en-tête"));
  return out;
} catch (const TextFileError& e) {
  throw ReplayError(e.what());
}

}  // namespace imubench
