furrow_add_bench(NAME furrow_profile_bench SOURCES profile_bench.cpp DEPS Furrow::profile)
