#include "furrow/nodes/wrinkle_solver.h"

#include "furrow/nodes/objects.h"
#include "registration.h"
#include "solved_entries.h"

#include <furrow/profile/solve_profile.h>

namespace furrow::nodes {

using graph::ValueType;

void WrinkleSolver::declare(graph::NodeTypeBuilder& t) {
  t.doc("Depth of every wrinkle line at the current pose from its rest profile and its skin shrink "
        "ratio (paper section 4.1), with each line's a0, h0, reach, gain and depth limit.");
  t.objectInput("lineSet", std::string(LineSetObject::kTypeName)).doc("The lines (wrinkleLines.lineSet).");
  t.input("shrink", std::vector<double>{}).doc("S per line (wrinkleDriver.shrink).");
  t.input("method", "exact").choices({"exact", "approx"})
      .doc("exact: keep the skin length (Newton on Eq. 6); approx: Eq. 9.");
  t.input("depthLimitKnee", 0.5).range(0.0, 0.999)
      .doc("For lines with a depthLimit L: depths up to knee * L pass unchanged, above they saturate towards L.");
  t.input("warmStart", false)
      .doc("Seed Newton with the previous frame's result: fewer steps, but results then depend on the frame order "
           "(equal only to the solver tolerance, not bit for bit).");
  t.output("depth", ValueType::DoubleArray).doc("h per line (model units).");
  t.output("halfWidth", ValueType::DoubleArray).doc("a per line (model units).");
  declareDiagnostics(t, "line");
  t.affects({"lineSet", "shrink", "method", "depthLimitKnee", "warmStart"},
            {"depth", "halfWidth", "stretched", "iterations", "depthLimited", "depthRatio"});
}

void WrinkleSolver::compute(graph::ComputeContext& c) const {
  auto lines = c.getObject<LineSetObject>("lineSet");
  const auto& shrink = c.get<std::vector<double>>("shrink");
  const size_t n = lines->set.lines.size();
  if (shrink.size() != n)
    throw std::invalid_argument("input 'shrink' has " + std::to_string(shrink.size()) + " entries, the line set " +
                                std::to_string(n) + " lines");
  const auto method = c.get<std::string>("method") == "approx" ? profile::SolveMethod::approximate
                                                               : profile::SolveMethod::exact;
  const double knee = c.get<double>("depthLimitKnee");
  const auto* warm = std::get_if<std::vector<double>>(&c.previous("depthRatio"));
  const bool useWarm = c.get<bool>("warmStart") && warm && warm->size() == n;

  SolvedEntries solved(n);
  std::string limitedNames;
  for (size_t l = 0; l < n; ++l) {
    const region::WrinkleLine& line = lines->set.lines[l];
    profile::ProfileSolveOptions options;
    options.method = method;
    options.rest_reach = line.reach;
    options.gain = line.gain;
    if (line.depthLimit > 0) options.depth_limit = profile::DepthLimit{line.depthLimit, knee};
    if (useWarm) options.warm_start_depth_ratio = (*warm)[l];
    try {
      solved.store(l, profile::solveProfile(line.a0, line.h0, shrink[l], options));
    } catch (const std::exception& e) {
      throw std::invalid_argument("line '" + line.name + "': " + e.what());
    }
    if (solved.depthLimited[l]) limitedNames += (limitedNames.empty() ? "" : ", ") + line.name;
  }
  if (!limitedNames.empty()) c.warn("depth limit active on lines " + limitedNames);
  c.set("depth", std::move(solved.depth));
  c.set("halfWidth", std::move(solved.halfWidth));
  solved.publishDiagnostics(c);
}

FURROW_BUILTIN_NODE(WrinkleSolver, "wrinkleSolver", 1)

}  // namespace furrow::nodes
