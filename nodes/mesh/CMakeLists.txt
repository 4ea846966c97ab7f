# furrow_mesh: mesh data types, glTF/OBJ input and output, UV charts/seams, UV locator, welding,
# Loop subdivision (CGAL lives only in src/loop_subdivision.cpp).
# tinygltf: the Debian library already contains the implementation (no TINYGLTF_IMPLEMENTATION).
# tinyobjloader: the double-precision build, so OBJ files written with 17 digits read back to a few ulps.
file(GLOB furrow_mesh_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
furrow_add_library(NAME mesh SOURCES ${furrow_mesh_sources}
  PUBLIC_DEPS Eigen3::Eigen Furrow::graph
  PRIVATE_DEPS nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader_double CGAL::CGAL)
