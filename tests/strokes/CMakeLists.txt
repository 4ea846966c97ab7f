# Surface strokes -> UV polylines (nodes/mesh/include/furrow/mesh/surface_strokes.h).
furrow_add_test(NAME furrow_strokes_tests
  SOURCES surface_strokes_test.cpp
  DEPS Furrow::mesh nlohmann_json::nlohmann_json)
