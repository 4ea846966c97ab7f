#pragma once
// What profileSolver (one line, per point) and wrinkleSolver (per line) both publish: one
// furrow::profile::ProfileSolution per entry, split into arrays, plus the diagnostic plugs they
// declare alike.
#include <furrow/graph/node.h>
#include <furrow/graph/node_type.h>
#include <furrow/graph/value.h>
#include <furrow/profile/solve_profile.h>

#include <string>
#include <vector>

namespace furrow::nodes {

// The diagnostic outputs both solvers declare (declareDiagnostics) and set (publishDiagnostics).
struct SolvedDiagnostics {
  static constexpr graph::Output<std::vector<graph::Int>> stretched{"stretched"};
  static constexpr graph::Output<std::vector<graph::Int>> iterations{"iterations"};
  static constexpr graph::Output<std::vector<graph::Int>> depthLimited{"depthLimited"};
  static constexpr graph::Output<std::vector<double>> depthRatio{"depthRatio"};
};

struct SolvedEntries {
  explicit SolvedEntries(size_t n)
      : halfWidth(n), depth(n), reach(n), effectiveShrink(n), depthRatio(n), stretched(n), iterations(n), depthLimited(n) {}

  void store(size_t i, const profile::ProfileSolution& s) {
    halfWidth[i] = s.half_width;
    depth[i] = s.depth;
    reach[i] = s.reach;
    effectiveShrink[i] = s.effective_shrink;
    depthRatio[i] = s.depth_ratio;
    stretched[i] = s.stretched;
    iterations[i] = s.iterations;
    depthLimited[i] = s.depth_limit_active;
    limitedCount += s.depth_limit_active;
  }

  // Sets stretched, iterations, depthLimited and depthRatio (the plugs declareDiagnostics adds).
  void publishDiagnostics(graph::ComputeContext& c) {
    c.set(SolvedDiagnostics::stretched, std::move(stretched));
    c.set(SolvedDiagnostics::iterations, std::move(iterations));
    c.set(SolvedDiagnostics::depthLimited, std::move(depthLimited));
    c.set(SolvedDiagnostics::depthRatio, std::move(depthRatio));
  }

  std::vector<double> halfWidth, depth, reach, effectiveShrink, depthRatio;
  std::vector<graph::Int> stretched, iterations, depthLimited;
  size_t limitedCount = 0;
};

// The diagnostic outputs both solvers have, per `entry` ("entry" or "line").
inline void declareDiagnostics(graph::NodeTypeBuilder& t, const std::string& entry) {
  t.output(SolvedDiagnostics::stretched).doc("1 where the skin is stretched past flat (h = 0), per " + entry + ".");
  t.output(SolvedDiagnostics::iterations).doc("Newton steps per " + entry + " (0 for approx).");
  t.output(SolvedDiagnostics::depthLimited).doc("1 where the depth limit changed h, per " + entry + ".");
  t.output(SolvedDiagnostics::depthRatio).doc("Unlimited h / a per " + entry + ": the next frame's warm start.");
}

}  // namespace furrow::nodes
