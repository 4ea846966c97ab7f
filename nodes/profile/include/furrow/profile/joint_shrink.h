#pragma once
// The joint-angle driver (paper Eq. 7-8, read as in docs/method.md#joint-driver): the skin shrink
// ratio S at each wrinkle point from the bend of one joint (joint_bend.h).
//
// Side: a point p (rest space) is on the inner side when the child bone swings towards it,
//   (p - centre) . swing_direction > 0; outer when < 0; none when = 0 or there is no bend.
// Modes, with theta the bend angle (radians) and d = |p - centre| (model units):
//   angle_ratio (the paper's S = beta'/beta, straight rest, beta = pi on both sides):
//     inner S = (pi - theta) / pi,   outer S = (pi + theta) / pi
//   arc_length (the skin at distance d shortens by d theta over a region of width w):
//     inner S = 1 - d theta / w,     outer S = 1 + d theta / w
//   side none: S = 1.
// The rest pose gives S = 1 everywhere. S is never clamped: an inner point with S <= 0 (arc-length
// mode with d theta >= w, or a 180-degree bend) is an error that names the point.
//
// Inputs: JointTransforms, rest_points (n points, rest/model space, model units), options.
// Outputs: JointShrink with n entries per vector, in the order of rest_points.
// Errors: InvalidProfileInput: as measureJointBend; region_width w <= 0 or not finite in
//   arc_length mode; a non-finite point (index); S <= 0 at a point (index, d, theta, w).
// Complexity: O(n).
#include "furrow/profile/joint_bend.h"

#include <Eigen/Core>

#include <vector>

namespace furrow::profile {

enum class ShrinkMode { angle_ratio, arc_length };
enum class JointSide { none, inner, outer };

struct JointShrinkOptions {
  ShrinkMode mode = ShrinkMode::angle_ratio;
  /// w > 0 (model units): width of the skin region across the line; used in arc_length mode.
  double region_width = 0.0;
  JointBendOptions bend;
};

struct JointShrink {
  JointBend bend;
  std::vector<double> shrink;    ///< S per point (dimensionless, > 0).
  std::vector<JointSide> side;   ///< Side of the joint per point.
  std::vector<double> distance;  ///< d = |p - centre| per point (model units).
};

/// Measures the bend and evaluates S at every point.
JointShrink jointShrinkRatios(const JointTransforms& transforms, const std::vector<Eigen::Vector3d>& rest_points,
                              const JointShrinkOptions& options = {});

/// Same from an already measured bend (e.g. one bend, several wrinkle lines).
JointShrink shrinkRatiosForBend(const JointBend& bend, const std::vector<Eigen::Vector3d>& rest_points,
                                const JointShrinkOptions& options = {});

}  // namespace furrow::profile
