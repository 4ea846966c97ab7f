#pragma once
// For one reach ratio k, a precomputed inverse of the arc length: the depth ratio r with
// Gamma(r; k) = T (arc_length.h) for any T, without iterating. solveProfile starts the exact
// solve (depth_ratio_solve.h) there, which then meets its tolerance with no Halley step.
// Method: docs/method.md#arc-length-and-the-exact-solve
//
// Variable: the excess d = T - k > 0 (the skin length beyond the flat span). r(d) lies between two
// asymptotes (M = shapeTotalVariation()):
//   d -> 0:   Gamma = k + Gamma''(0) r^2 / 2 + O(r^4), so r = sqrt(2 d / Gamma''(0)) (1 + O(d))
//   d -> inf: Gamma = M r + O(log r / r),             so r = (d + k) / M (1 + O(log r / r^2))
// and the table stores z = log(r / base(d)), base the asymptote of its side: small and flat at
// both ends, so r = base exp(z) is accurate to about an ulp (exp(log r) would carry the rounding
// of |log r| into r).
// Pieces, Chebyshev interpolants of z of degree 11 (12 nodes):
//   [0, d_s] in d itself: z is analytic in d about 0, the nearest singularity near
//     d = -Gamma''(0) / (2 phi'(0)^2) (from 1 + r^2 phi'(0)^2 = 0); d_s is a quarter of that
//     (~0.05), halved if the interpolant's tail says so (never needed for the k tested).
//   [log d_s, 20] in x = log d, left to right, each as wide as the previous one's tail allows
//     (last two coefficients below 2e-15), narrower where the bend between the asymptotes is
//     (r ~ 1 to 1e3): 32-38 pieces for k = 2.5 to 50 (pieces() counts the first too).
//   d > e^20 (r > 3.9e8): r = (d + k - c) / M with c = Gamma(r) - M r at the top of the table
//     (c -> 0; its change beyond is below 1e-16 r).
// Each node's r is solved by bracketed Newton on an excess-length quadrature free of the
// cancellation of Gamma - k, on panels split to the Bernstein ellipse rho = 8 instead of
// arc_length.h's 3.6 (src/arc_length_detail.h), so the table inverts the true Gamma rather than
// the library quadrature's approximation of it.
//
// Accuracy of r from the table alone (tests/profile/depth_ratio_table_test.cpp):
//   against a long double reference, r drawn in [1e-7, 1e8] for k in {2.5, 4, 20/3, 10, 50}:
//     relative error at most 2.0e-15 as a function of d; depthRatio(T) adds the rounding of T - k
//     (exact for T <= 2k; below an ulp of r above);
//   against solveDepthRatio converged to 1e-15, 3000 seeded T per k with d in [1e-12, 1e12]:
//     within 5e-15 r + 1e-13 T / Gamma'(r), the second term being the library quadrature's error
//     (1e-13 contract, 8.6e-14 measured) moving its root; at most 6.7e-14 relative for d >= 1;
//   the library's Gamma at the table's r is within 8.6e-14 T of T, so solveDepthRatio started
//     there meets its default tolerance 1e-12 with no step (tested: 0 steps at every sample);
//   outside those k: 1.9e-13 at k = 2.001 (the pieces reach their minimum width: 128 pieces,
//     ~11 ms), 2e-15 at k = 200 and 1e4, where the library's own Gamma errs by up to 1e-12 and
//     2e-9 (beyond arc_length.h's tested k <= 40), so the solve takes 1 Halley step at some T.
//
// Cost: build ~1000-1300 quadratures on the finer panels, 3.5-4.4 ms per k (bench/profile
// DepthRatioTableBuild); lookup one log (none for d <= d_s), a binary search over the pieces, a
// degree-11 Clenshaw sum and one exp, 28-45 ns (DepthRatioTableLookup). Memory ~4 KB.
// Threading: immutable after construction; one table may be shared by any number of threads.
// Deterministic: the table is a function of k only.
// Errors: InvalidProfileInput for k not finite or <= 2 (constructor), T not finite or <= 0 or
// T > 1e150 (depthRatio), d not finite or <= 0 or > 1e150 (depthRatioForExcess);
// std::runtime_error if a node's Newton solve does not converge (does not happen for valid k).
#include <array>
#include <vector>

namespace furrow::profile {

class DepthRatioTable {
 public:
  /// Builds the table for reach ratio k > 2 (deterministic: a function of k only).
  explicit DepthRatioTable(double reach_ratio);

  double reachRatio() const { return k_; }

  /// r >= 0 with Gamma(r; k) = T, T = C / a in (0, 1e150]. 0 for T <= k (stretched past flat).
  double depthRatio(double target_length) const;

  /// r > 0 with Gamma(r; k) - k = d, d in (0, 1e150]: the same inverse without the rounding of
  /// T - k (what the accuracy above is measured on).
  double depthRatioForExcess(double excess) const;

  int pieces() const { return 1 + static_cast<int>(lower_.size()); }  ///< For diagnostics.
  int nodes() const { return pieces() * kNodesPerPiece; }             ///< Quadrature nodes solved.

  static constexpr int kDegree = 11;
  static constexpr int kNodesPerPiece = kDegree + 1;
  using Coefficients = std::array<double, kNodesPerPiece>;

 private:
  double k_ = 0.0;
  double M_ = 0.0;                  ///< shapeTotalVariation().
  double small_coefficient_ = 0.0;  ///< 2 / Gamma''(0): r^2 ~ small_coefficient_ d as d -> 0.
  double small_limit_ = 0.0;        ///< d_s: the first piece covers d in [0, d_s].
  double large_offset_ = 0.0;       ///< k - c: r = (d + large_offset_) / M beyond the last piece.
  Coefficients small_piece_{};
  std::vector<double> lower_, upper_;  ///< Piece i covers x = log d in [lower_[i], upper_[i]].
  std::vector<Coefficients> pieces_;
};

}  // namespace furrow::profile
