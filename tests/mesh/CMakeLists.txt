furrow_add_test(NAME furrow_mesh_tests
  SOURCES io_roundtrip_test.cpp io_errors_test.cpp charts_weld_test.cpp uv_locator_test.cpp uv_tiles_test.cpp
          hand_sample_test.cpp validator_test.cpp loop_subdivision_test.cpp
  DEPS Furrow::mesh nlohmann_json::nlohmann_json)

# Not a test: prints the sample hand's facts and writes samples/hand_uv.svg (see samples/README.md).
add_executable(furrow_mesh_hand_report hand_report.cpp)
target_link_libraries(furrow_mesh_hand_report PRIVATE Furrow::mesh)
