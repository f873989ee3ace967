#include "app/config/yaml_check.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>

#include "app/config/scenario.h"
#include "app/util/lang.h"

namespace imubench {


std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

[[noreturn]] void fail(const Ctx& c, const YAML::Node& at, const std::string& path, const std::string& msg) {
  // The value a --set gave, or a key on its way there that the --set created (a node not from the file has no mark).
  // The most specific one blames: --set estimators.a.b=... before the --estimators that made estimators.a.
  const bool created = at.Mark().line < 0;
  const Ctx::Override* blame = nullptr;
  for (const auto& s : c.sets)
    if ((((path == s.path || path.rfind(s.path + ".", 0) == 0) && (s.own_values || created)) ||
         (s.path.rfind(path + ".", 0) == 0 && created)) &&
        (!blame || s.path.size() > blame->path.size()))
      blame = &s;
  if (blame) throw ScenarioError(blame->label + msgText(": key '", ": clé '") + path + msgText("': ", "' : ") + msg);
  std::ostringstream os;
  os << c.file;
  const YAML::Mark mark = at.Mark();
  if (mark.line >= 0) os << ':' << mark.line + 1 << ':' << mark.column + 1;
  os << msgText(": key '", ": clé '") << path << msgText("': ", "' : ") << msg;
  throw ScenarioError(os.str());
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return msgText("'", "« ") + n.Scalar() + msgText("'", " »");
    case YAML::NodeType::Sequence: return msgText("a list", "une liste");
    case YAML::NodeType::Map: return msgText("a mapping", "un dictionnaire");
    case YAML::NodeType::Null: return msgText("nothing", "une valeur vide");
    default: return msgText("an undefined value", "une valeur indéfinie");
  }
}

// Edit distance, for "did you mean" suggestions.
namespace {
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string suggestion(const std::string& key, const std::vector<std::string>& allowed) {
  std::string best;
  size_t best_d = std::max<size_t>(2, key.size() / 3) + 1;
  for (const auto& a : allowed) {
    const size_t d = editDistance(key, a);
    if (d < best_d) {
      best_d = d;
      best = a;
    }
  }
  return best.empty() ? "" : msgText("did you mean '", "vouliez-vous dire « ") + best + msgText("'? ", " » ? ");
}

// A mapping whose keys must all be in `allowed`; duplicate keys are errors too.
void checkKeys(const Ctx& c, const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string kp = joinPath(path, key);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string hint = suggestion(key, allowed);
      fail(c, it->first, kp,
           msgText("unknown key", "clé inconnue") + (hint.empty() ? " " : msgText("; ", " ; ") + hint) +
               msgText("(expected one of: ", "(clés possibles : ") + joinNames(allowed) + ")");
    }
    if (!seen.insert(key).second) fail(c, it->first, kp, msgText("duplicate key", "clé en double"));
  }
}

YAML::Node requireMap(const Ctx& c, const YAML::Node& n, const std::string& path) {
  if (!n.IsMap())
    fail(c, n, path,
         msgText("expected a mapping, got ", "un dictionnaire (clé: valeur) est attendu, pas ") + describe(n));
  return n;
}

double asNumber(const Ctx& c, const YAML::Node& n, const std::string& path, double lo, double hi, bool open_lo) {
  double v = 0;
  const NumberParse r = n.IsScalar() ? parseNumber(n.Scalar(), v) : NumberParse::Bad;
  if (r == NumberParse::Bad)
    fail(c, n, path, msgText("expected a number, got ", "un nombre est attendu, pas ") + describe(n));
  if (r == NumberParse::Range || v < lo || v > hi || (open_lo && v == lo)) {
    std::ostringstream os;
    os << msgText("value ", "la valeur ") << n.Scalar() << msgText(" is out of range (", " est hors limites (")
       << (open_lo ? "> " : ">= ") << lo << msgText(" and <= ", " et <= ") << hi << ")";
    fail(c, n, path, os.str());
  }
  return v;
}

long long asInteger(const Ctx& c, const YAML::Node& n, const std::string& path, long long lo, long long hi) {
  long long v = 0;
  const NumberParse r = n.IsScalar() ? parseInteger(n.Scalar(), v) : NumberParse::Bad;
  if (r == NumberParse::Bad)
    fail(c, n, path, msgText("expected an integer, got ", "un entier est attendu, pas ") + describe(n));
  if (r == NumberParse::Range || v < lo || v > hi)
    fail(c, n, path,
         msgText("value ", "la valeur ") + n.Scalar() + msgText(" is out of range (", " est hors limites (de ") +
             std::to_string(lo) + msgText(" to ", " à ") + std::to_string(hi) + ")");
  return v;
}

std::string asString(const Ctx& c, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) fail(c, n, path, msgText("expected a string, got ", "un texte est attendu, pas ") + describe(n));
  return n.Scalar();
}

YAML::Node required(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path) {
  const YAML::Node n = map[key];
  if (!n) fail(c, map, joinPath(path, key), msgText("missing (required)", "manquante (obligatoire)"));
  return n;
}


std::string joinNames(const std::vector<std::string>& names, const char* sep) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : sep) + n;
  return out;
}

bool asBool(const Ctx& c, const YAML::Node& n, const std::string& path) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    fail(c, n, path, msgText("expected true or false, got ", "true ou false est attendu, pas ") + describe(n));
  return v;
}

size_t asChoice(const Ctx& c, const YAML::Node& n, const std::string& path, const std::vector<std::string>& names) {
  const std::string v = asString(c, n, path);
  for (size_t i = 0; i < names.size(); ++i)
    if (v == names[i]) return i;
  std::string expected;  // "a", "a or b", "a, b or c"
  for (size_t i = 0; i < names.size(); ++i)
    expected += (i == 0 ? "" : i + 1 == names.size() ? msgText(" or ", " ou ") : ", ") + names[i];
  fail(c, n, path,
       messageLang() == Lang::fr ? "« " + v + " » n'est pas admis (au choix : " + expected + ")"
                                 : "expected " + expected + ", got '" + v + "'");
}

NumberParse parseInteger(const std::string& text, long long& out) {
  size_t i = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
  int base = 10;
  if (text.size() > i + 1 && text[i] == '0' && (text[i + 1] == 'x' || text[i + 1] == 'X')) base = 16;
  if (text.size() > i + 1 && text[i] == '0' && (text[i + 1] == 'b' || text[i + 1] == 'B')) base = 2;
  if (base != 10) i += 2;
  if (i >= text.size()) return NumberParse::Bad;
  unsigned long long v = 0;
  bool overflow = false;
  for (; i < text.size(); ++i) {
    const char ch = text[i];
    int d = -1;
    if (ch >= '0' && ch <= '9') d = ch - '0';
    else if (base == 16 && ch >= 'a' && ch <= 'f') d = ch - 'a' + 10;
    else if (base == 16 && ch >= 'A' && ch <= 'F') d = ch - 'A' + 10;
    if (d < 0 || d >= base) return NumberParse::Bad;
    if (v > (std::numeric_limits<unsigned long long>::max() - static_cast<unsigned>(d)) / static_cast<unsigned>(base))
      overflow = true;
    else
      v = v * static_cast<unsigned>(base) + static_cast<unsigned>(d);
  }
  const unsigned long long limit = static_cast<unsigned long long>(std::numeric_limits<long long>::max()) + (negative ? 1 : 0);
  if (overflow || v > limit) return NumberParse::Range;
  out = negative ? static_cast<long long>(0ULL - v) : static_cast<long long>(v);
  return NumberParse::Ok;
}

NumberParse parseNumber(const std::string& text, double& out) {
  size_t i = 0;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
  if (text.size() > i + 1 && text[i] == '0' && std::strchr("xXbB", text[i + 1])) {
    long long v = 0;
    const NumberParse r = parseInteger(text, v);
    if (r == NumberParse::Ok) out = static_cast<double>(v);
    return r;
  }
  // Decimal: digits with an optional point and an optional exponent, at least one digit before the exponent.
  size_t digits = 0, j = i;
  for (; j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])); ++j) ++digits;
  if (j < text.size() && text[j] == '.')
    for (++j; j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])); ++j) ++digits;
  if (digits == 0) return NumberParse::Bad;
  if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
    ++j;
    if (j < text.size() && (text[j] == '-' || text[j] == '+')) ++j;
    size_t e = 0;
    for (; j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])); ++j) ++e;
    if (e == 0) return NumberParse::Bad;
  }
  if (j != text.size()) return NumberParse::Bad;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  // ERANGE for an underflow (1e-320 is subnormal, 1e-400 rounds to 0) is a finite result and accepted; an overflow is not.
  if (!std::isfinite(v)) return NumberParse::Range;
  out = v;
  return NumberParse::Ok;
}

}  // namespace imubench
