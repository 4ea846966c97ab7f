#include "furrow/profile/depth_ratio_solve.h"

#include "furrow/profile/arc_length.h"
#include "validate.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace furrow::profile {

DepthRatioSolution solveDepthRatio(double target_length, double reach_ratio, const DepthRatioSolveOptions& options) {
  const double T = target_length, k = reach_ratio;
  detail::requireTargetLength(T);
  if (!(std::isfinite(k) && k > 2.0)) detail::fail("reach ratio k = A/a must be finite and > 2", k);
  if (!(options.relative_tolerance > 0.0 && options.relative_tolerance <= 1e-3))
    detail::fail("relative tolerance must be in (0, 1e-3]", options.relative_tolerance);
  if (options.max_iterations < 1) detail::fail("max_iterations must be >= 1", static_cast<double>(options.max_iterations));
  if (options.warm_start) detail::requireNonNegative(*options.warm_start, "warm start depth ratio");

  if (T <= k) return {0.0, k, 0, true};

  static const double M = shapeTotalVariation();
  double lo = (T - k) / M;
  double hi = T * std::sqrt((1.0 - k / T) * (1.0 + k / T)) / M;
  if (hi < lo) hi = lo;  // rounding only: the exact bounds are ordered
  double r = hi;
  if (options.warm_start && *options.warm_start >= lo && *options.warm_start <= hi) r = *options.warm_start;

  const double tolerance = options.relative_tolerance * T;
  for (int iterations = 0;; ++iterations) {
    const NormalizedArcLength gamma = normalizedArcLengthWithDerivative(r, k);
    const double residual = gamma.value - T;
    if (std::fabs(residual) <= tolerance) return {r, gamma.value, iterations, false};
    if (iterations == options.max_iterations)
      throw std::runtime_error("furrow::profile: depth solve did not converge in " + std::to_string(iterations) +
                               " steps (T = " + detail::formatValue(T) + ", k = " + detail::formatValue(k) + ")");
    if (residual > 0.0) {
      hi = r;
    } else {
      lo = r;
      if (r >= hi) hi = 2.0 * r + 1.0;  // the analytic upper bound was beaten by rounding: widen
    }
    // Halley's step (cubic convergence, Gamma'' comes free with the quadrature); Newton's if the
    // Halley denominator is not positive; bisection if the step leaves the bracket.
    const double f1 = gamma.derivative, f2 = gamma.second_derivative;
    const double halley = 2.0 * f1 * f1 - residual * f2;
    double next = halley > 0.0 ? r - 2.0 * residual * f1 / halley : f1 > 0.0 ? r - residual / f1 : hi;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    r = next;
  }
}

}  // namespace furrow::profile
