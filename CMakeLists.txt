cmake_minimum_required(VERSION 3.25)
project(imubench VERSION 0.1.0 LANGUAGES C CXX)

# Host code is C++17; the firmware library (estimators/) stays C++14 so that avr-g++ 5.4 builds it unchanged.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# --- dependencies: Debian packages only -------------------------------------------------------------------------------
# MuJoCo 2.2.2 (libmujoco-dev). Its CMake config names qhull's include dir, which exists only with libqhull-dev installed,
# so find the header and library directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
add_library(mujoco_imported INTERFACE)
target_include_directories(mujoco_imported SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mujoco_imported INTERFACE ${MUJOCO_LIBRARY})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
# OSMesa: the headless GL context for the renderer (found now so that a missing package fails at configure time).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(XLSXWRITER REQUIRED IMPORTED_TARGET xlsxwriter)  # tables.xlsx (libxlsxwriter-dev)
# The pages' Markdown -> HTML (libcmark-gfm-dev, libcmark-gfm-extensions-dev: the table extension; the .pc links both).
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)     # the video panel's text (libfreetype-dev)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)    # imubench live's web server (libcpp-httplib-dev)
find_package(JPEG REQUIRED)                                        # imubench live's frames (libjpeg-dev: libjpeg-turbo)

# Where the launcher's CLI finds models/ and scenarios/ by default (overridable with IMUBENCH_HOME at run time).
set(IMUBENCH_HOME "${CMAKE_CURRENT_SOURCE_DIR}")

# --- sim/: MuJoCo world, motion driver, truth ----------------------------------------------------------------------------
add_library(imubench_sim STATIC
  sim/attitude.cc
  sim/world.cc
  sim/motion.cc
  sim/pose.cc
  sim/sine.cc
  sim/truth.cc)
target_include_directories(imubench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imubench_sim PUBLIC mujoco_imported Eigen3::Eigen imubench_os)  # app/util/lang.h: messages

# --- app/util: child programs without a shell, run directories, stop signals (sim/render and the app use them) -----------
add_library(imubench_os STATIC app/util/process.cc app/util/run_dir.cc app/util/text.cc app/util/lang.cc
  app/util/progress.cc)
target_include_directories(imubench_os PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imubench_os PUBLIC ZLIB::ZLIB)

# --- sim/render: offscreen rendering (OSMesa), the panel's text (FreeType) and the video pipe; only this library links GL -
add_library(imubench_render STATIC sim/render.cc sim/panel_text.cc)
target_include_directories(imubench_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imubench_render PUBLIC mujoco_imported PkgConfig::OSMESA PkgConfig::FREETYPE imubench_os)

# --- estimators/: the firmware library (C++14, float only, no dependency on the rest of the repo) -----------------------
add_library(imubench_firmware STATIC
  estimators/imu_math.cpp
  estimators/own_angles.cpp
  estimators/lsm6ds3_driver.cpp
  estimators/calibration.cpp
  estimators/accel_tilt.cpp
  estimators/gyro_integration.cpp
  estimators/complementary.cpp
  estimators/madgwick.cpp
  estimators/mahony.cpp
  estimators/kalman.cpp
  estimators/quaternion_filters.cpp
  estimators/vqf.cpp)
target_include_directories(imubench_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(imubench_firmware PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(imubench_firmware PRIVATE -Wdouble-promotion -Wconversion -Werror -fno-exceptions -fno-rtti)

# --- sensors/: the virtual LSM6DS3 ---------------------------------------------------------------------------------------
add_library(imubench_sensors STATIC
  sensors/random.cc
  sensors/filters.cc
  sensors/error_model.cc
  sensors/registers.cc
  sensors/config.cc
  sensors/lsm6ds3.cc
  sensors/chip_errors.cc
  sensors/potentiometer.cc
  sensors/allan.cc)
target_include_directories(imubench_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imubench_sensors PUBLIC Eigen3::Eigen)

# --- avr/: an emulated Arduino Uno (simavr's ATmega328p) wired to the virtual chip, the pots, the LCD and the buttons --
find_path(SIMAVR_INCLUDE_DIR simavr/sim_avr.h REQUIRED)
find_library(SIMAVR_LIBRARY NAMES simavr REQUIRED)
add_library(imubench_avr STATIC
  avr/uno.cc
  avr/devices.cc)
target_include_directories(imubench_avr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(imubench_avr SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR} ${SIMAVR_INCLUDE_DIR}/simavr)
target_link_libraries(imubench_avr PUBLIC imubench_sensors ${SIMAVR_LIBRARY})
# avr/uno.cc replaces libsimavr's avr_cycle_timer_register_usec (the TWI's bus timing): the executable exports it.
target_link_options(imubench_avr INTERFACE -Wl,--export-dynamic-symbol=avr_cycle_timer_register_usec)

# --- app/: config (scenario, estimators) <- pipeline (simulate, firmware loop, bank) <- outputs (run directory, sinks) ----
add_library(imubench_app STATIC
  app/config/yaml_check.cc
  app/config/scenario.cc
  app/config/scenario_tables.cc
  app/config/scenario_tables_firmware.cc
  app/config/scenario_tables_outputs.cc
  app/config/motion_parse.cc
  app/config/overrides.cc
  app/config/estimators.cc
  app/config/trajectory.cc
  app/config/hand_motion.cc
  app/pipeline/estimator_bank.cc
  app/pipeline/pil_run.cc
  app/pipeline/sketch_build.cc
  app/pipeline/serial_table.cc
  app/pipeline/chip_reader.cc
  app/pipeline/firmware_loop.cc
  app/pipeline/simulate.cc
  app/outputs/csv.cc
  app/verbs/replay.cc
  app/outputs/replay_csv.cc
  app/outputs/replay_truth.cc
  app/verbs/score.cc
  app/outputs/metrics.cc
  app/outputs/decimate.cc
  app/outputs/plots.cc
  app/outputs/gnuplot.cc
  app/outputs/report.cc
  app/outputs/course_tables.cc
  app/outputs/course_tables_motion.cc
  app/outputs/course_tables_firmware.cc
  app/outputs/course_tables_render.cc
  app/outputs/report_html.cc
  app/outputs/markdown_html.cc
  app/verbs/batch.cc
  app/verbs/grade.cc
  app/verbs/worksheet.cc
  app/verbs/worksheet_files.cc
  app/verbs/worksheet_grade.cc
  app/verbs/simreal.cc
  app/verbs/simreal_scoring.cc
  app/verbs/campaign.cc
  app/verbs/live.cc
  app/verbs/live_server.cc
  app/outputs/sinks.cc
  app/outputs/video.cc
  app/outputs/sketch_score.cc
  app/verbs/run.cc)
find_package(Threads REQUIRED)
target_link_libraries(imubench_app PUBLIC PkgConfig::XLSXWRITER PkgConfig::CMARK_GFM PkgConfig::HTTPLIB JPEG::JPEG Threads::Threads imubench_avr imubench_sim imubench_render imubench_sensors imubench_firmware yaml-cpp
                      nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(imubench_app PUBLIC IMUBENCH_HOME="${IMUBENCH_HOME}")
# Where a PIL run finds the sketch's ELF (tests/firmware builds it); IMUBENCH_BUILD_DIR overrides it at run time.
set_source_files_properties(app/pipeline/pil_run.cc app/pipeline/sketch_build.cc PROPERTIES COMPILE_DEFINITIONS IMUBENCH_PIL_BUILD_DIR="${CMAKE_BINARY_DIR}")

add_executable(imubench app/cli/main.cc
  app/cli/verb_run.cc app/cli/verb_replay.cc app/cli/verb_score.cc app/cli/verb_simreal.cc app/cli/verb_bench.cc
  app/cli/verb_sweep.cc app/cli/verb_report_all.cc app/cli/verb_grade.cc app/cli/verb_worksheet.cc app/cli/verb_resolve.cc
  app/cli/verb_schema.cc app/cli/verb_list.cc app/cli/verb_campaign.cc app/cli/verb_live.cc
  app/cli/bench.cc app/cli/pil_bench.cc app/cli/cli_lang.cc)
find_package(benchmark REQUIRED)
target_link_libraries(imubench PRIVATE imubench_app CLI11::CLI11 nlohmann_json::nlohmann_json benchmark::benchmark)
# Where `imubench bench` finds the firmware the build made (tests/firmware).
target_compile_definitions(imubench PRIVATE IMUBENCH_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(imubench firmware)  # firmware.mode: pil loads the sketch's ELF
# The build tree holds build/imubench next to the launcher's ./imubench; keep the binary's name.
set_target_properties(imubench PROPERTIES OUTPUT_NAME imubench RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
add_subdirectory(tests)
add_subdirectory(libraries/tests)  # the clean-room Arduino libraries a student's sketch includes (libraries/)
