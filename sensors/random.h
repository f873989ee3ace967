// Random streams for one run: every random draw in sensors/ (and the hand motion's in app/config/) comes from a stream
// derived from the run's seed and the stream's name, so adding a stream never shifts another and the same seed gives
// the same bytes.
//
// The same bytes on any standard library, too: std::mt19937_64's output is fixed by the C++ standard (its 10000th value
// from the default seed is 9981545732273789042), but the algorithms of std::normal_distribution and
// std::uniform_real_distribution are each library's own. So the draws are made here from the engine's raw 64-bit words,
// as written below; another implementation (a port, another language) that follows these lines gets the same numbers,
// given IEEE-754 doubles and a correctly rounded log (glibc's; sqrt is exact by IEEE-754).
//   uniform: u = (w >> 11) * 2^-53, in [0, 1), from one word w (its top 53 bits).
//   normal:  Marsaglia's polar method (G. Marsaglia, T. A. Bray, "A convenient method for generating normal
//            variables", SIAM Review 6(3), 1964). Draw u1 then u2 (uniform above), v1 = 2 u1 - 1, v2 = 2 u2 - 1,
//            s = v1 * v1 + v2 * v2; while s >= 1 or s == 0 draw both again. With f = sqrt(-2 ln(s) / s), the first
//            call returns v1 * f and keeps v2 * f, which the next call returns without drawing; a uniform draw in
//            between does not discard it.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace imubench {

// A 64-bit seed for stream `name` of run seed `seed` (FNV-1a of the name mixed with the seed by SplitMix64).
uint64_t streamSeed(uint64_t seed, const std::string& name);

class RandomStream {
 public:
  RandomStream(uint64_t run_seed, const std::string& name) : rng_(streamSeed(run_seed, name)) {}
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {                                                             // N(0, 1)
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double v1, v2, s;
    do {
      v1 = 2 * uniform() - 1;
      v2 = 2 * uniform() - 1;
      s = v1 * v1 + v2 * v2;
    } while (s >= 1 || s == 0);
    const double f = std::sqrt(-2 * std::log(s) / s);
    spare_ = v2 * f;
    has_spare_ = true;
    return v1 * f;
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace imubench
