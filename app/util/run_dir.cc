#include "app/util/run_dir.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ctime>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <vector>
#include "app/util/lang.h"

namespace fs = std::filesystem;

namespace imubench {

const char kOutputMarker[] = ".imubench-output";

namespace {

// The marker's first two lines: what no user file holds by chance. The third names the writer (host, PID, time).
const char kMarkerHead[] = "imubench output directory: `--force` may replace it as a whole\nformat 1\n";
// The marker of the versions before "format 1" (one line), still accepted.
const char kMarkerV0[] = "imubench output: `--force` may replace this directory as a whole.\n";

volatile std::sig_atomic_t g_signal = 0;

// What to undo if the process leaves before commit: the temporary directory, then (deepest first) the folders this run
// created, removed only while empty. Never destroyed: the atexit handler may run after every static destructor.
struct Undo {
  std::vector<std::string> created;
};
std::mutex& undoMutex() {
  static auto* m = new std::mutex;
  return *m;
}
std::map<std::string, Undo>& pending() {
  static auto* s = new std::map<std::string, Undo>;
  return *s;
}

void undo(const std::string& tmp, const Undo& u) {
  std::error_code ec;
  fs::remove_all(tmp, ec);
  for (auto it = u.created.rbegin(); it != u.created.rend(); ++it) ::rmdir(it->c_str());
}

void removePending() {
  std::lock_guard<std::mutex> lock(undoMutex());
  for (const auto& p : pending()) undo(p.first, p.second);
  pending().clear();
}

void onSignal(int sig) { g_signal = sig; }

const char kPartial[] = ".partial-";

// The files a run wrote before the marker existed; a folder holding exactly some of these, scenario.yaml and
// metrics.json among them, and nothing else, is such a run. A folder of the user's, the catalogue, a repository or
// runs/ itself is none.
const std::set<std::string>& unmarkedRunFiles() {
  static const std::set<std::string> names = {
      "scenario.yaml", "metrics.json", "truth.csv",   "imu.csv",     "estimates.csv",  "errors.csv", "allan.csv",
      "report.md",     "report.html",  "serial.txt",  "tables.xlsx", "video.mp4",      "angles.png", "allan.png",
      "errors.png",    "pots.png",     "rates.png",   "raw.png",     "quaternion.png"};
  return names;
}

bool isUnmarkedRun(const fs::path& dir) {
  std::error_code ec;
  bool scenario = false, metrics = false;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (fs::symlink_status(it->path(), ec).type() != fs::file_type::regular) return false;
    const std::string n = it->path().filename().string();
    if (!unmarkedRunFiles().count(n)) return false;
    scenario = scenario || n == "scenario.yaml";
    metrics = metrics || n == "metrics.json";
  }
  return !ec && scenario && metrics;
}

// Whether `path` is a marker imubench wrote: a regular file (not a link) that begins with kMarkerHead, or is kMarkerV0.
bool isMarker(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat st {};
  char buf[512];
  ssize_t n = -1;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size < static_cast<off_t>(sizeof(buf)))
    n = ::read(fd, buf, sizeof(buf));
  ::close(fd);
  if (n < 0) return false;
  const std::string text(buf, static_cast<size_t>(n));
  return text.rfind(kMarkerHead, 0) == 0 || text == kMarkerV0;
}

// Whether `dir` holds the current directory (then replacing it would pull the ground from under the user's shell).
bool holdsCurrentDirectory(const fs::path& dir) {
  std::error_code ec;
  const fs::path here = fs::canonical(fs::current_path(ec), ec), d = fs::canonical(dir, ec);
  if (ec) return false;
  const auto mismatch = std::mismatch(d.begin(), d.end(), here.begin(), here.end());
  return mismatch.first == d.end();
}

// What a directory holds, recursively: one line per entry (path, type, inode, size, modification time), sorted, so
// that two snapshots differ if anything was added, removed, replaced or written. Links are not followed.
std::string snapshot(const fs::path& dir) {
  std::vector<std::string> lines;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, fs::directory_options::none, ec), end; !ec && it != end;
       it.increment(ec)) {
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0) continue;
    char buf[128];
    std::snprintf(buf, sizeof buf, " %o %llu %lld %lld.%09ld", static_cast<unsigned>(st.st_mode),
                  static_cast<unsigned long long>(st.st_ino), static_cast<long long>(st.st_size),
                  static_cast<long long>(st.st_mtim.tv_sec), st.st_mtim.tv_nsec);
    lines.push_back(fs::relative(it->path(), dir).string() + buf);
  }
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// The first entry (its path) that differs between two snapshots: one added or changed, else one removed.
std::string firstDifference(const std::string& before, const std::string& after) {
  auto lines = [](const std::string& text) {
    std::set<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.insert(l);
    return out;
  };
  auto pathOf = [](std::string l) {  // the line without its four trailing fields
    for (int k = 0; k < 4 && l.rfind(' ') != std::string::npos; ++k) l.resize(l.rfind(' '));
    return l;
  };
  const auto a = lines(before), b = lines(after);
  for (const auto& l : b)
    if (!a.count(l)) return pathOf(l);
  for (const auto& l : a)
    if (!b.count(l)) return pathOf(l);
  return msgText("something", "quelque chose");
}

// Whether the writer of a partial directory is gone: its marker's flock is free. A partial without a marker, or with
// a marker still empty, is one being created (the writer creates the marker, then locks it, then writes its content:
// an empty marker may not be locked yet — two runs starting in the same folder at the same instant, as grade's and
// worksheet's parallel runs do) or one whose writer died at that instant: removed only once it is a day old.
bool writerGone(const fs::path& partial) {
  const int fd = ::open((partial / kOutputMarker).c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  struct stat st {};
  if (fd < 0)
    return errno == ENOENT && ::lstat(partial.c_str(), &st) == 0 && std::time(nullptr) - st.st_mtime > 86400;
  if (::fstat(fd, &st) == 0 && st.st_size == 0) {
    ::close(fd);
    return std::time(nullptr) - st.st_mtime > 86400;
  }
  const bool free = ::flock(fd, LOCK_SH | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

// Removes ".<name>.partial-<id>" directories in `dir` whose writer is gone (writerGone).
void removeStale(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.empty() || n[0] != '.' || n.find(kPartial) == std::string::npos) continue;
    std::error_code e2;
    if (fs::symlink_status(it->path(), e2).type() == fs::file_type::directory && writerGone(it->path()))
      fs::remove_all(it->path(), e2);
  }
}

int renameFlags(const std::string& from, const std::string& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags);
}

// `s` cut to at most `n` bytes, never inside a UTF-8 character.
std::string cutUtf8(const std::string& s, size_t n) {
  if (s.size() <= n) return s;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n);
}

// A path the file system can take: every component within NAME_MAX, the whole within PATH_MAX.
void checkNameLengths(const fs::path& p) {
  if (p.string().size() >= PATH_MAX)
    throw OutputError(
        p.string().substr(0, 60) + msgText("…: the path is ", "…: le chemin fait ") +
        std::to_string(p.string().size()) +
        msgText(" bytes long, more than the system allows (", " octets, plus que ne le permet le système (") +
        std::to_string(PATH_MAX - 1) + ")");
  for (const auto& c : p)
    if (c.string().size() > NAME_MAX)
      throw OutputError(
          p.string() + msgText(": the name '", ": le nom « ") + cutUtf8(c.string(), 40) +
          msgText("…' is ", "… » fait ") + std::to_string(c.string().size()) +
          msgText(" bytes long, more than a file name may be (", " octets, plus que ne le permet un nom de fichier (") +
          std::to_string(NAME_MAX) + msgText("); choose a shorter --out", ") ; choisissez un --out plus court"));
}

// A word that makes a partial directory's name unique across processes that cannot see each other's PIDs.
std::string randomWord() {
  std::random_device rd;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(rd()));
  return buf;
}

// A directory or file the run could not create: a full disk or quota is the machine's state (exit 1), anything else a
// refused --out (exit 2).
[[noreturn]] void throwCreateError(const std::string& what, int err) {
  if (err == ENOSPC || err == EDQUOT)
    throw std::runtime_error(what + msgText(" (the disk is full: free some space and run again)",
                                            " (le disque est plein : libérez de la place et relancez)"));
  throw OutputError(what);
}

std::string hostName() {
  char h[256] = {0};
  if (::gethostname(h, sizeof(h) - 1) != 0) return "?";
  return h;
}

}  // namespace

void installStopSignals() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking read or wait returns EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stopRequested() { return g_signal != 0; }
int stopSignal() { return g_signal; }

std::string defaultOutPath(const std::string& name) {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  std::tm tm{};
  gmtime_r(&now.tv_sec, &tm);
  char stamp[48];
  const size_t n = std::strftime(stamp, sizeof(stamp), "%Y%m%dT%H%M%S", &tm);
  std::snprintf(stamp + n, sizeof(stamp) - n, ".%03ldZ", now.tv_nsec / 1000000);
  // Room for "-" + stamp and a claim's "-NNNNNN".
  return "runs/" + cutUtf8(name, NAME_MAX - 1 - std::strlen(stamp) - 7) + "-" + stamp;
}

RunDir::RunDir(const std::string& final_path, bool force, bool claim) {
  pending();  // constructed before the handler that walks it is registered
  [[maybe_unused]] static const bool registered = [] { return std::atexit(removePending) == 0; }();
  static std::atomic<int> counter{0};
  fs::path p = fs::absolute(final_path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  final_ = p.string();
  checkNameLengths(p);
  struct stat st {};
  if (::lstat(final_.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      std::error_code ec;
      const fs::path to = fs::read_symlink(p, ec);
      if (::stat(final_.c_str(), &st) != 0)
        throw OutputError(
            errno == ELOOP
                ? final_ + msgText(": a loop of symbolic links (through ", ": une boucle de liens symboliques (par ") +
                      to.string() +
                      msgText("); remove the link or point it at a directory",
                              ") ; supprimez le lien ou faites-le pointer vers un dossier")
                : final_ + msgText(": a symbolic link to ", ": un lien symbolique vers ") + to.string() +
                      msgText(", which does not exist (remove the link or create its target)",
                              ", qui n'existe pas (supprimez le lien ou créez sa cible)"));
      // A link to a directory: the run goes where it points.
      p = fs::canonical(p, ec);
      if (ec)
        throw OutputError(
            final_ + msgText(": cannot resolve the symbolic link: ", ": impossible de résoudre le lien symbolique : ") +
            ec.message());
      final_ = p.string();
    }
    if (!S_ISDIR(st.st_mode))
      throw OutputError(final_ + msgText(": exists and is not a directory", ": existe et n'est pas un dossier"));
    std::error_code ec;
    const bool empty = fs::is_empty(p, ec);
    if (ec) throw OutputError(final_ + msgText(": cannot read: ", ": lecture impossible : ") + ec.message());
    if (empty && !claim) {
      target_ = Target::Empty;
    } else if (claim) {
      // taken: the claim below finds a free name
    } else if (force) {
      if (!isMarker(p / kOutputMarker) && !isUnmarkedRun(p))
        throw OutputError(
            final_ +
            msgText(": exists, is not empty and is not a directory imubench wrote (it has no ",
                    ": existe, n'est pas vide et n'est pas un dossier écrit par imubench (il n'a pas de ") +
            kOutputMarker +
            msgText(" written by imubench): --force replaces only imubench's own output; ",
                    " écrit par imubench) : --force ne remplace que les sorties d'imubench ; ") +
            msgText("choose another --out or empty it yourself", "choisissez un autre --out ou videz-le vous-même"));
      if (holdsCurrentDirectory(p))
        throw OutputError(final_ +
                          msgText(": holds the current directory; --force will not replace it (run from elsewhere)",
                                  ": contient le dossier courant ; --force ne le remplacera pas (lancez depuis "
                                  "ailleurs)"));
      target_ = Target::Replace;
      dev_ = st.st_dev;
      ino_ = st.st_ino;
      snapshot_ = snapshot(p);
    } else {
      throw OutputError(final_ + msgText(": exists and is not empty (use --force to replace it)",
                                         ": existe et n'est pas vide (--force pour le remplacer)"));
    }
  } else if (errno == ELOOP) {
    throw OutputError(
        final_ + msgText(": a loop of symbolic links in the path", ": une boucle de liens symboliques dans le chemin"));
  } else if (errno != ENOENT) {
    throw OutputError(final_ + ": " + std::strerror(errno));
  }
  // The parents to create, remembered so that a failed run leaves none of them behind.
  Undo u;
  {
    std::vector<std::string> missing;
    std::error_code ec;
    for (fs::path a = p.parent_path(); !a.empty() && !fs::exists(fs::symlink_status(a, ec)); a = a.parent_path()) {
      missing.push_back(a.string());
      if (a == a.root_path()) break;
    }
    u.created.assign(missing.rbegin(), missing.rend());
    fs::create_directories(p.parent_path(), ec);
    if (ec) {
      undo("", u);
      throwCreateError(p.parent_path().string() +
                           msgText(": cannot create directory: ", ": impossible de créer le dossier : ") + ec.message(),
                       ec.value());
    }
  }
  if (claim) {
    const std::string base = final_;
    for (int k = 1;; ++k) {
      final_ = k == 1 ? base : base + "-" + std::to_string(k);
      if (::mkdir(final_.c_str(), 0777) == 0) break;
      if (errno != EEXIST || k > 999999) {
        const int err = errno;
        undo("", u);
        throwCreateError(
            final_ + msgText(": cannot create directory: ", ": impossible de créer le dossier : ") + std::strerror(err),
            err);
      }
    }
    u.created.push_back(final_);
    target_ = Target::Empty;
  }
  removeStale(p.parent_path());
  // ".<name>.partial-<pid>-<n><random>", the name cut so that the whole stays within NAME_MAX; created only if new.
  const std::string name = fs::path(final_).filename().string();
  for (int attempt = 0;; ++attempt) {
    const std::string suffix = kPartial + std::to_string(::getpid()) + "-" + std::to_string(counter++) + randomWord();
    tmp_ = (p.parent_path() / ("." + cutUtf8(name, NAME_MAX - 1 - suffix.size()) + suffix)).string();
    if (::mkdir(tmp_.c_str(), 0777) == 0) break;
    if (errno != EEXIST || attempt > 100) {
      const int err = errno;
      undo("", u);
      throwCreateError(
          tmp_ + msgText(": cannot create directory: ", ": impossible de créer le dossier : ") + std::strerror(err),
          err);
    }
  }
  {
    std::lock_guard<std::mutex> lock(undoMutex());
    pending()[tmp_] = u;
  }
  // The marker, locked for this run's lifetime, then its content; a failure (a full disk) undoes everything.
  const std::string marker = file(kOutputMarker);
  lock_fd_ = ::open(marker.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
  std::string error;
  int err = 0;
  if (lock_fd_ < 0) {
    err = errno;
    error = marker + msgText(": cannot create: ", ": création impossible : ") + std::strerror(err);
  } else if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    err = errno;
    error = marker + msgText(": cannot lock: ", ": verrouillage impossible : ") + std::strerror(err);
  } else {
    char when[32];
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    std::strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", &tm);
    const std::string text = std::string(kMarkerHead) + "written by host " + hostName() + ", pid " +
                             std::to_string(::getpid()) + ", " + when + "\n";
    const ssize_t w = ::write(lock_fd_, text.data(), text.size());
    if (w != static_cast<ssize_t>(text.size())) {
      err = w < 0 ? errno : ENOSPC;  // a short write: the disk is full
      error = marker + msgText(": write error: ", ": erreur d'écriture : ") + std::strerror(err);
    }
  }
  if (!error.empty()) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    lock_fd_ = -1;
    {
      std::lock_guard<std::mutex> lock(undoMutex());
      undo(tmp_, pending()[tmp_]);
      pending().erase(tmp_);
    }
    throwCreateError(error, err);
  }
}

RunDir::~RunDir() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
  if (committed_) return;
  std::lock_guard<std::mutex> lock(undoMutex());
  const auto it = pending().find(tmp_);
  if (it != pending().end()) {
    undo(tmp_, it->second);
    pending().erase(it);
  }
}

std::string RunDir::file(const std::string& name) const { return (fs::path(tmp_) / name).string(); }

void RunDir::commit() {
  if (stopRequested()) throw Interrupted("interrupted");
  const std::string changed =
      final_ +
      msgText(
          ": appeared or changed while the run was being written; it is left as it is and this run was discarded",
          ": est apparu ou a changé pendant l'écriture du calcul ; il est laissé tel quel et ce calcul est abandonné");
  // The old directory moved to `old`: whether it is the one --force accepted, holding what it held then.
  auto unchanged = [this](const std::string& old, std::string& why) {
    struct stat st {};
    if (::lstat(old.c_str(), &st) != 0 || st.st_dev != dev_ || st.st_ino != ino_) {
      why =
          final_ + msgText(
                       ": was replaced by another directory while the run was being written; it is left as it is and "
                       "this run was discarded",
                       ": a été remplacé par un autre dossier pendant l'écriture du calcul ; il est laissé tel quel et "
                       "ce calcul est abandonné");
      return false;
    }
    const std::string now = snapshot(old);
    if (now == snapshot_) return true;
    why = final_ + ": " + firstDifference(snapshot_, now) +
          msgText(" was written or removed in it while this run was being written; ",
                  " y a été écrit ou supprimé pendant l'écriture de ce calcul ; ") +
          final_ +
          msgText(" is left as it is, with it, and this run was discarded (run again)",
                  " est laissé tel quel, avec ce changement, et ce calcul est abandonné (relancez)");
    return false;
  };
  if (target_ == Target::Replace) {
    if (renameFlags(tmp_, final_, RENAME_EXCHANGE) == 0) {
      // tmp_ now holds what was at final_: remove it only if it is the directory --force accepted, as it was.
      std::string why;
      if (!unchanged(tmp_, why)) {
        renameFlags(tmp_, final_, RENAME_EXCHANGE);  // swap back
        throw OutputError(why);
      }
      std::error_code ec;
      fs::remove_all(tmp_, ec);
    } else if (errno == ENOENT) {
      target_ = Target::Absent;  // removed meanwhile: nothing to replace
    } else if (errno == EINVAL || errno == ENOSYS) {
      // No RENAME_EXCHANGE here (NFS, old kernels): the old directory moves aside, is checked, then the run moves in.
      std::string aside = tmp_;
      aside.replace(aside.rfind(kPartial), sizeof(kPartial) - 1, ".old-run-");
      if (renameFlags(final_, aside, 0) != 0)
        throw OutputError(final_ + msgText(": cannot replace: ", ": remplacement impossible : ") +
                          std::strerror(errno));
      std::string why;
      if (!unchanged(aside, why) || renameFlags(tmp_, final_, 0) != 0) {
        renameFlags(aside, final_, 0);  // put it back
        throw OutputError(why.empty() ? changed : why);
      }
      std::error_code ec;
      fs::remove_all(aside, ec);
      target_ = Target::Empty;  // done
      committed_ = true;
    } else {
      throw OutputError(final_ + msgText(": cannot replace: ", ": remplacement impossible : ") + std::strerror(errno));
    }
  }
  if (target_ != Target::Replace && !committed_) {
    // Absent: only if still absent. Empty: rename(2) replaces a directory only while it is empty (also the fallback
    // where RENAME_NOREPLACE is not supported: at worst an empty directory made meanwhile is replaced).
    int rc = renameFlags(tmp_, final_, target_ == Target::Absent ? RENAME_NOREPLACE : 0);
    if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) rc = renameFlags(tmp_, final_, 0);
    if (rc != 0) {
      if (errno == EEXIST || errno == ENOTEMPTY || errno == ENOTDIR || errno == EISDIR) throw OutputError(changed);
      throw OutputError(
          final_ +
          msgText(": cannot move the run into place: ", ": impossible de mettre en place le dossier du calcul : ") +
          std::strerror(errno));
    }
  }
  committed_ = true;
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
  std::lock_guard<std::mutex> lock(undoMutex());
  pending().erase(tmp_);
}

void checkOutputFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw OutputError(what + " " + path + msgText(": is a directory", ": est un dossier"));
    if (::access(path.c_str(), W_OK) != 0)
      throw OutputError(what + " " + path + msgText(": cannot write: ", ": écriture impossible : ") +
                        std::strerror(errno));
    return;
  }
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  if (::stat(parent.c_str(), &st) != 0)
    throw OutputError(what + " " + path + msgText(": folder ", ": dossier ") + parent.string() + ": " +
                      std::strerror(errno));
  if (!S_ISDIR(st.st_mode))
    throw OutputError(what + " " + path + ": " + parent.string() +
                      msgText(" is not a directory", " n'est pas un dossier"));
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw OutputError(what + " " + path +
                      msgText(": cannot create a file in ", ": impossible de créer un fichier dans ") +
                      parent.string() + ": " + std::strerror(errno));
}

void writeFile(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
    throw std::runtime_error(path + msgText(": cannot create: ", ": création impossible : ") + std::strerror(errno));
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !wrote)
    throw std::runtime_error(path + msgText(": write error: ", ": erreur d'écriture : ") +
                             std::strerror(wrote ? errno : err));
}

}  // namespace imubench
