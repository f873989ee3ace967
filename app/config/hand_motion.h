// Seeded synthetic hand motion for the `hand` setup's `hand` segments: band-limited random rotation and translation of a
// given RMS rate and acceleration, rests, taps and a phone motor's vibration, made into a pose track (sim/pose.h) that the
// hand follows like a recorded one. A user without a motion-capture lab gets motion that moves like a hand.
#pragma once

#include <cstdint>
#include <memory>

#include "sim/pose.h"

namespace imubench {

struct HandMotionSpec {
  double duration_s = 0;
  uint64_t motion_seed = 1;     // the motion's own seed (the scenario's seed draws the chip, not the motion)
  double rate_rms_dps = 60;     // RMS of the body rate's norm while moving
  double acc_rms_g = 0.1;       // RMS of the translational acceleration's norm while moving (g = 9.80665 m/s^2)
  double bandwidth_hz = 1.5;    // the motion's spectrum: 12 sinusoids per axis, frequencies uniform in [0.1, 1] x this
  double rest_every_s = 0;      // > 0: a rest of rest_s every rest_every_s (and always 1 s at rest at each end)
  double rest_s = 2;
  double taps_per_s = 0;        // taps: one-period sine pulses of the acceleration along the board's Z, 10 ms long
  double tap_g = 4;             // their peak
  double vibration_hz = 0;      // > 0: a phone motor: the board's X and Y shaken in quadrature at this frequency...
  double vibration_g = 1.5;     // ... with this peak acceleration
};

// How far a hand holding the board moves it from where the segment starts, per world axis: a forearm's reach about
// the elbow and wrist, a few tens of centimetres (the board 1 m above the floor never reaches it).
constexpr double kHandReachM = 0.25;

// What the translation became to stay within reach. A displacement bounded by R that oscillates at f has at most
// (2 pi f)^2 R of acceleration, so a large acc_rms_g cannot be carried by the band's low end: its lowest frequency rises
// from 0.1 x bandwidth until the peak of each coordinate (over the segment, of the 12 tones together, less the taps' and
// the vibration's share) fits the reach; if all the tones at the bandwidth itself still overshoot, the amplitude is
// scaled down and acc_rms_g is that much lower than asked.
struct HandTranslationInfo {
  double lowest_hz = 0;    // the band's lower edge: 0.1 x bandwidth unless the reach needed more
  double acc_rms_g = 0;    // the RMS acceleration norm while moving (the one asked for unless scaled down)
  double peak_m = 0;       // a bound on |displacement| of every coordinate over the segment (<= the reach given)
  double reach_m = 0;      // the reach left to the translation: kHandReachM less the taps' and the vibration's offsets
};
HandTranslationInfo handTranslationInfo(const HandMotionSpec& spec);

// The motion as a pose source, starting flat at (0, 0, 1) m (the driver moves it to where the hand is), evaluated
// analytically at any time, so the vibration and the taps are exact at any physics step.
//
// Rotation: q(t) = exp(e(t) r(t)), r a rotation vector whose components are sums of 12 sinusoids (random frequencies in
// [0.1, 1] x bandwidth, random phases, amplitudes 1/f so every frequency carries the same rate), scaled so that the rate
// of r has the requested RMS norm; translation likewise with amplitudes 1/f^2 (the same acceleration per frequency),
// scaled to the requested RMS acceleration norm, its band [lo, 1] x bandwidth with lo = 0.1 raised as far as needed
// for every coordinate to stay within kHandReachM of the start (see HandTranslationInfo). e(t) is 0 at rest and 1 in
// motion, with 0.5 s quintic transitions, so a rest is still and the motion starts and ends there. `info`, if given,
// receives what the translation became (the same as handTranslationInfo, without designing it twice).
std::shared_ptr<const PoseSource> makeHandMotion(const HandMotionSpec& spec, HandTranslationInfo* info = nullptr);


}  // namespace imubench
