#include "sensors/filters.h"

#include <cmath>

#include "sim/attitude.h"

namespace imubench {

LowPass2::LowPass2(double fc_hz, double fs_hz) {
  if (!(fc_hz > 0) || fc_hz >= 0.45 * fs_hz) return;  // bypass
  bypass_ = false;
  const double k = std::tan(kPi * fc_hz / fs_hz);
  const double q = 1.0 / std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + k / q + k * k);
  b0_ = k * k * norm;
  b1_ = 2 * b0_;
  b2_ = b0_;
  a1_ = 2 * (k * k - 1) * norm;
  a2_ = (1 - k / q + k * k) * norm;
}

double LowPass2::step(double x) {
  if (bypass_) return x;
  const double y = b0_ * x + z1_;
  z1_ = b1_ * x - a1_ * y + z2_;
  z2_ = b2_ * x - a2_ * y;
  return y;
}

void LowPass2::reset(double value) {
  // Steady state of the transposed direct form II for a constant input = output = value.
  z1_ = value - b0_ * value;
  z2_ = b2_ * value - a2_ * value;
}

HighPass1::HighPass1(double fc_hz, double fs_hz) {
  if (!(fc_hz > 0) || fc_hz >= 0.45 * fs_hz) return;
  bypass_ = false;
  const double k = std::tan(kPi * fc_hz / fs_hz);
  b0_ = 1.0 / (1.0 + k);
  a1_ = (k - 1) / (k + 1);
}

double HighPass1::step(double x) {
  if (bypass_) return x;
  const double y = b0_ * (x - x1_) - a1_ * y1_;
  x1_ = x;
  y1_ = y;
  return y;
}

void HighPass1::reset(double input) {
  x1_ = input;
  y1_ = 0;
}

}  // namespace imubench
