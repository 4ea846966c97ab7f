// Written glTF files pass the Khronos validator (tools/validate_gltf.sh). Skipped when node or
// the gltf-validator package is unavailable (the script exits 77); CI installs it.
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/write_mesh.h"
#include "test_support.h"

#include <sys/wait.h>

using namespace furrow::mesh;

namespace {

/// Runs the validator script; returns its exit code and output.
std::pair<int, std::string> validate(const std::vector<std::filesystem::path>& files, const test::TempDir& dir) {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  std::string cmd = "FURROW_NO_NPX=${FURROW_NO_NPX:-1} '" +
                    (std::filesystem::path(src ? src : ".") / "tools" / "validate_gltf.sh").string() + "'";
  for (const auto& f : files) cmd += " '" + f.string() + "'";
  const auto log = dir / "validator.log";
  cmd += " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::readText(log)};
}

GltfExtras sampleExtras(const ProceduralFinger& finger) {
  GltfExtras extras;
  extras.morph_targets.push_back({"crease", -0.0005 * finger.mesh.normals, {}});
  Animation anim;
  anim.name = "bend";
  JointTrack track;
  track.joint = 1;
  track.times = {0, 0.5, 1};
  track.values.resize(3, 4);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.6 * k, Eigen::Vector3d::UnitX()));
    track.values.row(k) << q.x(), q.y(), q.z(), q.w();
  }
  anim.joint_tracks.push_back(track);
  MorphWeightTrack weights;
  weights.times = {0, 1};
  weights.weights.resize(2, 1);
  weights.weights << 0, 1;
  anim.morph_weights = weights;
  extras.animations.push_back(anim);
  return extras;
}

}  // namespace

TEST(MeshGltfValidator, WrittenFilesHaveNoErrors) {
  test::TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  writeGltf(dir / "finger.glb", finger.mesh, &finger.skeleton);
  writeGltf(dir / "finger_rig.gltf", finger.mesh, &finger.skeleton, sampleExtras(finger));
  GltfWriteOptions external;
  external.embed_buffers = false;
  writeGltf(dir / "finger_external.gltf", finger.mesh, &finger.skeleton, sampleExtras(finger), external);
  std::vector<std::filesystem::path> files = {dir / "finger.glb", dir / "finger_rig.gltf", dir / "finger_external.gltf"};
  // Weights that sum to 1 only within validateMesh's tolerance (as interpolation or an exporter
  // leaves them) are normalised on the way out, so the file stays valid.
  ProceduralFinger loose = makeProceduralFinger();
  for (int v = 0; v < loose.mesh.vertexCount(); v += 3) loose.mesh.weights.row(v) *= 1 + 4e-4 * ((v % 7) - 3) / 3.0;
  writeGltf(dir / "finger_loose_weights.glb", loose.mesh, &loose.skeleton);
  files.push_back(dir / "finger_loose_weights.glb");
  const LoadedMesh loose_back = readMesh(dir / "finger_loose_weights.glb");
  EXPECT_TRUE(loose_back.warnings.empty());
  for (int v = 0; v < loose.mesh.vertexCount(); ++v) {
    const Eigen::RowVector4d w = loose_back.mesh.weights.row(v);
    EXPECT_TRUE(floatWeightSumIsOne(w.data(), 4)) << "vertex " << v;
  }
  if (const auto hand = test::sampleHand(); !hand.empty()) {
    const LoadedMesh loaded = readMesh(hand);
    writeGltf(dir / "hand.glb", loaded.mesh, &*loaded.skeleton);
    files.push_back(dir / "hand.glb");
  }
  const auto [rc, output] = validate(files, dir);
  if (rc == 77) GTEST_SKIP() << "gltf-validator unavailable: " << output;
  EXPECT_EQ(rc, 0) << output;
  // Each file got a report with zero errors.
  size_t reports = 0;
  for (size_t at = output.find(" 0 errors"); at != std::string::npos; at = output.find(" 0 errors", at + 1)) ++reports;
  EXPECT_EQ(reports, files.size()) << output;
}

TEST(MeshGltfValidator, DetectsAnInvalidFile) {
  test::TempDir dir;
  test::writeText(dir / "bad.gltf", R"({"asset":{"version":"2.0"},"nodes":[{"mesh":3}]})");
  const auto [rc, output] = validate({dir / "bad.gltf"}, dir);
  if (rc == 77) GTEST_SKIP() << "gltf-validator unavailable: " << output;
  EXPECT_EQ(rc, 1) << output;
  EXPECT_NE(output.find("UNRESOLVED_REFERENCE"), std::string::npos) << output;
}
