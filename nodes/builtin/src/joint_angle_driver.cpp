#include "furrow/nodes/joint_angle_driver.h"

#include "registration.h"

#include <furrow/profile/joint_shrink.h>

namespace furrow::nodes {

using graph::Int;
using graph::Mat4;
using graph::ValueType;
using graph::Vec3;

namespace {

Eigen::Isometry3d rigid(const Mat4& m, const char* plug) {
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw std::invalid_argument(std::string("input '") + plug +
                                "' is not an affine transform (bottom row must be 0 0 0 1)");
  }
  Eigen::Isometry3d iso;
  iso.matrix() = m;
  return iso;
}

}  // namespace

void JointAngleDriver::declare(graph::NodeTypeBuilder& t) {
  t.doc("Skin shrink ratio S at each wrinkle point from the bend of one joint, taken as one "
        "rotation about an arbitrary axis (never Euler angles).");
  t.input("parentRest", Mat4(Mat4::Identity())).doc("Parent joint's world transform at rest.");
  t.input("jointRest", Mat4(Mat4::Identity())).doc("Joint's world transform at rest.");
  t.input("parentCurrent", Mat4(Mat4::Identity())).doc("Parent joint's world transform now.");
  t.input("jointCurrent", Mat4(Mat4::Identity())).doc("Joint's world transform now.");
  t.input("points", std::vector<Vec3>{}).doc("Wrinkle points in rest space (model units).");
  t.input("mode", "ratio").choices({"ratio", "arcLength"})
      .doc("ratio: S = beta'/beta on the point's side; arcLength: S = 1 -/+ d theta / width.");
  t.input("width", 0.0).minimum(0.0).doc("Width of the skin region across the line (arcLength mode).");
  t.input("measure", "swing").choices({"swing", "axisAngle"})
      .doc("swing: ignore twist about the bone; axisAngle: the whole relative rotation.");
  t.input("childBoneAxis", Vec3(Vec3::Zero()))
      .doc("Bone direction in the joint's local frame; zero = from the parent to the joint at rest.");
  t.output("shrink", ValueType::DoubleArray).doc("S per point.");
  t.output("side", ValueType::IntArray).doc("1 inner (flexion) side, -1 outer, 0 on the axis.");
  t.output("angle", ValueType::Double).doc("Bend angle theta (radians).");
  t.output("axis", ValueType::Vec3).doc("Bend axis (rest space); zero when straight.");
  t.affects({"parentRest", "jointRest", "parentCurrent", "jointCurrent", "points", "mode", "width",
             "measure", "childBoneAxis"},
            {"shrink", "side", "angle", "axis"});
}

void JointAngleDriver::compute(graph::ComputeContext& c) const {
  profile::JointTransforms transforms;
  transforms.parent_rest = rigid(c.get<Mat4>("parentRest"), "parentRest");
  transforms.joint_rest = rigid(c.get<Mat4>("jointRest"), "jointRest");
  transforms.parent_current = rigid(c.get<Mat4>("parentCurrent"), "parentCurrent");
  transforms.joint_current = rigid(c.get<Mat4>("jointCurrent"), "jointCurrent");
  profile::JointShrinkOptions options;
  options.mode = c.get<std::string>("mode") == "arcLength" ? profile::ShrinkMode::arc_length
                                                          : profile::ShrinkMode::angle_ratio;
  options.region_width = c.get<double>("width");
  options.bend.measure = c.get<std::string>("measure") == "axisAngle" ? profile::BendMeasure::axis_angle
                                                                     : profile::BendMeasure::swing;
  if (const Vec3& axis = c.get<Vec3>("childBoneAxis"); axis != Vec3::Zero()) options.bend.child_bone_axis = axis;

  const profile::JointShrink result =
      profile::jointShrinkRatios(transforms, c.get<std::vector<Vec3>>("points"), options);
  std::vector<Int> side;
  side.reserve(result.side.size());
  for (auto s : result.side) side.push_back(s == profile::JointSide::inner ? 1 : s == profile::JointSide::outer ? -1 : 0);
  c.set("shrink", result.shrink);
  c.set("side", std::move(side));
  c.set("angle", result.bend.angle);
  c.set("axis", Vec3(result.bend.axis));
}

FURROW_BUILTIN_NODE(JointAngleDriver, "jointAngleDriver", 1)

}  // namespace furrow::nodes
