#include "app/pipeline/estimator_bank.h"

#include <stdexcept>

namespace imubench {

EstimatorBank::EstimatorBank(const std::vector<EstimatorSpec>& specs, double loop_hz) {
  for (const auto& spec : specs) {
    const EstimatorInfo* info = findEstimator(spec.name);
    if (!info) throw std::invalid_argument("unknown estimator " + spec.name);
    names_.push_back(spec.name);
    running_.push_back(info->make(spec, loop_hz));
  }
}

EstimatorBank::~EstimatorBank() = default;

void EstimatorBank::update(const ImuVector& g, const ImuVector& a, float dt) {
  for (auto& e : running_) e->update(g, a, dt);
}

size_t EstimatorBank::size() const { return running_.size(); }
const std::string& EstimatorBank::name(size_t i) const { return names_[i]; }
ImuQuaternion EstimatorBank::quaternion(size_t i) const { return running_[i]->quaternion(); }
ImuOwnAngles EstimatorBank::ownAngles(size_t i) const { return running_[i]->ownAngles(); }

}  // namespace imubench
