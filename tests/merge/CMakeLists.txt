furrow_add_test(NAME furrow_merge_tests
  SOURCES merge_finger_test.cpp merge_errors_test.cpp merge_hand_test.cpp crease_section_test.cpp
          merge_reuse_test.cpp skin_distance_test.cpp
  DEPS Furrow::merge Furrow::rig Furrow::animation Furrow::profile)
