// The depth-ratio table (depth_ratio_table.h): accuracy against a long double reference and
// against solveDepthRatio over seeded samples of T for several k, the 0-step exact solve it gives
// solveProfile, RestProfile, the shared cache (depth_ratio_tables.h) and bad input.
#include "furrow/profile/depth_ratio_table.h"
#include "furrow/profile/arc_length.h"
#include "furrow/profile/depth_ratio_solve.h"
#include "furrow/profile/depth_ratio_tables.h"
#include "furrow/profile/errors.h"
#include "furrow/profile/solve_profile.h"
#include "reference.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace furrow::profile {
namespace {

using test::expectMessage;
using test::threeFigures;

const double kReachRatios[] = {2.5, 4.0, kDefaultReachRatio, 10.0, 50.0};

// log-uniform in [lo, hi].
double logUniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

// The table's own accuracy, free of the library's quadrature: r drawn first, d = Gamma(r) - k from
// the long double reference, then r back from the table. The double rounding of d adds at most
// 1.1e-16 to the relative error of r (d log r / d log d <= 1).
TEST(DepthRatioTable, MatchesLongDoubleReference) {
  double worst = 0.0;
  for (double k : kReachRatios) {
    const DepthRatioTable table(k);
    std::mt19937_64 rng(1234);
    for (int i = 0; i < 120; ++i) {
      const double r = logUniform(rng, 1e-7, 1e8);
      const double d = static_cast<double>(test::referenceExcess(r, k));
      const double error = std::fabs(table.depthRatioForExcess(d) - r) / r;
      worst = std::max(worst, error);
      EXPECT_LE(error, 5e-15) << "r = " << r << ", k = " << k;
    }
  }
  RecordProperty("worst_relative_error", threeFigures(worst));
}

// Against the library's inverse: solveDepthRatio converged far past its default (1e-15). The two
// differ by the table's error plus the library quadrature's: its Gamma is within 1e-13 of the
// truth (arc_length.h), which moves its root by up to 1e-13 T / Gamma'(r), the bound below. At
// the table's r the residual of the library's Gamma is what the exact solve checks first: below
// 1e-13 T, so no Halley step is needed.
TEST(DepthRatioTable, AgreesWithSolveDepthRatioAndNeedsNoStep) {
  DepthRatioSolveOptions tight;
  tight.relative_tolerance = 1e-15;
  double worst_relative = 0.0, worst_residual = 0.0;
  for (double k : kReachRatios) {
    const DepthRatioTable table(k);
    std::mt19937_64 rng(99);
    for (int i = 0; i < 3000; ++i) {
      const double T = k + logUniform(rng, 1e-12, 1e12);
      const double r = table.depthRatio(T);
      const DepthRatioSolution solved = solveDepthRatio(T, k, tight);
      const double slope = normalizedArcLengthWithDerivative(solved.depth_ratio, k).derivative;
      EXPECT_NEAR(r, solved.depth_ratio, 5e-15 * solved.depth_ratio + 1e-13 * T / slope) << "T = " << T << ", k = " << k;
      if (T - k >= 1.0)  // where T - k defines r to better than the quadrature error
        worst_relative = std::max(worst_relative, std::fabs(r - solved.depth_ratio) / solved.depth_ratio);
      const double residual = std::fabs(normalizedArcLength(r, k) - T) / T;
      worst_residual = std::max(worst_residual, residual);
      EXPECT_LE(residual, 1e-13) << "T = " << T << ", k = " << k;
      DepthRatioSolveOptions started;
      started.warm_start = r;
      EXPECT_EQ(solveDepthRatio(T, k, started).iterations, 0) << "T = " << T << ", k = " << k;
    }
  }
  RecordProperty("worst_relative_difference_d_over_1", threeFigures(worst_relative));
  RecordProperty("worst_relative_residual", threeFigures(worst_residual));
}

// Outside the k above: near 2 the pieces reach their minimum width and the error rises; for large k
// the table stays exact but the library quadrature (tested for k <= 40) is not, and the solve
// then takes its one Halley step.
TEST(DepthRatioTable, ExtremeReachRatiosStayWithinOneStep) {
  for (const auto& [k, accuracy] : {std::pair{2.001, 3e-13}, std::pair{1e4, 5e-15}}) {
    const DepthRatioTable table(k);
    std::mt19937_64 rng(31);
    for (int i = 0; i < 30; ++i) {
      const double r = logUniform(rng, 1e-7, 1e8);
      const double d = static_cast<double>(test::referenceExcess(r, k));
      EXPECT_NEAR(table.depthRatioForExcess(d), r, accuracy * r) << "r = " << r << ", k = " << k;
      const double T = k + logUniform(rng, 1e-12, 1e12);
      DepthRatioSolveOptions started;
      started.warm_start = table.depthRatio(T);
      EXPECT_LE(solveDepthRatio(T, k, started).iterations, 1) << "T = " << T << ", k = " << k;
    }
  }
}

// Past the tabulated range (d > e^20) the table is the asymptote r = (d + k - c) / M, up to the
// largest T the solver accepts.
TEST(DepthRatioTable, LargeTargetsFollowTheAsymptote) {
  for (double k : {2.5, kDefaultReachRatio, 50.0}) {
    const DepthRatioTable table(k);
    DepthRatioSolveOptions tight;
    tight.relative_tolerance = 1e-15;
    std::mt19937_64 rng(5);
    for (int i = 0; i < 40; ++i) {
      const double T = logUniform(rng, 1e6, 1e150);
      const double r = solveDepthRatio(T, k, tight).depth_ratio;
      EXPECT_NEAR(table.depthRatio(T), r, 3e-15 * r) << "T = " << T << ", k = " << k;
    }
    const double top = solveDepthRatio(1e150, k, tight).depth_ratio;
    EXPECT_NEAR(table.depthRatio(1e150), top, 3e-15 * top);
  }
}

TEST(DepthRatioTable, StretchedAndTheFlatLimit) {
  const DepthRatioTable table(4.0);
  EXPECT_EQ(table.depthRatio(4.0), 0.0);
  EXPECT_EQ(table.depthRatio(1.0), 0.0);
  const double just = std::nextafter(4.0, 5.0);
  const double r = table.depthRatio(just);
  EXPECT_GT(r, 0.0);
  // Gamma = k + Gamma''(0) r^2 / 2 to O(r^4): the onset is a square root.
  const double curvature = normalizedArcLengthWithDerivative(0.0, 4.0).second_derivative;
  EXPECT_NEAR(r, std::sqrt(2.0 * (just - 4.0) / curvature), 1e-15 * r);
  EXPECT_EQ(table.reachRatio(), 4.0);
  EXPECT_GT(table.pieces(), 1);
  EXPECT_EQ(table.nodes(), table.pieces() * DepthRatioTable::kNodesPerPiece);
}

TEST(DepthRatioTable, DeterministicAndSharedAcrossThreads) {
  const DepthRatioTable a(7.25), b(7.25);
  std::vector<double> expected;
  for (double T = 7.2500001; T < 1e6; T *= 1.37) {
    EXPECT_EQ(a.depthRatio(T), b.depthRatio(T));
    expected.push_back(a.depthRatio(T));
  }
  DepthRatioTableCache cache(8);
  std::vector<std::vector<double>> seen(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      const auto table = cache.get(7.25);
      for (double T = 7.2500001; T < 1e6; T *= 1.37) seen[t].push_back(table->depthRatio(T));
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const auto& values : seen) EXPECT_EQ(values, expected);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(cache.get(7.25), cache.get(7.25));
}

TEST(DepthRatioTableCache, DropsTheLeastRecentlyUsedPastItsCapacity) {
  DepthRatioTableCache cache(2);
  const auto three = cache.get(3.0);
  const auto four = cache.get(4.0);
  EXPECT_EQ(cache.get(3.0), three);  // 3 is now the most recent
  const auto five = cache.get(5.0);  // drops 4
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.get(3.0), three);
  const auto four_again = cache.get(4.0);  // rebuilt, drops 5
  EXPECT_NE(four_again, four);
  EXPECT_EQ(four_again->depthRatio(9.0), four->depthRatio(9.0));  // the dropped one still works
  EXPECT_EQ(sharedDepthRatioTable().get(), &defaultDepthRatioTable());
  EXPECT_EQ(sharedDepthRatioTable(4.5), sharedDepthRatioTable(4.5));
}

// What solveProfile users get: the exact solve in 0 steps, the same tolerance, for the default and
// user reach ratios over a seeded sample of rest profiles and shrinks.
TEST(DepthRatioTable, ExactSolveTakesNoStep) {
  std::mt19937_64 rng(2024);
  for (double k : kReachRatios) {
    ProfileSolveOptions options;
    if (k != kDefaultReachRatio) options.rest_reach = k * 0.7;
    for (int i = 0; i < 300; ++i) {
      const double rest = logUniform(rng, 1e-3, 3.0), S = logUniform(rng, 0.05, 1.2);
      const ProfileSolution s = solveProfile(0.7, 0.7 * rest, S, options);
      EXPECT_EQ(s.iterations, 0) << "h0/a0 = " << rest << ", S = " << S << ", k = " << k;
      if (!s.stretched) {
        EXPECT_LE(std::fabs(s.arc_length - s.rest_arc_length), 1e-12 * s.rest_arc_length);
        EXPECT_NEAR(arcLength({s.half_width, s.depth, s.reach}), s.rest_arc_length, 1.1e-12 * s.rest_arc_length);
      }
    }
  }
}

TEST(RestProfile, SolvesBitIdenticallyToTheDirectCall) {
  std::mt19937_64 rng(77);
  for (const std::optional<double> reach : {std::optional<double>(), std::optional<double>(3.1)}) {
    const RestProfile rest(0.5, 0.12, reach);
    EXPECT_EQ(rest.arcLength(), restArcLength(0.5, 0.12, reach));
    for (const SolveMethod method : {SolveMethod::exact, SolveMethod::approximate}) {
      ProfileSolveOptions options;
      options.method = method;
      options.gain = 0.8;
      options.depth_limit = DepthLimit{0.4, 0.5};
      for (int i = 0; i < 50; ++i) {
        const double S = logUniform(rng, 0.1, 1.5);
        const ProfileSolution from_rest = solveProfile(rest, S, options);
        options.rest_reach = reach;
        const ProfileSolution direct = solveProfile(0.5, 0.12, S, options);
        EXPECT_EQ(solveProfile(rest, S, options).depth, from_rest.depth);  // the same reach may be repeated
        options.rest_reach.reset();
        EXPECT_EQ(from_rest.depth, direct.depth);
        EXPECT_EQ(from_rest.arc_length, direct.arc_length);
        EXPECT_EQ(from_rest.rest_arc_length, direct.rest_arc_length);
        EXPECT_EQ(from_rest.reach, direct.reach);
        EXPECT_EQ(from_rest.iterations, direct.iterations);
        EXPECT_EQ(from_rest.stretched, direct.stretched);
      }
    }
  }
}

TEST(RestProfile, WarmStartNoLongerChangesTheResult) {
  ProfileSolveOptions warm;
  for (double S = 1.0; S > 0.3; S -= 0.05) {
    const ProfileSolution cold = solveProfile(1.0, 0.2, S);
    const ProfileSolution started = solveProfile(1.0, 0.2, S, warm);
    EXPECT_EQ(started.depth, cold.depth);
    warm.warm_start_depth_ratio = started.depth_ratio * 1.1;
  }
}

TEST(DepthRatioTable, InvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectMessage([&] { DepthRatioTable table(2.0); }, "reach ratio k", "2");
  expectMessage([&] { DepthRatioTable table(nan); }, "reach ratio k", "nan");
  expectMessage([&] { sharedDepthRatioTable(-inf); }, "reach ratio k", "-inf");
  expectMessage([&] { DepthRatioTableCache cache(0); }, "capacity", "0");
  const DepthRatioTable& table = defaultDepthRatioTable();
  expectMessage([&] { table.depthRatio(nan); }, "target length T", "nan");
  expectMessage([&] { table.depthRatio(-1.0); }, "target length T", "-1");
  expectMessage([&] { table.depthRatio(0.0); }, "target length T", "0");
  expectMessage([&] { table.depthRatio(2e150); }, "target length T", "2e+150");
  expectMessage([&] { table.depthRatioForExcess(0.0); }, "excess length d", "0");
  expectMessage([&] { table.depthRatioForExcess(inf); }, "excess length d", "inf");
  expectMessage([&] { RestProfile rest(0.0, 0.1); }, "a0", "0");
  expectMessage([&] { RestProfile rest(1.0, -0.1); }, "h0", "-0.1");
  expectMessage([&] { RestProfile rest(1.0, 0.1, 1.5); }, "reach A0", "1.5");
  ProfileSolveOptions other_reach;
  other_reach.rest_reach = 4.0;
  expectMessage([&] { solveProfile(RestProfile(1.0, 0.1), 0.9, other_reach); }, "RestProfile", "4");
  expectMessage([&] { solveProfile(RestProfile(1.0, 0.1), -0.9); }, "shrink ratio S", "-0.9");
}

}  // namespace
}  // namespace furrow::profile
