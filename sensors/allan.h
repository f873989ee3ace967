// Overlapping Allan deviation of a rate signal sampled at fs (IEEE Std 952 form): for tau = m / fs,
//   sigma^2(tau) = 1 / (2 tau^2 (N - 2m)) * sum_k (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2,
// with theta the running integral of the samples.
#pragma once

#include <vector>

namespace imubench {

double allanDeviation(const std::vector<double>& rate, double fs_hz, double tau_s);

}  // namespace imubench
