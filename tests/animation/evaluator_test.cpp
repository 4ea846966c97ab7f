// The fused per-frame evaluator against the separate kernels.
#include "furrow/animation/dual_quaternion_skinning.h"
#include "furrow/animation/errors.h"
#include "furrow/animation/frame_evaluator.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "test_support.h"
#include "wrinkled_finger.h"

using namespace furrow;
using namespace furrow::animation;

namespace {

Pose somePose(const mesh::Skeleton& s) {
  Pose pose = restPose(s);
  rotateJoint(pose, s, 0, Eigen::Vector3d(0, 1, 0.5), 0.3);
  rotateJoint(pose, s, 1, Eigen::Vector3d(1, 0, 0), 1.3);
  rotateJoint(pose, s, 2, Eigen::Vector3d(1, 0, 0.4), 0.8);
  pose.joints[0].translation = Eigen::Vector3d(0.1, 0, -0.05);
  return pose;
}

}  // namespace

TEST(FrameEvaluator, WithoutWrinklesItIsPlainSkinningBitForBit) {
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  const Pose pose = somePose(finger.skeleton);
  const JointTransforms k = skinningMatrices(finger.skeleton, pose);
  for (SkinningMethod method : {SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion}) {
    FrameEvaluatorOptions options;
    options.skinning = method;
    FrameEvaluator evaluator(finger.mesh, finger.skeleton, WrinkleBinding{}, options);
    mesh::Positions p, expected;
    mesh::Normals n, expected_n;
    evaluator.evaluate(pose, Eigen::VectorXd(), p, n);
    if (method == SkinningMethod::LinearBlend)
      linearBlendSkinning(finger.mesh.positions, finger.mesh.normals, finger.mesh.joints, finger.mesh.weights, k, expected,
                          expected_n);
    else
      dualQuaternionSkinning(finger.mesh.positions, finger.mesh.normals, finger.mesh.joints, finger.mesh.weights, k, expected,
                             expected_n);
    EXPECT_EQ(p, expected);
    EXPECT_EQ(n, expected_n);
    EXPECT_EQ(evaluator.skinningMatrices(), k);
  }
}

TEST(FrameEvaluator, DqsRestSpaceModeIsDqsOfTheMorphedRest) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  FrameEvaluatorOptions options;
  options.skinning = SkinningMethod::DualQuaternion;
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b, options);
  Eigen::VectorXd depths(2);
  depths << 0.001, 0.002;
  const Pose pose = somePose(w.finger.skeleton);
  mesh::Positions p, expected, morphed = w.finger.mesh.positions;
  mesh::Normals n, expected_n;
  evaluator.evaluate(pose, depths, p, n);
  displaceRestSpace(b, depths, morphed);
  dualQuaternionSkinning(morphed, w.finger.mesh.normals, w.finger.mesh.joints, w.finger.mesh.weights,
                         skinningMatrices(w.finger.skeleton, pose), expected, expected_n);
  EXPECT_EQ(p, expected);
}

TEST(FrameEvaluator, OutputsAreReusedAndResultsDeterministic) {
  const auto w = test::makeWrinkledFinger();
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, bindWrinkles(w.attributes, w.lines));
  Eigen::VectorXd depths(2);
  depths << 0.001, 0.002;
  mesh::Positions p, q;
  mesh::Normals n, m;
  evaluator.evaluate(somePose(w.finger.skeleton), depths, p, n);
  const double* storage = p.data();
  evaluator.evaluate(restPose(w.finger.skeleton), depths, p, n);
  evaluator.evaluate(somePose(w.finger.skeleton), depths, p, n);
  EXPECT_EQ(p.data(), storage);  // no reallocation of the output
  evaluator.evaluate(somePose(w.finger.skeleton), depths, q, m);
  EXPECT_EQ(p, q);
  EXPECT_EQ(n, m);
}

TEST(FrameEvaluator, RejectsInconsistentInputs) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b);
  mesh::Positions p;
  mesh::Normals n;
  EXPECT_THROW_WITH(evaluator.evaluate(Pose{}, Eigen::VectorXd(), p, n), InvalidPoseInput, "pose has 0 joints");
  Pose nan = restPose(w.finger.skeleton);
  nan.joints[2].rotation = Eigen::Quaterniond(NAN, 0, 0, 1);
  EXPECT_THROW_WITH(evaluator.evaluate(nan, Eigen::VectorXd(), p, n), InvalidPoseInput, "finger_2", "unit quaternion");
  EXPECT_THROW_WITH(evaluator.evaluate(restPose(w.finger.skeleton), Eigen::VectorXd::Zero(5), p, n), InvalidPoseInput,
                    "5 values for 2 lines");
  mesh::TriangleMesh small = w.finger.mesh;
  small.positions.conservativeResize(10, 3);
  small.normals.conservativeResize(10, 3);
  small.joints.conservativeResize(10, 4);
  small.weights.conservativeResize(10, 4);
  EXPECT_THROW_WITH(FrameEvaluator(small, w.finger.skeleton, b), InvalidPoseInput, "binding has");
  mesh::TriangleMesh bad = w.finger.mesh;
  bad.joints(4, 0) = 9;
  EXPECT_THROW_WITH(FrameEvaluator(bad, w.finger.skeleton, b), InvalidPoseInput, "vertex 4", "joint 9");
  mesh::TriangleMesh unskinned = w.finger.mesh;
  unskinned.joints.resize(0, 4);
  unskinned.weights.resize(0, 4);
  EXPECT_THROW_WITH(FrameEvaluator(unskinned, w.finger.skeleton, b), InvalidPoseInput, "no skin");
}
