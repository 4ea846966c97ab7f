// Joint-angle driver: bend measurement and per-point S on a two-bone chain bent about an
// arbitrary axis, ball joints against their single-axis equivalent, twist, and bad input.
#include "furrow/profile/errors.h"
#include "furrow/profile/joint_shrink.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace furrow::profile {
namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Isometry3d makeTransform(const Matrix3d& rotation, const Vector3d& translation) {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = rotation;
  t.translation() = translation;
  return t;
}

// A parent bone from P along u (length 2), a joint at c = P + 2u with an arbitrary local frame.
struct Chain {
  Vector3d P{0.4, -1.1, 2.3};
  Vector3d u = Vector3d(1.0, 2.0, -0.7).normalized();
  Vector3d c = P + 2.0 * u;
  Matrix3d parent_frame = AngleAxisd(0.7, Vector3d(0.2, 1.0, 0.4).normalized()).toRotationMatrix();
  Matrix3d joint_frame = AngleAxisd(-1.3, Vector3d(-0.6, 0.1, 0.9).normalized()).toRotationMatrix();

  // Rest, and current = the child rotated by `bend` (rest space) with the whole chain moved by `world`.
  JointTransforms pose(const Matrix3d& bend, const Isometry3d& world = Isometry3d::Identity()) const {
    JointTransforms t;
    t.parent_rest = makeTransform(parent_frame, P);
    t.joint_rest = makeTransform(joint_frame, c);
    t.parent_current = world * t.parent_rest;
    t.joint_current = world * makeTransform(bend * joint_frame, c);
    return t;
  }
};

// A bend axis perpendicular to u, not aligned with any coordinate axis.
Vector3d bendAxis(const Vector3d& u) { return u.cross(Vector3d(0.3, -1.0, 0.5)).normalized(); }

TEST(JointDriver, TwoBoneChainSideAndAngle) {
  const Chain chain;
  const Vector3d n = bendAxis(chain.u), m = n.cross(chain.u);
  const Isometry3d world =
      makeTransform(AngleAxisd(2.1, Vector3d(1, -1, 3).normalized()).toRotationMatrix(), Vector3d(5, -3, 0.5));
  for (double theta : {0.05, 0.6, std::numbers::pi / 2, 2.5}) {
    const Matrix3d bend = AngleAxisd(theta, n).toRotationMatrix();
    const JointTransforms pose = chain.pose(bend, world);
    const std::vector<Vector3d> points = {
        chain.c + 0.3 * m + 0.1 * chain.u + 0.2 * n,  // inner, slightly along the child bone
        chain.c - 0.3 * m - 0.05 * chain.u,           // outer
        chain.c + 0.25 * m - 0.2 * n,                 // inner
    };
    for (const BendMeasure measure : {BendMeasure::swing, BendMeasure::axis_angle}) {
      JointShrinkOptions options;
      options.bend.measure = measure;
      const JointShrink ratio = jointShrinkRatios(pose, points, options);
      EXPECT_NEAR(ratio.bend.angle, theta, 1e-12);
      EXPECT_NEAR((ratio.bend.axis - n).norm(), 0.0, 1e-12);
      EXPECT_NEAR((ratio.bend.swing_direction - m).norm(), 0.0, 1e-12);
      EXPECT_NEAR((ratio.bend.centre - chain.c).norm(), 0.0, 1e-15);
      const JointSide expected_side[] = {JointSide::inner, JointSide::outer, JointSide::inner};
      for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_EQ(ratio.side[i], expected_side[i]) << i;
        // Independent check of "inner": as the bend starts, the child bone's tip moves towards the point.
        const Vector3d tip_rest = chain.c + chain.u;
        const Vector3d tip_now = chain.c + AngleAxisd(1e-3 * theta, n) * chain.u;
        const bool closer = (tip_now - points[i]).norm() < (tip_rest - points[i]).norm();
        EXPECT_EQ(closer, expected_side[i] == JointSide::inner) << i;
        const double expected = expected_side[i] == JointSide::inner ? (std::numbers::pi - theta) / std::numbers::pi
                                                                     : (std::numbers::pi + theta) / std::numbers::pi;
        EXPECT_NEAR(ratio.shrink[i], expected, 1e-12) << i;
      }
      options.mode = ShrinkMode::arc_length;
      options.region_width = 2.0;
      const JointShrink arc = jointShrinkRatios(pose, points, options);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = (points[i] - chain.c).norm();
        EXPECT_NEAR(arc.distance[i], d, 1e-15);
        const double sign = expected_side[i] == JointSide::inner ? -1.0 : 1.0;
        EXPECT_NEAR(arc.shrink[i], 1.0 + sign * d * theta / 2.0, 1e-12) << i;
      }
    }
  }
}

TEST(JointDriver, RestPoseGivesOne) {
  const Chain chain;
  const Isometry3d world = makeTransform(AngleAxisd(0.4, Vector3d(0, 1, 1).normalized()).toRotationMatrix(), Vector3d(1, 2, 3));
  const std::vector<Vector3d> points = {chain.c + Vector3d(0.1, 0.2, 0.3), chain.c - Vector3d(0.3, 0.0, 0.1)};
  const JointShrink ratio = jointShrinkRatios(chain.pose(Matrix3d::Identity(), world), points);
  EXPECT_NEAR(ratio.bend.angle, 0.0, 1e-7);
  for (double S : ratio.shrink) EXPECT_NEAR(S, 1.0, 1e-7);
  const JointShrink exact_rest = jointShrinkRatios(chain.pose(Matrix3d::Identity()), points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(exact_rest.shrink[i], 1.0);
    EXPECT_EQ(exact_rest.side[i], JointSide::none);
  }
}

TEST(JointDriver, BallJointMatchesEquivalentSingleAxisBend) {
  const Chain chain;
  // A ball-joint pose: two rotations about unrelated axes, then a twist about the bone.
  const Matrix3d ball =
      AngleAxisd(0.5, Vector3d(1, 0, 0)).toRotationMatrix() * AngleAxisd(-0.8, Vector3d(0, 0.6, 0.8)).toRotationMatrix();
  const Matrix3d twisted = ball * AngleAxisd(0.9, chain.u).toRotationMatrix();
  // Its single-axis equivalent: the shortest rotation taking u to ball * u.
  const Vector3d target = ball * chain.u;
  const Vector3d axis = chain.u.cross(target).normalized();
  const double angle = std::acos(std::clamp(chain.u.dot(target), -1.0, 1.0));
  const Matrix3d single = AngleAxisd(angle, axis).toRotationMatrix();
  std::vector<Vector3d> points;
  for (int i = 0; i < 12; ++i) {
    const double phi = 0.5 + i * 2.0 * std::numbers::pi / 12;
    points.push_back(chain.c + 0.3 * (std::cos(phi) * axis.cross(chain.u) + std::sin(phi) * axis) + 0.05 * chain.u);
  }
  JointShrinkOptions options;
  const JointShrink reference = jointShrinkRatios(chain.pose(single), points, options);
  for (const Matrix3d& pose : {ball, twisted}) {
    const JointShrink ratio = jointShrinkRatios(chain.pose(pose), points, options);
    EXPECT_NEAR(ratio.bend.angle, angle, 1e-12);
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(ratio.side[i], reference.side[i]) << i;
      EXPECT_NEAR(ratio.shrink[i], reference.shrink[i], 1e-12) << i;
    }
  }
  // Axis-angle reads the same ball rotation as its own single axis-angle rotation.
  options.bend.measure = BendMeasure::axis_angle;
  const AngleAxisd own(twisted);
  const JointShrink direct = jointShrinkRatios(chain.pose(twisted), points, options);
  const JointShrink rebuilt =
      jointShrinkRatios(chain.pose(AngleAxisd(own.angle(), own.axis()).toRotationMatrix()), points, options);
  EXPECT_NEAR(direct.bend.angle, own.angle(), 1e-12);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(direct.shrink[i], rebuilt.shrink[i], 1e-12);
}

TEST(JointDriver, PureTwistDoesNotBend) {
  const Chain chain;
  const Matrix3d twist = AngleAxisd(1.1, chain.u).toRotationMatrix();
  const std::vector<Vector3d> points = {chain.c + Vector3d(0.2, -0.1, 0.3)};
  EXPECT_NEAR(jointShrinkRatios(chain.pose(twist), points).shrink[0], 1.0, 1e-12);
  JointShrinkOptions options;
  options.bend.measure = BendMeasure::axis_angle;
  const JointShrink ratio = jointShrinkRatios(chain.pose(twist), points, options);
  EXPECT_NEAR(ratio.bend.angle, 1.1, 1e-12);  // the twist is the angle, but no side to shrink
  EXPECT_EQ(ratio.side[0], JointSide::none);
  EXPECT_EQ(ratio.shrink[0], 1.0);
}

TEST(JointDriver, ExplicitChildBoneAxis) {
  Chain chain;
  JointTransforms pose = chain.pose(AngleAxisd(0.4, bendAxis(chain.u)).toRotationMatrix());
  pose.parent_rest.translation() = chain.c;  // zero-length parent bone: axis must be given
  pose.parent_current.translation() = chain.c;
  const std::vector<Vector3d> points = {chain.c + 0.2 * bendAxis(chain.u).cross(chain.u)};
  EXPECT_THROW(jointShrinkRatios(pose, points), InvalidProfileInput);
  JointShrinkOptions options;
  options.bend.child_bone_axis = chain.joint_frame.transpose() * chain.u;  // u in the joint's frame
  const JointShrink ratio = jointShrinkRatios(pose, points, options);
  EXPECT_NEAR(ratio.bend.angle, 0.4, 1e-12);
  EXPECT_NEAR(ratio.shrink[0], (std::numbers::pi - 0.4) / std::numbers::pi, 1e-12);
}

TEST(JointDriver, InvalidInput) {
  const Chain chain;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vector3d n = bendAxis(chain.u);
  const std::vector<Vector3d> points = {chain.c + 0.5 * n.cross(chain.u)};
  JointTransforms pose = chain.pose(AngleAxisd(1.0, n).toRotationMatrix());
  JointTransforms bad = pose;
  bad.joint_current.matrix()(0, 3) = nan;
  try {
    jointShrinkRatios(bad, points);
    ADD_FAILURE() << "no exception";
  } catch (const InvalidProfileInput& e) {
    EXPECT_NE(std::string(e.what()).find("joint_current"), std::string::npos) << e.what();
  }
  bad = pose;
  bad.parent_rest.linear() *= 2.0;  // scaled: not rigid
  EXPECT_THROW(jointShrinkRatios(bad, points), InvalidProfileInput);
  bad = pose;
  bad.joint_rest.linear().col(0) *= -1.0;  // reflection
  EXPECT_THROW(jointShrinkRatios(bad, points), InvalidProfileInput);
  JointShrinkOptions arc;
  arc.mode = ShrinkMode::arc_length;
  for (double w : {0.0, -1.0, nan}) {
    arc.region_width = w;
    EXPECT_THROW(jointShrinkRatios(pose, points, arc), InvalidProfileInput) << w;
  }
  arc.region_width = 0.4;  // d theta = 0.5 > w: S < 0 at the inner point, an error naming it
  try {
    jointShrinkRatios(pose, points, arc);
    ADD_FAILURE() << "no exception";
  } catch (const InvalidProfileInput& e) { EXPECT_NE(std::string(e.what()).find("point 0"), std::string::npos) << e.what(); }
  EXPECT_THROW(jointShrinkRatios(pose, {Vector3d(nan, 0, 0)}), InvalidProfileInput);
  JointShrinkOptions axis;
  axis.bend.child_bone_axis = Vector3d::Zero();
  EXPECT_THROW(jointShrinkRatios(pose, points, axis), InvalidProfileInput);
  // Folded back by 180 degrees: bend axis undefined.
  EXPECT_THROW(jointShrinkRatios(chain.pose(AngleAxisd(std::numbers::pi, n).toRotationMatrix()), points), InvalidProfileInput);
}

}  // namespace
}  // namespace furrow::profile
