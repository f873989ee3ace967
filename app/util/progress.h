// A progress line on a terminal ("video: frame 120/360 ...", "sweep: 3/12 runs"), redrawn in place; nothing at all when
// the stream is not a terminal (a log file, a pipe, the tests), so no captured output ever holds one.
#pragma once

#include <cstdio>

namespace imubench {

class ProgressLine {
 public:
  explicit ProgressLine(FILE* stream);
  bool active() const { return tty_; }  // the stream is a terminal
  // Replaces the line with the printf-formatted text (one write: callers on several threads do not interleave).
  void show(const char* format, ...) const __attribute__((format(printf, 2, 3)));
  // Ends the line (a newline on a terminal).
  void done() const;

 private:
  FILE* stream_;
  bool tty_;
};

}  // namespace imubench
