# Wrinkle lines, deformation region and region remesh (paper section 3.1-3.3).
# CGAL lives only in src/sdg_edges.cpp and src/remesh_region.cpp (each is a heavy TU); Clipper
# (Debian libpolyclipping-dev) only in src/offset_union.cpp.
find_path(FURROW_POLYCLIPPING_INCLUDE_DIR polyclipping/clipper.hpp REQUIRED)
find_library(FURROW_POLYCLIPPING_LIBRARY polyclipping REQUIRED)
file(GLOB furrow_region_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
furrow_add_library(NAME region SOURCES ${furrow_region_sources}
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS CGAL::CGAL ${FURROW_POLYCLIPPING_LIBRARY})
target_include_directories(furrow_region PRIVATE ${FURROW_POLYCLIPPING_INCLUDE_DIR})
