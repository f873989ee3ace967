#include "app/csv.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace imubench {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), ncols_(columns.size()), buf_(1 << 20) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  std::setvbuf(f_, buf_.data(), _IOFBF, buf_.size());
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) std::fputc(',', f_);
    std::fputs(columns[i].c_str(), f_);
  }
  std::fputc('\n', f_);
  check();
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::sep() {
  if (col_ >= ncols_) throw std::logic_error(path_ + ": more fields than columns");
  if (col_++) std::fputc(',', f_);
}

void CsvWriter::field(double v, int decimals) {
  sep();
  if (!std::isfinite(v)) {
    std::fputs(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"), f_);
    return;
  }
  char tmp[64];
  int n = std::snprintf(tmp, sizeof(tmp), "%.*f", decimals, v);
  // Print -0.000 as 0.000: the sign of a value that rounds to zero is noise.
  if (tmp[0] == '-' && std::strspn(tmp + 1, "0.") == static_cast<size_t>(n - 1)) {
    std::fwrite(tmp + 1, 1, n - 1, f_);
    return;
  }
  std::fwrite(tmp, 1, n, f_);
}

void CsvWriter::field(long long v) {
  sep();
  std::fprintf(f_, "%lld", v);
}

void CsvWriter::empty() { sep(); }

void CsvWriter::endRow() {
  if (col_ != ncols_) throw std::logic_error(path_ + ": row has fewer fields than columns");
  std::fputc('\n', f_);
  col_ = 0;
  ++rows_;
  if ((rows_ & 1023) == 0) check();
}

void CsvWriter::check() {
  if (std::ferror(f_)) throw std::runtime_error(path_ + ": write error: " + std::strerror(errno));
}

void CsvWriter::close() {
  if (!f_) return;
  const bool bad = std::ferror(f_) != 0;
  const int err = errno;
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (bad || rc != 0) throw std::runtime_error(path_ + ": write error: " + std::strerror(bad ? err : errno));
}

}  // namespace imubench
