# The strain driver (issue 13 item 1): its kernel on procedural meshes, and the node on the sample hand.
furrow_add_test(NAME furrow_strain_tests
  SOURCES strain_shrink_test.cpp strain_driver_node_test.cpp
  DEPS Furrow::nodes)
