// The bench's side of the firmware estimators: the catalogue (names, parameters with their defaults and ranges, as the
// scenario's `estimators:` key and the CLI's --estimators name them) and a bank that runs the chosen ones side by side on
// the same samples, exactly as the firmware library's functions are called on the board.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "estimators/imu_math.h"

namespace imubench {

struct ParamSpec {
  const char* key;
  double def;
  double min, max;
  bool is_bool;
  bool is_int;
  const char* doc;
};

struct EstimatorInfo {
  const char* name;
  const char* description;
  std::vector<ParamSpec> params;
};

const std::vector<EstimatorInfo>& estimatorCatalogue();
const EstimatorInfo* findEstimator(const std::string& name);

// One estimator as a run uses it: its name and every parameter's value (defaults filled in).
struct EstimatorSpec {
  std::string name;
  std::vector<std::pair<std::string, double>> params;
  double param(const std::string& key) const;
};
EstimatorSpec defaultSpec(const EstimatorInfo& info);

class EstimatorBank {
 public:
  // loop_hz: the firmware loop's nominal rate (the Arduino Madgwick's begin(loop_hz)).
  EstimatorBank(const std::vector<EstimatorSpec>& specs, double loop_hz);
  ~EstimatorBank();
  EstimatorBank(const EstimatorBank&) = delete;
  EstimatorBank& operator=(const EstimatorBank&) = delete;

  void update(const ImuVector& gyro_dps, const ImuVector& accel_g, float dt);
  size_t size() const;
  const std::string& name(size_t i) const;
  ImuQuaternion quaternion(size_t i) const;

 private:
  struct Slot;
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace imubench
