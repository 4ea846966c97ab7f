#pragma once
// WrinkleSolver ("wrinkleSolver", version 1): every line's depth h(t) at the current pose — the
// profileSolver of each line of a line set at once, with the line's own a0, h0, reach, gain and
// depth limit (its record in wrinkleLines.lines).
//
// Reads:    lineSet (LineSet, with its depth stations), shrink (S per line: wrinkleDriver.shrink,
//           strainDriver.shrink; or S per depth station: strainDriver.stationShrink), method
//           (exact: skin length kept, Eq. 6; approx: Eq. 9), depthLimitKnee (for lines with a
//           depthLimit), warmStart.
// Computes: one solve per entry of shrink (docs/method.md#depth-along-the-line):
//           stationDepth (h per depth station, after the depth limit, model units: what
//           wrinkleDeformer.depth takes; with S per line every station of a line has the line's
//           h), then at every point where lines meet (shared end, T-junction, crossing) the
//           meeting stations get the mean of the lines' depths there, fading back to each line's
//           own depth over the junction blend (furrow/region/line_stations.h: blendAtMeetings);
//           depth (h per line: the line's solve with S per line, the arc-length mean of its
//           station depths before the blend with S per station); per entry of shrink: halfWidth
//           (a), stretched (1 where the skin is stretched past flat, h = 0), iterations,
//           depthLimited, depthRatio (unlimited h / a, the next frame's warm start).
// Affects:  every input affects every output.
// Warm start: warmStart is kept for rig files that set it and has no effect: the exact solve
//           starts from a precomputed inverse of the arc length (depth_ratio_table.h, 0 Newton
//           steps), so the same rig and pose give bit-identical depths whatever was evaluated
//           before. One RestProfile per line is shared by its stations' solves.
// Errors:   a shrink array whose size is neither the line count nor the station count; the
//           kernel's errors (S <= 0, S_eff <= 0) naming the line (and the station).
// Warnings: "depth limit active on lines ...".
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct LineSetObject;

class WrinkleSolver final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h); the diagnostic outputs (stretched, iterations,
  // depthLimited, depthRatio) are SolvedDiagnostics' (src/solved_entries.h), shared by both solvers.
  struct Plugs {
    static constexpr graph::ObjectInput<LineSetObject> lineSet{"lineSet"};
    static constexpr graph::Input<std::vector<double>> shrink{"shrink"};
    static constexpr graph::Input<std::string> method{"method"};
    static constexpr graph::Input<double> depthLimitKnee{"depthLimitKnee"};
    static constexpr graph::Input<bool> warmStart{"warmStart"};
    static constexpr graph::Output<std::vector<double>> depth{"depth"};
    static constexpr graph::Output<std::vector<double>> stationDepth{"stationDepth"};
    static constexpr graph::Output<std::vector<double>> halfWidth{"halfWidth"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
