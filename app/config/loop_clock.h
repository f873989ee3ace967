// firmware.clock: how the sketch's loop() measures its period (course §9.4.1, §10.3), as app/pipeline/firmware_loop.h
// runs it. millis: `millis() - t0 >= 1000 / f_ech` (1 ms steps); micros: micros() on a 16 MHz Uno (4 us steps); exact:
// the simulated time itself (no quantisation).
#pragma once

#include <string>

namespace imubench {

enum class LoopClock { millis, micros, exact };

inline const char* loopClockName(LoopClock c) {
  return c == LoopClock::millis ? "millis" : c == LoopClock::micros ? "micros" : "exact";
}

// The clock named `name` (millis, micros or exact) into *out; false (and *out unchanged) for any other name.
inline bool parseLoopClock(const std::string& name, LoopClock* out) {
  for (LoopClock c : {LoopClock::millis, LoopClock::micros, LoopClock::exact})
    if (name == loopClockName(c)) return *out = c, true;
  return false;
}

}  // namespace imubench
