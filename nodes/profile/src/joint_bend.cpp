#include "furrow/profile/joint_bend.h"

#include "validate.h"

#include <cmath>
#include <string>

namespace furrow::profile {
namespace {

// Below this bend (radians) the joint is at rest: what is left is the rounding of the transform
// products (~1e-16), and its axis is noise.
constexpr double kRestAngle = 1e-12;

Eigen::Matrix3d checkedRotation(const Eigen::Isometry3d& transform, const char* name) {
  if (!transform.matrix().allFinite())
    throw InvalidProfileInput(std::string("furrow::profile: transform ") + name + " has non-finite entries");
  const Eigen::Matrix3d rotation = transform.linear();
  const double error = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > 1e-6 || rotation.determinant() < 0.0)
    detail::fail(std::string("transform ") + name + " must be rigid: rotation part not orthonormal with det +1 (max |R^T R - I|)",
                 error);
  return rotation;
}

}  // namespace

JointBend measureJointBend(const JointTransforms& transforms, const JointBendOptions& options) {
  const Eigen::Matrix3d parent_rest = checkedRotation(transforms.parent_rest, "parent_rest");
  const Eigen::Matrix3d joint_rest = checkedRotation(transforms.joint_rest, "joint_rest");
  const Eigen::Matrix3d parent_current = checkedRotation(transforms.parent_current, "parent_current");
  const Eigen::Matrix3d joint_current = checkedRotation(transforms.joint_current, "joint_current");

  JointBend bend;
  bend.centre = transforms.joint_rest.translation();
  if (options.child_bone_axis) {
    const Eigen::Vector3d& local = *options.child_bone_axis;
    if (!local.allFinite() || !(local.norm() > 0.0))
      detail::fail("child_bone_axis must be finite and non-zero (norm)", local.norm());
    bend.bone_axis = (joint_rest * local).normalized();
  } else {
    const Eigen::Vector3d bone = bend.centre - transforms.parent_rest.translation();
    const double scale = std::max({1.0, bend.centre.norm(), transforms.parent_rest.translation().norm()});
    if (!(bone.norm() > 1e-12 * scale))
      detail::fail("parent and joint rest positions coincide: set child_bone_axis (distance)", bone.norm());
    bend.bone_axis = bone.normalized();
  }
  bend.relative_rotation = parent_rest * parent_current.transpose() * joint_current * joint_rest.transpose();
  const Eigen::Vector3d& u = bend.bone_axis;

  if (options.measure == BendMeasure::swing) {
    const Eigen::Vector3d swung = bend.relative_rotation * u;
    const Eigen::Vector3d cross = u.cross(swung);
    const double sine = cross.norm(), cosine = u.dot(swung);
    if (sine <= 1e-12 && cosine < 0.0)
      detail::fail("child bone folded back onto the parent: bend axis undefined (u . Du)", cosine);
    const double angle = std::atan2(sine, cosine);
    if (angle <= kRestAngle) return bend;
    bend.angle = angle;
    bend.axis = cross / sine;
  } else {
    const Eigen::AngleAxisd angle_axis(bend.relative_rotation);
    if (angle_axis.angle() <= kRestAngle) return bend;
    bend.angle = angle_axis.angle();
    bend.axis = angle_axis.axis().normalized();
  }
  const Eigen::Vector3d towards = bend.axis.cross(u);
  if (towards.norm() > 1e-12) bend.swing_direction = towards.normalized();
  return bend;
}

}  // namespace furrow::profile
