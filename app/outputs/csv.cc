#include "app/outputs/csv.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "app/util/lang.h"

namespace imubench {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), ncols_(columns.size()) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_)
    throw std::runtime_error(path + msgText(": cannot create: ", ": création impossible : ") + std::strerror(errno));
  buf_.reset(new char[kBuffer + kField]);
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  if (std::fwrite(header.data(), 1, header.size(), f_) != header.size())
    throw std::runtime_error(path_ + msgText(": write error: ", ": erreur d'écriture : ") + std::strerror(errno));
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::flush() {
  if (len_ && std::fwrite(buf_.get(), 1, len_, f_) != len_)
    throw std::runtime_error(path_ + msgText(": write error: ", ": erreur d'écriture : ") + std::strerror(errno));
  len_ = 0;
  check();
}

void CsvWriter::sep() {
  if (col_ >= ncols_) throw std::logic_error(path_ + ": more fields than columns");
  if (len_ >= kBuffer) flush();  // a field of up to kField bytes always fits after this
  if (col_++) buf_[len_++] = ',';
}

namespace {

// "00" "01" ... "99": two digits per division.
constexpr char kDigitPairs[] =
    "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849"
    "5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";

// Writes a's decimal digits, at least `min_digits` of them (leading zeros), ending just before `end`; returns the
// first digit's address.
char* digitsBackwards(unsigned long long a, int min_digits, char* end) {
  char* p = end;
  while (a >= 100) {
    const unsigned d = static_cast<unsigned>(a % 100) * 2;
    a /= 100;
    *--p = kDigitPairs[d + 1];
    *--p = kDigitPairs[d];
  }
  if (a >= 10) {
    const unsigned d = static_cast<unsigned>(a) * 2;
    *--p = kDigitPairs[d + 1];
    *--p = kDigitPairs[d];
  } else {
    *--p = static_cast<char>('0' + a);
  }
  while (end - p < min_digits) *--p = '0';
  return p;
}

}  // namespace

void CsvWriter::field(double v, int decimals) {
  sep();
  if (!std::isfinite(v)) {
    append(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"));
    return;
  }
  static const double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
  if (decimals >= 0 && decimals <= 12 && std::fabs(v) * kPow10[decimals] < 9e15) {
    // Fast path: the value scaled to an integer number of the last digit, rounded to nearest (ties to even) and written
    // with the point inserted. Deterministic; within half a unit of the last digit, like printf.
    const long long q = std::llrint(v * kPow10[decimals]);
    const unsigned long long a =
        q < 0 ? 0ULL - static_cast<unsigned long long>(q) : static_cast<unsigned long long>(q);
    char tmp[32];
    char* const end = tmp + sizeof(tmp);
    const char* first = digitsBackwards(a, decimals + 1, end);
    char* out = buf_.get() + len_;
    if (q < 0) *out++ = '-';  // -0.000 never appears: q == 0 has no sign
    const size_t int_digits = static_cast<size_t>(end - first) - static_cast<size_t>(decimals);
    std::memcpy(out, first, int_digits);
    out += int_digits;
    if (decimals > 0) {
      *out++ = '.';
      std::memcpy(out, first + int_digits, static_cast<size_t>(decimals));
      out += decimals;
    }
    len_ = static_cast<size_t>(out - buf_.get());
    return;
  }
  char tmp[401];
  const auto r = std::to_chars(tmp, tmp + sizeof(tmp) - 1, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) throw std::logic_error(path_ + ": number too long for CSV");
  const size_t n = static_cast<size_t>(r.ptr - tmp);
  *r.ptr = '\0';
  // Print -0.000 as 0.000: the sign of a value that rounds to zero is noise.
  if (tmp[0] == '-' && std::strspn(tmp + 1, "0.") == n - 1) {
    append(tmp + 1, n - 1);
    return;
  }
  append(tmp, n);
}

void CsvWriter::append(const char* s) { append(s, std::strlen(s)); }

void CsvWriter::append(const char* s, size_t n) {
  // Only a to_chars field can exceed kField (a double of up to 309 integer digits and 12 decimals fits in 512).
  if (len_ + n > kBuffer + kField) flush();
  if (n > kBuffer + kField) {
    if (std::fwrite(s, 1, n, f_) != n)
      throw std::runtime_error(path_ + msgText(": write error: ", ": erreur d'écriture : ") + std::strerror(errno));
    return;
  }
  std::memcpy(buf_.get() + len_, s, n);
  len_ += n;
}

void CsvWriter::angle(double deg, int decimals) {
  const double scale = std::pow(10.0, decimals);
  if (std::isfinite(deg) && std::nearbyint(deg * scale) <= -180.0 * scale) deg += 360.0;
  field(deg, decimals);
}

void CsvWriter::field(long long v) {
  sep();
  char tmp[24];
  const auto r = std::to_chars(tmp, tmp + sizeof(tmp), v);
  append(tmp, static_cast<size_t>(r.ptr - tmp));
}

void CsvWriter::empty() { sep(); }

void CsvWriter::endRow() {
  if (col_ != ncols_) throw std::logic_error(path_ + ": row has fewer fields than columns");
  if (len_ >= kBuffer) flush();
  buf_[len_++] = '\n';
  col_ = 0;
  ++rows_;
}

void CsvWriter::check() {
  if (std::ferror(f_))
    throw std::runtime_error(path_ + msgText(": write error: ", ": erreur d'écriture : ") + std::strerror(errno));
}

void CsvWriter::close() {
  if (!f_) return;
  flush();
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (rc != 0)
    throw std::runtime_error(path_ + msgText(": write error: ", ": erreur d'écriture : ") + std::strerror(errno));
}

}  // namespace imubench
