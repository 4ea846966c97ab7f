# furrow::animation — poses (in code and as JSON files), forward kinematics, linear blend and dual
# quaternion skinning, the wrinkle displacement (rest space before skinning, as glTF morph targets
# do, or along the skinned normal after it) and a per-frame evaluator. Pure kernels on Eigen/std
# types; no graph dependency.
furrow_add_library(NAME animation
  SOURCES
    src/pose.cpp
    src/pose_animation.cpp
    src/pose_file.cpp
    src/forward_kinematics.cpp
    src/linear_blend_skinning.cpp
    src/dual_quaternion_skinning.cpp
    src/skinning.cpp
    src/wrinkle_displacement.cpp
    src/wrinkle_morph_targets.cpp
    src/fold_guard.cpp
    src/posed_distance.cpp
    src/frame_evaluator.cpp
  PUBLIC_DEPS Furrow::mesh
  PRIVATE_DEPS Furrow::profile nlohmann_json::nlohmann_json)
