// Remesh: per-vertex data, triangle quality, coverage, edge loops and contour vertices.
#include "furrow/region/read_lines.h"
#include "furrow/region/remesh_region.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <tuple>

namespace furrow::region {
namespace {

using Eigen::Vector2d;

struct Built {
  LineSet set;
  std::vector<Region> regions;
  std::vector<RegionMesh> meshes;
};

RemeshOptions anisotropicOptions() {
  RemeshOptions o;
  o.anisotropic = true;
  return o;
}

RemeshOptions isotropicOptions() {
  RemeshOptions o;
  o.anisotropic = false;
  return o;
}

// One build per case and mode, shared by the tests of that case (the mesh is the expensive part).
const Built& built(const test::Case& c, bool anisotropic = false) {
  static std::map<std::pair<std::string, bool>, Built> cache;
  auto it = cache.find({c.name, anisotropic});
  if (it != cache.end()) return it->second;
  Built& b = cache[{c.name, anisotropic}];
  b.set = validateLines(test::caseLines(c));
  for (int g = 0; g < static_cast<int>(b.set.groups.size()); ++g) {
    b.regions.push_back(buildRegion(b.set, g));
    b.meshes.push_back(remeshRegion(b.regions.back(), anisotropic ? anisotropicOptions() : isotropicOptions()));
  }
  return b;
}

double angleDeg(const Vector2d& p, const Vector2d& q, const Vector2d& r) {
  const Vector2d u = q - p, v = r - p;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)) * 180.0 / std::numbers::pi;
}

// Every case in both modes: isotropic Delaunay refinement (the default) and anisotropic.
class RemeshCase : public ::testing::TestWithParam<std::tuple<test::Case, bool>> {
 protected:
  static bool anisotropic() { return std::get<1>(GetParam()); }
  static const Built& mesh() { return built(std::get<0>(GetParam()), anisotropic()); }
};

TEST_P(RemeshCase, VertexDistanceAndSiteAgreeWithBruteForce) {
  const Built& b = mesh();
  for (size_t g = 0; g < b.meshes.size(); ++g) {
    const RegionMesh& m = b.meshes[g];
    ASSERT_GT(m.uv.rows(), 0);
    for (Eigen::Index i = 0; i < m.uv.rows(); ++i) {
      const Vector2d p = m.uv.row(i).transpose();
      const NearestSite& s = m.site[static_cast<size_t>(i)];
      const NearestSite ref = test::bruteNearest(b.set, p, b.regions[g].lines);
      ASSERT_NEAR(s.distance, ref.distance, 1e-9) << "vertex " << i;
      const auto& pts = b.set.lines[s.line].points;
      const Vector2d foot = pts[s.segment] + s.t * (pts[s.segment + 1] - pts[s.segment]);
      ASSERT_NEAR((p - foot).norm(), s.distance, 1e-9) << "vertex " << i;
      if (s.vertex >= 0) { ASSERT_NEAR((p - pts[s.vertex]).norm(), s.distance, 1e-9); }
      ASSERT_NEAR(m.distance_model[i], s.distance * b.set.lines[s.line].sigma, 1e-12);
      // Within the reach of some line of the group (the region is the union of their offsets).
      double beyond = INFINITY;
      for (int l : b.regions[g].lines)
        beyond = std::min(beyond, test::bruteNearest(b.set, p, {l}).distance - reachUv(b.set.lines[l]));
      ASSERT_LE(beyond, 1e-9) << "vertex " << i;
    }
  }
}

TEST_P(RemeshCase, TrianglesAreValidAndMinAngleIsReported) {
  const Built& b = mesh();
  for (const RegionMesh& m : b.meshes) {
    double min_angle = 180.0;
    int below = 0;
    std::map<std::pair<int, int>, int> directed;
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
      const Vector2d a = m.uv.row(m.triangles(f, 0)).transpose(), c = m.uv.row(m.triangles(f, 2)).transpose();
      const Vector2d bb = m.uv.row(m.triangles(f, 1)).transpose();
      const double area2 = (bb - a).x() * (c - a).y() - (bb - a).y() * (c - a).x();
      ASSERT_GT(area2, 0.0) << "flipped or degenerate triangle " << f;
      const double ang = std::min({angleDeg(a, bb, c), angleDeg(bb, c, a), angleDeg(c, a, bb)});
      min_angle = std::min(min_angle, ang);
      if (ang < 20.0) ++below;
      for (int k = 0; k < 3; ++k) ++directed[{m.triangles(f, k), m.triangles(f, (k + 1) % 3)}];
    }
    EXPECT_NEAR(m.min_angle_deg, min_angle, 1e-9);
    if (!anisotropic()) {
      EXPECT_GT(m.min_angle_deg, 1.0);
      // Delaunay refinement reaches 20.7 degrees except next to small input angles.
      EXPECT_LT(below, std::max<Eigen::Index>(1, m.triangles.rows() / 20)) << below << " of " << m.triangles.rows();
    }
    for (const auto& [e, count] : directed) ASSERT_EQ(count, 1) << "edge used twice in one direction";
  }
}

TEST_P(RemeshCase, MeshCoversTheRegionPolygon) {
  const Built& b = mesh();
  for (size_t g = 0; g < b.meshes.size(); ++g) {
    double poly_area = 0.0, mesh_area = 0.0;
    for (const auto& poly : b.regions[g].boundary) {
      poly_area += test::ringArea(poly.outer);
      for (const auto& h : poly.holes) poly_area += test::ringArea(h);
    }
    const RegionMesh& m = b.meshes[g];
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
      const Vector2d a = m.uv.row(m.triangles(f, 0)).transpose(), bb = m.uv.row(m.triangles(f, 1)).transpose(),
                     c = m.uv.row(m.triangles(f, 2)).transpose();
      mesh_area += 0.5 * ((bb - a).x() * (c - a).y() - (bb - a).y() * (c - a).x());
    }
    EXPECT_NEAR(mesh_area, poly_area, 1e-9 * poly_area);
  }
}

TEST_P(RemeshCase, EveryLineSegmentIsAChainOfMeshEdges) {
  const Built& b = mesh();
  for (size_t g = 0; g < b.meshes.size(); ++g) {
    const RegionMesh& m = b.meshes[g];
    std::map<std::pair<int, int>, bool> edges;
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int i = m.triangles(f, k), j = m.triangles(f, (k + 1) % 3);
        edges[{std::min(i, j), std::max(i, j)}] = true;
      }
    for (int l : b.regions[g].lines) {
      const auto& pts = b.set.lines[l].points;
      for (size_t s = 0; s + 1 < pts.size(); ++s) {
        std::vector<std::pair<double, int>> on;
        for (Eigen::Index i = 0; i < m.uv.rows(); ++i) {
          double t = 0.0;
          if (pointSegmentDistance(m.uv.row(i).transpose(), pts[s], pts[s + 1], &t) <= 1e-12)
            on.push_back({t, static_cast<int>(i)});
        }
        std::sort(on.begin(), on.end());
        ASSERT_GE(on.size(), 2u);
        EXPECT_EQ(Vector2d(m.uv.row(on.front().second).transpose()), pts[s]);
        EXPECT_EQ(Vector2d(m.uv.row(on.back().second).transpose()), pts[s + 1]);
        for (size_t k = 0; k + 1 < on.size(); ++k)
          ASSERT_TRUE(edges.count({std::min(on[k].second, on[k + 1].second), std::max(on[k].second, on[k + 1].second)}))
              << "line " << l << " segment " << s << " has a gap at t=" << on[k].first;
      }
    }
  }
}

TEST_P(RemeshCase, EveryContourLevelHasVertices) {
  const Built& b = mesh();
  for (size_t g = 0; g < b.meshes.size(); ++g) {
    const Region& r = b.regions[g];
    const RegionMesh& m = b.meshes[g];
    for (size_t k = 0; k < r.levels.size(); ++k) {
      int count = 0;
      for (const auto& s : m.site) count += std::abs(s.distance - r.levels[k].distance) <= 1e-9;
      EXPECT_GE(count, 3) << "level " << k << " (x/a = " << r.levels[k].over_a << ")";
    }
  }
}

// Anisotropic: no triangle spans more than one band between contour levels (its corners lie on
// one level or on two neighbouring ones; the line is level 0), so every section through it is the
// piecewise-linear profile between levels, as in the isotropic mesh.
class AnisotropicRemeshCase : public ::testing::TestWithParam<test::Case> {};

TEST_P(AnisotropicRemeshCase, TrianglesSpanOneBandBetweenLevels) {
  const Built& b = built(GetParam(), true);
  for (size_t g = 0; g < b.meshes.size(); ++g) {
    const Region& r = b.regions[g];
    const RegionMesh& m = b.meshes[g];
    // Level index of a vertex: 0 on a line, k + 1 on level k, whose ring lies at x / a = over_a
    // (or the reach) from SOME line of the group, each line with its own a (within the rings'
    // chord error: points that split a ring's chord lie inside its arc); -1 between levels.
    auto levelOf = [&](int v) {
      if (m.site[static_cast<size_t>(v)].distance <= 1e-12) return 0;
      const Vector2d p = m.uv.row(v).transpose();
      for (int l : r.lines) {
        const WrinkleLine& line = b.set.lines[static_cast<size_t>(l)];
        const double d = test::bruteNearest(b.set, p, {l}).distance;
        for (size_t k = 0; k < r.levels.size(); ++k) {
          const double radius = r.levels[k].is_reach ? reachUv(line) : r.levels[k].over_a * halfWidthUv(line);
          if (std::abs(d - radius) <= r.arc_tolerance_uv + 1e-9 * radius) return static_cast<int>(k) + 1;
        }
      }
      return -1;
    };
    int between = 0, wide = 0;
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
      int lo = 1 << 30, hi = -1;
      for (int k = 0; k < 3; ++k) {
        const int level = levelOf(m.triangles(f, k));
        if (level < 0) {
          ++between;
          continue;
        }
        lo = std::min(lo, level), hi = std::max(hi, level);
      }
      wide += hi - lo > 1;
    }
    // Vertices off every level exist only where a contour ring was moved aside by
    // separateConstraints (a twentieth of the spacing) or where rings of two lines meet.
    EXPECT_LE(between, m.triangles.rows() / 50) << "group " << g;
    EXPECT_LE(wide, m.triangles.rows() / 50) << "group " << g;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, AnisotropicRemeshCase, ::testing::ValuesIn(test::allCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(Cases, RemeshCase, ::testing::Combine(::testing::ValuesIn(test::allCases()), ::testing::Bool()),
                         [](const auto& info) {
                           return std::get<0>(info.param).name + (std::get<1>(info.param) ? "_anisotropic" : "");
                         });

// Anisotropic: edges along a straight line as long as the spacing (0.75 a0 by default), across it
// the level gaps; far fewer vertices than the isotropic mesh; deterministic.
TEST(Remesh, AnisotropicMeshIsLongAlongTheLineAndHasFarFewerVertices) {
  const LineSet set = validateLines({test::line("s", {{0.3, 0.5}, {0.7, 0.5}}, 0.02, 2.0)});
  const Region r = buildRegion(set, 0);
  const RegionMesh iso = remeshRegion(r, isotropicOptions()), aniso = remeshRegion(r, anisotropicOptions());
  const double a = halfWidthUv(set.lines[0]);
  // Edges between two vertices on the line: at most 0.75 a0 (the default spacing), bisected.
  double longest_on_line = 0;
  int on_line_edges = 0;
  for (Eigen::Index f = 0; f < aniso.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = aniso.triangles(f, k), w = aniso.triangles(f, (k + 1) % 3);
      if (aniso.site[static_cast<size_t>(v)].distance > 1e-12 || aniso.site[static_cast<size_t>(w)].distance > 1e-12) continue;
      longest_on_line = std::max(longest_on_line, (aniso.uv.row(v) - aniso.uv.row(w)).norm());
      ++on_line_edges;
    }
  std::printf("straight line 20 a0 long: %ld vertices isotropic, %ld anisotropic; edges on the line up to %.3f a0\n",
              static_cast<long>(iso.uv.rows()), static_cast<long>(aniso.uv.rows()), longest_on_line / a);
  EXPECT_LE(longest_on_line, 0.75 * a * (1 + 1e-9));
  EXPECT_GE(longest_on_line, 0.5 * a);
  EXPECT_GT(on_line_edges, 0);
  EXPECT_LT(aniso.uv.rows(), iso.uv.rows() / 2);
  const RegionMesh again = remeshRegion(r, anisotropicOptions());
  EXPECT_EQ(again.uv, aniso.uv);
  EXPECT_EQ(again.triangles, aniso.triangles);
}

// Anisotropic rings keep the points their shape needs at the scale of the gap between levels, not
// at the region's arc tolerance: around a line's ends (where the rings are half circles) far
// fewer vertices than the contours have there; every ring edge stays within a quarter of the gap
// to the next level of its own level (its chord never comes near the neighbouring rings).
TEST(Remesh, AnisotropicRingsAroundLineEndsFollowTheLevelGapsNotTheArcTolerance) {
  const LineSet set = validateLines({test::line("s", {{0.3, 0.5}, {0.7, 0.5}}, 0.02, 2.0)});
  const Region r = buildRegion(set, 0);
  const RegionMesh m = remeshRegion(r, anisotropicOptions());
  auto beyondAnEnd = [&](const Vector2d& p) {
    const NearestSite s = r.nearest(p);
    return s.isEndpoint() && s.distance > 1e-12;
  };
  long contour_points = 0, mesh_vertices = 0;
  for (const Contour& c : r.contours)
    for (const Vector2d& p : c.points) contour_points += beyondAnEnd(p);
  for (Eigen::Index v = 0; v < m.uv.rows(); ++v) mesh_vertices += beyondAnEnd(m.uv.row(v).transpose());
  // The gap from each level to its nearest neighbour level (the line is level 0).
  std::vector<double> radii{0.0};
  for (const Level& l : r.levels) radii.push_back(l.distance);
  auto gapAt = [&](double d) {
    double gap = INFINITY;
    for (size_t k = 1; k < radii.size(); ++k)
      if (std::abs(radii[k] - d) <= 1e-9 * d) {
        gap = radii[k] - radii[k - 1];
        if (k + 1 < radii.size()) gap = std::min(gap, radii[k + 1] - radii[k]);
      }
    return gap;
  };
  double worst_sag_over_gap = 0.0;
  int ring_edges = 0;
  for (Eigen::Index f = 0; f < m.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = m.triangles(f, k), w = m.triangles(f, (k + 1) % 3);
      const double dv = m.site[static_cast<size_t>(v)].distance, dw = m.site[static_cast<size_t>(w)].distance;
      const double gap = gapAt(dv);
      if (!(dv > 1e-12) || std::abs(dv - dw) > 1e-9 * dv || !std::isfinite(gap)) continue;
      const Vector2d mid = 0.5 * (m.uv.row(v) + m.uv.row(w)).transpose();
      worst_sag_over_gap = std::max(worst_sag_over_gap, (dv - r.nearest(mid).distance) / gap);
      ++ring_edges;
    }
  std::printf(
      "straight line: %ld contour points beyond its ends, %ld mesh vertices; %d ring edges, worst chord %.3f of the gap\n",
      contour_points, mesh_vertices, ring_edges, worst_sag_over_gap);
  EXPECT_GT(ring_edges, 100);
  EXPECT_LE(worst_sag_over_gap, 0.25 + 1e-9);
  EXPECT_LT(mesh_vertices, contour_points / 2);
}

TEST(Remesh, IsotropicSpacingAlongTheLineFollowsA0) {
  const LineSet set = validateLines({test::line("s", {{0.3, 0.5}, {0.7, 0.5}}, 0.02, 2.0)});
  const Region r = buildRegion(set, 0);
  const RegionMesh m = remeshRegion(r, isotropicOptions());
  auto onLine = [](const RegionMesh& mesh) {
    int n = 0;
    for (const auto& s : mesh.site) n += s.distance <= 1e-12;
    return n;
  };
  // Default spacing a0/2 in model units = 0.005 UV: the 0.4-long line carries >= 80 edges.
  EXPECT_GE(onLine(m), 81);
  RemeshOptions fine = isotropicOptions();
  fine.spacing = 0.0025;  // model units -> 0.00125 UV: >= 320 edges
  const RegionMesh f = remeshRegion(r, fine);
  EXPECT_GE(onLine(f), 321);
  EXPECT_GT(f.triangles.rows(), m.triangles.rows());
  // Density follows the profile: triangles near the line are smaller than near the reach.
  double near = 0.0, far = 0.0;
  int n_near = 0, n_far = 0;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    double d = 0.0, len = 0.0;
    for (int k = 0; k < 3; ++k) {
      d += m.site[m.triangles(t, k)].distance / 3.0;
      len = std::max(len, (m.uv.row(m.triangles(t, k)) - m.uv.row(m.triangles(t, (k + 1) % 3))).norm());
    }
    if (d < halfWidthUv(set.lines[0])) near += len, ++n_near;
    if (d > 4.0 * halfWidthUv(set.lines[0])) far += len, ++n_far;
  }
  ASSERT_GT(n_near, 0);
  ASSERT_GT(n_far, 0);
  EXPECT_GT(far / n_far, 1.5 * near / n_near);
}

TEST(Remesh, IsDeterministic) {
  const LineSet set = validateLines(test::namedCases()[4].lines);
  const Region r = buildRegion(set, 0);
  const RegionMesh a = remeshRegion(r), b = remeshRegion(r);
  EXPECT_EQ(a.uv, b.uv);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(Remesh, BadOptions) {
  const LineSet set = validateLines(test::namedCases()[0].lines);
  const Region r = buildRegion(set, 0);
  RemeshOptions o;
  o.angle_bound = 0.2;
  EXPECT_THROW(remeshRegion(r, o), std::invalid_argument);
  o = RemeshOptions{};
  o.spacing = -1.0;
  EXPECT_THROW(remeshRegion(r, o), std::invalid_argument);
}

}  // namespace
}  // namespace furrow::region
