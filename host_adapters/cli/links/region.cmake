target_link_libraries(furrow PRIVATE Furrow::region)
