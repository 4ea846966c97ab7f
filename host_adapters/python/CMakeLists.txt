# The Python module `furrow`: a pybind11 extension `furrow._furrow` plus a small pure-Python
# package, laid out in ${CMAKE_CURRENT_BINARY_DIR}/furrow so that PYTHONPATH=<that dir's parent>
# imports it straight from the build tree.
#
# It is built against Debian's system python3.11, which is what Debian's Blender 3.4 embeds; a
# pyenv or venv interpreter first on PATH would give a module Blender may not load (and that
# interpreter may lack numpy). Override with -DPython3_EXECUTABLE=... if you know better.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the Furrow module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Furrow Python module: skipped (needs python3-dev and pybind11-dev)")
  return()
endif()

set(FURROW_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/furrow)
file(GLOB furrow_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO and no strip (LTO doubles link time on the shared 2-core box; symbols help ASan).
pybind11_add_module(furrow_python MODULE NO_EXTRAS ${furrow_python_sources})
target_link_libraries(furrow_python PRIVATE Furrow::nodes Furrow::graph)
target_compile_options(furrow_python PRIVATE -Wall -Wextra)
# $ORIGIN: inside the Blender add-on zip the Furrow libraries sit next to the module.
set_target_properties(furrow_python PROPERTIES
  OUTPUT_NAME _furrow
  LIBRARY_OUTPUT_DIRECTORY ${FURROW_PYTHON_PACKAGE_DIR}
  BUILD_RPATH "$ORIGIN")

# The pure-Python part of the package, copied next to the extension (re-copied on change).
file(GLOB furrow_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/furrow/*.py)
foreach(file ${furrow_python_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${FURROW_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# For tests/python, tests/blender, bench/python and the Blender add-on packaging.
set(FURROW_PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "Folder holding the built furrow package")
