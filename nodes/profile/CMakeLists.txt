# furrow::profile — the wrinkle cross-section (paper section 4): shape function, arc length,
# incompressibility solve (exact Eq. 6 and approximate Eq. 9), rig controls and the joint-angle
# driver. Pure kernels on Eigen/std types; no graph dependency.
furrow_add_library(NAME profile
  SOURCES
    src/shape_function.cpp
    src/arc_length.cpp
    src/depth_ratio_solve.cpp
    src/depth_ratio_table.cpp
    src/depth_ratio_tables.cpp
    src/approximate_depth.cpp
    src/depth_controls.cpp
    src/solve_profile.cpp
    src/joint_bend.cpp
    src/joint_shrink.cpp
  PUBLIC_DEPS Eigen3::Eigen)
