add_library(furrow_test_old_sdk_plugin MODULE old_sdk_plugin.cpp)
target_link_libraries(furrow_test_old_sdk_plugin PRIVATE Furrow::graph)
# A shared library with no entry point at all.
add_library(furrow_test_not_a_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/../../graph/src/version.cpp)
target_link_libraries(furrow_test_not_a_plugin PRIVATE Furrow::graph)

furrow_add_test(NAME furrow_graph_tests
  SOURCES evaluation_test.cpp errors_test.cpp serialization_test.cpp threading_test.cpp plugin_test.cpp
    node_type_test.cpp typed_plug_test.cpp
  DEPS Furrow::graph Threads::Threads)
add_dependencies(furrow_graph_tests furrow_sample_plugin furrow_test_old_sdk_plugin furrow_test_not_a_plugin)
target_compile_definitions(furrow_graph_tests PRIVATE
  FURROW_SAMPLE_PLUGIN="$<TARGET_FILE:furrow_sample_plugin>"
  FURROW_OLD_SDK_PLUGIN="$<TARGET_FILE:furrow_test_old_sdk_plugin>"
  FURROW_NOT_A_PLUGIN="$<TARGET_FILE:furrow_test_not_a_plugin>")
