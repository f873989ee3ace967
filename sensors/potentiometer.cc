#include "sensors/potentiometer.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace imubench {

PotentiometerParams PotentiometerParams::rigRoll() { return {875, 520, 157, 0.5}; }
PotentiometerParams PotentiometerParams::rigPitch() { return {153, 530, 880, 0.5}; }

Potentiometer::Potentiometer(const PotentiometerParams& p, uint64_t seed, const char* name)
    : p_(p), rng_(seed, std::string("pot.") + name) {
  a_ = p.counts_0;
  b_ = (p.counts_p90 - p.counts_m90) / 180.0;
  c_ = (p.counts_p90 + p.counts_m90 - 2 * p.counts_0) / (2 * 90.0 * 90.0);
}

double Potentiometer::curve(double deg) const { return a_ + b_ * deg + c_ * deg * deg; }

uint16_t Potentiometer::read(double deg) {
  const double v = curve(deg) + p_.noise_counts * rng_.normal();
  return static_cast<uint16_t>(std::clamp(std::nearbyint(v), 0.0, 1023.0));
}

}  // namespace imubench
