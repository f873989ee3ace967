# Fuzz targets (clang libFuzzer, ASan + UBSan), built with clang++ directly because the rest of the build uses g++.
# `./imubench test` runs each for FUZZ_SECONDS on its seed corpus (tests/fuzz/corpus_*) with a fixed -seed, so CI is
# reproducible; a long run (random seeds):
#   build/fuzz/fuzz_scenario -max_total_time=3600 -jobs=2 build/fuzz/corpus_scenario tests/fuzz/corpus_scenario
find_program(CLANGXX clang++)
set(FUZZ_SECONDS 45 CACHE STRING "seconds each fuzz target runs in the test suite")
if(NOT CLANGXX)
  add_test(NAME fuzz_toolchain COMMAND ${CMAKE_COMMAND} -E echo "clang++ not found (./imubench installs clang)")
  set_tests_properties(fuzz_toolchain PROPERTIES WILL_FAIL TRUE)
  return()
endif()
set(FUZZ_OUT ${CMAKE_BINARY_DIR}/fuzz)
file(MAKE_DIRECTORY ${FUZZ_OUT})
get_target_property(EIGEN_INC Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(FUZZ_FLAGS -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -I${PROJECT_SOURCE_DIR} -isystem ${EIGEN_INC} -DIMUBENCH_HOME="${PROJECT_SOURCE_DIR}")
file(GLOB FW_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/estimators/*.cpp)
set(SENSOR_SOURCES sensors/random.cc sensors/filters.cc sensors/error_model.cc sensors/registers.cc sensors/config.cc
    sensors/lsm6ds3.cc sensors/chip_errors.cc)
list(TRANSFORM SENSOR_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)

function(fuzz_target name)
  set(srcs ${ARGN})
  string(REPLACE "fuzz_" "" short ${name})
  add_custom_command(OUTPUT ${FUZZ_OUT}/${name}
    COMMAND ${CLANGXX} ${FUZZ_FLAGS} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc ${srcs} -o ${FUZZ_OUT}/${name} -lyaml-cpp -lz ${MUJOCO_LIBRARY}
    DEPENDS ${name}.cc ${srcs} COMMENT "clang++ -fsanitize=fuzzer,address,undefined ${name}" VERBATIM)
  add_custom_target(${name}_build ALL DEPENDS ${FUZZ_OUT}/${name})
  add_test(NAME ${name}
    COMMAND bash -c "set -o pipefail; mkdir -p '${FUZZ_OUT}/corpus_${short}' && '${FUZZ_OUT}/${name}' \
-max_total_time=${FUZZ_SECONDS} -seed=1 -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 '${FUZZ_OUT}/corpus_${short}' \
'${CMAKE_CURRENT_SOURCE_DIR}/corpus_${short}' 2>&1 | tail -n 30"
    WORKING_DIRECTORY ${FUZZ_OUT})
  set_tests_properties(${name} PROPERTIES COST 1000)  # the longest tests: start them first
endfunction()

# The scenario loader: every file of app/config/ (so a new one cannot be forgotten) and what it calls.
file(GLOB CONFIG_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/config/*.cc)
fuzz_target(fuzz_scenario ${CONFIG_SOURCES} ${PROJECT_SOURCE_DIR}/app/util/lang.cc ${PROJECT_SOURCE_DIR}/app/util/run_dir.cc
            ${PROJECT_SOURCE_DIR}/app/util/text.cc ${PROJECT_SOURCE_DIR}/sim/pose.cc ${PROJECT_SOURCE_DIR}/sim/sine.cc
            ${PROJECT_SOURCE_DIR}/sensors/random.cc ${PROJECT_SOURCE_DIR}/sensors/filters.cc
            ${PROJECT_SOURCE_DIR}/sensors/registers.cc ${PROJECT_SOURCE_DIR}/sensors/chip_errors.cc ${FW_SOURCES})
fuzz_target(fuzz_registers ${SENSOR_SOURCES})
fuzz_target(fuzz_replay ${PROJECT_SOURCE_DIR}/app/outputs/replay_csv.cc ${PROJECT_SOURCE_DIR}/app/util/text.cc
            ${PROJECT_SOURCE_DIR}/app/util/run_dir.cc ${PROJECT_SOURCE_DIR}/app/util/lang.cc)
