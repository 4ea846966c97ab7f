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
// Exact start: the depth-ratio table of the rest reach ratio (depth_ratio_table.h, shared per k by
//   depth_ratio_tables.h; the first solve of a new k builds it, 3.5-4.4 ms) gives r where the
//   library's Gamma is within 8.6e-14 T of T, so the Halley iteration of depth_ratio_solve.h meets
//   its tolerance (1e-12) at the first residual check: 0 steps. The previous frame's r is no
//   longer needed, and the result no longer depends on which frame was solved before.
// Complexity: exact: a table lookup (28-45 ns) and 1 arc-length quadrature (the residual check,
//   which also gives G), plus 1 for C unless the rest profile is precomputed (RestProfile);
//   approximate: 1 quadrature (G) plus the same 1 for C. Measured per call over 5 rest ratios and
//   an animation sweep (bench/profile ExactVsApprox): exact 508 ns vs approximate 395 ns (ratio
//   1.28-1.30) from (a0, h0); 322 vs 234 ns (1.37-1.39) from a RestProfile. Before the table the
//   exact call took 1243 ns from the bracket (2.8 Halley steps), 996 ns warm-started (2.05 steps):
//   ratios 3.14 and 2.55. Exact stays dearer because its one quadrature is at a deeper r (Eq. 9
//   is shallower: fewer panels) and for the lookup.
// Threading: pure; a RestProfile is immutable and may be shared between threads.
#include "furrow/profile/depth_controls.h"
#include "furrow/profile/shape_function.h"

#include <memory>
#include <optional>

namespace furrow::profile {

class DepthRatioTable;

enum class SolveMethod { exact, approximate };

struct ProfileSolveOptions {
  SolveMethod method = SolveMethod::exact;
  /// A0 at rest (model units); default kDefaultReachRatio * a0 (volume preserving). Must be > 2 a0.
  std::optional<double> rest_reach;
  /// Driver gain g >= 0 (1 = the driver's S as is).
  double gain = 1.0;
  /// Smooth depth limit; none by default.
  std::optional<DepthLimit> depth_limit;
  /// Not used since the exact solve starts from the depth-ratio table, which is closer to the root
  /// than any previous frame (0 steps instead of ~2); kept so that existing callers compile. The
  /// result no longer depends on it, so it is the same whatever frame was evaluated before.
  std::optional<double> warm_start_depth_ratio;
  /// Exact method: stop when |G(h_unlimited, a) - C| <= relative_tolerance * C.
  double relative_tolerance = 1e-12;
  int max_iterations = 100;
};

struct ProfileSolution {
  SolveMethod method = SolveMethod::exact;
  double effective_shrink = 1.0;    ///< S_eff (after the gain).
  double half_width = 0.0;          ///< a = S_eff a0.
  double depth = 0.0;               ///< h, after the depth limit (what to display).
  double reach = 0.0;               ///< A = S_eff A0.
  double rest_arc_length = 0.0;     ///< C = G(h0, a0).
  double arc_length = 0.0;          ///< G = G(h, a) of the returned (a, h, A).
  int iterations = 0;               ///< Newton/bisection steps (0 for approximate or stretched).
  bool stretched = false;           ///< Skin stretched past flat: h = 0.
  double net_area = 0.0;            ///< h (3A - 20a) / 48 (model units^2).
  double unlimited_depth = 0.0;     ///< h before the depth limit.
  bool depth_limit_active = false;  ///< A limit is set and changed the depth (h_unlimited > knee).
  double depth_ratio = 0.0;         ///< h_unlimited / a (a warm start for solveDepthRatio).
};

ProfileSolution solveProfile(double rest_half_width, double rest_depth, double shrink_ratio,
                             const ProfileSolveOptions& options = {});

/// What every solve from one rest profile shares, computed once: k = A0 / a0, C = G(h0, a0) and
/// the depth-ratio table for k. For many solves of one rest profile (the points of one line):
/// each saves C's quadrature, about 40% of an exact or an approximate solve (bench/profile).
/// Errors: as solveProfile for a0, h0 and A0. Complexity: 1 quadrature, plus a table build if k
/// is new (depth_ratio_tables.h).
class RestProfile {
 public:
  explicit RestProfile(double rest_half_width, double rest_depth, std::optional<double> rest_reach = std::nullopt);

  double halfWidth() const { return half_width_; }                                          ///< a0.
  double depth() const { return depth_; }                                                   ///< h0.
  double reachRatio() const { return reach_ratio_; }                                        ///< k = A0 / a0.
  double reach() const { return rest_reach_ ? *rest_reach_ : reach_ratio_ * half_width_; }  ///< A0.
  double arcLength() const { return half_width_ * normalized_arc_length_; }                 ///< C.
  double normalizedArcLength() const { return normalized_arc_length_; }                     ///< C / a0.
  std::optional<double> restReach() const { return rest_reach_; }                           ///< A0 as given.
  const DepthRatioTable& table() const { return *table_; }

 private:
  double half_width_ = 0.0, depth_ = 0.0, reach_ratio_ = 0.0, normalized_arc_length_ = 0.0;
  std::optional<double> rest_reach_;
  std::shared_ptr<const DepthRatioTable> table_;
};

/// solveProfile from a precomputed rest profile: bit-identical to the call with (a0, h0) and the
/// same options. options.rest_reach must be unset or equal to the profile's A0
/// (InvalidProfileInput otherwise: the reach belongs to the rest profile).
ProfileSolution solveProfile(const RestProfile& rest, double shrink_ratio, const ProfileSolveOptions& options = {});

/// C = G(h0, a0) for the rest profile (model units), with the same validation as solveProfile.
double restArcLength(double rest_half_width, double rest_depth, std::optional<double> rest_reach = std::nullopt);

}  // namespace furrow::profile
