furrow_add_bench(NAME furrow_nodes_bench SOURCES region_nodes_bench.cpp DEPS Furrow::nodes)
