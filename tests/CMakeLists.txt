# Each area owns its own subfolder with its own CMakeLists.txt; none needs editing here.
furrow_add_subdirectories()
