# Per-frame cost of the wrinkle rig on the sample hand and on its 16x denser Loop subdivision.
furrow_add_bench(NAME furrow_animation_dense_bench SOURCES animation_dense_bench.cpp DEPS Furrow::animation)
target_compile_definitions(furrow_animation_dense_bench PRIVATE FURROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
