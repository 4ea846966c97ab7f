#pragma once
// Forward kinematics: model-space joint transforms for a pose, and the skinning matrices.

#include "furrow/animation/pose.h"
#include "furrow/mesh/skeleton.h"

#include <Eigen/Core>

#include <vector>

namespace furrow::animation {

/// Model-space transforms, one per joint (Skeleton::joints order).
using JointTransforms = std::vector<Eigen::Matrix4d>;

/// Global transform of every joint under the pose, in Skeleton::topological_order:
///   G(j) = G(parent(j)) * parent_offset(j) * poseLocalTransform(j)   (G(-1) = identity).
/// For the rest pose this equals mesh::jointGlobalRestTransforms.
/// Inputs: skeleton (consistent, see mesh::validateSkeleton), pose with jointCount() entries.
/// Output: `global` resized to jointCount() (no allocation when it already has that size).
/// Errors: InvalidPoseInput if pose.joints has the wrong size. The pose values are not validated
/// here (validatePose does; the pose readers already have). Complexity O(joints).
void globalJointTransforms(const mesh::Skeleton& skeleton, const Pose& pose, JointTransforms& global);
JointTransforms globalJointTransforms(const mesh::Skeleton& skeleton, const Pose& pose);

/// Skinning matrices K(j) = G(j) * inverse_bind(j): they map a bind-space (rest) vertex to its
/// posed model-space position; at the bind pose they are the identity (to the precision of the
/// stored inverse bind matrices). glTF ignores the skinned mesh node's own transform, so do we.
/// Errors: InvalidPoseInput if global.size() != jointCount(). Complexity O(joints).
void skinningMatrices(const mesh::Skeleton& skeleton, const JointTransforms& global, JointTransforms& skinning);
JointTransforms skinningMatrices(const mesh::Skeleton& skeleton, const Pose& pose);

}  // namespace furrow::animation
