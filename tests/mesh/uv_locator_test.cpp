// The UV locator against brute force over all triangles.
#include "furrow/mesh/uv_locator.h"
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_overlap.h"
#include "test_support.h"

#include <limits>
#include <random>

using namespace furrow::mesh;

namespace {

Eigen::Vector3d bruteBarycentric(const TriangleMesh& m, int f, const Eigen::Vector2d& p) {
  const Eigen::Vector2d a = m.uvs.row(m.triangles(f, 0)), b = m.uvs.row(m.triangles(f, 1)), c = m.uvs.row(m.triangles(f, 2));
  Eigen::Matrix2d t;
  t << b - a, c - a;
  const Eigen::Vector2d l = t.colPivHouseholderQr().solve(p - a);
  return {1 - l.x() - l.y(), l.x(), l.y()};
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}

double bruteDistance(const TriangleMesh& m, int f, const Eigen::Vector2d& p) {
  if (bruteBarycentric(m, f, p).minCoeff() >= 0) return 0;
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    d = std::min(d, segmentDistance(p, m.uvs.row(m.triangles(f, k)), m.uvs.row(m.triangles(f, (k + 1) % 3))));
  return d;
}

Eigen::Vector2d reconstruct(const TriangleMesh& m, const UvLocation& loc) {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) q += loc.barycentric(k) * m.uvs.row(m.triangles(loc.triangle, k)).transpose();
  return q;
}

}  // namespace

TEST(MeshUvLocator, AgreesWithBruteForceOnRandomPoints) {
  const TriangleMesh mesh = makeProceduralFinger().mesh;
  const UvLocator locator(mesh.uvs, mesh.triangles);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coord(-0.1, 1.1);
  int inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    int strictly = -1;
    bool touching = false;
    for (int f = 0; f < mesh.triangleCount(); ++f) {
      const double depth = bruteBarycentric(mesh, f, p).minCoeff();
      if (depth > 1e-9) strictly = f;
      if (depth > -1e-9) touching = true;
    }
    const auto hit = locator.locate(p);
    if (strictly >= 0) {
      ++inside;
      ASSERT_TRUE(hit) << p.transpose();
      EXPECT_EQ(hit->triangle, strictly);
      EXPECT_NEAR(hit->barycentric.sum(), 1.0, 1e-12);
      EXPECT_LT((reconstruct(mesh, *hit) - p).norm(), 1e-12);
    } else if (!touching) {
      EXPECT_FALSE(hit) << p.transpose();
    }
  }
  EXPECT_GT(inside, 1500);  // the charts cover about 0.5 + 2 * 0.12 of the sampled 1.44
}

TEST(MeshUvLocator, EdgesAndVerticesGoToTheSmallestTriangleIndex) {
  const TriangleMesh mesh = makeProceduralFinger().mesh;
  const UvLocator locator(mesh.uvs, mesh.triangles);
  // Midpoint of every triangle edge and every vertex: the answer is the smallest-index triangle
  // that contains the point (brute force with a tolerance), with barycentric weights reproducing it.
  for (int f = 0; f < mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d a = mesh.uvs.row(mesh.triangles(f, k)), b = mesh.uvs.row(mesh.triangles(f, (k + 1) % 3));
      for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.5 * (a + b)), a}) {
        int smallest = -1;
        for (int g = 0; g < mesh.triangleCount() && smallest < 0; ++g)
          if (bruteBarycentric(mesh, g, p).minCoeff() >= -1e-12) smallest = g;
        const auto hit = locator.locate(p);
        ASSERT_TRUE(hit);
        EXPECT_EQ(hit->triangle, smallest) << p.transpose();
        EXPECT_LT((reconstruct(mesh, *hit) - p).norm(), 1e-12);
      }
    }
}

TEST(MeshUvLocator, NearestAgreesWithBruteForceAndRespectsLabels) {
  const TriangleMesh mesh = makeProceduralFinger().mesh;
  const UvCharts charts = computeUvCharts(mesh);
  const UvLocator locator(mesh.uvs, mesh.triangles, charts.triangle_chart);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-0.5, 1.5);
  for (int i = 0; i < 1500; ++i) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    for (int label : {-1, 0, 2}) {
      double best = std::numeric_limits<double>::infinity();
      for (int f = 0; f < mesh.triangleCount(); ++f)
        if (label < 0 || charts.triangle_chart[f] == label) best = std::min(best, bruteDistance(mesh, f, p));
      const auto hit = locator.nearest(p, label);
      ASSERT_TRUE(hit);
      if (label >= 0) { EXPECT_EQ(charts.triangle_chart[hit->triangle], label); }
      EXPECT_NEAR(hit->distance, best, 1e-12) << p.transpose() << " label " << label;
      EXPECT_NEAR((reconstruct(mesh, *hit) - p).norm(), hit->distance, 1e-12);
    }
  }
}

// Query points far outside the layout (up to 1e300 away, where a cell index no int holds) find
// the nearest triangle as brute force does (the cell was cast to int before it was clamped).
TEST(MeshUvLocator, FarPointsFindTheirNearestTriangle) {
  const TriangleMesh mesh = makeProceduralFinger().mesh;
  const UvLocator locator(mesh.uvs, mesh.triangles);
  for (const double far : {1e3, 1e12, 1e30, 1e300})
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(far, 0.5), Eigen::Vector2d(-far, -far), Eigen::Vector2d(0.3, far)}) {
      double best = std::numeric_limits<double>::infinity();
      for (int f = 0; f < mesh.triangleCount(); ++f) best = std::min(best, bruteDistance(mesh, f, p));
      const auto hit = locator.nearest(p);
      ASSERT_TRUE(hit) << p.transpose();
      ASSERT_GE(hit->triangle, 0);
      // At 1e300 the squared distances overflow for both: only the answer's existence is checked.
      if (std::isfinite(best)) { EXPECT_NEAR(hit->distance, best, 1e-12 * best) << p.transpose(); }
    }
}

TEST(MeshUvLocator, LabelRestrictsLocate) {
  const TriangleMesh mesh = makeProceduralFinger().mesh;
  const UvCharts charts = computeUvCharts(mesh);
  const UvLocator locator(mesh.uvs, mesh.triangles, charts.triangle_chart);
  const Eigen::Vector2d in_base_cap(0.26, 0.76);
  ASSERT_TRUE(locator.locate(in_base_cap));
  const int cap = charts.triangle_chart[locator.locate(in_base_cap)->triangle];
  EXPECT_NE(cap, 0);
  EXPECT_TRUE(locator.locate(in_base_cap, cap));
  EXPECT_FALSE(locator.locate(in_base_cap, 0));
}

TEST(MeshUvLocator, DegenerateTrianglesAndBadInput) {
  Uvs uv(4, 2);
  uv << 0, 0, 1, 0, 0, 1, 2, 0;
  Triangles t(2, 3);
  t << 0, 1, 2, 0, 1, 3;  // the second is flat in UV
  const UvLocator locator(uv, t);
  EXPECT_EQ(locator.degenerateTriangleCount(), 1);
  const auto hit = locator.locate(Eigen::Vector2d(0.5, 0.0));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->triangle, 0);
  EXPECT_FALSE(locator.locate(Eigen::Vector2d(1.5, 0.0)));
  EXPECT_FALSE(locator.locate(Eigen::Vector2d(std::nan(""), 0.0)));
  Triangles bad(1, 3);
  bad << 0, 1, 9;
  EXPECT_THROW_WITH(UvLocator(uv, bad), std::invalid_argument, "triangle 0");
}

TEST(MeshUvOverlap, SharedAreaOfCopiesMatchesTheGeometry) {
  // A unit square (two triangles), then a copy shifted by s in u: the union is 1 + s, the area
  // covered twice 1 - s, so the fraction is (1 - s) / (1 + s) up to the grid's resolution.
  Uvs uvs(8, 2);
  Triangles square(2, 3);
  square << 0, 1, 2, 0, 2, 3;
  for (double s : {0.0, 0.25, 0.5, 1.0}) {
    uvs << 0, 0, 1, 0, 1, 1, 0, 1, s, 0, 1 + s, 0, 1 + s, 1, s, 1;
    Triangles both(4, 3);
    both << square, (square.array() + 4).matrix();
    EXPECT_EQ(measureUvOverlap(uvs, square).overlapped_cells, 0);  // a shared edge is not an overlap
    UvOverlapOptions fixed;  // the grid's accuracy at 256 cells a side, not fitted to these 4 triangles
    fixed.fit_to_mesh = false;
    EXPECT_NEAR(measureUvOverlap(uvs, both, fixed).fraction(), (1 - s) / (1 + s), 2.0 / 256) << "shift " << s;
  }
  // Mirrored (reversed winding) copies overlap just the same.
  uvs << 0, 0, 1, 0, 1, 1, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1;
  Triangles mirrored(4, 3);
  mirrored << square, 4, 6, 5, 4, 7, 6;
  EXPECT_DOUBLE_EQ(measureUvOverlap(uvs, mirrored).fraction(), 1.0);
  EXPECT_THROW(measureUvOverlap(uvs, mirrored, {0}), std::invalid_argument);
  // Extreme and non-finite UVs (found by furrow_fuzz_gltf_reader: a float-to-int overflow in the
  // grid index): no grid, nothing reported, no undefined behaviour.
  for (const double extreme : {1e300, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    Uvs wild = uvs;
    wild(2, 0) = extreme;
    wild(5, 1) = -1e300;
    EXPECT_NO_THROW(measureUvOverlap(wild, mirrored)) << extreme;
  }
  // One far vertex with a finite span: the grid stretches, the indices stay inside it.
  Uvs far = uvs;
  far(2, 0) = 1e200;
  EXPECT_LE(measureUvOverlap(far, mirrored).fraction(), 1.0);
}
