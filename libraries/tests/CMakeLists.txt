# libraries/: clean-room, API-compatible Arduino libraries that the course's sketches include (LSM6DS3, MadgwickAHRS,
# Kalman, Grove_LCD_RGB_Backlight; see libraries/README.md). Added from the top-level CMakeLists.txt with
#     add_subdirectory(libraries/tests)
# (after imubench_firmware is defined and GTest is found). It builds:
#   - madgwick_compat_test: MadgwickAHRS against estimators/madgwick (same floats), the ZYX getters, the 9-axis update;
#   - kalman_compat_test: the Kalman library against the matrix form of its model, bias and angle convergence;
#   - arduino_libraries_avr: every library and the test sketches in sketches/ compiled and linked for the Uno with
#     avr-g++ and Debian's arduino-core-avr, warnings as errors (skipped, code 77, when either is missing).
include(GoogleTest)
set(IMUBENCH_ARDUINO_LIBRARIES ${PROJECT_SOURCE_DIR}/libraries)

add_executable(madgwick_compat_test madgwick_compat_test.cc
  ${IMUBENCH_ARDUINO_LIBRARIES}/MadgwickAHRS/src/MadgwickAHRS.cpp)
target_include_directories(madgwick_compat_test PRIVATE ${IMUBENCH_ARDUINO_LIBRARIES}/MadgwickAHRS/src)
target_link_libraries(madgwick_compat_test PRIVATE imubench_firmware GTest::gtest_main)
gtest_discover_tests(madgwick_compat_test)

add_executable(kalman_compat_test kalman_compat_test.cc ${IMUBENCH_ARDUINO_LIBRARIES}/Kalman/src/Kalman.cpp)
target_include_directories(kalman_compat_test PRIVATE ${IMUBENCH_ARDUINO_LIBRARIES}/Kalman/src)
target_link_libraries(kalman_compat_test PRIVATE GTest::gtest_main)
gtest_discover_tests(kalman_compat_test)

add_test(NAME arduino_libraries_avr
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/build_sketches.sh ${CMAKE_CURRENT_BINARY_DIR}/avr_sketches)
set_tests_properties(arduino_libraries_avr PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
