#include "furrow/animation/pose.h"

#include "furrow/animation/errors.h"
#include "furrow/animation/forward_kinematics.h"

#include <cmath>
#include <sstream>

namespace furrow::animation {
namespace {

std::string jointLabel(const mesh::Skeleton& s, int j) {
  return "joint " + std::to_string(j) + " ('" + s.joints[static_cast<size_t>(j)].name + "')";
}

void requireIndex(const mesh::Skeleton& s, int j, const char* who) {
  if (j < 0 || j >= s.jointCount())
    throw InvalidPoseInput(std::string(who) + ": joint index " + std::to_string(j) + " outside [0, " +
                           std::to_string(s.jointCount()) + ")");
}

Eigen::Vector3d requireAxis(const Eigen::Vector3d& axis, double angle, const char* who) {
  if (!axis.allFinite() || !(axis.norm() > 0.0)) {
    std::ostringstream m;
    m << who << ": rotation axis must be finite and non-zero (got " << axis.transpose() << ")";
    throw InvalidPoseInput(m.str());
  }
  if (!std::isfinite(angle)) throw InvalidPoseInput(std::string(who) + ": angle must be finite");
  return axis.normalized();
}

}  // namespace

Pose restPose(const mesh::Skeleton& skeleton) {
  Pose pose;
  pose.joints.resize(static_cast<size_t>(skeleton.jointCount()));
  return pose;
}

int requireJoint(const mesh::Skeleton& skeleton, const std::string& name, const std::string& context) {
  const int j = skeleton.findJoint(name);
  if (j < 0) throw InvalidPoseInput((context.empty() ? "" : context + ": ") + "unknown joint '" + name + "'");
  return j;
}

void validatePose(const Pose& pose, const mesh::Skeleton& skeleton, double tolerance) {
  if (pose.joints.size() != skeleton.joints.size())
    throw InvalidPoseInput("pose has " + std::to_string(pose.joints.size()) + " joints, the skeleton " +
                           std::to_string(skeleton.joints.size()));
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const JointPose& jp = pose.joints[static_cast<size_t>(j)];
    if (jp.rotation) {
      const double n = jp.rotation->norm();
      if (!jp.rotation->coeffs().allFinite() || !(std::abs(n - 1.0) <= tolerance)) {
        std::ostringstream m;
        m << jointLabel(skeleton, j) << ": rotation is not a unit quaternion (x y z w = " << jp.rotation->coeffs().transpose()
          << ", |q| = " << n << ")";
        throw InvalidPoseInput(m.str());
      }
    }
    if (jp.translation && !jp.translation->allFinite())
      throw InvalidPoseInput(jointLabel(skeleton, j) + ": translation is not finite");
  }
}

Eigen::Matrix4d poseLocalTransform(const mesh::Joint& joint, const JointPose& jp) {
  if (!jp.rotation && !jp.translation) return joint.rest_local.matrix();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const Eigen::Quaterniond& q = jp.rotation ? *jp.rotation : joint.rest_local.rotation;
  m.topLeftCorner<3, 3>() = q.toRotationMatrix() * joint.rest_local.scale.asDiagonal();
  m.topRightCorner<3, 1>() = jp.translation ? *jp.translation : joint.rest_local.translation;
  return m;
}

void rotateJoint(Pose& pose, const mesh::Skeleton& skeleton, int joint, const Eigen::Vector3d& axis, double angle) {
  requireIndex(skeleton, joint, "rotateJoint");
  const Eigen::Vector3d unit = requireAxis(axis, angle, "rotateJoint");
  if (pose.joints.size() != skeleton.joints.size()) throw InvalidPoseInput("rotateJoint: pose has the wrong size");
  JointPose& jp = pose.joints[static_cast<size_t>(joint)];
  const Eigen::Quaterniond current = jp.rotation ? *jp.rotation : skeleton.joints[static_cast<size_t>(joint)].rest_local.rotation;
  jp.rotation = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, unit)) * current).normalized();
}

void rotateJointsRigidly(Pose& pose, const mesh::Skeleton& skeleton, const std::vector<int>& joints, const Eigen::Vector3d& pivot,
                         const Eigen::Vector3d& axis, double angle) {
  const Eigen::Vector3d unit = requireAxis(axis, angle, "rotateJointsRigidly");
  if (!pivot.allFinite()) throw InvalidPoseInput("rotateJointsRigidly: pivot must be finite");
  if (pose.joints.size() != skeleton.joints.size()) throw InvalidPoseInput("rotateJointsRigidly: pose has the wrong size");
  std::vector<char> moved(skeleton.joints.size(), 0);
  for (int j : joints) {
    requireIndex(skeleton, j, "rotateJointsRigidly");
    moved[static_cast<size_t>(j)] = 1;
  }
  Eigen::Matrix4d rot = Eigen::Matrix4d::Identity();
  rot.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, unit).toRotationMatrix();
  rot.topRightCorner<3, 1>() = pivot - rot.topLeftCorner<3, 3>() * pivot;
  const JointTransforms before = globalJointTransforms(skeleton, pose);
  JointTransforms after = before;
  for (int j : skeleton.topological_order)
    if (moved[static_cast<size_t>(j)]) after[static_cast<size_t>(j)] = rot * before[static_cast<size_t>(j)];
  for (int j : skeleton.topological_order) {
    if (!moved[static_cast<size_t>(j)]) continue;
    const mesh::Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    const Eigen::Matrix4d base =
        (joint.parent >= 0 ? after[static_cast<size_t>(joint.parent)] : Eigen::Matrix4d::Identity()) * joint.parent_offset;
    const Eigen::Matrix4d local = base.inverse() * after[static_cast<size_t>(j)];
    const Eigen::Matrix3d r = local.topLeftCorner<3, 3>() * joint.rest_local.scale.cwiseInverse().asDiagonal();
    JointPose& jp = pose.joints[static_cast<size_t>(j)];
    jp.rotation = Eigen::Quaterniond(r).normalized();
    jp.translation = Eigen::Vector3d(local.topRightCorner<3, 1>());
  }
}

void flexJointChain(Pose& pose, const mesh::Skeleton& skeleton, const std::vector<int>& chain,
                    const std::vector<double>& angles) {
  if (angles.size() + 1 != chain.size())
    throw InvalidPoseInput("flexJointChain: " + std::to_string(angles.size()) + " angles for a chain of " +
                           std::to_string(chain.size()) + " joints (one per joint but the last)");
  for (int j : chain) requireIndex(skeleton, j, "flexJointChain");
  for (size_t k = 0; k < angles.size(); ++k) {
    if (!std::isfinite(angles[k])) throw InvalidPoseInput("flexJointChain: angle " + std::to_string(k) + " is not finite");
    const JointTransforms g = globalJointTransforms(skeleton, pose);
    const Eigen::Matrix4d& at = g[static_cast<size_t>(chain[k])];
    const Eigen::Vector3d origin = at.topRightCorner<3, 1>(), x = at.block<3, 1>(0, 0), flexing_side = -at.block<3, 1>(0, 1);
    const Eigen::Vector3d bone = g[static_cast<size_t>(chain[k + 1])].topRightCorner<3, 1>() - origin;
    if (!(bone.norm() > 0))
      throw InvalidPoseInput("flexJointChain: joint '" + skeleton.joints[static_cast<size_t>(chain[k + 1])].name +
                             "' coincides with '" + skeleton.joints[static_cast<size_t>(chain[k])].name + "'");
    const double sign = x.cross(bone).dot(flexing_side) > 0 ? 1.0 : -1.0;
    rotateJointsRigidly(pose, skeleton, std::vector<int>(chain.begin() + static_cast<long>(k), chain.end()), origin, x,
                        sign * angles[k]);
  }
}

void setModelSpaceJoints(Pose& pose, const mesh::Skeleton& skeleton, const std::vector<ModelSpaceJointPose>& targets) {
  if (pose.joints.size() != skeleton.joints.size()) throw InvalidPoseInput("setModelSpaceJoints: pose has the wrong size");
  std::vector<const ModelSpaceJointPose*> target(skeleton.joints.size(), nullptr);
  for (const ModelSpaceJointPose& t : targets) {
    requireIndex(skeleton, t.joint, "setModelSpaceJoints");
    const std::string& name = skeleton.joints[static_cast<size_t>(t.joint)].name;
    if (target[static_cast<size_t>(t.joint)]) throw InvalidPoseInput("setModelSpaceJoints: joint '" + name + "' is given twice");
    if (t.rotation && (!t.rotation->coeffs().allFinite() || std::abs(t.rotation->norm() - 1.0) > 1e-6))
      throw InvalidPoseInput("setModelSpaceJoints: joint '" + name + "': rotation is not a finite unit quaternion");
    if (t.translation && !t.translation->allFinite())
      throw InvalidPoseInput("setModelSpaceJoints: joint '" + name + "': translation is not finite");
    target[static_cast<size_t>(t.joint)] = &t;
  }
  JointTransforms global(skeleton.joints.size(), Eigen::Matrix4d::Identity());
  for (int j : skeleton.topological_order) {
    const mesh::Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    JointPose& jp = pose.joints[static_cast<size_t>(j)];
    const Eigen::Matrix4d base =
        (joint.parent >= 0 ? global[static_cast<size_t>(joint.parent)] : Eigen::Matrix4d::Identity()) * joint.parent_offset;
    if (const ModelSpaceJointPose* t = target[static_cast<size_t>(j)]) {
      const Eigen::Matrix4d current = base * poseLocalTransform(joint, jp);
      Eigen::Matrix4d wanted = Eigen::Matrix4d::Identity();
      wanted.topLeftCorner<3, 3>() =
          t->rotation ? t->rotation->toRotationMatrix()
                      : Eigen::Matrix3d(current.topLeftCorner<3, 3>() * joint.rest_local.scale.cwiseInverse().asDiagonal());
      wanted.topRightCorner<3, 1>() = t->translation ? *t->translation : Eigen::Vector3d(current.topRightCorner<3, 1>());
      const Eigen::Matrix4d local = base.inverse() * wanted;
      jp.rotation = Eigen::Quaterniond(Eigen::Matrix3d(local.topLeftCorner<3, 3>())).normalized();
      jp.translation = Eigen::Vector3d(local.topRightCorner<3, 1>());
    }
    global[static_cast<size_t>(j)] = base * poseLocalTransform(joint, jp);
  }
}

}  // namespace furrow::animation
