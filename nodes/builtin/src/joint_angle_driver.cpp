#include "furrow/nodes/joint_angle_driver.h"

#include "registration.h"

#include <furrow/profile/joint_shrink.h>

namespace furrow::nodes {

using graph::Int;
using graph::Mat4;
using graph::Vec3;

namespace {

// The transform on input `plug`, which must be affine.
Eigen::Isometry3d rigid(graph::ComputeContext& c, const graph::Input<Mat4>& plug) {
  const Mat4& m = c.get(plug);
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw std::invalid_argument("input '" + std::string(plug.name) + "' is not an affine transform (bottom row must be 0 0 0 1)");
  }
  Eigen::Isometry3d iso;
  iso.matrix() = m;
  return iso;
}

}  // namespace

void JointAngleDriver::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "Skin shrink ratio S at each wrinkle point from the bend of one joint, taken as one "
      "rotation about an arbitrary axis (never Euler angles).");
  t.input(Plugs::parentRest, Mat4(Mat4::Identity())).doc("Parent joint's world transform at rest.");
  t.input(Plugs::jointRest, Mat4(Mat4::Identity())).doc("Joint's world transform at rest.");
  t.input(Plugs::parentCurrent, Mat4(Mat4::Identity())).doc("Parent joint's world transform now.");
  t.input(Plugs::jointCurrent, Mat4(Mat4::Identity())).doc("Joint's world transform now.");
  t.input(Plugs::points, std::vector<Vec3>{}).doc("Wrinkle points in rest space (model units).");
  t.input(Plugs::mode, "ratio")
      .choices({"ratio", "arcLength"})
      .doc("ratio: S = beta'/beta on the point's side; arcLength: S = 1 -/+ d theta / width.");
  t.input(Plugs::width, 0.0).minimum(0.0).doc("Width of the skin region across the line (arcLength mode).");
  t.input(Plugs::measure, "swing")
      .choices({"swing", "axisAngle"})
      .doc("swing: ignore twist about the bone; axisAngle: the whole relative rotation.");
  t.input(Plugs::childBoneAxis, Vec3(Vec3::Zero()))
      .doc("Bone direction in the joint's local frame; zero = from the parent to the joint at rest.");
  t.output(Plugs::shrink).doc("S per point.");
  t.output(Plugs::side).doc("1 inner (flexion) side, -1 outer, 0 on the axis.");
  t.output(Plugs::angle).doc("Bend angle theta (radians).");
  t.output(Plugs::axis).doc("Bend axis (rest space); zero when straight.");
  t.affects({Plugs::parentRest, Plugs::jointRest, Plugs::parentCurrent, Plugs::jointCurrent, Plugs::points, Plugs::mode,
             Plugs::width, Plugs::measure, Plugs::childBoneAxis},
            {Plugs::shrink, Plugs::side, Plugs::angle, Plugs::axis});
}

void JointAngleDriver::compute(graph::ComputeContext& c) const {
  profile::JointTransforms transforms;
  transforms.parent_rest = rigid(c, Plugs::parentRest);
  transforms.joint_rest = rigid(c, Plugs::jointRest);
  transforms.parent_current = rigid(c, Plugs::parentCurrent);
  transforms.joint_current = rigid(c, Plugs::jointCurrent);
  profile::JointShrinkOptions options;
  options.mode = c.get(Plugs::mode) == "arcLength" ? profile::ShrinkMode::arc_length : profile::ShrinkMode::angle_ratio;
  options.region_width = c.get(Plugs::width);
  options.bend.measure = c.get(Plugs::measure) == "axisAngle" ? profile::BendMeasure::axis_angle : profile::BendMeasure::swing;
  if (const Vec3& axis = c.get(Plugs::childBoneAxis); axis != Vec3::Zero()) options.bend.child_bone_axis = axis;

  const profile::JointShrink result = profile::jointShrinkRatios(transforms, c.get(Plugs::points), options);
  std::vector<Int> side;
  side.reserve(result.side.size());
  for (auto s : result.side) side.push_back(s == profile::JointSide::inner ? 1 : s == profile::JointSide::outer ? -1 : 0);
  c.set(Plugs::shrink, result.shrink);
  c.set(Plugs::side, std::move(side));
  c.set(Plugs::angle, result.bend.angle);
  c.set(Plugs::axis, Vec3(result.bend.axis));
}

FURROW_BUILTIN_NODE(JointAngleDriver, "jointAngleDriver", 1)

}  // namespace furrow::nodes
