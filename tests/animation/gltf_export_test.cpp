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

#include "gltf_playback.h"

using namespace furrow;
using namespace furrow::animation;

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

  const test_support::GltfPlayback viewer(dir / "finger.glb");
  ASSERT_EQ(viewer.targetCount(), 2u);
  ASSERT_TRUE(viewer.hasWeights());
  FrameEvaluator evaluator(w.finger.mesh, s, b);
  const double size = (w.finger.mesh.positions.colwise().maxCoeff() - w.finger.mesh.positions.colwise().minCoeff()).norm();
  for (double t : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0, 2.0}) {
    mesh::Positions ours;
    mesh::Normals n;
    evaluator.evaluate(samplePoseAnimationAtTime(bend, t), sampleMorphWeights(*animation.morph_weights, t), ours, n);
    EXPECT_LT((viewer.play(t) - ours).rowwise().norm().maxCoeff(), 1e-5 * size) << "t = " << t;
    // Not vacuous: without the targets the viewer would be off by the crease depth.
    EXPECT_GT((viewer.play(t, false) - ours).rowwise().norm().maxCoeff(), 0.9 * viewer.weightsAt(t).minCoeff());
  }
}
