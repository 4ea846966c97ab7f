// The glTF reproduction property end to end through the mesh writer: export the wrinkled finger
// (skin, one morph target per wrinkle channel, the pose animation and weights = h(t)), re-import
// the raw file with tinygltf, play it as a viewer does (sample the channels, add the weighted
// targets in bind space, then skin) and compare with FrameEvaluator in rest-space mode: with one
// depth per line, and with a depth that varies along a line (one target per depth station).
#include "furrow/animation/frame_evaluator.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/animation/pose_animation.h"
#include "furrow/animation/wrinkle_morph_targets.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/write_mesh.h"
#include "test_support.h"
#include "wrinkled_finger.h"

#include "gltf_playback.h"

#include <functional>

using namespace furrow;
using namespace furrow::animation;

namespace {

// Joints 1 and 2 bend over 24 frames (keys every 6); depthsAt(u), u in [0, 1] the bend, gives a
// frame's depths. Writes finger.glb in dir and returns the animation it holds.
mesh::Animation exportBend(const test::WrinkledFinger& w, const WrinkleBinding& b,
                           const std::function<Eigen::VectorXd(double)>& depthsAt, const std::vector<std::string>& names,
                           const test::TempDir& dir, PoseAnimation& bend) {
  const mesh::Skeleton& s = w.finger.skeleton;
  std::vector<double> times;
  std::vector<Eigen::VectorXd> depths;
  for (int f = 0; f <= 24; f += 6) {
    Pose pose = restPose(s);
    rotateJoint(pose, s, 1, Eigen::Vector3d::UnitX(), 1.4 * f / 24);
    rotateJoint(pose, s, 2, Eigen::Vector3d::UnitX(), 1.0 * f / 24);
    bend.keys.push_back({static_cast<double>(f), pose});
    times.push_back(f / bend.fps);
    depths.push_back(depthsAt(f / 24.0));
  }
  mesh::GltfExtras extras;
  const std::vector<WrinkleChannel> channels = wrinkleChannels(b, depths, names);
  extras.morph_targets = wrinkleMorphTargets(b, channels);
  mesh::Animation animation = toGltfAnimation(bend, "bend");
  animation.morph_weights = wrinkleWeightTrack(b, channels, times, depths);
  extras.animations.push_back(animation);
  mesh::writeGltf(dir / "finger.glb", w.finger.mesh, &s, extras);
  return animation;
}

double sizeOf(const mesh::TriangleMesh& m) {
  return (m.positions.colwise().maxCoeff() - m.positions.colwise().minCoeff()).norm();
}

}  // namespace

TEST(GltfExport, ViewerPlaybackOfMorphTargetsMatchesTheRestSpaceEvaluation) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  // Depths grow with the bend.
  auto depthsAt = [](double u) { return Eigen::VectorXd(Eigen::Vector2d(0.0004 + 0.001 * u, 0.0003 + 0.0005 * u)); };
  test::TempDir dir;
  PoseAnimation bend;
  const mesh::Animation animation = exportBend(w, b, depthsAt, {}, dir, bend);
  const test_support::GltfPlayback viewer(dir / "finger.glb");
  ASSERT_EQ(viewer.targetCount(), 2u);
  ASSERT_TRUE(viewer.hasWeights());
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b);
  for (double t : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0, 2.0}) {
    mesh::Positions ours;
    mesh::Normals n;
    evaluator.evaluate(samplePoseAnimationAtTime(bend, t), sampleMorphWeights(*animation.morph_weights, t), ours, n);
    EXPECT_LT((viewer.play(t) - ours).rowwise().norm().maxCoeff(), 1e-5 * sizeOf(w.finger.mesh)) << "t = " << t;
    // Not vacuous: without the targets the viewer would be off by the crease depth.
    EXPECT_GT((viewer.play(t, false) - ours).rowwise().norm().maxCoeff(), 0.9 * viewer.weightsAt(t).minCoeff());
  }
}

TEST(GltfExport, ViewerPlaybackOfStationTargetsMatchesTheEvaluation) {
  auto w = test::makeWrinkledFinger();
  const std::vector<int> depthLine = test::addDepthAlongRings(w);
  WrinkleBinding b = bindWrinkles(w.attributes, w.lines, depthLine);
  computeWrinkleNormalDeltas(b, w.finger.mesh.positions, w.finger.mesh.triangles);
  // Line 0 deepens along its ring (its stations differ), line 1 is uniform.
  auto depthsAt = [](double u) {
    Eigen::VectorXd d(6);
    d << 0.0002 + 0.001 * u, 0.0009 * u, 0.0002 + 0.001 * u, 0.0005 * u, 0.0005 * u, 0.0005 * u;
    return d;
  };
  test::TempDir dir;
  PoseAnimation bend;
  exportBend(w, b, depthsAt, {"ring_a", "ring_b"}, dir, bend);
  const test_support::GltfPlayback viewer(dir / "finger.glb");
  ASSERT_EQ(viewer.targetCount(), 4u);  // line 0 per station, line 1 whole
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b);
  for (double t : {0.0, 0.25, 0.5, 0.77, 1.0}) {
    mesh::Positions ours;
    mesh::Normals n;
    // The weights are linear in the bend between keys, as the depths are.
    evaluator.evaluate(samplePoseAnimationAtTime(bend, t), depthsAt(std::min(1.0, t * bend.fps / 24.0)), ours, n);
    EXPECT_LT((viewer.play(t) - ours).rowwise().norm().maxCoeff(), 1e-5 * sizeOf(w.finger.mesh)) << "t = " << t;
    if (t > 0) EXPECT_GT((viewer.play(t, false) - ours).rowwise().norm().maxCoeff(), 1e-4) << "t = " << t;
  }
}
