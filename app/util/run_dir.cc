#include "app/util/run_dir.h"

#include <fcntl.h>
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
#include <mutex>
#include <set>

namespace fs = std::filesystem;

namespace imubench {

const char kOutputMarker[] = ".imubench-output";

namespace {

volatile std::sig_atomic_t g_signal = 0;
std::mutex g_mutex;
std::set<std::string>& pending() {
  static std::set<std::string> s;
  return s;
}

void removePending() {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (const auto& p : pending()) {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
  pending().clear();
}

void onSignal(int sig) { g_signal = sig; }

const char kPartial[] = ".partial-";

// A run directory written before the marker existed: files only (no folder), among them scenario.yaml and metrics.json,
// as every imubench run wrote them. A folder of the user's, the catalogue, a repository or runs/ itself is none.
bool isUnmarkedRun(const fs::path& dir) {
  std::error_code ec;
  bool scenario = false, metrics = false;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (fs::symlink_status(it->path(), ec).type() != fs::file_type::regular) return false;
    const std::string n = it->path().filename().string();
    scenario = scenario || n == "scenario.yaml";
    metrics = metrics || n == "metrics.json";
  }
  return !ec && scenario && metrics;
}

// Whether `dir` holds the current directory (then replacing it would pull the ground from under the user's shell).
bool holdsCurrentDirectory(const fs::path& dir) {
  std::error_code ec;
  const fs::path here = fs::canonical(fs::current_path(ec), ec), d = fs::canonical(dir, ec);
  if (ec) return false;
  const auto mismatch = std::mismatch(d.begin(), d.end(), here.begin(), here.end());
  return mismatch.first == d.end();
}

// Removes ".<name>.partial-<pid>[-<n>]" directories in `dir` whose process no longer exists.
void removeStale(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    const auto at = n.rfind(kPartial);
    if (n.empty() || n[0] != '.' || at == std::string::npos) continue;
    const std::string id = n.substr(at + sizeof(kPartial) - 1);
    const std::string pid_text = id.substr(0, id.find('-'));
    if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    if (id.size() > pid_text.size() &&
        (id.size() == pid_text.size() + 1 || id.find_first_not_of("0123456789", pid_text.size() + 1) != std::string::npos))
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    std::error_code e2;
    if (fs::symlink_status(it->path(), e2).type() == fs::file_type::directory) fs::remove_all(it->path(), e2);
  }
}

int renameFlags(const std::string& from, const std::string& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags);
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

RunDir::RunDir(const std::string& final_path, bool force) {
  [[maybe_unused]] static const bool registered = [] { return std::atexit(removePending) == 0; }();
  static std::atomic<int> counter{0};
  fs::path p = fs::absolute(final_path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  final_ = p.string();
  struct stat st {};
  if (::lstat(final_.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      std::error_code ec;
      const fs::path to = fs::read_symlink(p, ec);
      if (::stat(final_.c_str(), &st) != 0)
        throw OutputError(final_ + ": a symbolic link to " + to.string() + ", which does not exist (remove the link or " +
                          "create its target)");
      // A link to a directory: the run goes where it points.
      p = fs::canonical(p, ec);
      if (ec) throw OutputError(final_ + ": cannot resolve the symbolic link: " + ec.message());
      final_ = p.string();
    }
    if (!S_ISDIR(st.st_mode)) throw OutputError(final_ + ": exists and is not a directory");
    std::error_code ec;
    const bool empty = fs::is_empty(p, ec);
    if (ec) throw OutputError(final_ + ": cannot read: " + ec.message());
    if (empty) {
      target_ = Target::Empty;
    } else if (force) {
      if (!fs::exists(p / kOutputMarker, ec) && !isUnmarkedRun(p))
        throw OutputError(final_ + ": exists, is not empty and is not a directory imubench wrote (it has no " +
                          kOutputMarker + "): --force replaces only imubench's own output; choose another --out or " +
                          "empty it yourself");
      if (holdsCurrentDirectory(p))
        throw OutputError(final_ + ": holds the current directory; --force will not replace it (run from elsewhere)");
      target_ = Target::Replace;
      dev_ = st.st_dev;
      ino_ = st.st_ino;
    } else {
      throw OutputError(final_ + ": exists and is not empty (use --force to replace it)");
    }
  } else if (errno != ENOENT) {
    throw OutputError(final_ + ": " + std::strerror(errno));
  }
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) throw OutputError(p.parent_path().string() + ": cannot create directory: " + ec.message());
  removeStale(p.parent_path());
  // ".<name>.partial-<pid>[-<n>]", the name cut so that the whole stays within NAME_MAX (255 bytes).
  const int n = counter++;
  const std::string suffix = kPartial + std::to_string(::getpid()) + (n ? "-" + std::to_string(n) : "");
  std::string name = p.filename().string();
  if (1 + name.size() + suffix.size() > 255) name.resize(255 - 1 - suffix.size());
  tmp_ = (p.parent_path() / ("." + name + suffix)).string();
  fs::remove_all(tmp_, ec);
  if (!fs::create_directory(tmp_, ec) || ec)
    throw OutputError(tmp_ + ": cannot create directory: " + (ec ? ec.message() : std::string("already exists")));
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    pending().insert(tmp_);
  }
  try {
    writeFile(file(kOutputMarker), "imubench output: `--force` may replace this directory as a whole.\n");
  } catch (const std::exception& e) {
    throw OutputError(e.what());  // the destructor does not run: the temporary directory goes at exit
  }
}

RunDir::~RunDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  std::lock_guard<std::mutex> lock(g_mutex);
  pending().erase(tmp_);
}

std::string RunDir::file(const std::string& name) const { return (fs::path(tmp_) / name).string(); }

void RunDir::commit() {
  if (stopRequested()) throw Interrupted("interrupted");
  const std::string changed =
      final_ + ": appeared or changed while the run was being written; it is left as it is and this run was discarded";
  if (target_ == Target::Replace) {
    if (renameFlags(tmp_, final_, RENAME_EXCHANGE) == 0) {
      // tmp_ now holds what was at final_: remove it only if it is the directory --force accepted.
      struct stat st {};
      if (::lstat(tmp_.c_str(), &st) != 0 || st.st_dev != dev_ || st.st_ino != ino_) {
        renameFlags(tmp_, final_, RENAME_EXCHANGE);  // swap back
        throw OutputError(changed);
      }
      std::error_code ec;
      fs::remove_all(tmp_, ec);
    } else if (errno == ENOENT) {
      target_ = Target::Absent;  // removed meanwhile: nothing to replace
    } else if (errno == EINVAL || errno == ENOSYS) {
      // No RENAME_EXCHANGE here (NFS, old kernels): the old directory moves aside, is checked, then the run moves in.
      std::string aside = tmp_;
      aside.replace(aside.rfind(kPartial), sizeof(kPartial) - 1, ".old-run-");
      if (renameFlags(final_, aside, 0) != 0) throw OutputError(final_ + ": cannot replace: " + std::strerror(errno));
      struct stat st {};
      if (::lstat(aside.c_str(), &st) != 0 || st.st_dev != dev_ || st.st_ino != ino_ ||
          renameFlags(tmp_, final_, 0) != 0) {
        renameFlags(aside, final_, 0);  // put it back
        throw OutputError(changed);
      }
      std::error_code ec;
      fs::remove_all(aside, ec);
      target_ = Target::Empty;  // done
      committed_ = true;
    } else {
      throw OutputError(final_ + ": cannot replace: " + std::strerror(errno));
    }
  }
  if (target_ != Target::Replace && !committed_) {
    // Absent: only if still absent. Empty: rename(2) replaces a directory only while it is empty (also the fallback
    // where RENAME_NOREPLACE is not supported: at worst an empty directory made meanwhile is replaced).
    int rc = renameFlags(tmp_, final_, target_ == Target::Absent ? RENAME_NOREPLACE : 0);
    if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) rc = renameFlags(tmp_, final_, 0);
    if (rc != 0) {
      if (errno == EEXIST || errno == ENOTEMPTY || errno == ENOTDIR || errno == EISDIR) throw OutputError(changed);
      throw OutputError(final_ + ": cannot move the run into place: " + std::strerror(errno));
    }
  }
  committed_ = true;
  std::lock_guard<std::mutex> lock(g_mutex);
  pending().erase(tmp_);
}

void checkOutputFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw OutputError(what + " " + path + ": is a directory");
    if (::access(path.c_str(), W_OK) != 0) throw OutputError(what + " " + path + ": cannot write: " + std::strerror(errno));
    return;
  }
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  if (::stat(parent.c_str(), &st) != 0)
    throw OutputError(what + " " + path + ": folder " + parent.string() + ": " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) throw OutputError(what + " " + path + ": " + parent.string() + " is not a directory");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw OutputError(what + " " + path + ": cannot create a file in " + parent.string() + ": " + std::strerror(errno));
}

void writeFile(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !wrote) throw std::runtime_error(path + ": write error: " + std::strerror(wrote ? errno : err));
}

}  // namespace imubench
