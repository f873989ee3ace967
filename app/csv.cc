#include "app/csv.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace imubench {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), ncols_(columns.size()) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  out_.reserve(1 << 20);
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) out_ += ',';
    out_ += columns[i];
  }
  out_ += '\n';
  flush();
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::flush() {
  if (!out_.empty() && std::fwrite(out_.data(), 1, out_.size(), f_) != out_.size())
    throw std::runtime_error(path_ + ": write error: " + std::strerror(errno));
  out_.clear();
  check();
}

void CsvWriter::sep() {
  if (col_ >= ncols_) throw std::logic_error(path_ + ": more fields than columns");
  if (col_++) out_ += ',';
}

void CsvWriter::field(double v, int decimals) {
  sep();
  if (!std::isfinite(v)) {
    out_ += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  static const double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
  if (decimals >= 0 && decimals <= 12 && std::fabs(v) * kPow10[decimals] < 9e15) {
    // Fast path: the value scaled to an integer number of the last digit, rounded to nearest (ties to even) and written
    // with the point inserted. Deterministic; within half a unit of the last digit, like printf.
    const long long q = std::llrint(v * kPow10[decimals]);
    unsigned long long a = q < 0 ? 0ULL - static_cast<unsigned long long>(q) : static_cast<unsigned long long>(q);
    char tmp[32];
    int n = 0;
    do {  // digits, least significant first
      tmp[n++] = static_cast<char>('0' + a % 10);
      a /= 10;
    } while (a || n <= decimals);
    if (q < 0) out_ += '-';  // -0.000 never appears: q == 0 has no sign
    for (int i = n - 1; i >= 0; --i) {
      out_ += tmp[i];
      if (i == decimals && decimals > 0) out_ += '.';
    }
    return;
  }
  char tmp[401];
  const auto r = std::to_chars(tmp, tmp + sizeof(tmp) - 1, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) throw std::logic_error(path_ + ": number too long for CSV");
  const size_t n = static_cast<size_t>(r.ptr - tmp);
  *r.ptr = '\0';
  // Print -0.000 as 0.000: the sign of a value that rounds to zero is noise.
  if (tmp[0] == '-' && std::strspn(tmp + 1, "0.") == n - 1) {
    out_.append(tmp + 1, n - 1);
    return;
  }
  out_.append(tmp, n);
}

void CsvWriter::field(long long v) {
  sep();
  char tmp[24];
  const auto r = std::to_chars(tmp, tmp + sizeof(tmp), v);
  out_.append(tmp, static_cast<size_t>(r.ptr - tmp));
}

void CsvWriter::empty() { sep(); }

void CsvWriter::endRow() {
  if (col_ != ncols_) throw std::logic_error(path_ + ": row has fewer fields than columns");
  out_ += '\n';
  col_ = 0;
  ++rows_;
  if (out_.size() > (1u << 20) - 4096) flush();
}

void CsvWriter::check() {
  if (std::ferror(f_)) throw std::runtime_error(path_ + ": write error: " + std::strerror(errno));
}

void CsvWriter::close() {
  if (!f_) return;
  flush();
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (rc != 0) throw std::runtime_error(path_ + ": write error: " + std::strerror(errno));
}

}  // namespace imubench
