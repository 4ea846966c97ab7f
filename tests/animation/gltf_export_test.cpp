// The glTF reproduction property end to end through the mesh writer: export the wrinkled finger
// (skin, one morph target per line, the pose animation and weights = h(t)), re-import the raw file
// with tinygltf, play it as a viewer does (sample the channels, add the weighted targets in bind
// space, then skin) and compare with FrameEvaluator in rest-space mode.
#include "furrow/animation/frame_evaluator.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/animation/pose_animation.h"
#include "furrow/animation/wrinkle_morph_targets.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/write_mesh.h"
#include "test_support.h"
#include "wrinkled_finger.h"

#include <tiny_gltf.h>

#include <cstring>
#include <optional>

using namespace furrow;
using namespace furrow::animation;

namespace {

/// A float accessor as rows x width doubles (tight or strided buffer views).
Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> readFloats(const tinygltf::Model& m, int index, int width) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<size_t>(index));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& view = m.bufferViews.at(static_cast<size_t>(a.bufferView));
  const unsigned char* base = m.buffers.at(static_cast<size_t>(view.buffer)).data.data() + view.byteOffset + a.byteOffset;
  const size_t stride = view.byteStride ? view.byteStride : sizeof(float) * static_cast<size_t>(width);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(static_cast<Eigen::Index>(a.count), width);
  for (size_t r = 0; r < a.count; ++r)
    for (int c = 0; c < width; ++c) {
      float f;
      std::memcpy(&f, base + r * stride + sizeof(float) * static_cast<size_t>(c), sizeof f);
      out(static_cast<Eigen::Index>(r), c) = f;
    }
  return out;
}

}  // namespace

TEST(GltfExport, ViewerPlaybackOfMorphTargetsMatchesTheRestSpaceEvaluation) {
  const auto w = test::makeWrinkledFinger();
  const mesh::Skeleton& s = w.finger.skeleton;
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  // Animation: joints 1 and 2 bend over 24 frames; depths grow with the bend.
  PoseAnimation bend;
  std::vector<double> times;
  std::vector<Eigen::VectorXd> depths;
  for (int f = 0; f <= 24; f += 6) {
    Pose pose = restPose(s);
    rotateJoint(pose, s, 1, Eigen::Vector3d::UnitX(), 1.4 * f / 24);
    rotateJoint(pose, s, 2, Eigen::Vector3d::UnitX(), 1.0 * f / 24);
    bend.keys.push_back({static_cast<double>(f), pose});
    times.push_back(f / bend.fps);
    depths.push_back(Eigen::Vector2d(0.0004 + 0.001 * f / 24, 0.0003 + 0.0005 * f / 24));
  }
  mesh::GltfExtras extras;
  extras.morph_targets = wrinkleMorphTargets(b);
  mesh::Animation animation = toGltfAnimation(bend, "bend");
  animation.morph_weights = wrinkleWeightTrack(b, times, depths);
  extras.animations.push_back(animation);
  test::TempDir dir;
  mesh::writeGltf(dir / "finger.glb", w.finger.mesh, &s, extras);

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, (dir / "finger.glb").string())) << err;
  ASSERT_EQ(model.meshes.size(), 1u);
  const tinygltf::Primitive& prim = model.meshes[0].primitives.at(0);
  ASSERT_EQ(prim.targets.size(), 2u);
  const auto positions = readFloats(model, prim.attributes.at("POSITION"), 3);
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> targets;
  for (const auto& t : prim.targets) targets.push_back(readFloats(model, t.at("POSITION"), 3));
  // Channels: node -> joint through the skin's joint list.
  const tinygltf::Skin& skin = model.skins.at(0);
  ASSERT_EQ(model.animations.size(), 1u);
  mesh::Animation played;
  std::optional<mesh::MorphWeightTrack> weights;
  for (const auto& channel : model.animations[0].channels) {
    const tinygltf::AnimationSampler& sampler = model.animations[0].samplers.at(static_cast<size_t>(channel.sampler));
    EXPECT_EQ(sampler.interpolation, "LINEAR");
    const auto input = readFloats(model, sampler.input, 1);
    std::vector<double> t(input.data(), input.data() + input.size());
    if (channel.target_path == "weights") {
      const auto flat = readFloats(model, sampler.output, 1);  // K * targets values, frame-major
      ASSERT_EQ(flat.size(), static_cast<Eigen::Index>(2 * t.size()));
      weights = mesh::MorphWeightTrack{t, {}, mesh::Interpolation::Linear};
      weights->weights = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          flat.data(), static_cast<Eigen::Index>(t.size()), 2);
      continue;
    }
    mesh::JointTrack track;
    track.joint = static_cast<int>(std::find(skin.joints.begin(), skin.joints.end(), channel.target_node) - skin.joints.begin());
    track.path = channel.target_path == "rotation" ? mesh::JointTrack::Path::Rotation : mesh::JointTrack::Path::Translation;
    track.times = t;
    track.values = readFloats(model, sampler.output, channel.target_path == "rotation" ? 4 : 3);
    played.joint_tracks.push_back(track);
  }
  ASSERT_TRUE(weights);
  const mesh::LoadedMesh reread = mesh::readMesh(dir / "finger.glb");  // skeleton and skin as stored
  FrameEvaluator evaluator(w.finger.mesh, s, b);
  const double size = (w.finger.mesh.positions.colwise().maxCoeff() - w.finger.mesh.positions.colwise().minCoeff()).norm();
  for (double t : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0, 2.0}) {
    mesh::Positions morphed = positions;
    const Eigen::VectorXd h = sampleMorphWeights(*weights, t);
    for (size_t l = 0; l < targets.size(); ++l) morphed += h[static_cast<Eigen::Index>(l)] * targets[l];
    mesh::Positions viewer, ours;
    mesh::Normals no_normals, n;
    linearBlendSkinning(morphed, no_normals, reread.mesh.joints, reread.mesh.weights,
                        skinningMatrices(*reread.skeleton, sampleGltfAnimation(played, *reread.skeleton, t)), viewer, n);
    evaluator.evaluate(samplePoseAnimationAtTime(bend, t), sampleMorphWeights(*animation.morph_weights, t), ours, n);
    EXPECT_LT((viewer - ours).rowwise().norm().maxCoeff(), 1e-5 * size) << "t = " << t;
    // Not vacuous: without the targets the viewer would be off by the crease depth.
    mesh::Positions unmorphed;
    linearBlendSkinning(positions, no_normals, reread.mesh.joints, reread.mesh.weights,
                        skinningMatrices(*reread.skeleton, sampleGltfAnimation(played, *reread.skeleton, t)), unmorphed, n);
    EXPECT_GT((unmorphed - ours).rowwise().norm().maxCoeff(), 0.9 * h.minCoeff());
  }
}
