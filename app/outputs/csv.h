// Streamed CSV writing: one header line with units in every column name, then rows of numbers in fixed formats.
// Numbers are printed without printf (the profile found it at 30 % of a run): scaled to an integer of the last digit
// and rounded to nearest, or std::to_chars for very large values; locale-free, so the same values give the same bytes
// on every run.
// Write errors (a full disk) are not ignored: close() and every write throw std::runtime_error naming the file.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace imubench {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Appends one field to the current row; `decimals` digits after the point.
  void field(double v, int decimals);
  void field(long long v);
  // An angle of the convention's (-180, 180] [deg]: a value that would print as -180 (-179.9999997 at 6 decimals, an
  // atan2 of -pi) is written as +180.
  void angle(double deg, int decimals);
  void empty();   // an empty field (a value the setup does not have)
  void endRow();  // checks that the row has one field per column
  void close();   // flushes; throws on any write error

  size_t rows() const { return rows_; }

 private:
  void sep();
  void append(const char* s);
  void append(const char* s, size_t n);
  void check();
  void flush();
  std::string path_;
  std::FILE* f_ = nullptr;
  size_t ncols_ = 0, col_ = 0, rows_ = 0;
  static constexpr size_t kBuffer = 1 << 20;  // pending bytes are written in blocks of about this size
  static constexpr size_t kField = 512;       // room kept free for one field (the longest fixed-point double)
  std::unique_ptr<char[]> buf_;
  size_t len_ = 0;
};

}  // namespace imubench
