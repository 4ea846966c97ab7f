// The real WebXR hand (samples/assets/left.glb; skipped when absent) and samples/poses/fist.json.
#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/frame_evaluator.h"
#include "furrow/animation/pose_file.h"
#include "furrow/animation/skinning.h"
#include "furrow/mesh/read_mesh.h"
#include "test_support.h"

using namespace furrow;
using namespace furrow::animation;

namespace {

const char* const kFingers[] = {"index", "middle", "ring", "pinky"};

Eigen::Vector3d origin(const JointTransforms& g, const mesh::Skeleton& s, const std::string& name) {
  return g[static_cast<size_t>(requireJoint(s, name))].topRightCorner<3, 1>();
}

}  // namespace

TEST(Hand, RestPoseReproducesTheBindPose) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const mesh::LoadedMesh hand = mesh::readMesh(path);
  const mesh::Skeleton& s = *hand.skeleton;
  const double size = (hand.mesh.positions.colwise().maxCoeff() - hand.mesh.positions.colwise().minCoeff()).norm();
  for (SkinningMethod method : {SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion}) {
    const mesh::TriangleMesh skinned = skinMesh(hand.mesh, skinningMatrices(s, restPose(s)), {method});
    EXPECT_LT((skinned.positions - hand.mesh.positions).rowwise().norm().maxCoeff(), 1e-6 * size);
    EXPECT_LT((skinned.normals - hand.mesh.normals).rowwise().norm().maxCoeff(), 1e-5);
  }
}

TEST(Hand, FistClosesTheFingertipsOntoThePalm) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const mesh::LoadedMesh hand = mesh::readMesh(path);
  const mesh::Skeleton& s = *hand.skeleton;
  const PoseAnimation fist = readPoseAnimation(test::sourceFile("samples/poses/fist.json"), s);
  EXPECT_EQ(fist.fps, 24.0);
  EXPECT_EQ(fist.firstFrame(), 0.0);
  EXPECT_EQ(fist.lastFrame(), 48.0);
  // Frame 0 is the rest pose.
  const JointTransforms rest = globalJointTransforms(s, restPose(s));
  const JointTransforms first = globalJointTransforms(s, samplePoseAnimation(fist, 0));
  for (int j = 0; j < s.jointCount(); ++j) EXPECT_LT((first[j] - rest[j]).norm(), 1e-12) << s.joints[j].name;
  // The palm centre: mean of the four fingers' metacarpal and proximal joints; the palm faces the
  // proximal joints' -y (WebXR: +y is the back of the hand).
  Eigen::Vector3d palm = Eigen::Vector3d::Zero(), palm_normal = Eigen::Vector3d::Zero();
  for (const char* f : kFingers) {
    const std::string p = std::string(f) + "-finger-";
    palm += origin(rest, s, p + "metacarpal") + origin(rest, s, p + "phalanx-proximal");
    palm_normal -= rest[static_cast<size_t>(requireJoint(s, p + "phalanx-proximal"))].block<3, 1>(0, 1);
  }
  palm /= 8;
  palm_normal.normalize();
  EXPECT_GT(palm_normal.x(), 0.9);  // the palm chart faces +x (mesh tests)
  std::vector<std::string> tips;
  for (const char* f : kFingers) tips.push_back(std::string(f) + "-finger-tip");
  tips.push_back("thumb-tip");
  for (const std::string& tip : tips) {
    double previous = (origin(rest, s, tip) - palm).norm();
    const double at_rest = previous;
    for (double frame = 2; frame <= 48; frame += 2) {
      const double d = (origin(globalJointTransforms(s, samplePoseAnimation(fist, frame)), s, tip) - palm).norm();
      EXPECT_LT(d, previous + 1e-9) << tip << " moves away from the palm at frame " << frame;
      previous = d;
    }
    const Eigen::Vector3d end = origin(globalJointTransforms(s, samplePoseAnimation(fist, 48)), s, tip);
    if (tip == "thumb-tip") {
      EXPECT_LT((end - palm).norm(), 0.8 * at_rest);
    } else {
      EXPECT_LT((end - palm).norm(), 0.45 * at_rest) << tip;
      EXPECT_GT((end - palm).dot(palm_normal), 0.01) << tip << " ends on the palm side";
    }
  }
}

TEST(Hand, FistFramesEvaluateLikeSkinningAndDqsAcceptsTheRig) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const mesh::LoadedMesh hand = mesh::readMesh(path);
  const mesh::Skeleton& s = *hand.skeleton;
  const PoseAnimation fist = readPoseAnimation(test::sourceFile("samples/poses/fist.json"), s);
  const Pose pose = samplePoseAnimation(fist, 31.5);
  FrameEvaluator lbs(hand.mesh, s, WrinkleBinding{});
  FrameEvaluatorOptions options;
  options.skinning = SkinningMethod::DualQuaternion;
  FrameEvaluator dqs(hand.mesh, s, WrinkleBinding{}, options);
  mesh::Positions p, q;
  mesh::Normals n, m;
  lbs.evaluate(pose, Eigen::VectorXd(), p, n);
  dqs.evaluate(pose, Eigen::VectorXd(), q, m);
  const mesh::TriangleMesh expected = skinMesh(hand.mesh, skinningMatrices(s, pose));
  EXPECT_EQ(p, expected.positions);
  EXPECT_TRUE(q.allFinite());
  // The hand's skin has few, smooth blends: DQS and LBS stay within a few millimetres.
  EXPECT_LT((p - q).rowwise().norm().maxCoeff(), 0.005);
}
