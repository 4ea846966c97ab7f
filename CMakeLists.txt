cmake_minimum_required(VERSION 3.25)
project(Furrow VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Animated skin wrinkles as a node-graph SDK")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FURROW_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FURROW_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(FURROW_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FURROW_FUZZ "Instrument for libFuzzer (clang only; with FURROW_ONLY=tests/fuzz)" OFF)
option(FURROW_TSAN "Build with ThreadSanitizer (with FURROW_ONLY=...;tests/threading)" OFF)
# The fuzz and tsan presets build only the libraries (graph and nodes) plus these folders, e.g.
# "tests/fuzz" or "host_adapters/c;tests/threading". Empty (the default): everything.
set(FURROW_ONLY "" CACHE STRING "Build only graph, nodes and these folders (empty = everything)")

find_program(FURROW_CCACHE ccache)
if(FURROW_CCACHE)
  # A base directory (and not hashing the build folder, which -g would) makes cached objects
  # reusable across clones in different folders; debug info then names the first clone's paths.
  set(furrow_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${FURROW_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${furrow_launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${furrow_launcher})
endif()

if(FURROW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FURROW_FUZZ)
  # Libraries get coverage instrumentation; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FURROW_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
include(cmake/FurrowTargets.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(FURROW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(graph)
add_subdirectory(nodes)
if(FURROW_ONLY)
  foreach(folder ${FURROW_ONLY})
    add_subdirectory(${folder})
  endforeach()
  return()  # a partial build: no samples, benches or install rules
endif()
add_subdirectory(host_adapters)
add_subdirectory(samples)
if(FURROW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FURROW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/FurrowInstall.cmake)
