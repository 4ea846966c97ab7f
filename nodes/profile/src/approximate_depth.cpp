#include "furrow/profile/approximate_depth.h"

#include "validate.h"

#include <cmath>

namespace furrow::profile {

ApproximateDepth approximateDepth(double rest_half_width, double rest_depth, double shrink_ratio) {
  detail::requirePositive(rest_half_width, "rest half-width a0");
  detail::requireNonNegative(rest_depth, "rest depth h0");
  detail::requirePositive(shrink_ratio, "shrink ratio S");
  const double a0 = rest_half_width, h0 = rest_depth, S = shrink_ratio;
  const double flat_shrink = std::sqrt(1.0 + (h0 / a0) * (h0 / a0));
  const double radicand = h0 * h0 + (1.0 - S) * (1.0 + S) * a0 * a0;
  if (S >= flat_shrink || !(radicand > 0.0)) return {0.0, true};
  return {std::sqrt(radicand), false};
}

}  // namespace furrow::profile
