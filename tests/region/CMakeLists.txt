furrow_add_test(NAME furrow_region_tests
  SOURCES lines_test.cpp clean_strokes_test.cpp region_test.cpp remesh_test.cpp region_generator_test.cpp
          separate_constraints_test.cpp segment_grid_test.cpp line_stations_test.cpp line_fields_test.cpp meeting_widths_test.cpp
          renumber_lines_test.cpp
  DEPS Furrow::region)

# The generator's long run (100,000 sets; tens of minutes): built, not a ctest.
add_executable(furrow_region_stress region_stress.cpp)
target_link_libraries(furrow_region_stress PRIVATE Furrow::region)

# The CLI on the sample palm lines (SVG and JSON written and parseable) and on a bad file (exit 2).
if(TARGET furrow)
  add_test(NAME region_cli_palm
    COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow> -DMODE=good
            -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/palm_lines.json -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_palm
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_region_cli.cmake)
  add_test(NAME region_cli_bad_file
    COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow> -DMODE=bad
            -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_lines.json -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_bad
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_region_cli.cmake)
endif()

# The wrinkleLines node in a graph on a base mesh: what it accepts merges, what merge would refuse
# it refuses itself. A region built from an older line set is kept while the fields it reads agree.
furrow_add_test(NAME furrow_lines_node_tests SOURCES lines_node_test.cpp region_reuse_test.cpp DEPS Furrow::nodes)
