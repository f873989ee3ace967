// Text inputs and CSV fields shared by every reader of logs, recordings, pose files, kinds files and sketch sources
// (replay, score, simreal, trajectory segments, sketch builds): one reader, so every input gets the same checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

struct gzFile_s;  // zlib

namespace imubench {

// A text input that cannot be read or breaks a bound; the message names the file (and its line where there is one).
// Callers turn it into their own error type (exit 2). A stop request while reading throws Interrupted (run_dir.h).
struct TextFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What any input may hold once inflated (docs/robustness.md). The largest legitimate input is a recording of 600 s at
// 1 kHz (the bench's physics rate) with a run's truth.csv columns (21, 193 bytes a row): 600,001 lines, 116 MB; an hour
// at the course's 250 Hz loop is 900,001 lines, a BROAD trial 57,000 lines and 8 MB. The parsed rows are kept in memory
// (a replay scores the whole log, a pose file is smoothed and splined whole), so the bound on lines bounds the memory
// (at the bound: replay with every estimator 484 MB RSS, resolve of a pose file 405 MB), the bound on bytes the time
// (inflating 256 MiB: about 2 s), the bound on a line what one line can hold (rows are ~200 bytes).
constexpr uint64_t kMaxInputBytes = 256ull << 20;  // 256 MiB of text, after decompression
constexpr uint64_t kMaxInputLines = 1ull << 20;    // 1,048,576 lines
constexpr size_t kMaxLineBytes = 1u << 20;         // 1 MiB in one line

struct InputLimits {
  uint64_t max_bytes = kMaxInputBytes;
  uint64_t max_lines = kMaxInputLines;
  size_t max_line_bytes = kMaxLineBytes;
};

// Throws TextFileError unless `path` is a regular file or a link to one: "P: not a regular file (expected a WHAT): a
// FIFO" (a directory, a character device, ...), or "P: cannot read WHAT: <errno text>". Used by LineReader and by the
// folders whose files are inputs (score, simreal, a sketch's folder), so a FIFO or a directory named like an input is
// refused the same way wherever it is met.
void requireRegularFile(const std::string& path, const std::string& what);

// The lines of one text input, read as a stream (memory: the current line and a 64 KiB buffer), gzip-compressed or not
// (zlib reads a plain file as it is, whatever its name). Opened without blocking (O_NONBLOCK: a FIFO swapped in after
// the check is still refused, never waited on) and judged on the opened descriptor. Every error is a TextFileError
// naming the file: not a regular file, more than limits.max_bytes of text (the inflated size for gzip), more than
// limits.max_lines lines, a line over limits.max_line_bytes, a NUL byte (FILE:LINE:COLUMN), a truncated or corrupt gzip
// stream, a read error. A stop request (SIGINT/SIGTERM) is seen at every 64 KiB and throws Interrupted.
class LineReader {
 public:
  // `what` names the kind of input in messages ("CSV log": "F: cannot read CSV log: ...").
  LineReader(const std::string& path, const std::string& what, const InputLimits& limits = {});
  // An input already in memory (tests, fuzzing), named `name` in messages, with the same checks.
  static LineReader ofText(std::string text, std::string name, const InputLimits& limits = {});
  ~LineReader();
  LineReader(LineReader&& o) noexcept;
  LineReader& operator=(LineReader&&) = delete;
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its '\n' (a '\r' is kept; a UTF-8 byte-order mark at the start of line 1 is dropped); false
  // after the last one. A last line without '\n' is a line.
  bool next(std::string& line);
  // Everything not read yet, bytes as they are (sketch sources: hashed and compiled as written), with the same checks.
  std::string rest();
  // The number of the line last returned by next() (1-based; 0 before the first).
  uint64_t lineNumber() const { return line_; }
  const std::string& name() const { return name_; }

 private:
  LineReader(std::string name, const InputLimits& limits);
  size_t fill();  // appends up to 64 KiB to buf_; 0 at the end of the input
  void checkLine(const char* p, size_t n, uint64_t line) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string name_;
  InputLimits limits_;
  gzFile_s* gz_ = nullptr;
  bool eof_ = false;
  std::string buf_;
  size_t pos_ = 0;      // the next unread byte of buf_
  size_t scanned_ = 0;  // bytes after pos_ already known to hold no '\n'
  uint64_t bytes_ = 0;  // text bytes taken from the file so far
  uint64_t line_ = 0;
};

// The whole text of a regular file (LineReader's rest(): the same checks and bounds). `what` names the file in messages.
std::string readTextFile(const std::string& path, const std::string& what, const InputLimits& limits = {});

// A CSV header (the reader's first line) into `names`, trimmed; false for an empty input. A name given twice is a
// TextFileError "F:1:C: column 'X' appears twice (columns A and C)": a reader would take one and drop the other unseen.
bool readCsvHeader(LineReader& in, std::vector<std::string>& names);

// The fields of one CSV line (split at every comma, carriage returns dropped; fields not trimmed).
std::vector<std::string> splitCsvLine(const std::string& line);
// s without leading and trailing spaces and tabs.
std::string trimSpaces(const std::string& s);

}  // namespace imubench
