# A sample node plugin. Builds in two ways:
#  - inside the Furrow tree (the tests load it), and
#  - out of tree against an installed SDK, as a third party would:
#      cmake -S samples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<furrow prefix> && cmake --build build-plugin
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET Furrow::graph)
  project(FurrowSamplePlugin LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(Furrow 0.1 REQUIRED)
  enable_testing()
endif()

add_library(furrow_sample_plugin MODULE sample_plugin.cpp)
set_target_properties(furrow_sample_plugin PROPERTIES PREFIX "")
target_link_libraries(furrow_sample_plugin PRIVATE Furrow::graph)

if(NOT PROJECT_NAME STREQUAL "Furrow")
  # Out of tree: prove the plugin loads into the installed SDK.
  add_executable(load_sample_plugin load_sample_plugin.cpp)
  target_link_libraries(load_sample_plugin PRIVATE Furrow::graph)
  add_test(NAME load_sample_plugin COMMAND load_sample_plugin $<TARGET_FILE:furrow_sample_plugin>)
endif()
