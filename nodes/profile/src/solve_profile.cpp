#include "furrow/profile/solve_profile.h"

#include "furrow/profile/approximate_depth.h"
#include "furrow/profile/arc_length.h"
#include "furrow/profile/depth_ratio_solve.h"
#include "validate.h"

#include <cmath>

namespace furrow::profile {
namespace {

// k = A0 / a0 after validating the rest profile.
double restReachRatio(double a0, double h0, const std::optional<double>& rest_reach) {
  detail::requirePositive(a0, "rest half-width a0");
  detail::requireNonNegative(h0, "rest depth h0");
  if (!rest_reach) return kDefaultReachRatio;
  if (!std::isfinite(*rest_reach)) detail::fail("rest reach A0 must be finite", *rest_reach);
  if (!(*rest_reach > 2.0 * a0))
    detail::fail("rest reach A0 must be > 2 a0 = " + detail::formatValue(2.0 * a0), *rest_reach);
  const double k = *rest_reach / a0;
  if (!(k > 2.0)) detail::fail("reach ratio A0/a0 must be > 2", k);
  return k;
}

}  // namespace

double restArcLength(double rest_half_width, double rest_depth, std::optional<double> rest_reach) {
  const double k = restReachRatio(rest_half_width, rest_depth, rest_reach);
  return rest_half_width * normalizedArcLength(rest_depth / rest_half_width, k);
}

ProfileSolution solveProfile(double rest_half_width, double rest_depth, double shrink_ratio,
                             const ProfileSolveOptions& options) {
  const double a0 = rest_half_width, h0 = rest_depth;
  const double k = restReachRatio(a0, h0, options.rest_reach);
  detail::requirePositive(shrink_ratio, "shrink ratio S");
  if (options.depth_limit) limitDepth(0.0, *options.depth_limit);  // validates the limit up front

  ProfileSolution solution;
  solution.method = options.method;
  solution.effective_shrink = effectiveShrink(shrink_ratio, options.gain);
  const double S = solution.effective_shrink;
  const double a = S * a0;
  solution.half_width = a;
  solution.reach = k * a;
  const double rest_gamma = normalizedArcLength(h0 / a0, k);
  solution.rest_arc_length = a0 * rest_gamma;

  double gamma_unlimited = 0.0;  // Gamma at the unlimited depth ratio, when already known
  if (S == 1.0) {
    // The rest pose is the rest profile exactly, not to the solver's tolerance: a crease vertex
    // at rest must sit at h0, bit for bit.
    solution.depth_ratio = h0 / a0;
    solution.unlimited_depth = h0;
    solution.stretched = h0 == 0.0;  // a flat rest profile is the borderline of stretched
    gamma_unlimited = rest_gamma;
  } else if (options.method == SolveMethod::exact) {
    DepthRatioSolveOptions solve;
    solve.relative_tolerance = options.relative_tolerance;
    solve.max_iterations = options.max_iterations;
    solve.warm_start = options.warm_start_depth_ratio;
    const DepthRatioSolution ratio = solveDepthRatio(rest_gamma / S, k, solve);
    solution.depth_ratio = ratio.depth_ratio;
    solution.iterations = ratio.iterations;
    solution.stretched = ratio.stretched;
    solution.unlimited_depth = ratio.depth_ratio * a;
    gamma_unlimited = ratio.arc_length;
  } else {
    const ApproximateDepth approximate = approximateDepth(a0, h0, S);
    solution.unlimited_depth = approximate.depth;
    solution.stretched = approximate.stretched;
    solution.depth_ratio = approximate.depth / a;
    gamma_unlimited = normalizedArcLength(solution.depth_ratio, k);
  }

  solution.depth = solution.unlimited_depth;
  if (options.depth_limit) {
    solution.depth = limitDepth(solution.unlimited_depth, *options.depth_limit);
    solution.depth_limit_active = solution.depth != solution.unlimited_depth;
  }
  solution.arc_length = a * (solution.depth_limit_active ? normalizedArcLength(solution.depth / a, k)
                                                         : gamma_unlimited);
  // From k, not from A = k a: exactly 0 for the default reach (3 * (20.0 / 3) == 20 in double).
  solution.net_area = solution.depth * a * (3.0 * k - 20.0) / 48.0;
  return solution;
}

}  // namespace furrow::profile
