furrow_add_bench(NAME furrow_mesh_bench SOURCES mesh_bench.cpp DEPS Furrow::mesh)
