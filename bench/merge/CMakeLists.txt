furrow_add_bench(NAME furrow_merge_bench SOURCES merge_bench.cpp DEPS Furrow::merge Furrow::rig)
target_include_directories(furrow_merge_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/merge)
