// A student's Arduino sketch built for the Uno as the Arduino IDE builds it (docs/your-sketch.en.md):
//   - the sketch: an .ino file, or a sketch folder (NAME/NAME.ino, its other .ino tabs in name order, and its .h, .cpp,
//     .c and .S files, src/ included, as the IDE keeps them);
//   - the .ino files concatenated behind `#include <Arduino.h>`, with a prototype generated (by universal-ctags, as
//     arduino-builder does) for every function defined in them that has none, inserted before the first function
//     definition; `#line` directives so that every compiler message names the student's own file and line;
//   - the libraries its #includes name, found as the IDE finds them: firmware.libraries first (a library folder, or a
//     folder of them like ~/Arduino/libraries), then the bench's clean-room libraries (libraries/: LSM6DS3.h,
//     MadgwickAHRS.h, rgb_lcd.h, Kalman.h) and the firmware library (estimators/ as "imubench"), then the Arduino
//     core's own (Wire, SPI, EEPROM, SoftwareSerial); a library's sources are its src/ tree (1.5 layout) or its root and
//     utility/ (flat layout);
//   - compiled with Debian's avr-g++ against arduino-core-avr (the recipe tests/firmware writes into the build), linked,
//     and checked against the Uno's 32,256 bytes of flash and 2,048 of RAM.
// Everything is cached by content: the ELF under the hash of every source, library file and the recipe, each library's
// objects under their own, so a sweep or a class compiles each sketch once and each library once.
#pragma once

#include <string>
#include <vector>

namespace imubench {

// The build folder the firmware target filled (build/): $IMUBENCH_BUILD_DIR, else the one this binary was built in.
std::string firmwareBuildDir();

// Where built sketches and libraries are kept: $IMUBENCH_SKETCH_CACHE, else build/firmware/sketches.
std::string sketchCacheDir();

struct SketchBuild {
  std::string elf;                // the ELF to load
  std::string name;               // the sketch's name (its main .ino without the extension)
  std::string main_ino;           // the main .ino as it was given (compiler messages use these paths)
  std::vector<std::string> libraries;  // the libraries it was linked with, by name
  long long flash_bytes = 0, ram_bytes = 0;  // .text + .data, .data + .bss
  bool cached = false;            // the ELF was already built from these same bytes
  double seconds = 0;             // wall time of this call
};

// Builds (or finds in the cache) the sketch at `path` (an .ino or a sketch folder) with the extra library folders
// `libraries`. Throws ScenarioError: the path is not a sketch (naming it), or the build failed — then the message is
// the compiler's or linker's own lines (FILE.ino:LINE:COL: ...), or the memory that does not fit.
SketchBuild buildSketch(const std::string& path, const std::vector<std::string>& libraries);

// The files that make up the sketch at `path`, main .ino first (for the cache and for grade's listing). Throws
// ScenarioError if `path` is not a sketch.
std::vector<std::string> sketchFiles(const std::string& path);

}  // namespace imubench
