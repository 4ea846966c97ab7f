# The Blender 3.4 add-on, packaged as furrow-blender.zip (add-on + compiled module + libraries)
# for Preferences > Add-ons > Install. Target: furrow_blender_zip (part of ALL).
#
# This folder is configured before host_adapters/python (name order), so the packaging is
# deferred to the end of the top-level directory, when it is known whether the module is built.
set(FURROW_BLENDER_ZIP ${CMAKE_CURRENT_BINARY_DIR}/furrow-blender.zip CACHE INTERNAL "The Blender add-on zip")

function(furrow_blender_package source_dir)
  if(NOT TARGET furrow_python)
    message(STATUS "Furrow Blender add-on: skipped (no Python module)")
    return()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${source_dir}/furrow_blender/*.py
                                      ${PROJECT_SOURCE_DIR}/host_adapters/python/furrow/*.py)
  add_custom_command(OUTPUT ${FURROW_BLENDER_ZIP}
    COMMAND ${Python3_EXECUTABLE} ${source_dir}/package_addon.py
            --module $<TARGET_FILE:furrow_python>
            --addon ${source_dir}/furrow_blender
            --out ${FURROW_BLENDER_ZIP}
    DEPENDS furrow_python ${FURROW_EXPORTED_TARGETS} ${sources} ${source_dir}/package_addon.py
    COMMENT "Packaging the Blender add-on furrow-blender.zip"
    VERBATIM)
  add_custom_target(furrow_blender_zip ALL DEPENDS ${FURROW_BLENDER_ZIP})
endfunction()
# EVAL: a deferred call's arguments are expanded when it runs, so expand this folder's path now.
cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY \"${PROJECT_SOURCE_DIR}\" CALL furrow_blender_package \"${CMAKE_CURRENT_SOURCE_DIR}\")")
