#include "app/pipeline/serial_table.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>

namespace imubench {

namespace {

// Every function here takes the text as (s, n) and indices < n: no read past the end, no NUL terminator needed.

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isBlank(char c) { return c == ' ' || c == '\t'; }
// Characters that end a value's unit and separate fields (with ` - `, handled apart).
bool isSepChar(char c) { return c == '|' || c == ';' || c == ',' || c == '\t'; }
bool isIdentChar(char c) { return isDigit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// A number starts at s[i] after an optional sign: a digit, or `.` then a digit.
bool digitsStart(const char* s, size_t i, size_t n) {
  return i < n && (isDigit(s[i]) || (s[i] == '.' && i + 1 < n && isDigit(s[i + 1])));
}

// Magnitude of a decimal numeral that std::from_chars found out of range: true when it is too large (-> infinity),
// false when too small (-> 0). Decided by the decimal exponent of its first non-zero digit.
bool overflows(const char* s, size_t b, size_t mant_end, size_t exp_begin, size_t e) {
  long long e10 = 0;
  size_t i = b;
  while (i < mant_end && s[i] == '0') ++i;
  if (i < mant_end && isDigit(s[i])) {
    size_t k = 0;
    while (i < mant_end && isDigit(s[i])) ++i, ++k;
    e10 = static_cast<long long>(k) - 1;
  } else {
    if (i < mant_end && s[i] == '.') ++i;
    size_t z = 0;
    while (i < mant_end && s[i] == '0') ++i, ++z;
    e10 = -static_cast<long long>(z) - 1;
  }
  if (exp_begin < e) {
    size_t j = exp_begin + 1;  // past 'e'
    bool neg = false;
    if (j < e && (s[j] == '+' || s[j] == '-')) neg = s[j++] == '-';
    long long x = 0;
    for (; j < e; ++j) x = x < 1000000000LL ? x * 10 + (s[j] - '0') : x;  // saturates
    e10 += neg ? -x : x;
  }
  return e10 > 0;
}

// A number at s[i..n) (grammar in the header). Returns its end, or i when none starts there.
size_t scanNumber(const char* s, size_t i, size_t n, double* out) {
  size_t j = i;
  bool neg = false;
  if (j < n && (s[j] == '+' || s[j] == '-')) neg = s[j++] == '-';
  if (j + 3 <= n && (j + 3 == n || !isIdentChar(s[j + 3]))) {
    const char w[3] = {lower(s[j]), lower(s[j + 1]), lower(s[j + 2])};
    if (std::memcmp(w, "nan", 3) == 0 || std::memcmp(w, "ovf", 3) == 0) {
      *out = std::numeric_limits<double>::quiet_NaN();
      return j + 3;
    }
    if (std::memcmp(w, "inf", 3) == 0) {
      *out = neg ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      return j + 3;
    }
  }
  if (!digitsStart(s, j, n)) return i;
  size_t m = j;
  while (m < n && isDigit(s[m])) ++m;
  if (m < n && s[m] == '.') {
    ++m;
    while (m < n && isDigit(s[m])) ++m;
  }
  const size_t mant_end = m;
  size_t exp_begin = m;
  if (m < n && (s[m] == 'e' || s[m] == 'E')) {
    size_t k = m + 1;
    if (k < n && (s[k] == '+' || s[k] == '-')) ++k;
    if (k < n && isDigit(s[k])) {
      while (k < n && isDigit(s[k])) ++k;
      m = k;
    }
  }
  double v = 0;
  const auto r = std::from_chars(s + j, s + m, v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    v = overflows(s, j, mant_end, exp_begin, m) ? std::numeric_limits<double>::infinity() : 0.0;
  } else if (r.ec != std::errc()) {
    return i;  // cannot happen for the grammar above; kept so that the scan never stalls or misreads
  } else if (r.ptr != s + m) {
    m = static_cast<size_t>(r.ptr - s);
  }
  *out = neg ? -v : v;
  return m;
}

bool isWholeNumber(const char* s, size_t b, size_t e, double* v) { return b < e && scanNumber(s, b, e, v) == e; }

// The end of a value's unit word starting at u (rule 3c).
size_t unitEnd(const char* s, size_t u, size_t n) {
  while (u < n) {
    const char c = s[u];
    if (c == ' ' || isSepChar(c)) break;
    if (c == '-' && !digitsStart(s, u + 1, n)) break;
    ++u;
  }
  return u;
}

// A word that belongs to the preceding value's unit even after spaces: begins with °, º, %, µ (U+00B5) or μ (U+03BC).
bool startsUnitWord(const char* s, size_t w, size_t n) {
  if (w >= n) return false;
  const unsigned char c = static_cast<unsigned char>(s[w]);
  if (c == '%') return true;
  if (w + 1 >= n) return false;
  const unsigned char d = static_cast<unsigned char>(s[w + 1]);
  return (c == 0xC2 && (d == 0xB0 || d == 0xBA || d == 0xB5)) || (c == 0xCE && d == 0xBC);
}

// The label in s[b..e) before a `=` or `:` (rule 3a); empty when there is none.
std::string extractLabel(const char* s, size_t b, size_t e) {
  // Its end: no blanks, separator characters, or dash runs standing alone / after a blank.
  for (;;) {
    while (e > b && (isBlank(s[e - 1]) || isSepChar(s[e - 1]))) --e;
    size_t d = e;
    while (d > b && s[d - 1] == '-') --d;
    if (d < e && (d == b || isBlank(s[d - 1]))) {
      e = d;
      continue;
    }
    break;
  }
  // Its start: after the last field separator.
  size_t start = b;
  size_t i = e;
  while (i > b) {
    const char c = s[i - 1];
    if (isSepChar(c)) {
      start = i;
      break;
    }
    if (c == '-') {
      size_t d = i - 1;  // the dash run is s[d..i)
      while (d > b && s[d - 1] == '-') --d;
      if ((d == b || isBlank(s[d - 1])) && i < e && isBlank(s[i])) {
        start = i;
        break;
      }
      i = d;
      continue;
    }
    --i;
  }
  while (start < e && (isBlank(s[start]) || s[start] == '-')) ++start;
  return std::string(s + start, e - start);
}

bool plotterForm(const char* s, size_t n, std::vector<SerialValue>* out) {
  auto isTokSep = [](char c) { return c == ',' || c == ' ' || c == '\t'; };
  bool labelled = true, numbers = true;
  size_t tokens = 0;
  double v;
  for (size_t i = 0; i < n && (labelled || numbers);) {
    while (i < n && isTokSep(s[i])) ++i;
    if (i == n) break;
    size_t e = i;
    while (e < n && !isTokSep(s[e])) ++e;
    ++tokens;
    if (labelled) {
      const void* c = std::memchr(s + i, ':', e - i);
      const size_t colon = c ? static_cast<size_t>(static_cast<const char*>(c) - s) : e;
      labelled = colon > i && colon < e && isWholeNumber(s, colon + 1, e, &v);
    }
    if (numbers) numbers = isWholeNumber(s, i, e, &v);
    i = e;
  }
  if (tokens == 0 || !(labelled || numbers)) return false;
  size_t k = 0;
  for (size_t i = 0; i < n;) {
    while (i < n && isTokSep(s[i])) ++i;
    if (i == n) break;
    size_t e = i;
    while (e < n && !isTokSep(s[e])) ++e;
    if (labelled) {
      const size_t colon = static_cast<size_t>(static_cast<const char*>(std::memchr(s + i, ':', e - i)) - s);
      scanNumber(s, colon + 1, e, &v);
      out->push_back({std::string(s + i, colon - i), v});
    } else {
      scanNumber(s, i, e, &v);
      out->push_back({"value " + std::to_string(++k), v});
    }
    i = e;
  }
  return true;
}

void courseForm(const char* s, size_t n, std::vector<SerialValue>* out) {
  size_t p = 0;
  while (p < n) {
    size_t q = p;
    while (q < n && s[q] != '=' && s[q] != ':') ++q;
    if (q == n) return;
    size_t r = q;
    while (r < n && (s[r] == '=' || s[r] == ':' || isBlank(s[r]))) ++r;
    double v;
    const size_t e = scanNumber(s, r, n, &v);
    if (e == r) {  // no number: the label is skipped
      p = r;
      continue;
    }
    size_t u = unitEnd(s, e, n);
    size_t w = u;
    while (w < n && s[w] == ' ') ++w;
    if (w > u && startsUnitWord(s, w, n)) u = unitEnd(s, w, n);
    std::string label = extractLabel(s, p, q);
    if (!label.empty()) out->push_back({std::move(label), v});
    p = u;
  }
}

// Appends v with the fewest digits that read back as v; nan, inf, -inf; -0 as 0.
void appendValue(std::string* out, double v) {
  if (std::isnan(v)) {
    *out += "nan";
    return;
  }
  if (std::isinf(v)) {
    *out += v > 0 ? "inf" : "-inf";
    return;
  }
  if (v == 0) v = 0;  // -0 -> 0
  char tmp[64];
  const auto r = std::to_chars(tmp, tmp + sizeof(tmp), v);
  out->append(tmp, static_cast<size_t>(r.ptr - tmp));
}

// Appends t with 6 decimals; a value that rounds to -0.000000 as 0.000000.
void appendTime(std::string* out, double t) {
  if (!std::isfinite(t)) {
    appendValue(out, t);
    return;
  }
  char tmp[400];  // the longest double in fixed notation with 6 decimals is 1 + 309 + 1 + 6 characters
  const auto r = std::to_chars(tmp, tmp + sizeof(tmp), t, std::chars_format::fixed, 6);
  const size_t len = r.ec == std::errc() ? static_cast<size_t>(r.ptr - tmp) : 0;
  size_t first = 0;
  if (len > 0 && tmp[0] == '-') {
    bool zero = true;
    for (size_t i = 1; i < len; ++i) zero = zero && (tmp[i] == '0' || tmp[i] == '.');
    if (zero) first = 1;
  }
  out->append(tmp + first, len - first);
}

void appendText(std::string* out, const std::string& text) { *out += csvTextField(text); }

}  // namespace

std::vector<SerialValue> parseSerialLine(const std::string& line) {
  std::vector<SerialValue> out;
  size_t n = line.size();
  if (n > 0 && line[n - 1] == '\r') --n;
  const char* s = line.data();
  if (!plotterForm(s, n, &out)) courseForm(s, n, &out);
  return out;
}

std::string csvTextField(const std::string& text) {
  const bool neutralise = !text.empty() && std::strchr("=+-@\t\r", text[0]) != nullptr && text[0] != '\0';
  bool quote = neutralise;
  for (size_t i = 0; i < text.size() && !quote; ++i) {
    const char c = text[i];
    quote = c == ',' || c == '"' || c == '\r' || c == '\n';
  }
  if (!quote) return text;
  std::string out;
  out.reserve(text.size() + 4);
  out += '"';
  if (neutralise) out += '\'';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

// ---- SerialTable ----

void SerialTable::addLine(double t_s, const std::string& line) {
  ++lines_;
  std::vector<SerialValue> values = parseSerialLine(line);
  if (values.empty()) return;
  Row row{t_s, {}};
  for (SerialValue& sv : values) {
    auto it = index_.find(sv.label);
    size_t k;
    if (it != index_.end()) {
      k = it->second;
    } else if (index_.size() < kMaxLabels) {
      k = index_.size();
      columns_.push_back(sv.label);
      index_.emplace(std::move(sv.label), k);
    } else {
      ++dropped_;
      continue;
    }
    if (row.cells.size() <= k) row.cells.resize(k + 1);
    if (!row.cells[k]) row.cells[k] = sv.value;  // the first of a label printed twice wins
  }
  rows_.push_back(std::move(row));
}

std::optional<double> SerialTable::value(size_t row, const std::string& label) const {
  if (row >= rows_.size()) return std::nullopt;
  const auto it = index_.find(label);
  if (it == index_.end()) return std::nullopt;
  const Row& r = rows_[row];
  if (it->second >= r.cells.size()) return std::nullopt;
  return r.cells[it->second];
}

std::vector<std::pair<double, double>> SerialTable::series(const std::string& label) const {
  std::vector<std::pair<double, double>> out;
  const auto it = index_.find(label);
  if (it == index_.end()) return out;
  const size_t k = it->second;
  for (const Row& r : rows_)
    if (k < r.cells.size() && r.cells[k]) out.emplace_back(r.t_s, *r.cells[k]);
  return out;
}

void SerialTable::writeCsv(std::ostream& os) const {
  std::string buf;
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (i) buf += ',';
    appendText(&buf, columns_[i]);
  }
  buf += '\n';
  const size_t labels = columns_.size() - 1;
  for (const Row& r : rows_) {
    appendTime(&buf, r.t_s);
    for (size_t k = 0; k < labels; ++k) {
      buf += ',';
      if (k < r.cells.size() && r.cells[k]) appendValue(&buf, *r.cells[k]);
    }
    buf += '\n';
    if (buf.size() >= (1 << 16)) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

// ---- LcdLog ----

void LcdLog::update(double t_s, const std::string& line0, const std::string& line1, int r, int g, int b) {
  if (!rows_.empty()) {
    const Row& last = rows_.back();
    if (last.line0 == line0 && last.line1 == line1 && last.r == r && last.g == g && last.b == b) return;
  }
  rows_.push_back({t_s, line0, line1, r, g, b});
}

void LcdLog::writeCsv(std::ostream& os) const {
  std::string buf = "t_s,line0,line1,r,g,b\n";
  for (const Row& row : rows_) {
    appendTime(&buf, row.t_s);
    buf += ',';
    appendText(&buf, row.line0);
    buf += ',';
    appendText(&buf, row.line1);
    for (const int c : {row.r, row.g, row.b}) {
      buf += ',';
      buf += std::to_string(c);
    }
    buf += '\n';
    if (buf.size() >= (1 << 16)) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

}  // namespace imubench
