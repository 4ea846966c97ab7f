#pragma once
// ProfileSolver ("profileSolver", version 1): the wrinkle's depth at the current pose.
//
// Reads:    a0, h0 (rest half-width and depth, model units), restReach (0 = the volume-preserving
//           20 a0 / 3), shrink (S per point, or one S for the whole line), method (exact: skin
//           length kept, Eq. 6, Newton; approx: Eq. 9), gain (S_eff = 1 - gain (1 - S)),
//           depthLimit (0 = none; else the smooth limit of furrow/profile/depth_controls.h with
//           knee depthLimitKnee).
// Computes: per entry of `shrink`: a, h, A, effectiveShrink, stretched (1 where the skin is
//           stretched past flat and h = 0), iterations (Newton steps), depthLimited (1 where the
//           limit changed h), depthRatio (unlimited h / a, the next warm start); and the scalar
//           restArcLength C. All outputs come from one compute (furrow::profile::solveProfile).
// Affects:  every input affects every output.
// Start:    the exact solve starts from a precomputed inverse of the arc length
//           (depth_ratio_table.h) and meets its tolerance in 0 Newton steps, whatever was
//           evaluated before (depthRatio is still published).
// Errors:   invalid parameters (a0 <= 0, h0 < 0, reach <= 2 a0, S <= 0 or not finite, S_eff <= 0)
//           make the node fail with the kernel's message and the index of the entry at fault.
// Warnings: "depth limit active at N of M entries".
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

class ProfileSolver final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h); the diagnostic outputs (stretched, iterations,
  // depthLimited, depthRatio) are SolvedDiagnostics' (src/solved_entries.h), shared by both solvers.
  struct Plugs {
    static constexpr graph::Input<double> a0{"a0"};
    static constexpr graph::Input<double> h0{"h0"};
    static constexpr graph::Input<double> restReach{"restReach"};
    static constexpr graph::Input<std::vector<double>> shrink{"shrink"};
    static constexpr graph::Input<std::string> method{"method"};
    static constexpr graph::Input<double> gain{"gain"};
    static constexpr graph::Input<double> depthLimit{"depthLimit"};
    static constexpr graph::Input<double> depthLimitKnee{"depthLimitKnee"};
    static constexpr graph::Output<std::vector<double>> a{"a"};
    static constexpr graph::Output<std::vector<double>> h{"h"};
    static constexpr graph::Output<std::vector<double>> A{"A"};
    static constexpr graph::Output<std::vector<double>> effectiveShrink{"effectiveShrink"};
    static constexpr graph::Output<double> restArcLength{"restArcLength"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
