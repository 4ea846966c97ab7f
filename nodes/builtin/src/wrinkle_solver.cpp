#include "furrow/nodes/wrinkle_solver.h"

#include "furrow/nodes/objects.h"
#include "registration.h"
#include "solved_entries.h"

#include <furrow/profile/solve_profile.h>
#include <furrow/region/line_stations.h>

#include <optional>

namespace furrow::nodes {

void WrinkleSolver::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "Depth of every wrinkle line at the current pose from its rest profile and its skin shrink "
      "ratio (paper section 4.1), with each line's a0, h0, reach, gain and depth limit; per line or "
      "along the lines (per depth station), lines that meet sharing one depth at the meeting point.");
  t.objectInput(Plugs::lineSet).doc("The lines (wrinkleLines.lineSet).");
  t.input(Plugs::shrink, std::vector<double>{})
      .doc("S per line (wrinkleDriver.shrink, strainDriver.shrink) or per depth station (strainDriver.stationShrink).");
  t.input(Plugs::method, "exact")
      .choices({"exact", "approx"})
      .doc("exact: keep the skin length (Newton on Eq. 6); approx: Eq. 9.");
  t.input(Plugs::depthLimitKnee, 0.5)
      .range(0.0, 0.999)
      .doc("For lines with a depthLimit L: depths up to knee * L pass unchanged, above they saturate towards L.");
  t.input(Plugs::warmStart, false)
      .doc(
          "No effect (kept for older rig files): the exact solve starts from a precomputed inverse of the arc "
          "length and takes 0 Newton steps.");
  t.output(Plugs::depth).doc("h per line (model units); with S per station, the arc-length mean of the line's station depths.");
  t.output(Plugs::stationDepth)
      .doc("h per depth station (model units), equal at the stations where lines meet (their mean): wrinkleDeformer.depth.");
  t.output(Plugs::halfWidth).doc("a per entry of shrink (model units).");
  declareDiagnostics(t, "entry of shrink");
  t.affects({Plugs::lineSet, Plugs::shrink, Plugs::method, Plugs::depthLimitKnee, Plugs::warmStart},
            {Plugs::depth, Plugs::stationDepth, Plugs::halfWidth, SolvedDiagnostics::stretched, SolvedDiagnostics::iterations,
             SolvedDiagnostics::depthLimited, SolvedDiagnostics::depthRatio});
}

namespace {

// The arc-length (trapezoid) mean of one line's station values.
double lineMean(const std::vector<double>& arcs, const double* values) {
  double sum = 0.0;
  for (size_t k = 0; k + 1 < arcs.size(); ++k) sum += 0.5 * (values[k] + values[k + 1]) * (arcs[k + 1] - arcs[k]);
  const double length = arcs.back() - arcs.front();
  return length > 0.0 ? sum / length : values[0];
}

}  // namespace

void WrinkleSolver::compute(graph::ComputeContext& c) const {
  auto lines = c.get(Plugs::lineSet);
  const auto& shrink = c.get(Plugs::shrink);
  const region::LineStations& stations = lines->stations;
  const size_t n = lines->set.lines.size();
  const size_t stationCount = static_cast<size_t>(stations.count());
  const bool perStation = shrink.size() == stationCount && shrink.size() != n;
  if (shrink.size() != n && !perStation)
    throw std::invalid_argument("input 'shrink' has " + std::to_string(shrink.size()) + " entries; the line set has " +
                                std::to_string(n) + " lines and " + std::to_string(stationCount) + " depth stations");
  const auto method = c.get(Plugs::method) == "approx" ? profile::SolveMethod::approximate : profile::SolveMethod::exact;
  const double knee = c.get(Plugs::depthLimitKnee);
  const std::vector<double>* warm = c.previous(SolvedDiagnostics::depthRatio);
  const bool useWarm = c.get(Plugs::warmStart) && warm && warm->size() == shrink.size();

  SolvedEntries solved(shrink.size());
  std::vector<char> limitedLine(n, 0);
  // One rest profile per line (k, C and the depth-ratio table): shared by its stations' solves.
  std::vector<std::optional<profile::RestProfile>> restProfile(n);
  for (size_t e = 0; e < shrink.size(); ++e) {
    const size_t l = perStation ? static_cast<size_t>(stations.line[e]) : e;
    const region::WrinkleLine& line = lines->set.lines[l];
    profile::ProfileSolveOptions options;
    options.method = method;
    options.gain = line.gain;
    if (line.depthLimit > 0) options.depth_limit = profile::DepthLimit{line.depthLimit, knee};
    if (useWarm) options.warm_start_depth_ratio = (*warm)[e];
    try {
      if (!restProfile[l]) restProfile[l].emplace(line.a0, line.h0, line.reach);
      solved.store(e, profile::solveProfile(*restProfile[l], shrink[e], options));
    } catch (const std::exception& ex) {
      throw std::invalid_argument(
          "line '" + line.name + "'" +
          (perStation ? " at station " + std::to_string(e - static_cast<size_t>(stations.offset[l])) : "") + ": " + ex.what());
    }
    limitedLine[l] |= solved.depthLimited[e] ? 1 : 0;
  }
  std::string limitedNames;
  for (size_t l = 0; l < n; ++l)
    if (limitedLine[l]) limitedNames += (limitedNames.empty() ? "" : ", ") + lines->set.lines[l].name;
  if (!limitedNames.empty()) c.warn("depth limit active on lines " + limitedNames);
  std::vector<double> lineDepth = solved.depth, stationDepth = solved.depth;
  if (perStation) {
    for (size_t l = 0; l < n; ++l) lineDepth[l] = lineMean(stations.arc[l], solved.depth.data() + stations.offset[l]);
    lineDepth.resize(n);
  } else {
    stationDepth = region::stationsFromLines(stations, solved.depth);
  }
  region::blendAtMeetings(stations, stationDepth);
  c.set(Plugs::depth, std::move(lineDepth));
  c.set(Plugs::stationDepth, std::move(stationDepth));
  c.set(Plugs::halfWidth, std::move(solved.halfWidth));
  solved.publishDiagnostics(c);
}

FURROW_BUILTIN_NODE(WrinkleSolver, "wrinkleSolver", 1)

}  // namespace furrow::nodes
