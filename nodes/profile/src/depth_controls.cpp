#include "furrow/profile/depth_controls.h"

#include "validate.h"

#include <cmath>

namespace furrow::profile {

double effectiveShrink(double shrink_ratio, double gain) {
  detail::requirePositive(shrink_ratio, "shrink ratio S");
  detail::requireNonNegative(gain, "driver gain g");
  const double effective = 1.0 - gain * (1.0 - shrink_ratio);
  if (!(effective > 0.0))
    detail::fail("effective shrink ratio S_eff = 1 - g (1 - S) must be > 0 (S = " + detail::formatValue(shrink_ratio) +
                     ", g = " + detail::formatValue(gain) + ")",
                 effective);
  return effective;
}

double limitDepth(double depth, const DepthLimit& limit) {
  detail::requireNonNegative(depth, "depth h");
  detail::requirePositive(limit.limit, "depth limit L");
  if (!(limit.knee >= 0.0 && limit.knee < 1.0)) detail::fail("depth limit knee must be in [0, 1)", limit.knee);
  const double knee = limit.knee * limit.limit;
  if (depth <= knee) return depth;
  const double span = limit.limit - knee;
  return knee + span * std::tanh((depth - knee) / span);
}

}  // namespace furrow::profile
