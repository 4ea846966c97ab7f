#include "furrow/nodes/wrinkle_driver.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/animation/forward_kinematics.h>
#include <furrow/profile/joint_shrink.h>
#include <furrow/region/wrinkle_lines.h>

namespace furrow::nodes {

using graph::Int;
using graph::ValueType;

namespace {

Eigen::Isometry3d rigid(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d iso;
  iso.matrix() = m;
  return iso;
}

int parentOf(const region::WrinkleLine& line, int joint, const mesh::Skeleton& s) {
  if (!line.parentJoint.empty()) {
    const int p = s.findJoint(line.parentJoint);
    if (p < 0) throw std::invalid_argument("line '" + line.name + "': unknown parentJoint '" + line.parentJoint + "'");
    return p;
  }
  const int p = s.joints[static_cast<size_t>(joint)].parent;
  if (p < 0) {
    throw std::invalid_argument("line '" + line.name + "': joint '" + line.joint +
                                "' has no parent joint in the skeleton (a flat rig?); give the line a \"parentJoint\"");
  }
  return p;
}

}  // namespace

void WrinkleDriver::declare(graph::NodeTypeBuilder& t) {
  t.doc("Skin shrink ratio S of every wrinkle line from the bend of its joint against its parent "
        "joint at the current pose (the jointAngleDriver of each line, fed by skeleton and pose).");
  t.objectInput("lineSet", std::string(LineSetObject::kTypeName)).doc("Lines with their joints (wrinkleLines.lineSet).");
  t.objectInput("skeleton", std::string(SkeletonObject::kTypeName)).doc("The skeleton.");
  t.objectInput("pose", std::string(PoseObject::kTypeName)).doc("The current pose (pose.pose).");
  t.input("mode", "ratio").choices({"ratio", "arcLength"})
      .doc("ratio: S = beta'/beta on the point's side; arcLength: S = 1 -/+ d theta / width.");
  t.input("measure", "swing").choices({"swing", "axisAngle"})
      .doc("swing: ignore twist about the bone; axisAngle: the whole relative rotation.");
  t.input("width", 0.0).minimum(0.0).doc("arcLength mode: skin region width (model units); 0 = each line's 2 A.");
  t.output("shrink", ValueType::DoubleArray).doc("S per line (mean over its points).");
  t.output("angle", ValueType::DoubleArray).doc("Bend angle per line (radians).");
  t.output("side", ValueType::IntArray).doc("Per line: 1 inner (flexion) side, -1 outer, 0 straight or undriven.");
  t.affects({"lineSet", "skeleton", "pose", "mode", "measure", "width"}, {"shrink", "angle", "side"});
}

void WrinkleDriver::compute(graph::ComputeContext& c) const {
  auto lines = c.getObject<LineSetObject>("lineSet");
  auto skeleton = c.getObject<SkeletonObject>("skeleton");
  auto pose = c.getObject<PoseObject>("pose");
  const mesh::Skeleton& s = skeleton->skeleton;
  if (pose->pose.joints.size() != s.joints.size())
    throw std::invalid_argument("input 'pose' belongs to a skeleton of " + std::to_string(pose->pose.joints.size()) +
                                " joints, input 'skeleton' has " + std::to_string(s.jointCount()));
  const auto rest = mesh::jointGlobalRestTransforms(s);
  const auto current = animation::globalJointTransforms(s, pose->pose);
  profile::JointShrinkOptions options;
  options.mode = c.get<std::string>("mode") == "arcLength" ? profile::ShrinkMode::arc_length
                                                          : profile::ShrinkMode::angle_ratio;
  options.bend.measure = c.get<std::string>("measure") == "axisAngle" ? profile::BendMeasure::axis_angle
                                                                     : profile::BendMeasure::swing;
  const double width = c.get<double>("width");

  const size_t n = lines->set.lines.size();
  std::vector<double> shrink(n, 1.0), angle(n, 0.0);
  std::vector<Int> side(n, 0);
  for (size_t l = 0; l < n; ++l) {
    const region::WrinkleLine& line = lines->set.lines[l];
    if (line.joint.empty()) continue;
    const int joint = s.findJoint(line.joint);
    if (joint < 0) throw std::invalid_argument("line '" + line.name + "': unknown joint '" + line.joint + "'");
    const int parent = parentOf(line, joint, s);
    if (lines->restPoints.size() != n)
      throw std::invalid_argument("line '" + line.name + "': the line set has no rest points (connect a base mesh to wrinkleLines.mesh)");
    profile::JointTransforms transforms{rigid(rest[static_cast<size_t>(parent)]), rigid(rest[static_cast<size_t>(joint)]),
                                        rigid(current[static_cast<size_t>(parent)]), rigid(current[static_cast<size_t>(joint)])};
    options.region_width = width > 0 ? width : 2.0 * region::reachModel(line);
    profile::JointShrink result;
    try {
      result = profile::jointShrinkRatios(transforms, lines->restPoints[l], options);
    } catch (const std::exception& e) {
      throw std::invalid_argument("line '" + line.name + "': " + e.what());
    }
    double sum = 0;
    int sides = 0;
    for (size_t k = 0; k < result.shrink.size(); ++k) {
      sum += result.shrink[k];
      sides += result.side[k] == profile::JointSide::inner ? 1 : result.side[k] == profile::JointSide::outer ? -1 : 0;
    }
    shrink[l] = sum / static_cast<double>(result.shrink.size());
    angle[l] = result.bend.angle;
    side[l] = (sides > 0) - (sides < 0);
  }
  c.set("shrink", std::move(shrink));
  c.set("angle", std::move(angle));
  c.set("side", std::move(side));
}

FURROW_BUILTIN_NODE(WrinkleDriver, "wrinkleDriver", 1)

}  // namespace furrow::nodes
