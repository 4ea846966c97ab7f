# Each kernel area owns its own subfolder with its own CMakeLists.txt; none needs editing here.
# builtin (the graph nodes wrapping the kernels) comes last, so it sees every kernel target.
file(GLOB furrow_areas LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT furrow_areas)
list(REMOVE_ITEM furrow_areas ${CMAKE_CURRENT_SOURCE_DIR}/builtin)
list(APPEND furrow_areas ${CMAKE_CURRENT_SOURCE_DIR}/builtin)
foreach(area ${furrow_areas})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
