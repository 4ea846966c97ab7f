# The builtin node types: thin wrappers mapping plugs onto the kernels of each area.
file(GLOB furrow_node_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
furrow_add_library(NAME nodes SOURCES ${furrow_node_sources} PUBLIC_DEPS Furrow::graph)
# Kernel areas a node wraps are linked here as they land.
foreach(area profile region mesh rig merge animation)
  if(TARGET furrow_${area})
    target_link_libraries(furrow_nodes PUBLIC Furrow::${area})
  endif()
endforeach()
