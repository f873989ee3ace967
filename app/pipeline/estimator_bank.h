// The bench's side of the firmware estimators: a bank that runs the chosen ones (each made by its entry of the registry,
// app/config/estimators.h) side by side on the same samples, exactly as the firmware library's functions are called on
// the board.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/config/estimators.h"
#include "estimators/imu_math.h"

namespace imubench {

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
  ImuOwnAngles ownAngles(size_t i) const;  // its own angles, as the firmware prints them

 private:
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<RunningEstimator>> running_;  // made by the registry's entries (app/config/estimators.h)
};

}  // namespace imubench
