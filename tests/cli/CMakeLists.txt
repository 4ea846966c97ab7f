# End-to-end runs of the `furrow` tool on the bundled sample and on broken rigs.
add_test(NAME furrow_cli_sample
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sample_cli_test.sh $<TARGET_FILE:furrow> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/sample_out)
set_tests_properties(furrow_cli_sample PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME furrow_cli_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/error_cli_test.sh $<TARGET_FILE:furrow> ${CMAKE_CURRENT_BINARY_DIR}/errors_out)
set_tests_properties(furrow_cli_errors PROPERTIES TIMEOUT 120)
# The bad-input suite (issue 16): >= 100 cases, exit code + culprit named + no file left behind.
add_test(NAME furrow_cli_bad_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.sh $<TARGET_FILE:furrow> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs_out)
set_tests_properties(furrow_cli_bad_inputs PROPERTIES TIMEOUT 600)
# `furrow lines` (issue 14): strokes on the sample hand added, listed, removed, mirrored; bad inputs.
add_test(NAME furrow_cli_lines
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lines_cli_test.sh $<TARGET_FILE:furrow> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/lines_out)
set_tests_properties(furrow_cli_lines PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The body rig (samples/body_rig.json): demo on the sample body's UV tiles (issue 15 item 5).
add_test(NAME furrow_cli_body_rig
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/body_rig_cli_test.sh $<TARGET_FILE:furrow> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/body_rig_out)
set_tests_properties(furrow_cli_body_rig PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
