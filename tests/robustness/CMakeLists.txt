# Robustness of the rig loader and of a graph after bad input (issue 16): a refused load names the
# file, node and plug; a graph stays usable after a refused edit or a failing compute.
furrow_add_test(NAME furrow_robustness_tests SOURCES rig_loader_robustness_test.cpp pose_file_robustness_test.cpp
  DEPS Furrow::nodes Furrow::animation Furrow::mesh)
