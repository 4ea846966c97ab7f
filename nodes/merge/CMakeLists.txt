# Merge (paper section 3.3): region meshes into the base mesh, watertight, with per-vertex wrinkle
# attributes. CGAL lives only in src/band_cdt.cpp (one heavy TU).
file(GLOB furrow_merge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
furrow_add_library(NAME merge SOURCES ${furrow_merge_sources}
  PUBLIC_DEPS Furrow::mesh Furrow::region
  PRIVATE_DEPS CGAL::CGAL)
