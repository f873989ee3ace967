#!/bin/sh
# build_sketches.sh - compiles every library under libraries/ and links each test sketch in libraries/tests/sketches/
# for the Arduino Uno with avr-g++ against Debian's arduino-core-avr, as the Arduino IDE would (the .ino gets
# `#include <Arduino.h>` on top). Any compiler warning fails the build. Prints each sketch's flash and RAM use.
#
#   libraries/tests/build_sketches.sh [output-dir]      (default: a fresh directory under /tmp)
# Exit status 77 (skipped) when avr-g++ or arduino-core-avr is not installed.
set -eu

HERE=$(cd "$(dirname "$0")" && pwd)
LIBS=$(cd "$HERE/.." && pwd)
OUT=${1:-$(mktemp -d /tmp/imubench-sketches.XXXXXX)}
mkdir -p "$OUT/core" "$OUT/lib"

AVR=/usr/share/arduino/hardware/arduino/avr
CORE=$AVR/cores/arduino
if ! command -v avr-g++ >/dev/null 2>&1 || [ ! -f "$CORE/Arduino.h" ]; then
  echo "skipped: avr-g++ or arduino-core-avr ($CORE) missing (apt-get install gcc-avr avr-libc arduino-core-avr)"
  exit 77
fi
MCU="-mmcu=atmega328p -DF_CPU=16000000L -DARDUINO=10807 -DARDUINO_AVR_UNO -DARDUINO_ARCH_AVR"
INC="-I$CORE -I$AVR/variants/standard -I$AVR/libraries/Wire/src"
for lib in "$LIBS"/*/src; do INC="$INC -I$lib"; done
CXXFLAGS="$MCU -Os -std=gnu++11 -fno-exceptions -fno-threadsafe-statics -DDECIMAL_DIG=9 -ffunction-sections -fdata-sections -Wall -Wextra"
CFLAGS="$MCU -Os -std=gnu11 -ffunction-sections -fdata-sections"

# The Arduino core and Wire (not ours: compiled without -Werror).
for f in "$CORE"/*.c "$AVR"/libraries/Wire/src/utility/twi.c; do
  avr-gcc $CFLAGS -w $INC -c "$f" -o "$OUT/core/$(basename "$f").o"
done
for f in "$CORE"/*.cpp "$AVR"/libraries/Wire/src/Wire.cpp; do
  avr-g++ $CXXFLAGS -w $INC -c "$f" -o "$OUT/core/$(basename "$f").o"
done
avr-gcc $MCU -x assembler-with-cpp $INC -c "$CORE/wiring_pulse.S" -o "$OUT/core/wiring_pulse.S.o"
rm -f "$OUT/core.a"
avr-ar rcs "$OUT/core.a" "$OUT"/core/*.o

# Our libraries: zero warnings.
for src in "$LIBS"/*/src/*.cpp; do
  avr-g++ $CXXFLAGS -Werror $INC -c "$src" -o "$OUT/lib/$(basename "$src").o"
done

# The sketches.
for dir in "$HERE"/sketches/*/; do
  name=$(basename "$dir")
  { echo '#include <Arduino.h>'; echo "#line 1 \"$name.ino\""; cat "$dir/$name.ino"; } > "$OUT/$name.cpp"
  avr-g++ $CXXFLAGS -Werror $INC -c "$OUT/$name.cpp" -o "$OUT/$name.o"
  avr-gcc $MCU -Os -Wl,--gc-sections -o "$OUT/$name.elf" "$OUT/$name.o" "$OUT"/lib/*.o "$OUT/core.a" -lm
  echo "$name: $(avr-size -C --mcu=atmega328p "$OUT/$name.elf" | grep -E 'Program|Data' | tr -s ' ' | tr '\n' ' ')"
done
echo "output in $OUT"
