// Driver gain and smooth depth limit (docs/method.md#gain-and-depth-limit): formulas, continuity,
// monotonicity, bound, and how solveProfile reports them.
#include "furrow/profile/depth_controls.h"
#include "furrow/profile/arc_length.h"
#include "furrow/profile/errors.h"
#include "furrow/profile/solve_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace furrow::profile {
namespace {

TEST(Gain, EffectiveShrink) {
  EXPECT_DOUBLE_EQ(effectiveShrink(0.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(effectiveShrink(0.5, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(effectiveShrink(0.5, 0.2), 0.9);
  EXPECT_DOUBLE_EQ(effectiveShrink(1.5, 0.2), 1.1);
  EXPECT_DOUBLE_EQ(effectiveShrink(0.9, 2.0), 0.8);
}

TEST(Gain, SolverUsesAndReportsEffectiveShrink) {
  ProfileSolveOptions options;
  options.gain = 0.1;
  const ProfileSolution s = solveProfile(1.0, 0.1, 0.5, options);
  EXPECT_DOUBLE_EQ(s.effective_shrink, 0.95);
  EXPECT_DOUBLE_EQ(s.half_width, 0.95);
  EXPECT_NEAR(s.depth, solveProfile(1.0, 0.1, 0.95).depth, 1e-12);
  options.gain = 0.0;  // frozen at rest
  EXPECT_NEAR(solveProfile(1.0, 0.1, 0.5, options).depth, 0.1, 1e-9);
  // Depth grows continuously and monotonically with the gain for a shrinking skin.
  double previous = 0.0;
  for (double g = 0.0; g <= 1.5; g += 0.01) {
    options.gain = g;
    const double h = solveProfile(1.0, 0.3, 0.6, options).depth;
    EXPECT_GT(h, previous) << "g = " << g;
    previous = h;
  }
}

TEST(DepthLimit, IdentityBelowKneeAndPlainTanhWithoutKnee) {
  const DepthLimit limit{2.0, 0.5};
  for (double h = 0.0; h <= 1.0; h += 0.05) EXPECT_EQ(limitDepth(h, limit), h);
  for (double h : {0.0, 0.3, 1.0, 5.0}) EXPECT_DOUBLE_EQ(limitDepth(h, {2.0, 0.0}), 2.0 * std::tanh(h / 2.0));
}

TEST(DepthLimit, ContinuousMonotoneAndBounded) {
  for (double knee : {0.0, 0.3, 0.5, 0.9}) {
    const DepthLimit limit{1.5, knee};
    double previous = -1.0;
    for (double h = 0.0; h <= 40.0; h += 1e-3) {
      const double out = limitDepth(h, limit);
      EXPECT_LE(out, limit.limit);
      EXPECT_LE(out, h);
      EXPECT_GE(out, previous);
      const double span = limit.limit * (1.0 - knee);
      if (h - knee * limit.limit < 5.0 * span && h > 0.0) {
        EXPECT_GT(out, previous);  // strictly, while tanh resolves
      }
      if (previous >= 0.0) {
        EXPECT_LE(out - previous, 1e-3 + 1e-15);  // slope <= 1: no jump
      }
      previous = out;
    }
    EXPECT_LE(limitDepth(1e300, limit), limit.limit);
    // C1 and C2 at the knee: one-sided difference quotients match.
    const double K = knee * limit.limit, e = 1e-5;
    const double above = (limitDepth(K + e, limit) - limitDepth(K, limit)) / e;
    if (K > e) { EXPECT_NEAR((limitDepth(K, limit) - limitDepth(K - e, limit)) / e, 1.0, 1e-9); }
    EXPECT_NEAR(above, 1.0, 1e-6);
    const double curvature = (limitDepth(K + 2 * e, limit) - 2 * limitDepth(K + e, limit) + limitDepth(K, limit)) / (e * e);
    const double span = limit.limit - K;  // |f''(K + e)| ~ 2 e / span^2 -> 0 at the knee
    EXPECT_NEAR(curvature, 0.0, 6.0 * e / (span * span) + 1e-4);
  }
}

TEST(DepthLimit, SolverReportsBothDepths) {
  ProfileSolveOptions options;
  options.depth_limit = DepthLimit{0.5, 0.5};
  const ProfileSolution deep = solveProfile(1.0, 0.1, 0.5, options);  // unlimited ~3.5
  EXPECT_TRUE(deep.depth_limit_active);
  EXPECT_GT(deep.unlimited_depth, 3.0);
  EXPECT_DOUBLE_EQ(deep.depth, limitDepth(deep.unlimited_depth, *options.depth_limit));
  EXPECT_LT(deep.depth, 0.5);
  EXPECT_NEAR(deep.arc_length, arcLength({deep.half_width, deep.depth, deep.reach}), 1e-15 * deep.arc_length);
  EXPECT_LT(deep.arc_length, deep.rest_arc_length);                              // the limit gives up incompressibility, visibly
  EXPECT_NEAR(deep.depth_ratio * deep.half_width, deep.unlimited_depth, 1e-15);  // warm start unaffected
  const ProfileSolution rest = solveProfile(1.0, 0.1, 1.0, options);
  EXPECT_FALSE(rest.depth_limit_active);  // rest depth 0.1 below the knee 0.25: untouched
  EXPECT_EQ(rest.depth, rest.unlimited_depth);
  // Animated through the limit: monotone in S, never above L, and never changing faster than the
  // unlimited depth does (the limit is 1-Lipschitz: it cannot add a pop).
  ProfileSolution previous = solveProfile(1.0, 0.1, 1.0, options);
  for (double S = 0.998; S >= 0.3; S -= 0.002) {
    const ProfileSolution s = solveProfile(1.0, 0.1, S, options);
    EXPECT_GE(s.depth, previous.depth) << "S = " << S;
    EXPECT_LE(s.depth - previous.depth, s.unlimited_depth - previous.unlimited_depth + 1e-15) << "S = " << S;
    EXPECT_LE(s.depth, 0.5);
    previous = s;
  }
}

TEST(Controls, InvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(effectiveShrink(0.0, 1.0), InvalidProfileInput);
  EXPECT_THROW(effectiveShrink(0.5, -1.0), InvalidProfileInput);
  EXPECT_THROW(effectiveShrink(0.5, nan), InvalidProfileInput);
  try {
    effectiveShrink(0.4, 2.0);  // S_eff = -0.2: an error, never clamped
    ADD_FAILURE() << "no exception";
  } catch (const InvalidProfileInput& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("S_eff"), std::string::npos) << message;
    EXPECT_NE(message.find("g = 2"), std::string::npos) << message;
  }
  EXPECT_THROW(limitDepth(1.0, {0.0, 0.5}), InvalidProfileInput);
  EXPECT_THROW(limitDepth(1.0, {-1.0, 0.5}), InvalidProfileInput);
  EXPECT_THROW(limitDepth(1.0, {nan, 0.5}), InvalidProfileInput);
  EXPECT_THROW(limitDepth(1.0, {1.0, 1.0}), InvalidProfileInput);
  EXPECT_THROW(limitDepth(1.0, {1.0, -0.1}), InvalidProfileInput);
  EXPECT_THROW(limitDepth(-1.0, {1.0, 0.5}), InvalidProfileInput);
  ProfileSolveOptions options;
  options.depth_limit = DepthLimit{-2.0, 0.5};
  EXPECT_THROW(solveProfile(1.0, 0.1, 1.0, options), InvalidProfileInput);  // even when unused
  options = {};
  options.gain = 3.0;
  EXPECT_THROW(solveProfile(1.0, 0.1, 0.5, options), InvalidProfileInput);
}

}  // namespace
}  // namespace furrow::profile
