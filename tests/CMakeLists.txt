include(GoogleTest)

add_executable(imubench_tests
  test_attitude.cc
  test_scenario.cc
  test_motion.cc
  test_physics.cc
  test_hand.cc
  test_registers.cc
  test_chip.cc
  test_driver.cc
  test_estimators.cc
  test_render.cc
  test_video.cc
  test_handoff.cc
  test_accuracy.cc
  test_replay_truth.cc
  test_text.cc
  test_pil.cc
  test_course.cc
  test_serial_table.cc
  test_sketch.cc
  test_outputs.cc
  test_worksheet.cc
  test_campaign.cc)
target_link_libraries(imubench_tests PRIVATE imubench_app imubench_avr GTest::gtest_main)
# The sketches test_pil.cc runs on the emulated Uno.
target_compile_definitions(imubench_tests PRIVATE IMUBENCH_FIRMWARE_DIR="${CMAKE_BINARY_DIR}/firmware")
add_dependencies(imubench_tests firmware)
gtest_discover_tests(imubench_tests DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT "IMUBENCH_HOME=${PROJECT_SOURCE_DIR}")

# The CLI as a user meets it: exit codes, messages, the run directory.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
# The command line in French: every verb's --help and CLI11's parse errors under --lang fr or a French locale.
add_test(NAME cli_french COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_french_test.sh $<TARGET_FILE:imubench>)
# imubench campaign: percentiles against a Rayleigh distribution, here = GNU parallel + --collect byte for byte, retry.txt.
# imubench live through its API (docs/live.md): real time, the truth and madgwick after a target, a recording re-run.
add_test(NAME live_api COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_api_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/live_api)
set_tests_properties(live_api PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
# The live lab's page in headless Chromium, real input events over the DevTools protocol (skipped, 77, without Chromium
# or python3-websocket); the screenshot stays in live_page/live.png, the latency figures in live_page/latency.json.
add_test(NAME live_page COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_page_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/live_page)
# Alone on the machine: its real-time checks and latency figures are this machine's, not a busy one's.
set_tests_properties(live_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME campaign COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
# ... and on a real Slurm: a single-node cluster the test starts as root (munged, slurmctld, slurmd), the plan's job array
# submitted with sbatch --wait, --collect equal to the local run (about 12 s; skipped, exit 77, without root or slurm-wlm).
add_test(NAME campaign_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_slurm_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign_slurm PROPERTIES SKIP_RETURN_CODE 77 LABELS slurm TIMEOUT 400)
add_subdirectory(firmware)

# The bad-input catalogue (each case: exit 2, one message naming file/line/key, no directory left).
add_test(NAME bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
# The same bad inputs in French (--lang fr, LANG=fr_FR.UTF-8): same exit code and place (file:line:col, key), no English.
add_test(NAME french_messages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/french_messages_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
# Output directories under stress: a full disk (tmpfs, as root), a writer in another PID namespace, --force on look-alike
# folders, names too long, two default names at once.
add_test(NAME output_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
# docs/layout.md: app/'s includes point one way (cli -> verbs -> outputs -> pipeline -> config -> sim/sensors/estimators).
add_test(NAME layout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout_check.sh ${PROJECT_SOURCE_DIR})
# imubench worksheet and grade --worksheets end to end: no answer in a student's files, the key's values are the run's,
# one wrong cell flagged, neighbours' devices differ, bad input refused with file and line.
add_test(NAME worksheet COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/worksheet_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
# docs/scenario-reference.md's key table is what `imubench schema` prints.
add_test(NAME readme_schema COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_schema_check.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
# Every relative link (and #anchor) of README.md and docs/*.md resolves.
add_test(NAME docs_links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_links_check.sh ${PROJECT_SOURCE_DIR})
add_subdirectory(fuzz)
# report.html in headless Chromium (skipped, exit 77, when none is installed); the screenshot stays in report_html/.
add_test(NAME report_html COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_html_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/report_html)
set_tests_properties(report_html PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# Under --lang fr: run, sweep and replay write and print no English sentence for a person (a list of English words).
add_test(NAME french COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/french_test.sh $<TARGET_FILE:imubench> ${PROJECT_SOURCE_DIR})
set_tests_properties(french PROPERTIES TIMEOUT 180)
