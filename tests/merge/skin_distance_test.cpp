// The profile distance on the rest skin (furrow/merge/skin_distance.h), against brute force.
#include <furrow/merge/skin_distance.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>

namespace furrow::merge {
namespace {

using Jacobian = Eigen::Matrix<double, 3, 2>;

// A random UV -> 3-D map with singular values in [0.5, 2] (stretch, anisotropy and shear).
Jacobian randomJacobian(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), scale(0.5, 2);
  const Eigen::Matrix3d rotation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  const Eigen::Matrix2d in = Eigen::Rotation2Dd(3.2 * u(rng)).toRotationMatrix();
  Jacobian diagonal = Jacobian::Zero();
  diagonal(0, 0) = scale(rng), diagonal(1, 1) = scale(rng);
  return rotation * diagonal * in;
}

// Brute force: the 3-D distance from J p to the image of the UV line through q along t, by
// sampling that image densely around the nearest parameter and refining.
double bruteForceLineDistance(const Jacobian& j, const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& t) {
  double best = std::numeric_limits<double>::infinity(), at = 0, span = 20 * (p - q).norm() / t.norm() + 1;
  for (int pass = 0; pass < 6; ++pass) {
    const double lo = at - span, hi = at + span;
    for (int i = 0; i <= 2000; ++i) {
      const double s = lo + (hi - lo) * i / 2000.0;
      const double d = (j * (p - (q + s * t))).norm();
      if (d < best) best = d, at = s;
    }
    span /= 500;
  }
  return best;
}

// The lifted ray from the foot q through p = q + offset, cut into `steps` steps, each counted across
// the line's 3-D direction (J t) by acrossLineLength, as skin_placement.cpp does; on a flat
// surface with an affine UV map J.
double acrossRayLength(const Jacobian& j, const Eigen::Vector2d& offset, const Eigen::Vector2d* t, int steps) {
  const Eigen::Vector3d along = t ? Eigen::Vector3d((j * *t).normalized()) : Eigen::Vector3d::Zero();
  double sum = 0;
  for (int k = 0; k < steps; ++k) sum += acrossLineLength(j * offset / steps, t ? &along : nullptr);
  return sum;
}

TEST(AcrossLineLength, SummedOverTheLiftedRayIsTheSurfaceDistanceToTheLineUnderAnyAffineUvMap) {
  std::mt19937 rng(20261219);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 500; ++trial) {
    const Jacobian j = randomJacobian(rng);
    const Eigen::Vector2d q(u(rng), u(rng)), t = Eigen::Vector2d(u(rng), u(rng)).normalized();
    const Eigen::Vector2d normal(-t.y(), t.x());
    const Eigen::Vector2d offset = 0.3 * u(rng) * normal;  // the UV-nearest foot of p = q + offset is q
    const double expected = bruteForceLineDistance(j, q + offset, q, t);
    EXPECT_NEAR(acrossRayLength(j, offset, &t, 6), expected, 1e-9 * (1 + expected)) << "trial " << trial;
    // At an end of the line the distance is to the end point itself.
    EXPECT_NEAR(acrossRayLength(j, offset, nullptr, 6), (j * offset).norm(), 1e-14);
  }
}

TEST(AcrossLineLength, IsTheUvDistanceTimesTheScaleOfAConformalMap) {
  const Jacobian j = 1.7 * (Jacobian() << 1, 0, 0, 0.6, 0, 0.8).finished();  // a rotation into 3-D, scaled
  const Eigen::Vector2d t(1, 0), offset(0, 0.25);
  EXPECT_NEAR(acrossRayLength(j, offset, &t, 1), 1.7 * 0.25, 1e-15);
}

// A step along the line counts nothing; one across it counts in full; a curved path across the
// line (a quarter circle in the plane normal to it) counts its arc length, not its chord.
TEST(AcrossLineLength, CountsOnlyTheAcrossPartOfEachStep) {
  const Eigen::Vector3d along(1, 0, 0);
  EXPECT_EQ(acrossLineLength(Eigen::Vector3d(0.3, 0, 0), &along), 0.0);
  EXPECT_NEAR(acrossLineLength(Eigen::Vector3d(0.3, 0.4, 0), &along), 0.4, 1e-15);
  double arc = 0;
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    const double a = 0.5 * M_PI * k / n, b = 0.5 * M_PI * (k + 1) / n;
    arc += acrossLineLength(Eigen::Vector3d(0.01, std::sin(b) - std::sin(a), std::cos(b) - std::cos(a)), &along);
  }
  EXPECT_NEAR(arc, 0.5 * M_PI, 1e-6);
}

// The crease (both distances within 2 a0) uses the skin's; the region boundary (UV distance at
// the reach) the UV one, so the profile ends where the region does; in between the value is
// continuous and between the two.
TEST(ProfileDistance, IsTheSkinDistanceInTheCreaseAndTheUvDistanceAtTheReach) {
  const double a0 = 1.0, reach = 20.0 / 3.0;
  for (const double ratio : {0.7, 0.9, 1.0, 1.2, 1.5}) {
    double previous = 0;
    for (int i = 0; i <= 10000; ++i) {
      const double x_uv = 1.2 * reach * i / 10000.0, x_skin = ratio * x_uv;
      const double x = profileDistance(x_uv, x_skin, a0, reach);
      if (std::max(x_uv, x_skin) <= 2 * a0) EXPECT_EQ(x, x_skin);
      if (x_uv >= reach) EXPECT_EQ(x, x_uv);
      EXPECT_GE(x, std::min(x_uv, x_skin) - 1e-15);
      EXPECT_LE(x, std::max(x_uv, x_skin) + 1e-15);
      if (i > 0) EXPECT_LE(std::abs(x - previous), 4 * 1.2 * reach / 10000.0) << "ratio " << ratio << " at " << x_uv;
      previous = x;
    }
  }
}

}  // namespace
}  // namespace furrow::merge
