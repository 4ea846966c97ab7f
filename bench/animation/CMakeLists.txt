furrow_add_bench(NAME furrow_animation_bench SOURCES animation_bench.cpp DEPS Furrow::animation)
target_compile_definitions(furrow_animation_bench PRIVATE FURROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
