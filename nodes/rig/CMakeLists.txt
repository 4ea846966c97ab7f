# Kernels that bind wrinkle lines to a base mesh (UV-to-model scale, chart of each line).
furrow_add_library(NAME rig SOURCES src/line_scale.cpp PUBLIC_DEPS Furrow::mesh Furrow::region)
