// Forward kinematics, LBS and DQS against closed forms.
#include "furrow/animation/dual_quaternion_skinning.h"
#include "furrow/animation/errors.h"
#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/animation/skinning.h"
#include "test_support.h"

#include <algorithm>
#include <cmath>

using namespace furrow;
using namespace furrow::animation;
using test::kPi;

namespace {

Eigen::Quaterniond aboutZ(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// A planar 3-joint chain along x: base at (0.3, -0.2, 0.1), links of length 2 and 1.5.
mesh::Skeleton planarChain() {
  mesh::RestTransform base, second, third;
  base.translation = Eigen::Vector3d(0.3, -0.2, 0.1);
  base.rotation = aboutZ(0.4);  // overridden by the pose below; the rest must not leak through
  second.translation = Eigen::Vector3d(2, 0, 0);
  third.translation = Eigen::Vector3d(1.5, 0, 0);
  return mesh::makeSkeleton({{"base", -1, base}, {"second", 0, second}, {"third", 1, third}});
}

}  // namespace

TEST(ForwardKinematics, ThreeJointChainMatchesClosedForm) {
  const mesh::Skeleton s = planarChain();
  const double a = 0.7, b = -1.1, c = 0.25;
  Pose pose = restPose(s);
  pose.joints[0].rotation = aboutZ(a);
  pose.joints[1].rotation = aboutZ(b);
  pose.joints[2].rotation = aboutZ(c);
  const JointTransforms g = globalJointTransforms(s, pose);
  const Eigen::Vector3d base(0.3, -0.2, 0.1);
  const Eigen::Vector3d second = base + 2.0 * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
  const Eigen::Vector3d third = second + 1.5 * Eigen::Vector3d(std::cos(a + b), std::sin(a + b), 0);
  EXPECT_LT((g[0].topRightCorner<3, 1>() - base).norm(), 1e-15);
  EXPECT_LT((g[1].topRightCorner<3, 1>() - second).norm(), 1e-14);
  EXPECT_LT((g[2].topRightCorner<3, 1>() - third).norm(), 1e-14);
  EXPECT_LT((g[2].topLeftCorner<3, 3>() - aboutZ(a + b + c).toRotationMatrix()).norm(), 1e-14);
  // A translation override moves the joint and everything below it.
  pose.joints[1].translation = Eigen::Vector3d(3, 0, 0);
  const JointTransforms g2 = globalJointTransforms(s, pose);
  EXPECT_LT((g2[2].topRightCorner<3, 1>() - (base + 3.0 * Eigen::Vector3d(std::cos(a), std::sin(a), 0) +
                                             1.5 * Eigen::Vector3d(std::cos(a + b), std::sin(a + b), 0)))
                .norm(),
            1e-14);
}

TEST(ForwardKinematics, RestPoseReproducesRestTransformsAndIdentitySkinning) {
  const mesh::Skeleton s = planarChain();
  const JointTransforms g = globalJointTransforms(s, restPose(s));
  const auto rest = mesh::jointGlobalRestTransforms(s);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(g[j], rest[j]);  // same association order: bit for bit
  for (const auto& k : skinningMatrices(s, restPose(s))) EXPECT_TRUE(k.isIdentity(1e-14));
  EXPECT_THROW(globalJointTransforms(s, Pose{}), InvalidPoseInput);
}

// Float32 inverse bind matrices (as a glTF file stores them) leave the rest pose off by float
// precision; refined, the rest skinning is the identity to double precision. A joint bound in
// another pose keeps its matrix.
TEST(ForwardKinematics, FloatInverseBindMatricesAreRefinedToTheRestPoseOthersKept) {
  mesh::Skeleton s = planarChain();
  for (auto& joint : s.joints) joint.inverse_bind = joint.inverse_bind.cast<float>().cast<double>();
  Eigen::Matrix4d other_pose = s.joints[2].inverse_bind;
  other_pose(0, 3) += 1e-3;  // bound 1 mm off along x: a real bind pose, not a rounding
  s.joints[2].inverse_bind = other_pose;
  double before = 0;
  for (const auto& k : skinningMatrices(s, restPose(s)))
    before = std::max(before, (k - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff());
  EXPECT_GT(before, 1e-9);
  EXPECT_EQ(mesh::refineInverseBindMatrices(s), 2);
  const auto k = skinningMatrices(s, restPose(s));
  EXPECT_TRUE(k[0].isIdentity(1e-14));
  EXPECT_TRUE(k[1].isIdentity(1e-14));
  EXPECT_EQ(s.joints[2].inverse_bind, other_pose);
  EXPECT_EQ(mesh::refineInverseBindMatrices(s), 0);  // nothing left to refine
}

TEST(ForwardKinematics, RotateJointIsAboutTheParentFrameAxis) {
  const mesh::Skeleton s = planarChain();
  Pose pose = restPose(s);
  rotateJoint(pose, s, 0, Eigen::Vector3d(0, 0, 2), 0.3);  // axis need not be unit
  EXPECT_TRUE(pose.joints[0].rotation->isApprox(aboutZ(0.7), 1e-14));
  EXPECT_THROW_WITH(rotateJoint(pose, s, 0, Eigen::Vector3d::Zero(), 0.3), InvalidPoseInput, "axis");
  EXPECT_THROW_WITH(rotateJoint(pose, s, 5, Eigen::Vector3d::UnitZ(), 0.3), InvalidPoseInput, "5");
}

TEST(ForwardKinematics, RotateJointsRigidlyMovesTheSetAsOneBody) {
  const mesh::Skeleton s = planarChain();
  Pose pose = restPose(s);
  const Eigen::Vector3d pivot(1, 1, 0), axis(0.2, 0.3, 1);
  const double angle = 0.8;
  const JointTransforms before = globalJointTransforms(s, pose);
  rotateJointsRigidly(pose, s, {1, 2}, pivot, axis, angle);
  const JointTransforms after = globalJointTransforms(s, pose);
  Eigen::Matrix4d rot = Eigen::Matrix4d::Identity();
  rot.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  rot.topRightCorner<3, 1>() = pivot - rot.topLeftCorner<3, 3>() * pivot;
  EXPECT_TRUE(after[0].isApprox(before[0], 1e-14));
  EXPECT_LT((after[1] - rot * before[1]).norm(), 1e-13);
  EXPECT_LT((after[2] - rot * before[2]).norm(), 1e-13);
}

// Bones along +z of each joint frame, flexion axis x: flexing joint k by theta moves the joints
// after it on the circle about joint k's x axis, towards -y.
TEST(ForwardKinematics, FlexJointChainCurlsTowardsMinusYAboutEachJointsX) {
  mesh::RestTransform second, third;
  second.translation = Eigen::Vector3d(0, 0, 2);
  third.translation = Eigen::Vector3d(0, 0, 1);
  const mesh::Skeleton s = mesh::makeSkeleton({{"root", -1, {}}, {"second", 0, second}, {"third", 1, third}});
  Pose pose = restPose(s);
  const double theta = 0.6, phi = 0.9;
  flexJointChain(pose, s, {0, 1, 2}, {theta, phi});
  const JointTransforms g = globalJointTransforms(s, pose);
  const Eigen::Vector3d p1 = g[1].topRightCorner<3, 1>(), p2 = g[2].topRightCorner<3, 1>();
  // Joint 1 at 2 (0, -sin theta, cos theta); joint 2 one further along the direction turned by theta + phi.
  EXPECT_LT((p1 - 2 * Eigen::Vector3d(0, -std::sin(theta), std::cos(theta))).norm(), 1e-12);
  EXPECT_LT((p2 - p1 - Eigen::Vector3d(0, -std::sin(theta + phi), std::cos(theta + phi))).norm(), 1e-12);
  Pose extended = restPose(s);
  flexJointChain(extended, s, {0, 1, 2}, {-theta, 0.0});  // a negative angle extends
  EXPECT_GT(globalJointTransforms(s, extended)[1](1, 3), 0);
  EXPECT_THROW_WITH(flexJointChain(pose, s, {0, 1, 2}, {0.1}), InvalidPoseInput, "1 angles for a chain of 3");
  EXPECT_THROW_WITH(flexJointChain(pose, s, {0, 1, 2}, {0.1, NAN}), InvalidPoseInput, "angle 1");
  EXPECT_THROW_WITH(flexJointChain(pose, s, {0, 7}, {0.1}), InvalidPoseInput, "7");
}

TEST(LinearBlendSkinning, BindPoseGivesRestPositions) {
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  const mesh::TriangleMesh skinned = skinMesh(finger.mesh, skinningMatrices(finger.skeleton, restPose(finger.skeleton)));
  EXPECT_LT((skinned.positions - finger.mesh.positions).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((skinned.normals - finger.mesh.normals).cwiseAbs().maxCoeff(), 1e-12);
  const mesh::TriangleMesh dq =
      skinMesh(finger.mesh, skinningMatrices(finger.skeleton, restPose(finger.skeleton)), {SkinningMethod::DualQuaternion});
  EXPECT_LT((dq.positions - finger.mesh.positions).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LinearBlendSkinning, AgreesWithDqsOnSingleInfluenceVertices) {
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  const mesh::Skeleton& s = finger.skeleton;
  Pose pose = restPose(s);
  rotateJoint(pose, s, 1, Eigen::Vector3d(1, 0, 0.3), 1.1);
  rotateJoint(pose, s, 2, Eigen::Vector3d(1, 0.2, 0), 0.9);
  pose.joints[0].translation = Eigen::Vector3d(0.01, -0.02, 0.03);
  rotateJoint(pose, s, 0, Eigen::Vector3d(0, 1, 1), 0.4);
  const JointTransforms k = skinningMatrices(s, pose);
  const mesh::TriangleMesh lbs = skinMesh(finger.mesh, k);
  const mesh::TriangleMesh dqs = skinMesh(finger.mesh, k, {SkinningMethod::DualQuaternion});
  int single = 0, blended_differ = 0;
  for (int v = 0; v < finger.mesh.vertexCount(); ++v) {
    if (finger.mesh.weights.row(v).maxCoeff() == 1.0) {
      ++single;
      EXPECT_LT((lbs.positions.row(v) - dqs.positions.row(v)).norm(), 1e-15) << v;
      EXPECT_LT((lbs.normals.row(v) - dqs.normals.row(v)).norm(), 1e-14) << v;
    } else if ((lbs.positions.row(v) - dqs.positions.row(v)).norm() > 1e-6) {
      ++blended_differ;
    }
  }
  EXPECT_GT(single, 100);
  EXPECT_GT(blended_differ, 10);  // and they do differ where bones blend
}

// The LBS blend M = (I + R) / 2 of a 90 degree bend scales in-plane offsets by cos(45 deg).
TEST(LinearBlendSkinning, NinetyDegreeBendShortensBlendedOffsetDqsKeepsIt) {
  const mesh::Skeleton s = test::twoBoneSkeleton();
  Pose pose = restPose(s);
  rotateJoint(pose, s, 1, Eigen::Vector3d::UnitZ(), kPi / 2);
  const JointTransforms k = skinningMatrices(s, pose);
  const double delta = 1e-3;
  mesh::Positions p(4, 3);
  p << 0, 1, 0, delta, 1, 0,  // the joint and an offset in the bend plane
      0, 1, 0, 0, 1, delta;   // an offset along the bend axis
  mesh::Normals no_normals;
  mesh::JointIndices j = mesh::JointIndices::Zero(4, 4);
  j.col(1).setOnes();
  mesh::JointWeights w = mesh::JointWeights::Zero(4, 4);
  w.col(0).setConstant(0.5);
  w.col(1).setConstant(0.5);
  mesh::Positions lbs, dqs;
  mesh::Normals n_out;
  linearBlendSkinning(p, no_normals, j, w, k, lbs, n_out);
  dualQuaternionSkinning(p, no_normals, j, w, k, dqs, n_out);
  const double lbs_ratio = (lbs.row(1) - lbs.row(0)).norm() / delta;
  const double dqs_ratio = (dqs.row(1) - dqs.row(0)).norm() / delta;
  EXPECT_NEAR(lbs_ratio, std::cos(kPi / 4), 1e-12);  // 29.3% shorter
  EXPECT_NEAR(dqs_ratio, 1.0, 1e-12);
  EXPECT_NEAR((lbs.row(3) - lbs.row(2)).norm() / delta, 1.0, 1e-12);  // along the axis: no loss
  std::cout << "[ measured ] 90 degree bend, 50/50 weights: LBS keeps " << lbs_ratio << " of a rest offset, DQS " << dqs_ratio
            << "\n";
}

TEST(LinearBlendSkinning, NormalsUseTheInverseTranspose) {
  // A non-uniform scale skinning matrix: normals must stay perpendicular to skinned tangents.
  JointTransforms k(1, Eigen::Matrix4d::Identity());
  k[0].topLeftCorner<3, 3>() = Eigen::Vector3d(2, 1, 0.5).asDiagonal();
  mesh::Positions p(1, 3);
  p << 1, 2, 3;
  mesh::Normals n(1, 3);
  n << Eigen::RowVector3d(1, 1, 0).normalized();
  const Eigen::Vector3d tangent(1, -1, 0);  // perpendicular to n
  mesh::Positions out_p;
  mesh::Normals out_n;
  linearBlendSkinning(p, n, mesh::JointIndices::Zero(1, 4), mesh::JointWeights::Constant(1, 4, 0.25), k, out_p, out_n);
  EXPECT_NEAR(out_n.row(0).norm(), 1.0, 1e-15);
  EXPECT_NEAR(out_n.row(0).dot(k[0].topLeftCorner<3, 3>() * tangent), 0.0, 1e-15);
  EXPECT_THROW_WITH(
      dualQuaternionSkinning(p, n, mesh::JointIndices::Zero(1, 4), mesh::JointWeights::Constant(1, 4, 0.25), k, out_p, out_n),
      InvalidPoseInput, "joint 0", "not rigid");
}

TEST(LinearBlendSkinning, RejectsBadShapesAndIndices) {
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  const JointTransforms k = skinningMatrices(finger.skeleton, restPose(finger.skeleton));
  mesh::Positions p;
  mesh::Normals n;
  mesh::JointIndices bad = finger.mesh.joints;
  bad(7, 2) = 3;
  EXPECT_THROW_WITH(linearBlendSkinning(finger.mesh.positions, finger.mesh.normals, bad, finger.mesh.weights, k, p, n),
                    InvalidPoseInput, "vertex 7", "joint 3");
  bad(7, 2) = -1;
  EXPECT_THROW_WITH(dualQuaternionSkinning(finger.mesh.positions, finger.mesh.normals, bad, finger.mesh.weights, k, p, n),
                    InvalidPoseInput, "vertex 7", "joint -1");
  EXPECT_THROW_WITH(linearBlendSkinning(finger.mesh.positions, finger.mesh.normals, finger.mesh.joints,
                                        finger.mesh.weights.topRows(3), k, p, n),
                    InvalidPoseInput, "weights");
  mesh::TriangleMesh unskinned = finger.mesh;
  unskinned.joints.resize(0, 4);
  unskinned.weights.resize(0, 4);
  EXPECT_THROW_WITH(skinMesh(unskinned, k), InvalidPoseInput, "no skin");
}
