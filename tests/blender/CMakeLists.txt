# The Blender add-on, tested in real Blender 3.4 headless: skipped (with a message) when Blender
# is not installed, and in sanitizer builds (Blender would need the ASan runtime preloaded into a
# non-instrumented 100 MB binary; the Python tests cover the module under ASan instead).
if(NOT TARGET furrow_python)
  return()
endif()
if(FURROW_SANITIZE)
  add_test(NAME furrow_blender.addon
           COMMAND ${CMAKE_COMMAND} -E echo "Blender add-on test skipped in sanitizer builds")
  set_tests_properties(furrow_blender.addon PROPERTIES DISABLED TRUE)
  return()
endif()
add_test(NAME furrow_blender.addon
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_test.py
                 --zip ${FURROW_BLENDER_ZIP}
                 --cli $<TARGET_FILE:furrow>
                 --source-dir ${PROJECT_SOURCE_DIR}
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(furrow_blender.addon PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                     ENVIRONMENT "PYTHONPYCACHEPREFIX=${CMAKE_CURRENT_BINARY_DIR}/pycache")
