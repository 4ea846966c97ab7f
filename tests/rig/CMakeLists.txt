furrow_add_test(NAME furrow_rig_tests SOURCES line_scale_test.cpp DEPS Furrow::rig)
