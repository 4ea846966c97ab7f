# The C API's test: a C99 program (compiled as C) run once per section, plus a node plugin with
# one plug of every value kind, loaded through furrow_load_plugin.
add_library(furrow_c_api_test_plugin MODULE probe_plugin.cpp)
set_target_properties(furrow_c_api_test_plugin PROPERTIES PREFIX "")
target_link_libraries(furrow_c_api_test_plugin PRIVATE Furrow::graph)

add_executable(furrow_c_api_test c_api_test_main.c c_api_test_values.c c_api_test_errors.c c_api_test_mesh.c)
set_target_properties(furrow_c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(furrow_c_api_test PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(furrow_c_api_test PRIVATE Furrow::c Threads::Threads m)
add_dependencies(furrow_c_api_test furrow_c_api_test_plugin)

foreach(section types values errors mesh rig threads)
  add_test(NAME furrow_c_api.${section}
           COMMAND furrow_c_api_test ${section} $<TARGET_FILE:furrow_c_api_test_plugin>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(furrow_c_api.${section} PROPERTIES
    ENVIRONMENT "FURROW_SOURCE_DIR=${PROJECT_SOURCE_DIR};FURROW_BINARY_DIR=${PROJECT_BINARY_DIR}")
endforeach()

# The same library from Python through ctypes (not under sanitizers: python3 itself is not
# instrumented, so an ASan-built library cannot be loaded into it).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT FURROW_SANITIZE)
  add_test(NAME furrow_c_api.ctypes
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ctypes_smoke.py
                   $<TARGET_FILE:furrow_c> $<TARGET_FILE:furrow_c_api_test_plugin>)
endif()
