#include "furrow/profile/solve_profile.h"

#include "furrow/profile/approximate_depth.h"
#include "furrow/profile/arc_length.h"
#include "furrow/profile/depth_ratio_solve.h"
#include "furrow/profile/depth_ratio_table.h"
#include "furrow/profile/depth_ratio_tables.h"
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
  if (!(*rest_reach > 2.0 * a0)) detail::fail("rest reach A0 must be > 2 a0 = " + detail::formatValue(2.0 * a0), *rest_reach);
  const double k = *rest_reach / a0;
  if (!(k > 2.0)) detail::fail("reach ratio A0/a0 must be > 2", k);
  return k;
}

// The validated rest profile: a0, h0, k and C / a0 = Gamma(h0 / a0; k).
struct Rest {
  double a0, h0, k, gamma;
};

Rest makeRest(double a0, double h0, const std::optional<double>& rest_reach) {
  const double k = restReachRatio(a0, h0, rest_reach);
  return {a0, h0, k, normalizedArcLength(h0 / a0, k)};
}

// h_unlimited by the exact solve, started from the table: fills depth_ratio, iterations,
// stretched and unlimited_depth; returns Gamma at the solution.
double solveExact(const Rest& rest, const DepthRatioTable& table, double S, const ProfileSolveOptions& options,
                  ProfileSolution& solution) {
  const double T = rest.gamma / S;
  DepthRatioSolveOptions solve;
  solve.relative_tolerance = options.relative_tolerance;
  solve.max_iterations = options.max_iterations;
  solve.warm_start = table.depthRatio(T);  // within ~1e-14 of the root: the first check passes
  const DepthRatioSolution ratio = solveDepthRatio(T, rest.k, solve);
  solution.depth_ratio = ratio.depth_ratio;
  solution.iterations = ratio.iterations;
  solution.stretched = ratio.stretched;
  solution.unlimited_depth = ratio.depth_ratio * solution.half_width;
  return ratio.arc_length;
}

ProfileSolution solveFromRest(const Rest& rest, const DepthRatioTable& table, double shrink_ratio,
                              const ProfileSolveOptions& options) {
  const double a0 = rest.a0, h0 = rest.h0, k = rest.k;
  detail::requirePositive(shrink_ratio, "shrink ratio S");
  if (options.depth_limit) limitDepth(0.0, *options.depth_limit);  // validates the limit up front

  ProfileSolution solution;
  solution.method = options.method;
  solution.effective_shrink = effectiveShrink(shrink_ratio, options.gain);
  const double S = solution.effective_shrink;
  const double a = S * a0;
  solution.half_width = a;
  solution.reach = k * a;
  solution.rest_arc_length = a0 * rest.gamma;

  double gamma_unlimited = 0.0;  // Gamma at the unlimited depth ratio, when already known
  if (S == 1.0) {
    // The rest pose is the rest profile exactly, not to the solver's tolerance: a crease vertex
    // at rest must sit at h0, bit for bit.
    solution.depth_ratio = h0 / a0;
    solution.unlimited_depth = h0;
    solution.stretched = h0 == 0.0;  // a flat rest profile is the borderline of stretched
    gamma_unlimited = rest.gamma;
  } else if (options.method == SolveMethod::exact) {
    gamma_unlimited = solveExact(rest, table, S, options, solution);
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
  solution.arc_length = a * (solution.depth_limit_active ? normalizedArcLength(solution.depth / a, k) : gamma_unlimited);
  // From k, not from A = k a: exactly 0 for the default reach (3 * (20.0 / 3) == 20 in double).
  solution.net_area = solution.depth * a * (3.0 * k - 20.0) / 48.0;
  return solution;
}

}  // namespace

double restArcLength(double rest_half_width, double rest_depth, std::optional<double> rest_reach) {
  const Rest rest = makeRest(rest_half_width, rest_depth, rest_reach);
  return rest.a0 * rest.gamma;
}

ProfileSolution solveProfile(double rest_half_width, double rest_depth, double shrink_ratio, const ProfileSolveOptions& options) {
  const Rest rest = makeRest(rest_half_width, rest_depth, options.rest_reach);
  if (rest.k == kDefaultReachRatio) return solveFromRest(rest, defaultDepthRatioTable(), shrink_ratio, options);
  const std::shared_ptr<const DepthRatioTable> table = sharedDepthRatioTable(rest.k);
  return solveFromRest(rest, *table, shrink_ratio, options);
}

RestProfile::RestProfile(double rest_half_width, double rest_depth, std::optional<double> rest_reach) : rest_reach_(rest_reach) {
  const Rest rest = makeRest(rest_half_width, rest_depth, rest_reach);
  half_width_ = rest.a0;
  depth_ = rest.h0;
  reach_ratio_ = rest.k;
  normalized_arc_length_ = rest.gamma;
  table_ = sharedDepthRatioTable(rest.k);
}

ProfileSolution solveProfile(const RestProfile& rest, double shrink_ratio, const ProfileSolveOptions& options) {
  if (options.rest_reach && options.rest_reach != rest.restReach())
    detail::fail("rest reach A0 is the RestProfile's (" +
                     (rest.restReach() ? detail::formatValue(*rest.restReach()) : std::string("default")) +
                     "); leave options.rest_reach unset",
                 *options.rest_reach);
  const Rest data{rest.halfWidth(), rest.depth(), rest.reachRatio(), rest.normalizedArcLength()};
  return solveFromRest(data, rest.table(), shrink_ratio, options);
}

}  // namespace furrow::profile
