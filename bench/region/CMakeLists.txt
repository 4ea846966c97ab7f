furrow_add_bench(NAME furrow_region_bench SOURCES region_bench.cpp DEPS Furrow::region)
furrow_add_bench(NAME furrow_clean_strokes_bench SOURCES clean_strokes_bench.cpp DEPS Furrow::region)
