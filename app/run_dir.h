// A run directory that appears complete or not at all: files are written into a hidden temporary sibling
// (".<name>.partial-<pid>"), which commit() renames into place. Until then, leaving by an exception, exit() or a stop
// signal removes the temporary directory.
#pragma once

#include <stdexcept>
#include <string>

namespace imubench {

// A refused output directory (exists and is not empty, or cannot be created): exit code 2.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class RunDir {
 public:
  // Refuses an existing non-empty `final_path` unless `force` (then it is replaced at commit).
  RunDir(const std::string& final_path, bool force);
  ~RunDir();
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;

  std::string file(const std::string& name) const;  // a path inside the temporary directory
  const std::string& finalPath() const { return final_; }
  void commit();

 private:
  std::string final_, tmp_;
  bool force_ = false, committed_ = false;
};

// SIGINT/SIGTERM set a flag that long loops poll with stopRequested(); the signal number is stopSignal().
void installStopSignals();
bool stopRequested();
int stopSignal();

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace imubench
