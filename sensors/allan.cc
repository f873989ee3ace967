#include "sensors/allan.h"

#include <cmath>
#include <stdexcept>

namespace imubench {

double allanDeviation(const std::vector<double>& rate, double fs_hz, double tau_s) {
  const size_t m = static_cast<size_t>(std::llround(tau_s * fs_hz));
  const size_t n = rate.size();
  if (m == 0 || n < 2 * m + 1) throw std::invalid_argument("allanDeviation: tau out of range for the data");
  std::vector<double> theta(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) theta[i + 1] = theta[i] + rate[i] / fs_hz;
  const double tau = static_cast<double>(m) / fs_hz;
  double sum = 0;
  const size_t terms = n + 1 - 2 * m;
  for (size_t k = 0; k < terms; ++k) {
    const double d = theta[k + 2 * m] - 2 * theta[k + m] + theta[k];
    sum += d * d;
  }
  return std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(terms)));
}

}  // namespace imubench
