furrow_add_test(NAME furrow_nodes_tests
  SOURCES profile_nodes_test.cpp region_nodes_test.cpp merge_node_test.cpp hand_rig_test.cpp rest_crease_test.cpp
          junction_depth_test.cpp junction_width_test.cpp fold_over_test.cpp merge_reuse_node_test.cpp posed_crease_test.cpp
          mesh_source_test.cpp body_rig_test.cpp generated_lines_rig_test.cpp drawn_strokes_rig_test.cpp
  DEPS Furrow::nodes TinyGLTF::TinyGLTF)
