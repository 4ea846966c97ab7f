#pragma once
// Arc length of the wrinkle profile, G(h, a) = integral_0^A sqrt(1 + f'(x)^2) dx (paper Eq. 6).
// Method: docs/method.md#arc-length-and-the-exact-solve
//
// Because f = h phi(x/a) (shape_function.h), G(h, a) = a * Gamma(h/a; k) with
//   Gamma(r; k) = integral_0^k sqrt(1 + r^2 phi'(t)^2) dt,   k = A/a,
// even, convex and increasing in r >= 0, Gamma(0) = k, and bounded by
//   sqrt(k^2 + r^2 M^2) <= Gamma(r) <= k + r M,   M = integral_0^k |phi'| = 2 phi(28/15) + 1
// (M is the total variation of phi and does not depend on k). The solver uses these bounds.
//
// Quadrature: 10-point Gauss-Legendre on panels. Each section ([0, 2] and [2, k]) starts as one
// panel. The integrand is analytic except at the complex roots of 1 + r^2 phi'(t)^2 = 0, which are
// known in closed form (phi' is a quadratic per section; they approach the real zeros of phi',
// t = 28/15, 2 and k, as r grows). A panel is bisected until every such root lies outside its
// Bernstein ellipse of parameter rho = 3.6, which bounds the Gauss-Legendre error by about
// rho^-20 of the panel's share. Measured against a long double reference (tests/profile): at most
// 2e-14 relative on a grid of r in [1e-3, 2e5] and k in [2.05, 40], and 8.6e-14 on a 1%-spaced
// scan of r in [1e-3, 1e5] (k = 2.5, r = 0.43, just before the first split; 3.3e-14 for the
// default k); the contract is 1e-13.
// 10 points and rho = 3.6 are the cheapest pair found that keeps a 5x margin: 8 or 9 points need
// more panels, 12 points buy nothing at typical r. The layout is a function of (r, k) only, so
// results are deterministic. Panels used: 2 for r <~ 0.5, 3 at r = 1, 4 at r = 3, 6 at r = 10,
// 15 at r = 100, growing like log(r); the ArcLengthQuadrature benchmark reports them.
//
// Errors: InvalidProfileInput for r < 0, r > 1e150 (r^2 would overflow), k <= 2 or non-finite input.
// Complexity: O(log(1 + r)) integrand evaluations (10 per panel).
#include "furrow/profile/shape_function.h"

namespace furrow::profile {

/// Gamma and its first two derivatives in r, from the same nodes:
///   Gamma'(r)  = integral_0^k r phi'^2 / sqrt(1 + r^2 phi'^2) dt,
///   Gamma''(r) = integral_0^k phi'^2 / (1 + r^2 phi'^2)^(3/2) dt  (> 0: Gamma is convex).
struct NormalizedArcLength {
  double value = 0.0;              ///< Gamma(r; k) (dimensionless).
  double derivative = 0.0;         ///< dGamma/dr, 0 at r = 0.
  double second_derivative = 0.0;  ///< d^2 Gamma/dr^2.
  int panels = 0;                  ///< Gauss-Legendre panels used (10 nodes each), for diagnostics.
};

/// The total variation M = integral_0^k |phi'(t)| dt = 2 max(phi) + 1 (independent of k).
double shapeTotalVariation();

/// Gamma(r; k). Input: depth ratio r = h/a >= 0, reach ratio k > 2.
double normalizedArcLength(double depth_ratio, double reach_ratio = kDefaultReachRatio);

/// Gamma(r; k), Gamma' and Gamma'' from one pass over the nodes (one square root and one division
/// per node).
NormalizedArcLength normalizedArcLengthWithDerivative(double depth_ratio, double reach_ratio = kDefaultReachRatio);

/// G(h, a) = a Gamma(h/a; A/a), the skin length over [0, A] (model units). Validates like
/// validateShape.
double arcLength(const ShapeParameters& shape);

}  // namespace furrow::profile
