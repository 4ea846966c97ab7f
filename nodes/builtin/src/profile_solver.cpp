#include "furrow/nodes/profile_solver.h"

#include "registration.h"
#include "solved_entries.h"

#include <furrow/profile/errors.h>
#include <furrow/profile/solve_profile.h>

namespace furrow::nodes {

void ProfileSolver::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "Depth of a wrinkle at the current pose from its rest profile and the skin shrink ratio "
      "(paper section 4.1: skin incompressibility, Eq. 6, or the approximation Eq. 9).");
  t.input(Plugs::a0, 1.0).minimum(0.0).doc("Rest half-width a0 (model units), > 0.");
  t.input(Plugs::h0, 0.1).minimum(0.0).doc("Rest depth h0 (model units), >= 0.");
  t.input(Plugs::restReach, 0.0).minimum(0.0).doc("Rest reach A0 (model units), > 2 a0; 0 = 20 a0 / 3, which preserves volume.");
  t.input(Plugs::shrink, std::vector<double>{1.0})
      .doc("Skin shrink ratio S per point (or one for the whole line); 1 = rest, < 1 shrinks.");
  t.input(Plugs::method, "exact")
      .choices({"exact", "approx"})
      .doc("exact: keep the skin length (Newton on Eq. 6); approx: Eq. 9.");
  t.input(Plugs::gain, 1.0).minimum(0.0).doc("Driver gain g: S_eff = 1 - g (1 - S).");
  t.input(Plugs::depthLimit, 0.0)
      .minimum(0.0)
      .doc("Smooth depth limit L (model units); the depth never exceeds it. 0 = no limit.");
  t.input(Plugs::depthLimitKnee, 0.5)
      .range(0.0, 0.999)
      .doc("Depths up to knee * L pass unchanged; above, they saturate smoothly towards L.");
  t.output(Plugs::a).doc("Half-width a = S_eff a0 per entry.");
  t.output(Plugs::h).doc("Depth h per entry (after the depth limit).");
  t.output(Plugs::A).doc("Reach A = S_eff A0 per entry.");
  t.output(Plugs::effectiveShrink).doc("S_eff per entry.");
  declareDiagnostics(t, "entry");
  t.output(Plugs::restArcLength).doc("C = G(h0, a0), the skin length kept.");
  t.affects({Plugs::a0, Plugs::h0, Plugs::restReach, Plugs::shrink, Plugs::method, Plugs::gain, Plugs::depthLimit,
             Plugs::depthLimitKnee},
            {Plugs::a, Plugs::h, Plugs::A, Plugs::effectiveShrink, SolvedDiagnostics::stretched, SolvedDiagnostics::iterations,
             SolvedDiagnostics::depthLimited, SolvedDiagnostics::depthRatio, Plugs::restArcLength});
}

void ProfileSolver::compute(graph::ComputeContext& c) const {
  const double a0 = c.get(Plugs::a0), h0 = c.get(Plugs::h0);
  const auto& shrink = c.get(Plugs::shrink);
  if (shrink.empty()) throw std::invalid_argument("input 'shrink' is empty; give one S or one per point");
  profile::ProfileSolveOptions options;
  options.method = c.get(Plugs::method) == "approx" ? profile::SolveMethod::approximate : profile::SolveMethod::exact;
  if (const double reach = c.get(Plugs::restReach); reach > 0) options.rest_reach = reach;
  options.gain = c.get(Plugs::gain);
  if (const double limit = c.get(Plugs::depthLimit); limit > 0) {
    options.depth_limit = profile::DepthLimit{limit, c.get(Plugs::depthLimitKnee)};
  }
  const std::vector<double>* warm = c.previous(SolvedDiagnostics::depthRatio);
  const bool useWarm = warm && warm->size() == shrink.size();

  const size_t n = shrink.size();
  SolvedEntries solved(n);
  for (size_t i = 0; i < n; ++i) {
    if (useWarm) options.warm_start_depth_ratio = (*warm)[i];
    try {
      solved.store(i, profile::solveProfile(a0, h0, shrink[i], options));
    } catch (const profile::InvalidProfileInput& e) {
      throw std::invalid_argument(n == 1 ? std::string(e.what()) : "entry " + std::to_string(i) + ": " + e.what());
    }
  }
  if (solved.limitedCount > 0) {
    c.warn("depth limit active at " + std::to_string(solved.limitedCount) + " of " + std::to_string(n) + " entries");
  }
  c.set(Plugs::a, std::move(solved.halfWidth));
  c.set(Plugs::h, std::move(solved.depth));
  c.set(Plugs::A, std::move(solved.reach));
  c.set(Plugs::effectiveShrink, std::move(solved.effectiveShrink));
  solved.publishDiagnostics(c);
  c.set(Plugs::restArcLength, profile::restArcLength(a0, h0, options.rest_reach));
}

FURROW_BUILTIN_NODE(ProfileSolver, "profileSolver", 1)

}  // namespace furrow::nodes
