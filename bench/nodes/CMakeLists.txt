furrow_add_bench(NAME furrow_nodes_bench SOURCES region_nodes_bench.cpp DEPS Furrow::nodes)
furrow_add_bench(NAME furrow_hand_rig_bench SOURCES hand_rig_bench.cpp DEPS Furrow::nodes)
target_compile_definitions(furrow_hand_rig_bench PRIVATE FURROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
