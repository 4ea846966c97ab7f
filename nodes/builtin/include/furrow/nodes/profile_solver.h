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
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
