#pragma once
// WrinkleSolver ("wrinkleSolver", version 1): every line's depth h(t) at the current pose — the
// profileSolver of each line of a line set at once, with the line's own a0, h0, reach, gain and
// depth limit (its record in wrinkleLines.lines).
//
// Reads:    lineSet (LineSet), shrink (S per line, wrinkleDriver.shrink), method (exact: skin length
//           kept, Eq. 6; approx: Eq. 9), depthLimitKnee (for lines with a depthLimit), warmStart.
// Computes: per line: depth (h after the depth limit, model units: the line's morph weight),
//           halfWidth (a), stretched (1 where the skin is stretched past flat, h = 0), iterations,
//           depthLimited, depthRatio (unlimited h / a, the next frame's warm start).
// Affects:  every input affects every output.
// Warm start: off by default, so the same rig and pose give bit-identical depths whatever was
//           evaluated before. With warmStart on, the previous depthRatio seeds Newton (1-2 steps
//           instead of 4-7); results then agree only to the solver tolerance (|G - C| <= 1e-12 C).
// Errors:   a shrink array whose size is not the line count; the kernel's errors (S <= 0, S_eff <= 0)
//           naming the line.
// Warnings: "depth limit active on lines ...".
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

class WrinkleSolver final : public graph::Node {
 public:
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
