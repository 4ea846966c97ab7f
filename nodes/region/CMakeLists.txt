# Wrinkle lines, Voronoi deformation region and region remesh (paper section 3.1-3.3).
# CGAL lives only in src/voronoi_region.cpp and src/remesh_region.cpp (each is a heavy TU).
file(GLOB furrow_region_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
furrow_add_library(NAME region SOURCES ${furrow_region_sources}
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS CGAL::CGAL)
