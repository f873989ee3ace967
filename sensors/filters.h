// Digital filters of the chip's signal chain. A continuous-time prototype discretised by the bilinear transform with
// pre-warping at the cut-off, so the -3 dB point is exact at any sample rate.
#pragma once

namespace imubench {

// Second-order Butterworth low-pass: |H(f)| = 1 / sqrt(1 + (f / fc)^4) for the analogue prototype.
class LowPass2 {
 public:
  LowPass2() = default;
  // fc is clamped below 0.45 fs (a cut-off at or above Nyquist means "no filtering" and the filter is bypassed).
  LowPass2(double fc_hz, double fs_hz);
  double step(double x);
  void reset(double value);  // steady state at `value`
  bool bypassed() const { return bypass_; }

 private:
  bool bypass_ = true;
  double b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  double z1_ = 0, z2_ = 0;  // transposed direct form II
};

// First-order high-pass: H(s) = s / (s + 2 pi fc).
class HighPass1 {
 public:
  HighPass1() = default;
  HighPass1(double fc_hz, double fs_hz);
  double step(double x);
  void reset(double input);  // steady state for a constant input (output 0)

 private:
  bool bypass_ = true;
  double b0_ = 1, a1_ = 0, x1_ = 0, y1_ = 0;
};

}  // namespace imubench
