// Exact (Eq. 6) and approximate (Eq. 9) depth: agreement with bisection on the reference,
// tolerance, warm start, monotonicity, stretched skin, Eq. 9 limits and the table of
// docs/method.md#gain-and-depth-limit.
#include "furrow/profile/approximate_depth.h"
#include "furrow/profile/arc_length.h"
#include "furrow/profile/depth_ratio_solve.h"
#include "furrow/profile/errors.h"
#include "furrow/profile/solve_profile.h"
#include "reference.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace furrow::profile {
namespace {

using test::expectMessage;
using test::threeFigures;

const double kRestRatios[] = {0.02, 0.1, 0.3, 0.6, 1.5};
const double kShrinks[] = {0.999, 0.99, 0.9, 0.7, 0.5, 0.2, 0.05};

TEST(ExactSolve, NewtonAgreesWithBisectionOnReference) {
  for (double k : {kDefaultReachRatio, 3.5}) {
    for (double rest : kRestRatios) {
      for (double S : kShrinks) {
        const long double T = test::referenceGamma(rest, k) / S;
        const DepthRatioSolution newton = solveDepthRatio(normalizedArcLength(rest, k) / S, k);
        ASSERT_FALSE(newton.stretched);
        // Bracket of +-1e-4 around Newton's root, verified by the signs of the reference residual.
        const long double bisected =
            test::referenceBisection(T, k, newton.depth_ratio * (1 - 1e-4L), newton.depth_ratio * (1 + 1e-4L));
        // |Gamma(r) - T| <= 1e-12 T bounds |r - r*| by 1e-12 T / Gamma'(r*) (plus quadrature error).
        const double slope = normalizedArcLengthWithDerivative(static_cast<double>(bisected), k).derivative;
        const double bound = 1.2e-12 * static_cast<double>(T) / slope + 1e-15 * static_cast<double>(bisected);
        EXPECT_NEAR(newton.depth_ratio, static_cast<double>(bisected), bound)
            << "h0/a0 = " << rest << ", S = " << S << ", k = " << k;
        const long double residual = test::referenceGamma(newton.depth_ratio, k) - T;
        EXPECT_LE(std::fabs(static_cast<double>(residual)), 1.1e-12 * static_cast<double>(T));
      }
    }
  }
}

TEST(ExactSolve, SolutionMeetsToleranceAndKeepsLength) {
  for (double rest : kRestRatios) {
    for (double S : kShrinks) {
      const ProfileSolution s = solveProfile(0.8, 0.8 * rest, S);
      EXPECT_LE(std::fabs(s.arc_length - s.rest_arc_length), 1e-12 * s.rest_arc_length);
      // G recomputed from the returned (a, h, A) through the physical API.
      EXPECT_NEAR(arcLength({s.half_width, s.depth, s.reach}), s.rest_arc_length, 1.1e-12 * s.rest_arc_length);
      EXPECT_DOUBLE_EQ(s.half_width, S * 0.8);
      EXPECT_DOUBLE_EQ(s.reach, kDefaultReachRatio * S * 0.8);
      EXPECT_EQ(s.net_area, 0.0);
      EXPECT_EQ(s.iterations, 0);  // the depth-ratio table's start already meets the tolerance
    }
  }
}

TEST(ExactSolve, RestPoseReproducesRestDepth) {
  for (double rest : kRestRatios) {
    const ProfileSolution s = solveProfile(1.3, 1.3 * rest, 1.0);
    const double slope = normalizedArcLengthWithDerivative(rest).derivative;
    EXPECT_NEAR(s.depth, 1.3 * rest, 1.3 * 1.1e-12 * normalizedArcLength(rest) / slope);
  }
}

TEST(ExactSolve, WarmStartConvergesInFewSteps) {
  for (double rest : {0.02, 0.1, 0.3, 0.6}) {
    ProfileSolveOptions options;
    int warm_total = 0, cold_total = 0, frames = 0;
    for (int frame = 0; frame <= 120; ++frame) {  // S from 1 to 0.5 and back in 120 frames
      const double S = 0.75 + 0.25 * std::cos(frame * 3.14159265358979 / 60.0);
      const ProfileSolution s = solveProfile(1.0, rest, S, options);
      const ProfileSolution cold = solveProfile(1.0, rest, S);
      EXPECT_NEAR(s.depth, cold.depth, 1e-8 * cold.depth);
      if (frame > 0) {
        warm_total += s.iterations;
        cold_total += cold.iterations;
        ++frames;
        EXPECT_LE(s.iterations, 4) << "frame " << frame;
      }
      options.warm_start_depth_ratio = s.depth_ratio;
    }
    EXPECT_LE(warm_total, cold_total) << "h0/a0 = " << rest;
    EXPECT_LE(static_cast<double>(warm_total) / frames, 2.2) << "h0/a0 = " << rest;
  }
  // Warm start at the root: no step at all.
  const ProfileSolution s = solveProfile(1.0, 0.2, 0.8);
  ProfileSolveOptions again;
  again.warm_start_depth_ratio = s.depth_ratio;
  EXPECT_EQ(solveProfile(1.0, 0.2, 0.8, again).iterations, 0);
  // A useless warm start (far outside the bracket) still converges.
  again.warm_start_depth_ratio = 1e6;
  EXPECT_NEAR(solveProfile(1.0, 0.2, 0.8, again).depth, s.depth, 1e-9);
}

TEST(ExactSolve, SmallerShrinkGivesDeeperCrease) {
  for (const SolveMethod method : {SolveMethod::exact, SolveMethod::approximate}) {
    for (double rest : kRestRatios) {
      ProfileSolveOptions options;
      options.method = method;
      double previous = -1.0;
      for (double S = 1.3; S >= 0.02; S -= 0.01) {
        const double h = solveProfile(1.0, rest, S, options).depth;
        EXPECT_GE(h, previous) << "S = " << S;
        if (previous > 0.0) { EXPECT_GT(h, previous) << "S = " << S; }
        previous = h;
      }
    }
  }
}

TEST(ExactSolve, StretchedPastFlat) {
  // h0/a0 = 0.1: the excess length is tiny, S = 1.01 already stretches the skin flat.
  const ProfileSolution s = solveProfile(1.0, 0.1, 1.01);
  EXPECT_TRUE(s.stretched);
  EXPECT_EQ(s.depth, 0.0);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_DOUBLE_EQ(s.arc_length, s.reach);  // a flat profile is as long as its span
  EXPECT_GT(s.reach, s.rest_arc_length);
  // Just below the flat limit T = k: a shallow wrinkle, not stretched.
  const double S_flat = normalizedArcLength(0.1) / kDefaultReachRatio;
  const ProfileSolution just = solveProfile(1.0, 0.1, S_flat * (1 - 1e-6));
  EXPECT_FALSE(just.stretched);
  EXPECT_GT(just.depth, 0.0);
  EXPECT_TRUE(solveProfile(1.0, 0.1, S_flat * (1 + 1e-9)).stretched);
  EXPECT_TRUE(solveProfile(1.0, 0.0, 1.0).stretched);  // a flat rest wrinkle at rest
}

TEST(ApproximateSolve, Eq9Limits) {
  for (double a0 : {0.5, 2.0}) {
    for (double h0 : {0.0, 0.05, 0.6, 3.0}) {
      EXPECT_NEAR(approximateDepth(a0, h0, 1e-9).depth, std::hypot(h0, a0), 1e-12 * std::hypot(h0, a0));
      EXPECT_NEAR(approximateDepth(a0, h0, 1.0).depth, h0, 1e-15 * a0);
      const double S_flat = std::sqrt(1.0 + (h0 / a0) * (h0 / a0));
      const ApproximateDepth at = approximateDepth(a0, h0, S_flat);
      EXPECT_TRUE(at.stretched);
      EXPECT_EQ(at.depth, 0.0);
      EXPECT_TRUE(approximateDepth(a0, h0, S_flat * 1.5).stretched);
      EXPECT_GT(approximateDepth(a0, h0, S_flat * (1 - 1e-6)).depth, 0.0);
      EXPECT_LT(approximateDepth(a0, h0, S_flat * (1 - 1e-12)).depth, 1e-5 * a0);  // continuous at the limit
      // The closed form itself: h^2 + a^2 = h0^2 + a0^2 with a = S a0.
      const double S = 0.63, h = approximateDepth(a0, h0, S).depth;
      EXPECT_NEAR(h * h + S * S * a0 * a0, h0 * h0 + a0 * a0, 1e-13 * (h0 * h0 + a0 * a0));
    }
  }
  ProfileSolveOptions approx;
  approx.method = SolveMethod::approximate;
  const ProfileSolution s = solveProfile(1.0, 0.3, 0.8, approx);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_NEAR(s.arc_length, arcLength({s.half_width, s.depth, s.reach}), 1e-15 * s.arc_length);
  EXPECT_LT(s.arc_length, s.rest_arc_length);  // Eq. 9 loses skin length (it is shallower)
}

// docs/method.md#gain-and-depth-limit, measured independently with a high-precision reference: h/h0, exact / Eq. 9.
TEST(ExactSolve, ReproducesSensitivityTable) {
  const double shrinks[] = {0.99, 0.95, 0.9, 0.8, 0.5};
  struct Row {
    double rest;
    const char* exact[5];
    const char* approx[5];
  };
  const Row rows[] = {
      {0.1, {"3.57", "8.19", "12.2", "18.8", "35.1"}, {"1.73", "3.28", "4.47", "6.08", "8.72"}},
      {0.3, {"1.54", "2.94", "4.25", "6.43", "11.8"}, {"1.11", "1.44", "1.76", "2.24", "3.06"}},
      {0.6, {"1.18", "1.77", "2.39", "3.45", "6.13"}, {"1.03", "1.13", "1.24", "1.41", "1.76"}},
  };
  ProfileSolveOptions approx;
  approx.method = SolveMethod::approximate;
  for (const Row& row : rows) {
    for (int j = 0; j < 5; ++j) {
      const double exact = solveProfile(1.0, row.rest, shrinks[j]).depth / row.rest;
      const double eq9 = solveProfile(1.0, row.rest, shrinks[j], approx).depth / row.rest;
      EXPECT_EQ(threeFigures(exact), row.exact[j]) << "h0/a0 = " << row.rest << ", S = " << shrinks[j];
      EXPECT_EQ(threeFigures(eq9), row.approx[j]) << "h0/a0 = " << row.rest << ", S = " << shrinks[j];
    }
  }
}

TEST(ExactSolve, UserReachReportsNetArea) {
  ProfileSolveOptions options;
  options.rest_reach = 5.0;  // a0 = 1: k = 5
  const ProfileSolution s = solveProfile(1.0, 0.3, 0.9, options);
  EXPECT_DOUBLE_EQ(s.reach, 5.0 * 0.9);
  EXPECT_NEAR(s.net_area, s.depth * (3.0 * s.reach - 20.0 * s.half_width) / 48.0, 1e-15);
  EXPECT_LT(s.net_area, 0.0);
  EXPECT_LE(std::fabs(s.arc_length - s.rest_arc_length), 1e-12 * s.rest_arc_length);
  EXPECT_NEAR(s.rest_arc_length, restArcLength(1.0, 0.3, 5.0), 0.0);
}

TEST(ExactSolve, InvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectMessage([&] { solveProfile(0.0, 0.1, 0.9); }, "a0", "0");
  expectMessage([&] { solveProfile(-2.0, 0.1, 0.9); }, "a0", "-2");
  expectMessage([&] { solveProfile(nan, 0.1, 0.9); }, "a0", "nan");
  expectMessage([&] { solveProfile(1.0, -0.1, 0.9); }, "h0", "-0.1");
  expectMessage([&] { solveProfile(1.0, inf, 0.9); }, "h0", "inf");
  expectMessage([&] { solveProfile(1.0, 0.1, 0.0); }, "shrink ratio S", "0");
  expectMessage([&] { solveProfile(1.0, 0.1, -0.5); }, "shrink ratio S", "-0.5");
  expectMessage([&] { solveProfile(1.0, 0.1, nan); }, "shrink ratio S", "nan");
  expectMessage([&] { solveProfile(1.0, 0.1, inf); }, "shrink ratio S", "inf");
  ProfileSolveOptions reach;
  reach.rest_reach = 2.0;  // = 2 a0
  expectMessage([&] { solveProfile(1.0, 0.1, 0.9, reach); }, "reach A0", "2");
  reach.rest_reach = nan;
  expectMessage([&] { solveProfile(1.0, 0.1, 0.9, reach); }, "reach A0", "nan");
  ProfileSolveOptions approx;
  approx.method = SolveMethod::approximate;
  expectMessage([&] { solveProfile(1.0, 0.1, -1.0, approx); }, "shrink ratio S", "-1");
  expectMessage([&] { approximateDepth(1.0, -1.0, 0.5); }, "h0", "-1");
  EXPECT_THROW(solveDepthRatio(-1.0), InvalidProfileInput);
  EXPECT_THROW(solveDepthRatio(7.0, 1.5), InvalidProfileInput);
  DepthRatioSolveOptions bad;
  bad.warm_start = nan;
  EXPECT_THROW(solveDepthRatio(7.0, kDefaultReachRatio, bad), InvalidProfileInput);
  bad = {};
  bad.relative_tolerance = 0.0;
  EXPECT_THROW(solveDepthRatio(7.0, kDefaultReachRatio, bad), InvalidProfileInput);
}

}  // namespace
}  // namespace furrow::profile
