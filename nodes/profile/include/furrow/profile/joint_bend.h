#pragma once
// The bend of one joint relative to its rest pose, as a single rotation about an arbitrary axis
// (paper §4.2; docs/method.md#joint-driver). Never Euler angles: they pop at ball joints.
//
// From world (model-space) transforms of the joint and of its parent, at rest and now, the
// rotation of the child bone relative to the parent bone, expressed in rest space:
//   D = R_parent_rest R_parent_current^T R_joint_current R_joint_rest^T
// (moving the whole chain rigidly gives D = I). Two ways to read D as one bend:
//   swing (default): the swing of a swing-twist split about the child bone axis u, i.e. the
//     shortest rotation taking u to D u: angle = atan2(|u x Du|, u . Du), axis = u x Du / |u x Du|.
//     Twist about the bone does not bend the skin and is ignored.
//   axis_angle: the axis-angle of D itself (twist included in the angle).
// The child bone axis u at rest is the direction parent -> joint at rest (the child continues the
// parent: the straight rest pose of docs/method.md#joint-driver), or a given axis in the joint's
// local frame.
// A bend below 1e-12 rad (the rounding of the transform products at the rest pose) is reported as
// angle 0 with no axis. swing_direction = normalise(axis x u) is the way the child bone swings: a point p is on the
// inner (flexion) side when (p - centre) . swing_direction > 0 (joint_shrink.h).
//
// Inputs: JointTransforms (rigid transforms, model units), JointBendOptions.
// Outputs: JointBend, all vectors in rest space; angle in radians in [0, pi].
// Errors: InvalidProfileInput naming the transform or option: non-finite entries, a rotation part
//   that is not a rotation (|R^T R - I| > 1e-6 or det < 0), parent and joint at the same rest
//   position without a child_bone_axis, a zero or non-finite child_bone_axis, or (swing) a bone
//   folded back by 180 degrees, where the bend axis is undefined.
// Complexity: O(1).
#include <Eigen/Geometry>

#include <optional>

namespace furrow::profile {

/// World transforms of a joint and its parent, at the rest (bind) pose and at the current pose.
struct JointTransforms {
  Eigen::Isometry3d parent_rest = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d joint_rest = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d parent_current = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d joint_current = Eigen::Isometry3d::Identity();
};

enum class BendMeasure { swing, axis_angle };

struct JointBendOptions {
  BendMeasure measure = BendMeasure::swing;
  /// Child bone direction in the joint's local frame; default: parent -> joint at rest.
  std::optional<Eigen::Vector3d> child_bone_axis;
};

struct JointBend {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();      ///< Joint origin at rest (model units).
  Eigen::Vector3d bone_axis = Eigen::Vector3d::UnitX();  ///< Unit child bone direction u at rest.
  double angle = 0.0;                                    ///< theta in [0, pi] (radians).
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();        ///< Unit bend axis; zero when angle = 0.
  /// Unit direction the child bone swings towards; zero when there is no bend or (axis_angle) the
  /// rotation is a pure twist about u.
  Eigen::Vector3d swing_direction = Eigen::Vector3d::Zero();
  Eigen::Matrix3d relative_rotation = Eigen::Matrix3d::Identity();  ///< D (rest space).
};

JointBend measureJointBend(const JointTransforms& transforms, const JointBendOptions& options = {});

}  // namespace furrow::profile
