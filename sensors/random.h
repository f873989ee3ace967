// Random streams for one run: every random draw in sensors/ comes from a stream derived from the run's seed and the
// stream's name, so adding a stream never shifts another and the same seed gives the same bytes.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace imubench {

// A 64-bit seed for stream `name` of run seed `seed` (FNV-1a of the name mixed with the seed by SplitMix64).
uint64_t streamSeed(uint64_t seed, const std::string& name);

class RandomStream {
 public:
  RandomStream(uint64_t run_seed, const std::string& name) : rng_(streamSeed(run_seed, name)) {}
  double normal() { return normal_(rng_); }  // N(0, 1)
  double uniform() { return uniform_(rng_); }  // [0, 1)

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace imubench
