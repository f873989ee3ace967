#include "app/util/text.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <unordered_map>

#include "app/util/lang.h"
#include "app/util/run_dir.h"  // stopRequested, Interrupted

namespace imubench {

namespace {

constexpr size_t kChunk = 64 << 10;  // bytes taken from zlib at a time: a stop request is seen after at most this

const char* kindOf(mode_t m) {
  if (S_ISDIR(m)) return msgText("a directory", "un dossier");
  if (S_ISFIFO(m)) return msgText("a FIFO", "un tube nommé (FIFO)");
  if (S_ISCHR(m)) return msgText("a character device", "un périphérique en mode caractère");
  if (S_ISBLK(m)) return msgText("a block device", "un périphérique en mode bloc");
  if (S_ISSOCK(m)) return msgText("a socket", "une socket");
  return msgText("not a file", "pas un fichier");
}

std::string thousands(uint64_t v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), msgText(",", " "));
  return s;
}

std::string sizeText(uint64_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return thousands(bytes) + msgText(" bytes", " octets");
}

// The bounds, as the messages state them.
std::string boundsText(const InputLimits& l) {
  return msgText("an input is at most ", "une entrée fait au plus ") + sizeText(l.max_bytes) +
         msgText(" of text once decompressed and ", " de texte une fois décompressée et ") + thousands(l.max_lines) +
         msgText(" lines (docs/robustness.md)", " lignes (docs/robustness.md)");
}

}  // namespace

void requireRegularFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw TextFileError(path + msgText(": cannot read ", ": lecture impossible (") + what + msgText(": ", ") : ") +
                        std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw TextFileError(path + msgText(": not a regular file (expected a ", ": n'est pas un fichier ordinaire (") +
                        what + msgText("): ", ") : ") + kindOf(st.st_mode));
}

LineReader::LineReader(std::string name, const InputLimits& limits) : name_(std::move(name)), limits_(limits) {}

LineReader::LineReader(const std::string& path, const std::string& what, const InputLimits& limits)
    : LineReader(path, limits) {
  // Nothing that is not a regular file is opened (opening a serial port resets the Uno on it); the descriptor is
  // checked again, opened without blocking, in case the path changed in between.
  requireRegularFile(path, what);
  int fd = -1;
  while ((fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)) < 0 && errno == EINTR)
    if (stopRequested()) throw Interrupted("interrupted");
  if (fd < 0)
    throw TextFileError(path + msgText(": cannot read ", ": lecture impossible (") + what + msgText(": ", ") : ") +
                        std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw TextFileError(path + msgText(": not a regular file (expected a ", ": n'est pas un fichier ordinaire (") +
                        what + ")");
  }
  if (static_cast<uint64_t>(st.st_size) > limits_.max_bytes) {
    ::close(fd);
    throw TextFileError(path + ": " + thousands(static_cast<uint64_t>(st.st_size)) + msgText(" bytes; ", " octets ; ") +
                        boundsText(limits_));
  }
  gz_ = gzdopen(fd, "rb");
  if (!gz_) {
    ::close(fd);
    throw TextFileError(path + msgText(": cannot read ", ": lecture impossible (") + what +
                        msgText(": out of memory", ") : mémoire insuffisante"));
  }
  gzbuffer(gz_, 128 << 10);
}

LineReader LineReader::ofText(std::string text, std::string name, const InputLimits& limits) {
  LineReader r(std::move(name), limits);
  if (text.size() > limits.max_bytes)
    throw TextFileError(r.name_ + ": " + thousands(text.size()) + msgText(" bytes; ", " octets ; ") +
                        boundsText(limits));
  r.buf_ = std::move(text);
  r.eof_ = true;
  return r;
}

LineReader::LineReader(LineReader&& o) noexcept
    : name_(std::move(o.name_)),
      limits_(o.limits_),
      gz_(o.gz_),
      eof_(o.eof_),
      buf_(std::move(o.buf_)),
      pos_(o.pos_),
      scanned_(o.scanned_),
      bytes_(o.bytes_),
      line_(o.line_) {
  o.gz_ = nullptr;
}

LineReader::~LineReader() {
  if (gz_) gzclose(gz_);
}

void LineReader::fail(const std::string& what) const { throw TextFileError(name_ + what); }

size_t LineReader::fill() {
  if (eof_ || !gz_) return 0;
  if (stopRequested()) throw Interrupted("interrupted");
  if (pos_ > 0 && (pos_ >= kChunk || pos_ == buf_.size())) {  // drop what was returned (at most one line is kept)
    buf_.erase(0, pos_);
    pos_ = 0;
  }
  const size_t old = buf_.size();
  buf_.resize(old + kChunk);
  const int n = gzread(gz_, &buf_[old], static_cast<unsigned>(kChunk));
  buf_.resize(old + static_cast<size_t>(n > 0 ? n : 0));
  if (n < 0) {
    const int err = errno;
    if (stopRequested()) throw Interrupted("interrupted");  // a read cut by the signal
    int code = Z_OK;
    const char* msg = gzerror(gz_, &code);
    if (code == Z_ERRNO) fail(msgText(": read error: ", ": erreur de lecture : ") + std::string(std::strerror(err)));
    fail(msgText(": not a valid gzip file: ", ": fichier gzip invalide : ") + std::string(msg ? msg : "?"));
  }
  if (n == 0) {
    // A truncated stream ends like a short file, with Z_BUF_ERROR ("unexpected end of file") kept by zlib.
    int code = Z_OK;
    const char* msg = gzerror(gz_, &code);
    if (code != Z_OK && code != Z_STREAM_END)
      fail(msgText(": truncated or corrupt gzip file: ", ": fichier gzip tronqué ou corrompu : ") +
           std::string(msg ? msg : "?"));
    eof_ = true;
    return 0;
  }
  bytes_ += static_cast<uint64_t>(n);
  if (bytes_ > limits_.max_bytes)
    fail(msgText(": more than ", ": plus de ") + sizeText(limits_.max_bytes) +
         msgText(" of text (decompressed); ", " de texte (décompressé) ; ") + boundsText(limits_));
  return static_cast<size_t>(n);
}

void LineReader::checkLine(const char* p, size_t n, uint64_t line) const {
  const std::string at = ":" + std::to_string(line);
  if (line > limits_.max_lines)
    fail(at + msgText(": more than ", ": plus de ") + thousands(limits_.max_lines) + msgText(" lines; ", " lignes ; ") +
         boundsText(limits_));
  if (n > limits_.max_line_bytes)
    fail(at + msgText(": a line of more than ", ": une ligne de plus de ") + sizeText(limits_.max_line_bytes) +
         msgText(" (not a text file?)", " (pas un fichier texte ?)"));
  if (const void* z = std::memchr(p, '\0', n))
    fail(at + ":" + std::to_string(static_cast<const char*>(z) - p + 1) +
         msgText(": a NUL byte (not a text file; UTF-16 text must be saved as UTF-8)",
                 ": un octet NUL (pas un fichier texte ; un texte UTF-16 doit être enregistré en UTF-8)"));
}

bool LineReader::next(std::string& line) {
  for (;;) {
    const size_t avail = buf_.size() - pos_;
    const char* p = buf_.data() + pos_;
    if (scanned_ < avail) {
      if (const void* nl = std::memchr(p + scanned_, '\n', avail - scanned_)) {
        const size_t n = static_cast<size_t>(static_cast<const char*>(nl) - p);
        checkLine(p, n, line_ + 1);
        line.assign(p, n);
        pos_ += n + 1;
        scanned_ = 0;
        break;
      }
      scanned_ = avail;
    }
    if (scanned_ > limits_.max_line_bytes) checkLine(p, scanned_, line_ + 1);  // a line too long: fails
    if (fill() == 0) {
      if (pos_ == buf_.size()) return false;
      checkLine(buf_.data() + pos_, buf_.size() - pos_, line_ + 1);
      line.assign(buf_, pos_, std::string::npos);
      pos_ = buf_.size();
      scanned_ = 0;
      break;
    }
  }
  if (++line_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
  return true;
}

std::string LineReader::rest() {
  while (fill() > 0) {
  }
  // The same checks as next(), line by line.
  uint64_t line = line_;
  for (size_t a = pos_; a < buf_.size();) {
    const void* nl = std::memchr(buf_.data() + a, '\n', buf_.size() - a);
    const size_t b = nl ? static_cast<size_t>(static_cast<const char*>(nl) - buf_.data()) : buf_.size();
    checkLine(buf_.data() + a, b - a, ++line);
    a = b + 1;
  }
  line_ = line;
  std::string out = buf_.substr(pos_);
  buf_.clear();
  pos_ = scanned_ = 0;
  return out;
}

std::string readTextFile(const std::string& path, const std::string& what, const InputLimits& limits) {
  LineReader in(path, what, limits);
  return in.rest();
}

bool readCsvHeader(LineReader& in, std::vector<std::string>& names) {
  std::string line;
  if (!in.next(line)) return false;
  names = splitCsvLine(line);
  std::unordered_map<std::string, size_t> first;
  for (size_t i = 0; i < names.size(); ++i) {
    names[i] = trimSpaces(names[i]);
    if (names[i].empty()) continue;
    const auto it = first.emplace(names[i], i);
    if (!it.second)
      throw TextFileError(in.name() + ":1:" + std::to_string(i + 1) + msgText(": column '", ": la colonne « ") +
                          names[i] + msgText("' appears twice (columns ", " » apparaît deux fois (colonnes ") +
                          std::to_string(it.first->second + 1) + msgText(" and ", " et ") + std::to_string(i + 1) +
                          ")");
  }
  return true;
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

std::string trimSpaces(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

}  // namespace imubench
