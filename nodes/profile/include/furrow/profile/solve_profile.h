#pragma once
// One call from the rest profile and a shrink ratio to the posed profile: the kernel behind the
// ProfileSolver node and `furrow profile`.
// Method: docs/method.md#arc-length-and-the-exact-solve (and the sections after it)
//
//   S_eff = 1 - g (1 - S)                          gain (depth_controls.h)
//   a = S_eff a0,  A = S_eff A0                     the reach keeps its ratio k = A0/a0
//   C = G(h0, a0)                                   rest skin length (arc_length.h)
//   h_unlimited: G(h, a) = C by Newton (exact, Eq. 6, depth_ratio_solve.h)
//                or sqrt(h0^2 + (1 - S_eff^2) a0^2)   (approximate, Eq. 9, approximate_depth.h)
//   h = limitDepth(h_unlimited)                     when a depth limit is set (depth_controls.h)
//   G = G(h, a)                                     skin length of the returned profile
//
// G equals C to the solver tolerance for the exact method unless the depth limit changed h; for
// the approximate method G - C shows how far Eq. 9 is from incompressible. A user reach A0 is
// allowed (A0 > 2 a0); the volume is then not preserved and net_area = h (3A - 20a)/48 says by how
// much (0 for the default reach).
//
// Inputs: rest half-width a0 > 0, rest depth h0 >= 0 (model units), driver shrink ratio S > 0.
// Outputs: ProfileSolution (model units; ratios dimensionless).
// Errors: InvalidProfileInput naming the parameter and value: a0 <= 0, h0 < 0, A0 <= 2 a0,
//   S <= 0, S_eff <= 0, gain < 0, bad depth limit, any non-finite value. Not an error: skin
//   stretched past flat (h = 0, stretched = true).
// Complexity: exact: iterations + 2 arc-length quadratures (C, one per iterate, the last one
//   giving G): about 2.8 iterations cold and 2.0-2.2 warm along an animation (bench/profile);
//   approximate: 2 quadratures (C and G).
#include "furrow/profile/depth_controls.h"
#include "furrow/profile/shape_function.h"

#include <optional>

namespace furrow::profile {

enum class SolveMethod { exact, approximate };

struct ProfileSolveOptions {
  SolveMethod method = SolveMethod::exact;
  /// A0 at rest (model units); default kDefaultReachRatio * a0 (volume preserving). Must be > 2 a0.
  std::optional<double> rest_reach;
  /// Driver gain g >= 0 (1 = the driver's S as is).
  double gain = 1.0;
  /// Smooth depth limit; none by default.
  std::optional<DepthLimit> depth_limit;
  /// Previous frame's ProfileSolution::depth_ratio (exact method only). Ignored if outside the
  /// bracket of depth_ratio_solve.h (e.g. 0 from a stretched frame).
  std::optional<double> warm_start_depth_ratio;
  /// Exact method: stop when |G(h_unlimited, a) - C| <= relative_tolerance * C.
  double relative_tolerance = 1e-12;
  int max_iterations = 100;
};

struct ProfileSolution {
  SolveMethod method = SolveMethod::exact;
  double effective_shrink = 1.0;  ///< S_eff (after the gain).
  double half_width = 0.0;        ///< a = S_eff a0.
  double depth = 0.0;             ///< h, after the depth limit (what to display).
  double reach = 0.0;             ///< A = S_eff A0.
  double rest_arc_length = 0.0;   ///< C = G(h0, a0).
  double arc_length = 0.0;        ///< G = G(h, a) of the returned (a, h, A).
  int iterations = 0;             ///< Newton/bisection steps (0 for approximate or stretched).
  bool stretched = false;         ///< Skin stretched past flat: h = 0.
  double net_area = 0.0;          ///< h (3A - 20a) / 48 (model units^2).
  double unlimited_depth = 0.0;   ///< h before the depth limit.
  bool depth_limit_active = false;  ///< A limit is set and changed the depth (h_unlimited > knee).
  double depth_ratio = 0.0;       ///< h_unlimited / a: pass as the next warm start.
};

ProfileSolution solveProfile(double rest_half_width, double rest_depth, double shrink_ratio,
                             const ProfileSolveOptions& options = {});

/// C = G(h0, a0) for the rest profile (model units), with the same validation as solveProfile.
double restArcLength(double rest_half_width, double rest_depth,
                     std::optional<double> rest_reach = std::nullopt);

}  // namespace furrow::profile
