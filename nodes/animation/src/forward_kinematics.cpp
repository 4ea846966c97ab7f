#include "furrow/animation/forward_kinematics.h"

#include "furrow/animation/errors.h"

namespace furrow::animation {

void globalJointTransforms(const mesh::Skeleton& skeleton, const Pose& pose, JointTransforms& global) {
  if (pose.joints.size() != skeleton.joints.size())
    throw InvalidPoseInput("forward kinematics: pose has " + std::to_string(pose.joints.size()) + " joints, the skeleton " +
                           std::to_string(skeleton.joints.size()));
  global.resize(skeleton.joints.size());
  for (int j : skeleton.topological_order) {
    const mesh::Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    const Eigen::Matrix4d local = poseLocalTransform(joint, pose.joints[static_cast<size_t>(j)]);
    // Same association as mesh::jointGlobalRestTransforms, so the rest pose reproduces it bit for bit.
    const Eigen::Matrix4d base = joint.parent >= 0 ? global[static_cast<size_t>(joint.parent)] : Eigen::Matrix4d::Identity();
    global[static_cast<size_t>(j)] = base * joint.parent_offset * local;
  }
}

JointTransforms globalJointTransforms(const mesh::Skeleton& skeleton, const Pose& pose) {
  JointTransforms global;
  globalJointTransforms(skeleton, pose, global);
  return global;
}

void skinningMatrices(const mesh::Skeleton& skeleton, const JointTransforms& global, JointTransforms& skinning) {
  if (global.size() != skeleton.joints.size())
    throw InvalidPoseInput("skinning matrices: " + std::to_string(global.size()) + " global transforms for " +
                           std::to_string(skeleton.joints.size()) + " joints");
  skinning.resize(global.size());
  for (size_t j = 0; j < global.size(); ++j) skinning[j].noalias() = global[j] * skeleton.joints[j].inverse_bind;
}

JointTransforms skinningMatrices(const mesh::Skeleton& skeleton, const Pose& pose) {
  JointTransforms skinning;
  skinningMatrices(skeleton, globalJointTransforms(skeleton, pose), skinning);
  return skinning;
}

}  // namespace furrow::animation
