#include "app/run_dir.h"

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

namespace fs = std::filesystem;

namespace imubench {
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

}  // namespace

void installStopSignals() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stopRequested() { return g_signal != 0; }
int stopSignal() { return g_signal; }

RunDir::RunDir(const std::string& final_path, bool force) : force_(force) {
  static const bool registered = [] { return std::atexit(removePending) == 0; }();
  (void)registered;
  fs::path p = fs::absolute(final_path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  final_ = p.string();
  std::error_code ec;
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) throw OutputError(final_ + ": exists and is not a directory");
    if (!fs::is_empty(p, ec) && !force)
      throw OutputError(final_ + ": exists and is not empty (use --force to replace it)");
  }
  fs::create_directories(p.parent_path(), ec);
  if (ec) throw OutputError(p.parent_path().string() + ": cannot create directory: " + ec.message());
  tmp_ = (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
  fs::remove_all(tmp_, ec);
  if (!fs::create_directory(tmp_, ec) || ec)
    throw OutputError(tmp_ + ": cannot create directory: " + (ec ? ec.message() : std::string("already exists")));
  std::lock_guard<std::mutex> lock(g_mutex);
  pending().insert(tmp_);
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
  std::error_code ec;
  const fs::path fin(final_);
  if (fs::exists(fin, ec)) {
    // Move the old directory aside first so that the final path is never missing a complete run for long.
    const fs::path old = fin.parent_path() / ("." + fin.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(old, ec);
    fs::rename(fin, old, ec);
    if (ec) throw OutputError(final_ + ": cannot replace: " + ec.message());
    fs::rename(tmp_, fin, ec);
    if (ec) throw OutputError(final_ + ": cannot move the run into place: " + ec.message());
    fs::remove_all(old, ec);
  } else {
    fs::rename(tmp_, fin, ec);
    if (ec) throw OutputError(final_ + ": cannot move the run into place: " + ec.message());
  }
  committed_ = true;
  std::lock_guard<std::mutex> lock(g_mutex);
  pending().erase(tmp_);
}

}  // namespace imubench
