#include "furrow/nodes/wrinkle_driver.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/animation/forward_kinematics.h>
#include <furrow/profile/joint_shrink.h>
#include <furrow/region/wrinkle_lines.h>

namespace furrow::nodes {

using graph::Int;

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
  t.doc(
      "Skin shrink ratio S of every wrinkle line from the bend of its joint against its parent "
      "joint at the current pose (the jointAngleDriver of each line, fed by skeleton and pose).");
  t.objectInput(Plugs::lineSet).doc("Lines with their joints (wrinkleLines.lineSet).");
  t.objectInput(Plugs::skeleton).doc("The skeleton.");
  t.objectInput(Plugs::pose).doc("The current pose (pose.pose).");
  t.input(Plugs::mode, "ratio")
      .choices({"ratio", "arcLength"})
      .doc("ratio: S = beta'/beta on the point's side; arcLength: S = 1 -/+ d theta / width.");
  t.input(Plugs::measure, "swing")
      .choices({"swing", "axisAngle"})
      .doc("swing: ignore twist about the bone; axisAngle: the whole relative rotation.");
  t.input(Plugs::width, 0.0).minimum(0.0).doc("arcLength mode: skin region width (model units); 0 = each line's 2 A.");
  t.output(Plugs::shrink).doc("S per line (mean over its points).");
  t.output(Plugs::angle).doc("Bend angle per line (radians).");
  t.output(Plugs::side).doc("Per line: 1 inner (flexion) side, -1 outer, 0 straight or undriven.");
  t.affects({Plugs::lineSet, Plugs::skeleton, Plugs::pose, Plugs::mode, Plugs::measure, Plugs::width},
            {Plugs::shrink, Plugs::angle, Plugs::side});
}

void WrinkleDriver::compute(graph::ComputeContext& c) const {
  auto lines = c.get(Plugs::lineSet);
  auto skeleton = c.get(Plugs::skeleton);
  auto pose = c.get(Plugs::pose);
  const mesh::Skeleton& s = skeleton->skeleton;
  if (pose->pose.joints.size() != s.joints.size())
    throw std::invalid_argument("input 'pose' belongs to a skeleton of " + std::to_string(pose->pose.joints.size()) +
                                " joints, input 'skeleton' has " + std::to_string(s.jointCount()));
  const auto rest = mesh::jointGlobalRestTransforms(s);
  const auto current = animation::globalJointTransforms(s, pose->pose);
  profile::JointShrinkOptions options;
  options.mode = c.get(Plugs::mode) == "arcLength" ? profile::ShrinkMode::arc_length : profile::ShrinkMode::angle_ratio;
  options.bend.measure = c.get(Plugs::measure) == "axisAngle" ? profile::BendMeasure::axis_angle : profile::BendMeasure::swing;
  const double width = c.get(Plugs::width);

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
      throw std::invalid_argument("line '" + line.name +
                                  "': the line set has no rest points (connect a base mesh to wrinkleLines.mesh)");
    profile::JointTransforms transforms{rigid(rest[static_cast<size_t>(parent)]), rigid(rest[static_cast<size_t>(joint)]),
                                        rigid(current[static_cast<size_t>(parent)]), rigid(current[static_cast<size_t>(joint)])};
    options.region_width = width > 0 ? width : 2.0 * region::reachModel(line);
    profile::JointShrink result;
    try {
      result = profile::jointShrinkRatios(transforms, lines->restPoints[l], options);
    } catch (const std::exception& e) { throw std::invalid_argument("line '" + line.name + "': " + e.what()); }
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
  c.set(Plugs::shrink, std::move(shrink));
  c.set(Plugs::angle, std::move(angle));
  c.set(Plugs::side, std::move(side));
}

FURROW_BUILTIN_NODE(WrinkleDriver, "wrinkleDriver", 1)

}  // namespace furrow::nodes
