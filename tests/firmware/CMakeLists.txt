# Proof that estimators/ is firmware: cross-builds for the ATmega328p and a Cortex-M4F, the Arduino example sketch
# linked against Debian's Arduino AVR core, and the cycle bench run under simavr and cross-checked against the host.
find_program(AVR_GXX avr-g++)
find_program(AVR_GCC avr-gcc)
find_program(AVR_SIZE avr-size)
find_program(SIMAVR simavr)
find_program(ARM_GXX arm-none-eabi-g++)
set(ARDUINO_AVR_DIR /usr/share/arduino/hardware/arduino/avr CACHE PATH "Debian's arduino-core-avr")

file(GLOB FW_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/estimators/*.cpp)
file(GLOB FW_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/estimators/*.h)
set(FW_OUT ${CMAKE_BINARY_DIR}/firmware)
file(MAKE_DIRECTORY ${FW_OUT}/avr ${FW_OUT}/arm ${FW_OUT}/arduino)

# The host half of the cross-check.
add_executable(firmware_crosscheck crosscheck.cc)
target_link_libraries(firmware_crosscheck PRIVATE imubench_firmware)
target_include_directories(firmware_crosscheck PRIVATE ${PROJECT_SOURCE_DIR})

if(NOT AVR_GXX OR NOT AVR_SIZE OR NOT SIMAVR OR NOT ARM_GXX OR NOT EXISTS ${ARDUINO_AVR_DIR}/cores/arduino/Arduino.h)
  # Never skip silently: the launcher installs these; a build without them fails this test.
  add_test(NAME firmware_toolchains COMMAND ${CMAKE_COMMAND} -E echo
           "missing: avr-g++/avr-size/simavr/arm-none-eabi-g++/arduino-core-avr (./imubench installs them)")
  set_tests_properties(firmware_toolchains PROPERTIES WILL_FAIL TRUE)
  return()
endif()

set(AVR_FLAGS -mmcu=atmega328p -DF_CPU=16000000UL -Os -std=c++14 -fno-exceptions -fno-rtti -fno-threadsafe-statics
    -ffunction-sections -fdata-sections -Wall -Wextra -Wdouble-promotion -Werror)
set(ARM_FLAGS -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2 -fno-math-errno -std=c++14 -fno-exceptions
    -fno-rtti -ffunction-sections -fdata-sections -Wall -Wextra -Wdouble-promotion -Werror)

set(AVR_OBJECTS)
set(ARM_OBJECTS)
foreach(src ${FW_SOURCES})
  get_filename_component(stem ${src} NAME_WE)
  add_custom_command(OUTPUT ${FW_OUT}/avr/${stem}.o
    COMMAND ${AVR_GXX} ${AVR_FLAGS} -I${PROJECT_SOURCE_DIR} -c ${src} -o ${FW_OUT}/avr/${stem}.o
    DEPENDS ${src} ${FW_HEADERS} COMMENT "avr-g++ ${stem}.cpp (ATmega328p)" VERBATIM)
  add_custom_command(OUTPUT ${FW_OUT}/arm/${stem}.o
    COMMAND ${ARM_GXX} ${ARM_FLAGS} -I${PROJECT_SOURCE_DIR} -c ${src} -o ${FW_OUT}/arm/${stem}.o
    DEPENDS ${src} ${FW_HEADERS} COMMENT "arm-none-eabi-g++ ${stem}.cpp (Cortex-M4F)" VERBATIM)
  list(APPEND AVR_OBJECTS ${FW_OUT}/avr/${stem}.o)
  list(APPEND ARM_OBJECTS ${FW_OUT}/arm/${stem}.o)
endforeach()

# Cycle bench: every estimator timed with Timer1, results on the UART; two images (BENCH_GROUP in bench_entries.h),
# since one would not fit the 32 KB of flash.
add_custom_command(OUTPUT ${FW_OUT}/avr/cycle_bench.elf
  COMMAND ${AVR_GXX} ${AVR_FLAGS} -DBENCH_GROUP=1 -I${PROJECT_SOURCE_DIR} -c ${CMAKE_CURRENT_SOURCE_DIR}/cycle_bench.cpp
          -o ${FW_OUT}/avr/cycle_bench_main.o
  COMMAND ${AVR_GXX} -mmcu=atmega328p -Os -Wl,--gc-sections ${FW_OUT}/avr/cycle_bench_main.o ${AVR_OBJECTS}
          -o ${FW_OUT}/avr/cycle_bench.elf -lm
  DEPENDS ${AVR_OBJECTS} cycle_bench.cpp bench_entries.h bench_inputs.h
  COMMENT "linking the AVR cycle bench" VERBATIM)
add_custom_command(OUTPUT ${FW_OUT}/avr/cycle_bench_2.elf
  COMMAND ${AVR_GXX} ${AVR_FLAGS} -DBENCH_GROUP=2 -I${PROJECT_SOURCE_DIR} -c ${CMAKE_CURRENT_SOURCE_DIR}/cycle_bench.cpp
          -o ${FW_OUT}/avr/cycle_bench_2_main.o
  COMMAND ${AVR_GXX} -mmcu=atmega328p -Os -Wl,--gc-sections ${FW_OUT}/avr/cycle_bench_2_main.o ${AVR_OBJECTS}
          -o ${FW_OUT}/avr/cycle_bench_2.elf -lm
  DEPENDS ${AVR_OBJECTS} cycle_bench.cpp bench_entries.h bench_inputs.h
  COMMENT "linking the AVR cycle bench (second image)" VERBATIM)

# The ARM build: the library as a static archive (compiled warning-free with hard float).
add_custom_command(OUTPUT ${FW_OUT}/arm/libimubench.a
  COMMAND arm-none-eabi-ar rcs ${FW_OUT}/arm/libimubench.a ${ARM_OBJECTS}
  DEPENDS ${ARM_OBJECTS} COMMENT "arm-none-eabi-ar libimubench.a" VERBATIM)

# The Arduino example sketch for the Uno, against Debian's Arduino AVR core and its Wire library (no IDE).
set(CORE ${ARDUINO_AVR_DIR}/cores/arduino)
set(WIRE ${ARDUINO_AVR_DIR}/libraries/Wire/src)
file(GLOB CORE_C ${CORE}/*.c)
file(GLOB CORE_CPP ${CORE}/*.cpp)
set(CORE_S ${CORE}/wiring_pulse.S)
set(ARDUINO_DEFS -DARDUINO=10807 -DARDUINO_AVR_UNO -DARDUINO_ARCH_AVR -mmcu=atmega328p -DF_CPU=16000000L -Os
    -ffunction-sections -fdata-sections)
set(ARDUINO_INC -I${CORE} -I${ARDUINO_AVR_DIR}/variants/standard -I${WIRE} -I${WIRE}/utility -I${PROJECT_SOURCE_DIR}/estimators)
set(SKETCH ${PROJECT_SOURCE_DIR}/estimators/arduino/examples/ImubenchRig/ImubenchRig.ino)
set(ARDUINO_OBJECTS)
set(CORE_OBJECTS)  # the core alone (without Wire), for students' sketches
foreach(src ${CORE_C} ${WIRE}/utility/twi.c)
  get_filename_component(stem ${src} NAME)
  if(NOT stem STREQUAL "twi.c")
    list(APPEND CORE_OBJECTS ${FW_OUT}/arduino/${stem}.o)
  endif()
  add_custom_command(OUTPUT ${FW_OUT}/arduino/${stem}.o
    COMMAND ${AVR_GCC} ${ARDUINO_DEFS} -std=gnu11 -w ${ARDUINO_INC} -c ${src} -o ${FW_OUT}/arduino/${stem}.o
    DEPENDS ${src} VERBATIM)
  list(APPEND ARDUINO_OBJECTS ${FW_OUT}/arduino/${stem}.o)
endforeach()
# Debian's core 1.8.7 expects a newer avr-gcc whose <float.h> has DECIMAL_DIG in C++11; gcc-avr 5.4's has not. On AVR
# double is the 32-bit float, whose DECIMAL_DIG is 9.
foreach(src ${CORE_CPP} ${WIRE}/Wire.cpp)
  get_filename_component(stem ${src} NAME)
  if(NOT stem STREQUAL "Wire.cpp")
    list(APPEND CORE_OBJECTS ${FW_OUT}/arduino/${stem}.o)
  endif()
  add_custom_command(OUTPUT ${FW_OUT}/arduino/${stem}.o
    COMMAND ${AVR_GXX} ${ARDUINO_DEFS} -std=gnu++11 -fno-exceptions -fno-threadsafe-statics -DDECIMAL_DIG=9 ${ARDUINO_INC}
            -c ${src} -o ${FW_OUT}/arduino/${stem}.o
    DEPENDS ${src} VERBATIM)
  list(APPEND ARDUINO_OBJECTS ${FW_OUT}/arduino/${stem}.o)
endforeach()
add_custom_command(OUTPUT ${FW_OUT}/arduino/wiring_pulse.S.o
  COMMAND ${AVR_GCC} ${ARDUINO_DEFS} -x assembler-with-cpp ${ARDUINO_INC} -c ${CORE_S} -o ${FW_OUT}/arduino/wiring_pulse.S.o
  DEPENDS ${CORE_S} VERBATIM)
list(APPEND ARDUINO_OBJECTS ${FW_OUT}/arduino/wiring_pulse.S.o)
list(APPEND CORE_OBJECTS ${FW_OUT}/arduino/wiring_pulse.S.o)
add_custom_command(OUTPUT ${FW_OUT}/arduino/ImubenchRig.elf
  COMMAND ${AVR_GXX} ${ARDUINO_DEFS} -std=c++14 -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wall -Wextra
          -Wdouble-promotion -Werror ${ARDUINO_INC} -x c++ -include Arduino.h -c ${SKETCH} -o ${FW_OUT}/arduino/sketch.o
  COMMAND ${AVR_GXX} -mmcu=atmega328p -Os -Wl,--gc-sections ${FW_OUT}/arduino/sketch.o ${AVR_OBJECTS} ${ARDUINO_OBJECTS}
          -o ${FW_OUT}/arduino/ImubenchRig.elf -lm
  DEPENDS ${SKETCH} ${AVR_OBJECTS} ${ARDUINO_OBJECTS} COMMENT "linking the Arduino Uno sketch ImubenchRig" VERBATIM)

# Test sketches for the emulated Uno (avr/, tests/test_pil.cc), built like the example.
set(PIL_PROBE ${CMAKE_CURRENT_SOURCE_DIR}/pil_probe.ino)
add_custom_command(OUTPUT ${FW_OUT}/arduino/pil_probe.elf
  COMMAND ${AVR_GXX} ${ARDUINO_DEFS} -std=c++14 -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wall -Wextra
          -Werror ${ARDUINO_INC} -x c++ -include Arduino.h -c ${PIL_PROBE} -o ${FW_OUT}/arduino/pil_probe.o
  COMMAND ${AVR_GXX} -mmcu=atmega328p -Os -Wl,--gc-sections ${FW_OUT}/arduino/pil_probe.o ${ARDUINO_OBJECTS}
          -o ${FW_OUT}/arduino/pil_probe.elf -lm
  DEPENDS ${PIL_PROBE} ${ARDUINO_OBJECTS} COMMENT "linking the PIL probe sketch" VERBATIM)

# The same sketch printing on every pass (the Serial-print slowdown in PIL: scenarios/pil_serial_slowdown.yaml).
add_custom_command(OUTPUT ${FW_OUT}/arduino/ImubenchRig_every1.elf
  COMMAND ${AVR_GXX} ${ARDUINO_DEFS} -std=c++14 -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wall -Wextra
          -Wdouble-promotion -Werror -DPRINT_EVERY=1 ${ARDUINO_INC} -x c++ -include Arduino.h -c ${SKETCH}
          -o ${FW_OUT}/arduino/sketch_every1.o
  COMMAND ${AVR_GXX} -mmcu=atmega328p -Os -Wl,--gc-sections ${FW_OUT}/arduino/sketch_every1.o ${AVR_OBJECTS}
          ${ARDUINO_OBJECTS} -o ${FW_OUT}/arduino/ImubenchRig_every1.elf -lm
  DEPENDS ${SKETCH} ${AVR_OBJECTS} ${ARDUINO_OBJECTS} COMMENT "linking ImubenchRig printing every pass" VERBATIM)

# How a PIL run builds the sketch with the scenario's settings (app/pipeline/pil_run.cc): the compiler, its arguments, the objects.
set(PIL_RECIPE "${AVR_GXX}")
foreach(a ${ARDUINO_DEFS} -std=c++14 -fno-exceptions -fno-rtti -fno-threadsafe-statics ${ARDUINO_INC})
  string(APPEND PIL_RECIPE "\nC ${a}")
endforeach()
foreach(a ${AVR_OBJECTS} ${ARDUINO_OBJECTS})
  string(APPEND PIL_RECIPE "\nL ${a}")
endforeach()
string(APPEND PIL_RECIPE "\nS ${SKETCH}\n")
file(GENERATE OUTPUT ${FW_OUT}/arduino/pil_recipe.txt CONTENT "${PIL_RECIPE}")

# How `--sketch` builds a student's sketch (app/pipeline/sketch_build.cc): the tools, the Uno's flags, the core's include
# folders and objects (Wire and the other core libraries are found and compiled from LIBS, as the IDE does).
set(SKETCH_RECIPE "CC ${AVR_GCC}\nCXX ${AVR_GXX}\nSIZE ${AVR_SIZE}")
foreach(a -mmcu=atmega328p -DF_CPU=16000000L -DARDUINO=10807 -DARDUINO_AVR_UNO -DARDUINO_ARCH_AVR -DDECIMAL_DIG=9)
  string(APPEND SKETCH_RECIPE "\nFLAG ${a}")
endforeach()
foreach(d ${CORE} ${ARDUINO_AVR_DIR}/variants/standard)
  string(APPEND SKETCH_RECIPE "\nINC ${d}")
endforeach()
foreach(o ${CORE_OBJECTS})
  string(APPEND SKETCH_RECIPE "\nCORE ${o}")
endforeach()
string(APPEND SKETCH_RECIPE "\nLIBS ${ARDUINO_AVR_DIR}/libraries\n")
file(GENERATE OUTPUT ${FW_OUT}/arduino/sketch_recipe.txt CONTENT "${SKETCH_RECIPE}")

add_custom_target(firmware ALL DEPENDS ${FW_OUT}/arduino/ImubenchRig_every1.elf ${FW_OUT}/avr/cycle_bench.elf ${FW_OUT}/avr/cycle_bench_2.elf ${FW_OUT}/arm/libimubench.a
                  ${FW_OUT}/arduino/ImubenchRig.elf ${FW_OUT}/arduino/pil_probe.elf)

# The Arduino library as the IDE takes it: build/arduino/imubench/{library.properties, src/, examples/}.
set(ARDLIB ${CMAKE_BINARY_DIR}/arduino/imubench)
add_custom_command(OUTPUT ${ARDLIB}/library.properties
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ARDLIB}/src
  COMMAND ${CMAKE_COMMAND} -E copy ${FW_SOURCES} ${FW_HEADERS} ${ARDLIB}/src
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/estimators/arduino/examples ${ARDLIB}/examples
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/estimators/arduino/library.properties ${ARDLIB}
  DEPENDS ${FW_SOURCES} ${FW_HEADERS} ${SKETCH} ${PROJECT_SOURCE_DIR}/estimators/arduino/library.properties VERBATIM)
add_custom_target(arduino_library ALL DEPENDS ${ARDLIB}/library.properties)

add_test(NAME firmware_avr_cycle_bench
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.sh ${SIMAVR} $<TARGET_FILE:firmware_crosscheck>
          ${FW_OUT}/avr/cycle_bench.elf ${FW_OUT}/avr/cycle_bench_2.elf)
add_test(NAME firmware_uno_sketch_fits
  COMMAND bash -c "set -e; read -r text data bss rest < <(${AVR_SIZE} ${FW_OUT}/arduino/ImubenchRig.elf | tail -1); \
echo \"ImubenchRig: flash $((text + data)) of 32256 bytes, RAM $((data + bss)) of 2048\"; \
test $((text + data)) -le 32256 && test $((data + bss)) -le 1536")
add_test(NAME firmware_arm_library
  COMMAND bash -c "arm-none-eabi-nm -C ${FW_OUT}/arm/libimubench.a | grep -q ' T madgwickUpdateImuDt' && \
! arm-none-eabi-nm ${FW_OUT}/arm/libimubench.a | grep -E ' U (__aeabi_d|__adddf3|__muldf3)'")
