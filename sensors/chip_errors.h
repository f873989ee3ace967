// The error model's terms as the scenario's chip.errors keys name them: one row per term, with its unit in its name, the
// member of ChipParams it sets, the factor to SI, its datasheet value (DocID026899 table 3, typ., read as 1 sigma of
// the per-device draw; docs/chip-model.md's assumptions where the datasheet is silent) and its accepted range. The datasheet's
// ChipParams and a scenario's are both made from these rows, so the two cannot disagree.
#pragma once

#include <vector>

#include "sensors/lsm6ds3.h"

namespace imubench {

struct ChipErrorKey {
  const char* key;                // e.g. gyro_noise_dps_rthz
  TriadParams ChipParams::*triad;  // &ChipParams::gyro / accel, or nullptr for a term of the chip itself
  double TriadParams::*term;       // the triad's term (triad != nullptr)
  double ChipParams::*own;         // the chip's term (triad == nullptr)
  double to_si;                    // key unit -> SI
  double datasheet;                // default, in the key's unit
  double max;                      // accepted 0..max (a correlation time: > 0)
};
const std::vector<ChipErrorKey>& chipErrorKeys();

// Sets the key's term of `p` to `value` given in the key's unit.
void setChipError(ChipParams& p, const ChipErrorKey& k, double value);

}  // namespace imubench
