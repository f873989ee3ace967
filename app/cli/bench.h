// imubench bench: the performance figures. The `avr` section runs the firmware cycle bench under simavr (every
// estimator's cycles per update on a 16 MHz ATmega328p, the rate each allows, the Uno sketch's flash and RAM).
#pragma once

#include <string>

namespace imubench {

// Prints the tables and, when json_path is not empty, writes {"avr", "host", "pipeline", "end_to_end", "render", "pil"}
// there. long_s: the duration of the flat-memory run (peak RSS of a child `imubench run`), 0 to skip it. only:
// "end_to_end" runs that section alone (and writes {"end_to_end"}); empty: every section.
int runBench(const std::string& json_path, double long_s, const std::string& self_exe, const std::string& only = "");

}  // namespace imubench
