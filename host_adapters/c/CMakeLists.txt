# The plain-C API over the graph (include/furrow/c/furrow.h): shared library furrow_c (Furrow::c).
# The C++ SDK stays private; only the furrow_* C symbols are exported.
file(GLOB furrow_c_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
furrow_add_library(NAME c SOURCES ${furrow_c_sources} PRIVATE_DEPS Furrow::nodes)
set_target_properties(furrow_c PROPERTIES C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(furrow_c PRIVATE FURROW_VERSION_STRING="${PROJECT_VERSION}")
