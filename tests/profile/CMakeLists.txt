furrow_add_test(NAME furrow_profile_tests
  SOURCES
    shape_function_test.cpp
    arc_length_test.cpp
    depth_solve_test.cpp
    depth_ratio_table_test.cpp
    depth_controls_test.cpp
    joint_driver_test.cpp
  DEPS Furrow::profile)

# `furrow profile` end to end: runs the built tool on valid and invalid input.
if(TARGET furrow)
  add_test(NAME furrow_profile_cli
           COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
endif()
