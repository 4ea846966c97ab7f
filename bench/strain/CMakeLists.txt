furrow_add_bench(NAME furrow_strain_bench SOURCES strain_driver_bench.cpp DEPS Furrow::nodes)
target_compile_definitions(furrow_strain_bench PRIVATE FURROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
