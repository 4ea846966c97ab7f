furrow_add_test(NAME furrow_animation_tests
  SOURCES fk_skinning_test.cpp wrinkle_test.cpp pose_file_test.cpp evaluator_test.cpp hand_test.cpp
          gltf_export_test.cpp depth_along_test.cpp fold_guard_test.cpp posed_distance_test.cpp
  DEPS Furrow::animation Furrow::profile TinyGLTF::TinyGLTF)

# Not a test: writes samples/poses/fist.json from the sample hand (see nodes/animation/README.md).
add_executable(furrow_animation_make_fist make_fist.cpp)
target_link_libraries(furrow_animation_make_fist PRIVATE Furrow::animation)
