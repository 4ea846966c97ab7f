// Arc length Gamma(r; k) and G(h, a): agreement with a long double reference, derivative, bounds.
#include "furrow/profile/arc_length.h"
#include "furrow/profile/errors.h"
#include "reference.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace furrow::profile {
namespace {

std::vector<double> ratioGrid() {
  std::vector<double> r = {0.0, 1e-8, 1e-3, 0.05, 0.1, 0.3, 0.6};
  for (double v = 1.0; v <= 1.1e5; v *= 2.15) r.push_back(v);
  return r;
}

const double kReachRatios[] = {2.05, 3.0, kDefaultReachRatio, 10.0, 40.0};

TEST(ArcLength, MatchesHighPrecisionReference) {
  double worst = 0.0;
  for (double k : kReachRatios) {
    for (double r : ratioGrid()) {
      const long double reference = test::referenceGamma(r, k);
      const double value = normalizedArcLength(r, k);
      const double error = static_cast<double>(std::fabs((value - reference) / reference));
      worst = std::max(worst, error);
      EXPECT_LE(error, 1e-13) << "r = " << r << ", k = " << k;
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// Between the grid points above: a 1%-spaced scan, where the error peaks just before a panel is
// split (the nearest singularity is then on its ellipse): 8.6e-14 at r = 0.43 for k = 2.5.
TEST(ArcLength, MatchesReferenceOnADenseScan) {
  double worst = 0.0;
  for (double k : {2.5, kDefaultReachRatio, 50.0}) {
    for (double r = 1e-3; r < 1e5; r *= 1.01) {
      const long double reference = test::referenceGamma(r, k);
      const double error = static_cast<double>(std::fabs((normalizedArcLength(r, k) - reference) / reference));
      worst = std::max(worst, error);
      EXPECT_LE(error, 1e-13) << "r = " << r << ", k = " << k;
    }
  }
  RecordProperty("worst_relative_error", test::threeFigures(worst));
}

TEST(ArcLength, DerivativeMatchesReferenceDifference) {
  for (double k : {3.0, kDefaultReachRatio}) {
    for (double r : {0.05, 0.5, 3.0, 30.0, 700.0}) {
      const long double e = 1e-5L * r;
      const long double numeric = (test::referenceGamma(r + e, k) - test::referenceGamma(r - e, k)) / (2 * e);
      const double derivative = normalizedArcLengthWithDerivative(r, k).derivative;
      EXPECT_NEAR(derivative, static_cast<double>(numeric), 1e-9 * std::fabs(static_cast<double>(numeric)))
          << "r = " << r << ", k = " << k;
    }
  }
}

TEST(ArcLength, FlatAndBounds) {
  const double M = shapeTotalVariation();
  // M = integral |phi'| by the reference quadrature (independent of the closed form 2 max phi + 1).
  auto abs_slope = [](test::Real t) { return std::fabs(test::slopeLD(t, 20.0L / 3)); };
  const long double M_ref = test::integrateGradedLD(0, 28.0L / 15, abs_slope) +
                            test::integrateGradedLD(28.0L / 15, 2, abs_slope) + test::integrateGradedLD(2, 20.0L / 3, abs_slope);
  EXPECT_NEAR(M, static_cast<double>(M_ref), 1e-14);
  for (double k : kReachRatios) {
    EXPECT_EQ(normalizedArcLength(0.0, k), k);
    double previous = k;
    for (double r : ratioGrid()) {
      if (r == 0.0) continue;
      const double g = normalizedArcLength(r, k);
      EXPECT_GE(g, std::sqrt(k * k + r * r * M * M) * (1 - 1e-15)) << r;
      EXPECT_LE(g, k + r * M) << r;
      EXPECT_GE(g, previous) << r;  // increasing (Gamma(1e-8) - k ~ 1e-16 rounds away)
      if (r >= 1e-3) { EXPECT_GT(g, previous) << r; }
      previous = g;
    }
  }
}

TEST(ArcLength, PhysicalLengthScalesWithHalfWidth) {
  for (double a : {0.01, 1.0, 42.0}) {
    const ShapeParameters shape{a, 0.7 * a, 5.0 * a};
    const long double reference = a * test::referenceGamma(0.7L, 5.0L);
    EXPECT_NEAR(arcLength(shape), static_cast<double>(reference), 1e-13 * static_cast<double>(reference));
  }
  // G is a length along [0, A] of a curve with |f'| >= 0: never shorter than the flat span.
  EXPECT_EQ(arcLength({2.0, 0.0, 13.0}), 13.0);
}

TEST(ArcLength, Deterministic) {
  for (double r : ratioGrid()) EXPECT_EQ(normalizedArcLength(r, 4.5), normalizedArcLength(r, 4.5));
}

TEST(ArcLength, InvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(normalizedArcLength(-0.1), InvalidProfileInput);
  EXPECT_THROW(normalizedArcLength(nan), InvalidProfileInput);
  EXPECT_THROW(normalizedArcLength(1e200), InvalidProfileInput);
  EXPECT_THROW(normalizedArcLength(0.5, 2.0), InvalidProfileInput);
  EXPECT_THROW(normalizedArcLength(0.5, nan), InvalidProfileInput);
  EXPECT_THROW(arcLength({1.0, 0.1, 1.5}), InvalidProfileInput);
  EXPECT_THROW(arcLength({0.0, 0.1, 1.5}), InvalidProfileInput);
}

}  // namespace
}  // namespace furrow::profile
