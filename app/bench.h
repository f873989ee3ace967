// imubench bench: the performance figures. The `avr` section runs the firmware cycle bench under simavr (every
// estimator's cycles per update on a 16 MHz ATmega328p, the rate each allows, the Uno sketch's flash and RAM).
#pragma once

#include <string>

namespace imubench {

// Prints the table and, when json_path is not empty, writes {"avr": {...}} there. Returns the exit code.
int runBench(const std::string& json_path);

}  // namespace imubench
