# Per-frame cost of driving a graph through the C API versus the C++ Graph API, in one run.
furrow_add_bench(NAME furrow_hosts_c_bench SOURCES hosts_c_bench.cpp DEPS Furrow::c Furrow::nodes)
target_compile_definitions(furrow_hosts_c_bench PRIVATE FURROW_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
