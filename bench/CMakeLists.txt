# Each area owns its own subfolder with its own CMakeLists.txt; none needs editing here.
file(GLOB furrow_areas LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT furrow_areas)
foreach(area ${furrow_areas})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
