// The rig's potentiometers (Grove rotary angle sensor on A0 / A1, Arduino 10-bit ADC): the rig's "real angle".
// Their reading is offset at level and non-linear (the rig's README warns); the model is the parabola through the three
// measured points (-90, 0, +90 deg) -> counts, plus Gaussian ADC noise, rounded and clamped to 0..1023.
#pragma once

#include <cstdint>

#include "sensors/random.h"

namespace imubench {

struct PotentiometerParams {
  double counts_m90 = 0, counts_0 = 0, counts_p90 = 0;  // ADC counts at -90, 0, +90 deg
  double noise_counts = 0.5;                           // 1 sigma
  static PotentiometerParams rigRoll();   // 875 / 520 / 157
  static PotentiometerParams rigPitch();  // 153 / 530 / 880
};

class Potentiometer {
 public:
  Potentiometer(const PotentiometerParams& p, uint64_t seed, const char* name);
  // The noise-free transfer curve (counts, not rounded) at angle `deg`.
  double curve(double deg) const;
  // One ADC reading.
  uint16_t read(double deg);

 private:
  PotentiometerParams p_;
  double a_, b_, c_;  // counts = a + b deg + c deg^2
  RandomStream rng_;
};

}  // namespace imubench
