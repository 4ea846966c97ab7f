#pragma once
// The exact incompressibility solve (paper Eq. 6) in normalised form: find r >= 0 with
// Gamma(r; k) = T (arc_length.h), where T = C / a is the rest skin length over the current
// half-width. In physical terms h = r a solves G(h, a) = C.
// Method: docs/method.md#arc-length-and-the-exact-solve
//
// Method: Newton's method on r in Halley's form, safeguarded by a bracket. Gamma is convex and
// increasing, so plain Newton started above the root would decrease monotonically to it; Halley's
// step, r - 2 f f' / (2 f'^2 - f f'') with f = Gamma - T, uses the Gamma'' that the quadrature
// yields at the cost of three multiplications per node and converges cubically, which is what
// keeps a warm start at about 2 steps even when r changes by 10% per frame (it falls back to the
// Newton step if its denominator is not positive). The initial bracket comes from the bounds of
// arc_length.h:  (T - k) / M <= r* <= sqrt(T^2 - k^2) / M.
// A cold start begins at the upper bound; a warm start is used when it lies inside the bracket:
// the previous frame's r, or (what solveProfile passes) the depth-ratio table's r
// (depth_ratio_table.h), at which the first check already passes. The bracket shrinks with the sign of every residual, and a step
// that leaves it is replaced by bisection, so the iteration cannot diverge. Stops when |Gamma(r) - T| <= relative_tolerance * T
// (the residual is checked before each step, so a warm start at the root takes 0 steps).
//
// Stretched past flat: if T <= k (the skin is at least as long as the flat span) there is no
// solution with r > 0; the result is r = 0 with stretched = true. This is not an error.
//
// Errors: InvalidProfileInput for a non-finite or non-positive T, T > 1e150, k <= 2, a negative or
// non-finite warm start, tolerance outside (0, 1e-3] or max_iterations < 1; std::runtime_error if
// max_iterations steps do not converge (does not happen for valid input; see the benchmarks for
// typical counts).
// Complexity: (iterations + 1) x normalizedArcLengthWithDerivative: about 2.8 steps cold, 2.0-2.2
// warm-started along an animation, 0 from the table (bench/profile NewtonSteps).
#include "furrow/profile/shape_function.h"

#include <optional>

namespace furrow::profile {

struct DepthRatioSolveOptions {
  /// |Gamma(r) - T| <= relative_tolerance * T at the returned r (that is |G - C| <= tol * C).
  double relative_tolerance = 1e-12;
  /// Upper bound on Newton/bisection steps before std::runtime_error.
  int max_iterations = 100;
  /// Previous solution r = h/a (e.g. last frame's), used as the starting point if inside the bracket.
  std::optional<double> warm_start;
};

struct DepthRatioSolution {
  double depth_ratio = 0.0;  ///< r = h/a (dimensionless), 0 when stretched.
  double arc_length = 0.0;   ///< Gamma(r; k) at the returned r (normalised length, G / a).
  int iterations = 0;        ///< Steps taken (Newton or bisection); 0 when stretched.
  bool stretched = false;    ///< T <= k: no wrinkle, r = 0.
};

/// Solves Gamma(r; k) = target_length. Inputs: target_length T = C / a > 0, reach ratio k > 2.
DepthRatioSolution solveDepthRatio(double target_length, double reach_ratio = kDefaultReachRatio,
                                   const DepthRatioSolveOptions& options = {});

}  // namespace furrow::profile
