# The Python module's unittest suites, one ctest case per test_*.py, run with the interpreter the
# module was built for and PYTHONPATH pointing at the built package (host_adapters/python).
if(NOT TARGET furrow_python)
  return()
endif()

set(furrow_python_test_env
  PYTHONPATH=${FURROW_PYTHON_PATH}
  PYTHONPYCACHEPREFIX=${CMAKE_CURRENT_BINARY_DIR}/pycache
  FURROW_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  FURROW_BINARY_DIR=${PROJECT_BINARY_DIR})
if(FURROW_SANITIZE)
  # The interpreter is not instrumented: the ASan runtime must be loaded first, and libstdc++
  # with it (python3 does not link it; ASan's __cxa_throw interceptor needs it at start-up).
  # Python's own allocations are not ours, so leak checking is off.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE furrow_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                  OUTPUT_VARIABLE furrow_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND furrow_python_test_env "LD_PRELOAD=${furrow_libasan}:${furrow_libstdcxx}"
       ASAN_OPTIONS=detect_leaks=0)
endif()
set(FURROW_PYTHON_TEST_ENV "${furrow_python_test_env}" CACHE INTERNAL "Environment of tests importing furrow")

file(GLOB furrow_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test ${furrow_python_tests})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME furrow_python.${name}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # A suite that needs the sample hand reports itself skipped (not passed) when it is missing.
  set_tests_properties(furrow_python.${name} PROPERTIES ENVIRONMENT "${furrow_python_test_env}"
                       SKIP_REGULAR_EXPRESSION "samples/assets/left.glb missing")
endforeach()
