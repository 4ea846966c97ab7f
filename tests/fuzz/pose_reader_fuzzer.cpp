// Fuzz target: the pose file reader (nodes/animation/pose_file.h) against a three-joint skeleton
// (the procedural finger's: finger_0, finger_1, finger_2).
// Contract checked: any file either reads or throws PoseFileError; an animation that reads is
// written and read back to the same animation file text (the writer's exact round trip).
#include "fuzz_support.h"

#include <furrow/animation/errors.h>
#include <furrow/animation/pose_file.h>
#include <furrow/mesh/procedural_finger.h>

#include <sstream>

using namespace furrow;

namespace {

std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const mesh::Skeleton skeleton = mesh::makeProceduralFinger().skeleton;
  const std::filesystem::path path = fuzz::inputAsFile(data, size, ".json");
  animation::PoseAnimation animation;
  try {
    animation = animation::readPoseAnimation(path, skeleton);
  } catch (const animation::PoseFileError&) { return 0; }
  const std::filesystem::path written = path.string() + ".written.json";
  try {
    animation::writePoseAnimation(written, animation, skeleton);
    const std::string first = fileText(written);
    animation::writePoseAnimation(written, animation::readPoseAnimation(written, skeleton), skeleton);
    if (fileText(written) != first) fuzz::contractViolated("write -> read -> write changed the pose file:\n" + first);
  } catch (const std::exception& e) {
    fuzz::contractViolated(std::string("a pose that reads cannot be written and read back: ") + e.what());
  }
  return 0;
}
