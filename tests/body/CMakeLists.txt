# The sample body (samples/assets/body.glb), end to end: reader, rest pose, hierarchical rig.
furrow_add_test(NAME furrow_body_tests
  SOURCES body_reader_test.cpp body_pose_test.cpp
  DEPS Furrow::mesh Furrow::animation nlohmann_json::nlohmann_json)
