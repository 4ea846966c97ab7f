// Shape function f(x; a, h, A): closed-form values, C1 join, f = h phi(x/a), net area, bad input.
#include "furrow/profile/shape_function.h"
#include "furrow/profile/errors.h"
#include "reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace furrow::profile {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Parameter sets: default reach and user reaches, several scales.
const ShapeParameters kShapes[] = {
    {1.0, 0.1, 20.0 / 3.0}, {0.37, 0.9, 0.37 * 20.0 / 3.0}, {2.5, 0.02, 6.0}, {1.0, 1.0, 2.1}, {0.2, 0.05, 3.0}};

TEST(ShapeFunction, ClosedFormValues) {
  for (const ShapeParameters& s : kShapes) {
    const double a = s.half_width, h = s.depth, A = s.reach;
    EXPECT_NEAR(shapeValue(0.0, s), -h, 1e-15 * h);
    EXPECT_NEAR(shapeValue(a, s), 0.0, 1e-15 * h);
    EXPECT_NEAR(shapeValue(2.0 * a, s), h / 8.0, 1e-15 * h);
    EXPECT_NEAR(shapeSlope(0.0, s), 7.0 * h / (4.0 * a), 1e-14 * h / a);
    EXPECT_NEAR(shapeValue(A, s), 0.0, 1e-14 * h);
    EXPECT_NEAR(shapeSlope(A, s), 0.0, 1e-14 * h / a);
    EXPECT_EQ(shapeValue(A * 1.5, s), 0.0);  // flat skin beyond the reach
  }
}

TEST(ShapeFunction, C1JoinAtTwoA) {
  for (const ShapeParameters& s : kShapes) {
    const double a = s.half_width, h = s.depth, k = s.reach / a;
    // |f''| <= (h/a^2) max(1/16, 3 / (4 (k-2)^2)) near 2a: the slope must vanish linearly from both sides.
    const double curvature = h / (a * a) * std::max(1.0 / 16.0, 0.75 / ((k - 2) * (k - 2)));
    for (double e : {1e-3 * a, 1e-5 * a, 1e-7 * a}) {
      EXPECT_NEAR(shapeValue(2.0 * a - e, s), h / 8.0, curvature * e * e + 1e-15 * h);  // flat: f' = 0
      EXPECT_NEAR(shapeValue(2.0 * a + e, s), h / 8.0, curvature * e * e + 1e-15 * h);
      EXPECT_LE(std::fabs(shapeSlope(2.0 * a - e, s)), 1.01 * curvature * e + 1e-15 * h / a);
      EXPECT_LE(std::fabs(shapeSlope(2.0 * a + e, s)), 1.01 * curvature * e + 1e-15 * h / a);
    }
    EXPECT_NEAR(shapeSlope(2.0 * a, s), 0.0, 1e-15 * h / a);
  }
}

// The paper's polynomials exactly as printed (Eq. 1; Eq. 2 on its corrected interval), long double.
test::Real printedShape(test::Real x, const ShapeParameters& s) {
  const test::Real a = s.half_width, h = s.depth, A = s.reach;
  if (x <= 2 * a) return 5 * h / (32 * a * a * a) * x * x * x - 29 * h / (32 * a * a) * x * x + 7 * h / (4 * a) * x - h;
  if (x >= A) return 0;
  const test::Real D = (A - 2 * a) * (A - 2 * a) * (A - 2 * a);
  return h / (4 * D) * x * x * x - 3 * h * (A + 2 * a) / (8 * D) * x * x + 3 * h * A * a / (2 * D) * x -
         (-h * A * A * A + 6 * h * A * A * a) / (8 * D);
}

TEST(ShapeFunction, MatchesPrintedEquations) {
  for (const ShapeParameters& s : kShapes) {
    // The printed expansion carries terms ~ h (A / (A - 2a))^3: that is its own rounding scale.
    const double scale = s.depth * std::pow(s.reach / (s.reach - 2 * s.half_width), 3);
    for (int i = 0; i <= 400; ++i) {
      const double x = s.reach * i / 400.0;
      EXPECT_NEAR(shapeValue(x, s), static_cast<double>(printedShape(x, s)), 1e-15 * s.depth + 1e-17 * scale) << x;
    }
  }
}

TEST(ShapeFunction, SlopeIsDerivativeOfValue) {
  for (const ShapeParameters& s : kShapes) {
    for (int i = 1; i < 50; ++i) {
      const double x = s.reach * i / 50.0, e = 1e-6 * s.half_width;
      if (std::fabs(x - 2.0 * s.half_width) < 2 * e) continue;
      const double numeric = (shapeValue(x + e, s) - shapeValue(x - e, s)) / (2 * e);
      EXPECT_NEAR(shapeSlope(x, s), numeric, 1e-7 * s.depth / s.half_width) << "x = " << x;
    }
  }
}

TEST(ShapeFunction, NormalisedFormMatchesPhysical) {
  for (const ShapeParameters& s : kShapes) {
    const double k = s.reach / s.half_width;
    for (int i = 0; i <= 200; ++i) {
      const double x = s.reach * i / 200.0;
      EXPECT_NEAR(shapeValue(x, s), s.depth * normalizedShape(x / s.half_width, k), 1e-15 * s.depth);
      EXPECT_NEAR(shapeSlope(x, s), s.depth / s.half_width * normalizedShapeSlope(x / s.half_width, k),
                  1e-13 * s.depth / s.half_width);
    }
  }
  EXPECT_DOUBLE_EQ(normalizedShape(0.0), -1.0);
  EXPECT_DOUBLE_EQ(normalizedShape(2.0), 0.125);
  EXPECT_NEAR(normalizedShape(1.0), 0.0, 1e-16);
  EXPECT_NEAR(normalizedShapeSlope(28.0 / 15.0), 0.0, 1e-15);  // the local maximum of section 1
}

// Integral of f over [0, A]: 20-point Gauss-Legendre in long double per section, exact for cubics.
long double integrateShape(const ShapeParameters& s) {
  auto f = [&](test::Real x) { return static_cast<test::Real>(shapeValue(static_cast<double>(x), s)); };
  const test::Real a = s.half_width, A = s.reach;
  return test::integratePanelLD(0, 2 * a, f) + test::integratePanelLD(2 * a, A, f);
}

TEST(ShapeFunction, VolumePreservedForDefaultReach) {
  for (double a : {0.1, 1.0, 3.7}) {
    for (double h : {0.01, 0.3, 2.0}) {
      const ShapeParameters s{a, h, kDefaultReachRatio * a};
      EXPECT_NEAR(static_cast<double>(integrateShape(s)), 0.0, 1e-12 * h * a) << a << " " << h;
      EXPECT_NEAR(netArea(s), 0.0, 1e-15 * h * a);
    }
  }
}

TEST(ShapeFunction, NetAreaForUserReach) {
  for (const ShapeParameters& s : kShapes) {
    const double expected = s.depth * (3.0 * s.reach - 20.0 * s.half_width) / 48.0;
    EXPECT_NEAR(static_cast<double>(integrateShape(s)), expected, 1e-12 * s.depth * s.half_width);
    EXPECT_NEAR(netArea(s), expected, 1e-15 * s.depth * s.reach);
  }
}

void expectInvalid(const ShapeParameters& s, const std::string& name) {
  try {
    shapeValue(0.5, s);
    ADD_FAILURE() << "no exception for " << name;
  } catch (const InvalidProfileInput& e) { EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what(); }
}

TEST(ShapeFunction, InvalidInput) {
  expectInvalid({0.0, 0.1, 1.0}, "half-width a");
  expectInvalid({-1.0, 0.1, 1.0}, "half-width a");
  expectInvalid({kNaN, 0.1, 1.0}, "half-width a");
  expectInvalid({1.0, -0.1, 7.0}, "depth h");
  expectInvalid({1.0, kInf, 7.0}, "depth h");
  expectInvalid({1.0, 0.1, 2.0}, "reach A");  // A = 2a exactly
  expectInvalid({1.0, 0.1, 1.0}, "reach A");
  expectInvalid({1.0, 0.1, kNaN}, "reach A");
  const ShapeParameters good{1.0, 0.1, kDefaultReachRatio};
  EXPECT_THROW(shapeValue(-0.1, good), InvalidProfileInput);
  EXPECT_THROW(shapeSlope(kNaN, good), InvalidProfileInput);
  EXPECT_THROW(normalizedShape(1.0, 2.0), InvalidProfileInput);
  EXPECT_THROW(normalizedShapeSlope(-1.0), InvalidProfileInput);
  try {
    shapeValue(0.5, {1.0, -0.25, 7.0});
  } catch (const InvalidProfileInput& e) {
    EXPECT_NE(std::string(e.what()).find("-0.25"), std::string::npos) << "value quoted: " << e.what();
  }
}

}  // namespace
}  // namespace furrow::profile
