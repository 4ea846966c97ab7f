#include "furrow/profile/joint_shrink.h"

#include "validate.h"

#include <cmath>
#include <numbers>
#include <string>

namespace furrow::profile {

JointShrink shrinkRatiosForBend(const JointBend& bend, const std::vector<Eigen::Vector3d>& rest_points,
                                const JointShrinkOptions& options) {
  if (!(std::isfinite(bend.angle) && bend.angle >= 0.0 && bend.angle <= std::numbers::pi))
    detail::fail("bend angle must be in [0, pi] radians", bend.angle);
  if (!bend.centre.allFinite() || !bend.swing_direction.allFinite())
    throw InvalidProfileInput("furrow::profile: bend centre or swing direction is not finite");
  if (options.mode == ShrinkMode::arc_length) detail::requirePositive(options.region_width, "region width w");

  JointShrink result;
  result.bend = bend;
  const std::size_t n = rest_points.size();
  result.shrink.resize(n);
  result.side.resize(n);
  result.distance.resize(n);
  const double theta = bend.angle;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = rest_points[i];
    if (!p.allFinite()) throw InvalidProfileInput("furrow::profile: wrinkle point " + std::to_string(i) + " is not finite");
    const Eigen::Vector3d offset = p - bend.centre;
    const double d = offset.norm();
    const double across = offset.dot(bend.swing_direction);
    const JointSide side = theta == 0.0 || across == 0.0 ? JointSide::none : across > 0.0 ? JointSide::inner : JointSide::outer;
    const double sign = side == JointSide::inner ? -1.0 : side == JointSide::outer ? 1.0 : 0.0;
    const double change = options.mode == ShrinkMode::angle_ratio ? theta / std::numbers::pi : d * theta / options.region_width;
    const double S = 1.0 + sign * change;
    if (!(S > 0.0))
      detail::fail(
          "shrink ratio at wrinkle point " + std::to_string(i) + " must be > 0 (d = " + detail::formatValue(d) +
              ", theta = " + detail::formatValue(theta) +
              (options.mode == ShrinkMode::arc_length ? ", w = " + detail::formatValue(options.region_width) + "; widen w"
                                                      : std::string()) +
              ")",
          S);
    result.shrink[i] = S;
    result.side[i] = side;
    result.distance[i] = d;
  }
  return result;
}

JointShrink jointShrinkRatios(const JointTransforms& transforms, const std::vector<Eigen::Vector3d>& rest_points,
                              const JointShrinkOptions& options) {
  return shrinkRatiosForBend(measureJointBend(transforms, options.bend), rest_points, options);
}

}  // namespace furrow::profile
