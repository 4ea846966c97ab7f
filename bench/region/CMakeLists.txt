furrow_add_bench(NAME furrow_region_bench SOURCES region_bench.cpp DEPS Furrow::region)
