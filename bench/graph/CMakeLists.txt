furrow_add_bench(NAME furrow_graph_bench SOURCES graph_bench.cpp DEPS Furrow::graph)
target_include_directories(furrow_graph_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/graph)
