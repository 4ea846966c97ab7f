// furrow::mesh::strainShrinkRatios without a graph: a flat sheet under known affine maps (the
// stretch across a line is exact, the stretch along it does not count) and the procedural finger
// bent at known angles against the analytic strain of linear blend skinning.
#include <furrow/animation/forward_kinematics.h>
#include <furrow/animation/linear_blend_skinning.h>
#include <furrow/animation/pose.h>
#include <furrow/mesh/procedural_finger.h>
#include <furrow/mesh/strain_shrink.h>

#include "furrow_test_support.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace furrow::mesh {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// A square sheet of side `size` in the z = 0 plane, n x n quads split along alternating
// diagonals; UV (u, v) = (x / (2 size), y / size): anisotropic on purpose, so that a direction
// perpendicular in UV is not perpendicular on the surface.
TriangleMesh makeSheet(int n, double size) {
  TriangleMesh m;
  const int side = n + 1;
  m.positions.resize(side * side, 3);
  m.uvs.resize(side * side, 2);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double x = size * i / n, y = size * j / n;
      m.positions.row(j * side + i) << x, y, 0;
      m.uvs.row(j * side + i) << x / (2 * size), y / size;
    }
  m.triangles.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * side + i, b = a + 1, c = a + side, d = c + 1;
      if ((i + j) % 2 == 0) {
        m.triangles.row(f++) << a, b, d;
        m.triangles.row(f++) << a, d, c;
      } else {
        m.triangles.row(f++) << a, b, c;
        m.triangles.row(f++) << b, d, c;
      }
    }
  return m;
}

Positions applyAffine(const Positions& p, const Matrix3d& a, const Vector3d& b) {
  Positions out(p.rows(), 3);
  for (Eigen::Index v = 0; v < p.rows(); ++v) out.row(v) = (a * p.row(v).transpose() + b).transpose();
  return out;
}

struct SheetLine {
  StrainLine line;
  Vector3d along, across;  // unit, on the rest sheet (3-D metric)
};

// A straight line from UV (0.2, 0.3) to (0.3, 0.7): on the sheet from (0.4, 0.3) to (0.6, 0.7) size.
SheetLine sheetLine(double size) {
  SheetLine s;
  s.line.points = {Vector2d(0.2, 0.3), Vector2d(0.25, 0.5), Vector2d(0.3, 0.7)};
  s.line.reach = 0.08 * size;
  s.along = Vector3d(0.2, 0.4, 0).normalized();
  s.across = Vector3d::UnitZ().cross(s.along);
  return s;
}

// Stretch k_across across the line and k_along along it, then a rigid motion.
Matrix3d stretchAcrossAndAlong(const SheetLine& s, double k_across, double k_along) {
  const Matrix3d stretch = k_along * s.along * s.along.transpose() + k_across * s.across * s.across.transpose() +
                           Vector3d::UnitZ() * Vector3d::UnitZ().transpose();
  return Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix() * stretch;
}

TEST(StrainShrink, AffineStretchAcrossTheLineIsMeasuredExactly) {
  const double size = 0.05;
  const TriangleMesh sheet = makeSheet(40, size);
  const SheetLine s = sheetLine(size);
  for (double k : {0.55, 0.8, 1.0, 1.3}) {
    const auto result = strainShrinkRatios(
        sheet, applyAffine(sheet.positions, stretchAcrossAndAlong(s, k, 1.0), Vector3d(0.1, -0.2, 0.3)), {s.line});
    ASSERT_EQ(result.size(), 1u);
    EXPECT_NEAR(result[0].shrink, k, 1e-9) << "imposed stretch across " << k;
    ASSERT_EQ(result[0].point_shrink.size(), 3u);
    for (double v : result[0].sample_raw) EXPECT_NEAR(v, k, 1e-9);
    for (double v : result[0].point_shrink) EXPECT_NEAR(v, k, 1e-9);
  }
}

TEST(StrainShrink, StretchAlongTheLineLeavesSAtOne) {
  const double size = 0.05;
  const TriangleMesh sheet = makeSheet(40, size);
  const SheetLine s = sheetLine(size);
  for (double k : {0.6, 1.5}) {
    const auto along =
        strainShrinkRatios(sheet, applyAffine(sheet.positions, stretchAcrossAndAlong(s, 1.0, k), Vector3d::Zero()), {s.line});
    EXPECT_NEAR(along[0].shrink, 1.0, 1e-9) << "imposed stretch along " << k;
    for (double v : along[0].sample_raw) EXPECT_NEAR(v, 1.0, 1e-9);
    // Both at once: only the stretch across counts.
    const auto both =
        strainShrinkRatios(sheet, applyAffine(sheet.positions, stretchAcrossAndAlong(s, 0.7, k), Vector3d::Zero()), {s.line});
    EXPECT_NEAR(both[0].shrink, 0.7, 1e-9);
  }
}

TEST(StrainShrink, PerpendicularIsTakenInTheRestMetricNotInUv) {
  // The UV layout squeezes x by 2: the UV perpendicular of the line maps to a 3-D direction that
  // is not perpendicular to it, and a stretch along the line would leak into S.
  const double size = 0.05;
  const TriangleMesh sheet = makeSheet(40, size);
  const SheetLine s = sheetLine(size);
  const auto result =
      strainShrinkRatios(sheet, applyAffine(sheet.positions, stretchAcrossAndAlong(s, 1.0, 2.0), Vector3d::Zero()), {s.line});
  const Vector2d uv_across(-0.4, 0.1);  // perpendicular to the UV direction (0.1, 0.4)
  const Vector3d uv_across_3d = Vector3d(2 * uv_across.x(), uv_across.y(), 0).normalized();
  const double uv_metric_s = (stretchAcrossAndAlong(s, 1.0, 2.0) * uv_across_3d).norm();
  ASSERT_GT(uv_metric_s, 1.05);  // what a UV-metric perpendicular would have reported
  EXPECT_NEAR(result[0].shrink, 1.0, 1e-9);
}

TEST(StrainShrink, RestPoseGivesOne) {
  const double size = 0.05;
  const TriangleMesh sheet = makeSheet(20, size);
  const auto result = strainShrinkRatios(sheet, sheet.positions, {sheetLine(size).line});
  EXPECT_NEAR(result[0].shrink, 1.0, 1e-12);
}

TEST(StrainShrink, SmoothingFollowsAStrainThatVariesAlongTheLine) {
  // x' = x, y' = y + c y^2 / 2 ... stretched across a horizontal line by 1 + c y: a line rising
  // in y sees S grow along it; the raw samples follow the local stretch, the smoothed ones stay
  // between its extremes, and smoothing 0 keeps the raw values.
  const double size = 0.05, c = 8.0;
  const TriangleMesh sheet = makeSheet(60, size);
  Positions bent = sheet.positions;
  for (Eigen::Index v = 0; v < bent.rows(); ++v) bent(v, 1) += 0.5 * c * bent(v, 1) * bent(v, 1);
  StrainLine line;
  line.points = {Vector2d(0.1, 0.2), Vector2d(0.4, 0.8)};  // from (0.2, 0.2) size to (0.8, 0.8) size
  line.reach = 0.05 * size;
  StrainShrinkOptions raw;
  raw.smoothing = 0;
  const auto r = strainShrinkRatios(sheet, bent, {line}, {}, raw);
  const auto smooth = strainShrinkRatios(sheet, bent, {line});
  ASSERT_GT(r[0].sample_raw.size(), 10u);
  EXPECT_EQ(r[0].sample_shrink, r[0].sample_raw);
  // The line at 45 degrees: across it is (-1, 1)/sqrt2, whose stretch is sqrt((1 + (1 + c y)^2) / 2).
  auto expected = [&](double y) { return std::sqrt((1 + (1 + c * y) * (1 + c * y)) / 2); };
  EXPECT_NEAR(r[0].point_shrink.front(), expected(0.2 * size), 2e-3);
  EXPECT_NEAR(r[0].point_shrink.back(), expected(0.8 * size), 2e-3);
  for (size_t k = 1; k < r[0].sample_raw.size(); ++k) EXPECT_GT(r[0].sample_raw[k], r[0].sample_raw[k - 1]);
  for (double v : smooth[0].sample_shrink) {
    EXPECT_GE(v, r[0].sample_raw.front() - 1e-12);
    EXPECT_LE(v, r[0].sample_raw.back() + 1e-12);
  }
}

TEST(StrainShrink, BadInputNamesTheLine) {
  const TriangleMesh sheet = makeSheet(4, 1.0);
  StrainLine line;
  line.name = "crease";
  line.points = {Vector2d(0.1, 0.1)};
  line.reach = 0.1;
  EXPECT_THROW_WITH(bindStrainShrink(sheet, {line}), std::invalid_argument, "line 'crease' (#0)", "1 points");
  line.points.push_back(Vector2d(0.3, 0.3));
  line.reach = 0;
  EXPECT_THROW_WITH(bindStrainShrink(sheet, {line}), std::invalid_argument, "line 'crease' (#0)", "reach");
  line.reach = 0.1;
  const auto binding = bindStrainShrink(sheet, {line});
  EXPECT_THROW_WITH(measureStrainShrink(binding, Positions::Zero(3, 3)), std::invalid_argument, "3 vertices", "25");
  Positions nan = sheet.positions;
  nan(7, 2) = std::nan("");
  EXPECT_THROW_WITH(measureStrainShrink(binding, nan), std::invalid_argument, "vertex 7");
  Positions flat = sheet.positions;
  for (Eigen::Index v = 0; v < flat.rows(); ++v) flat.row(v) << 0.0, 0.0, 0.0;
  EXPECT_THROW_WITH(measureStrainShrink(binding, flat), std::invalid_argument, "line 'crease' (#0)", "collapsed");
  StrainShrinkOptions bad;
  bad.smoothing = -1;
  EXPECT_THROW_WITH(bindStrainShrink(sheet, {line}, {}, bad), std::invalid_argument, "smoothing");
}

// ---- The procedural finger bent at its middle joint ----

struct BentFinger {
  ProceduralFinger finger;
  FingerOptions options;
  Vector3d centre;  // joint 1, model space
};

BentFinger makeFineFinger() {
  BentFinger b;
  b.options.around = 128;
  b.options.along = 192;
  b.options.caps = false;
  b.options.joint1_twist = 0;
  b.finger = makeProceduralFinger(b.options);
  b.centre = Vector3d(0, b.options.length / b.options.bones, 0);
  return b;
}

// Linear blend skinning of the finger with joint 1 bent by theta about +x.
Positions bend(const BentFinger& b, double theta) {
  const auto& s = b.finger.skeleton;
  animation::Pose pose = animation::restPose(s);
  if (theta != 0) animation::rotateJoint(pose, s, animation::requireJoint(s, "finger_1"), Vector3d::UnitX(), theta);
  Positions out;
  Normals normals;
  animation::linearBlendSkinning(b.finger.mesh.positions, Normals(), b.finger.mesh.joints, b.finger.mesh.weights,
                                 animation::skinningMatrices(s, pose), out, normals);
  return out;
}

// The skin's stretch along the finger axis (across a ring line) at rest point q, from the LBS
// formula in the continuum: q' = q + alpha(y) (R - I)(q - c), alpha linear over the blend zone,
// so dq'/dy = e_y + alpha (R - I) e_y + alpha' (R - I)(q - c).
double analyticAxialStretch(const BentFinger& b, double theta, const Vector3d& q) {
  const double w = b.options.blend_width, y0 = b.centre.y() - w / 2;
  const double alpha = std::clamp((q.y() - y0) / w, 0.0, 1.0);
  const double slope = q.y() > y0 && q.y() < y0 + w ? 1.0 / w : 0.0;
  const Matrix3d rmi = Eigen::AngleAxisd(theta, Vector3d::UnitX()).toRotationMatrix() - Matrix3d::Identity();
  return (Vector3d::UnitY() + alpha * rmi * Vector3d::UnitY() + slope * rmi * (q - b.centre)).norm();
}

// Its area average over the cylinder within `radius` of p (the kernel's neighbourhood, in the continuum).
double analyticDiscAverage(const BentFinger& b, double theta, const Vector3d& p, double radius) {
  const double r = b.options.radius, phi0 = std::atan2(-p.z(), p.x());
  const int steps = 120;
  double sum = 0;
  int count = 0;
  for (int i = -steps; i <= steps; ++i)
    for (int j = -steps; j <= steps; ++j) {
      const double phi = phi0 + (radius / r) * i / steps, y = p.y() + radius * j / steps;
      const Vector3d q(r * std::cos(phi), y, -r * std::sin(phi));
      if ((q - p).norm() > radius) continue;
      sum += analyticAxialStretch(b, theta, q);
      ++count;
    }
  return sum / count;
}

TEST(StrainShrink, BentFingerMatchesTheAnalyticSkinStrain) {
  const BentFinger b = makeFineFinger();
  // A ring line at the joint, over the inner side: bending about +x swings the child bone to +z,
  // the finger's angle a sits at (r cos a, y, -r sin a), so +z is a = -pi/2, u = 0.75.
  const double v = 0.5 * (1 - b.centre.y() / b.options.length);
  StrainLine line;
  line.name = "ring";
  line.points = {Vector2d(0.70, v), Vector2d(0.75, v), Vector2d(0.80, v)};
  line.reach = 0.001;
  StrainShrinkOptions options;
  options.smoothing = 0;  // compare sample by sample
  const StrainShrinkBinding binding = bindStrainShrink(b.finger.mesh, {line}, {}, options);
  const auto& samples = binding.lines[0].samples;
  ASSERT_GE(samples.size(), 5u);
  std::printf("finger bent at its joint: S on the inner ring line (kernel vs analytic LBS strain)\n");
  for (double degrees : {0.0, 30.0, 60.0, 90.0}) {
    const double theta = degrees * M_PI / 180;
    const auto measured = measureStrainShrink(binding, bend(b, theta));
    double worst = 0, mean_expected = 0;
    for (size_t k = 0; k < samples.size(); ++k) {
      const double expected = analyticDiscAverage(b, theta, samples[k].rest_position, line.reach);
      worst = std::max(worst, std::abs(measured[0].sample_raw[k] - expected));
      mean_expected += expected / samples.size();
    }
    std::printf(
        "  %5.1f deg: S = %.6f (line mean), analytic %.6f (sample mean), joint driver ratio mode %.6f, worst sample diff %.2e\n",
        degrees, measured[0].shrink, mean_expected, (M_PI - theta) / M_PI, worst);
    // Mesh discretisation (0.4 x 0.4 mm triangles under a 1 mm reach): within 0.5 % of the strain 1 - S.
    EXPECT_LE(worst, 5e-3 * std::abs(1 - mean_expected) + 1e-12) << degrees << " degrees";
    if (degrees == 0) {
      EXPECT_NEAR(measured[0].shrink, 1.0, 1e-12);
    } else {
      EXPECT_LT(measured[0].shrink, 1.0);  // the inner side is compressed
    }
  }
}

TEST(StrainShrink, BentFingerOuterSideIsStretched) {
  const BentFinger b = makeFineFinger();
  const double v = 0.5 * (1 - b.centre.y() / b.options.length);
  StrainLine inner, outer;
  inner.points = {Vector2d(0.72, v), Vector2d(0.78, v)};
  outer.points = {Vector2d(0.22, v), Vector2d(0.28, v)};  // a = pi/2: -z, the back of the finger
  inner.reach = outer.reach = 0.001;
  const auto r = strainShrinkRatios(b.finger.mesh, bend(b, M_PI / 3), {inner, outer});
  EXPECT_LT(r[0].shrink, 0.9);
  EXPECT_GT(r[1].shrink, 1.1);
}

TEST(StrainShrink, ANeighbourhoodCrossesTheUvSeam) {
  // The finger's seam runs along a = 0 (+x; u = 0 and u = 1). Bending about +x is symmetric under
  // x -> -x, which maps angle a to pi - a (u to 0.5 - u), a line beside the seam onto one in the
  // middle of the chart. A 2 mm reach (0.25 rad) reaches across the seam from the first line: if
  // the neighbourhood stopped there, its average would be one-sided and S would differ.
  const BentFinger b = makeFineFinger();
  const double v = 0.5 * (1 - b.centre.y() / b.options.length);
  StrainLine seam, mirror, shifted;
  seam.points = {Vector2d(0.005, v), Vector2d(0.03, v)};
  mirror.points = {Vector2d(0.495, v), Vector2d(0.47, v)};
  shifted.points = {Vector2d(0.025, v), Vector2d(0.05, v)};  // 0.13 rad further: what a one-sided average sees
  seam.reach = mirror.reach = shifted.reach = 0.002;
  const auto r = strainShrinkRatios(b.finger.mesh, bend(b, M_PI / 4), {seam, mirror, shifted});
  std::printf("beside the seam S = %.6f, its mirror image S = %.6f, 0.13 rad away S = %.6f\n", r[0].shrink, r[1].shrink,
              r[2].shrink);
  EXPECT_NEAR(r[0].shrink, r[1].shrink, 1e-3);
  EXPECT_GT(std::abs(r[2].shrink - r[0].shrink), 1e-2);  // S varies here: a one-sided average would show
}

}  // namespace
}  // namespace furrow::mesh
