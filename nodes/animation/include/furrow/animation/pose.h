#pragma once
// A pose of a skeleton: per joint, a local rotation and/or translation that replaces the joint
// node's rest value (glTF animation-channel semantics: the value is the node's new local TRS
// component, not a delta from rest). Scale always stays at rest.

#include "furrow/mesh/skeleton.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace furrow::animation {

/// One joint's override. An empty component keeps the rest value (Joint::rest_local).
struct JointPose {
  std::optional<Eigen::Quaterniond> rotation;  ///< unit quaternion, joint frame -> scene-graph parent frame
  std::optional<Eigen::Vector3d> translation;  ///< model units, in the scene-graph parent's frame
};

/// joints[j] belongs to Skeleton::joints[j]; size == skeleton.jointCount().
struct Pose {
  std::vector<JointPose> joints;
};

/// The rest pose: jointCount() empty overrides. O(joints).
Pose restPose(const mesh::Skeleton& skeleton);

/// Joint index by exact name. Throws InvalidPoseInput "unknown joint 'name'" (with `context`
/// prepended if given) when the skeleton has none.
int requireJoint(const mesh::Skeleton& skeleton, const std::string& name, const std::string& context = {});

/// Checks that pose.joints has one entry per joint and every override is finite, with rotations
/// of unit length within `tolerance`. Throws InvalidPoseInput naming the joint.
void validatePose(const Pose& pose, const mesh::Skeleton& skeleton, double tolerance = 1e-6);

/// The joint's local transform T * R * S under the pose (rest values where not overridden).
Eigen::Matrix4d poseLocalTransform(const mesh::Joint& joint, const JointPose& joint_pose);

/// Building poses in code: rotates joint `joint` by `angle` radians (right-handed) about `axis`
/// given in its scene-graph parent's frame (the frame rest_local maps into), about the joint's own
/// origin: R_new = AngleAxis(angle, axis) * R_current, translation unchanged. R_current is the
/// pose's rotation if set, else the rest rotation. Its children follow through forward kinematics.
/// Errors: InvalidPoseInput for a joint out of range, a zero/non-finite axis or angle.
void rotateJoint(Pose& pose, const mesh::Skeleton& skeleton, int joint, const Eigen::Vector3d& axis, double angle);

/// Rotates a set of joints rigidly, as one body, by `angle` about the model-space line through
/// `pivot` with direction `axis`: each joint's global transform G becomes Rot * G. The overrides
/// of the listed joints are rewritten (rotation and translation) so that forward kinematics gives
/// exactly that, whatever the hierarchy; joints not listed keep their local transforms (so the
/// descendants of a listed joint that are not listed follow it, as usual).
/// This is how a finger curls in a flat rig such as the WebXR hand, whose joints are all children
/// of one root: rotate {proximal, intermediate, distal, tip} about the knuckle, and so on.
/// Errors: InvalidPoseInput for an index out of range, a zero/non-finite axis, pivot or angle.
/// Complexity O(joints).
void rotateJointsRigidly(Pose& pose, const mesh::Skeleton& skeleton, const std::vector<int>& joints, const Eigen::Vector3d& pivot,
                         const Eigen::Vector3d& axis, double angle);

/// Curls a chain of joints (proximal to tip) the way a finger flexes, whatever the hierarchy:
/// for k = 0, 1, ..., the joints from k on rotate rigidly (rotateJointsRigidly) by angles[k]
/// radians about joint k's posed x axis through its origin, in the sense that moves joint k + 1
/// towards joint k's -y side (the WebXR hand's joint frames: x the flexion axis, +y out of the back
/// of the hand); a negative angle extends. angles: one per joint but the last.
/// Errors: InvalidPoseInput for a joint out of range, angles of the wrong count or not finite, or
/// a joint that coincides with the next one (no bone to flex). O(chain x joints).
void flexJointChain(Pose& pose, const mesh::Skeleton& skeleton, const std::vector<int>& chain, const std::vector<double>& angles);

/// A joint's target in MODEL space (the skin's space, where joints' global transforms live):
/// its global rotation (without the rest scale) and / or the global position of its origin.
struct ModelSpaceJointPose {
  int joint = -1;
  std::optional<Eigen::Quaterniond> rotation;  ///< unit; unset = keep the joint's current global rotation
  std::optional<Eigen::Vector3d> translation;  ///< unset = keep its current global position
};

/// Rewrites the local overrides of the targeted joints so that forward kinematics puts each at
/// its model-space target, whatever the hierarchy: joints are visited parents first, each
/// target's local = (G(parent) parent_offset)^-1 [R t] (scale stays at rest); joints not targeted
/// keep their local transforms and so follow their parents. This is how a host that knows world
/// (armature-space) bone matrices sets a pose. Errors: InvalidPoseInput for a joint out of range,
/// a duplicate target, a non-finite or non-unit value, a pose of the wrong size. O(joints).
void setModelSpaceJoints(Pose& pose, const mesh::Skeleton& skeleton, const std::vector<ModelSpaceJointPose>& targets);

}  // namespace furrow::animation
