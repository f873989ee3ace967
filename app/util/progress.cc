#include "app/util/progress.h"

#include <unistd.h>

#include <cstdarg>

namespace imubench {

ProgressLine::ProgressLine(FILE* stream) : stream_(stream), tty_(::isatty(::fileno(stream)) != 0) {}

void ProgressLine::show(const char* format, ...) const {
  if (!tty_) return;
  char line[256] = "\r";
  va_list args;
  va_start(args, format);
  std::vsnprintf(line + 1, sizeof(line) - 1, format, args);
  va_end(args);
  std::fputs(line, stream_);
  std::fflush(stream_);
}

void ProgressLine::done() const {
  if (tty_) std::fputc('\n', stream_);
}

}  // namespace imubench
