// VoronoiRegion: region, nearest site and contours against brute force on the cases.
#include "furrow/region/read_lines.h"
#include "furrow/region/voronoi_region.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace furrow::region {
namespace {

using Eigen::Vector2d;

class RegionCase : public ::testing::TestWithParam<test::Case> {};

TEST_P(RegionCase, GroupsAsExpected) {
  const LineSet set = validateLines(test::caseLines(GetParam()));
  EXPECT_EQ(static_cast<int>(set.groups.size()), GetParam().expected_groups);
}

// Inside iff some line of the group is within its reach (the union of the lines' offsets); the
// boundary polygon agrees up to the arc tolerance; the nearest-site query is exact.
TEST_P(RegionCase, RegionAndNearestSiteAgreeWithBruteForce) {
  const LineSet set = validateLines(test::caseLines(GetParam()));
  for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
    const Region r = buildRegion(set, g);
    ASSERT_FALSE(r.boundary.empty());
    Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    double rmax = 0.0;
    for (int l : r.lines) {
      rmax = std::max(rmax, reachUv(set.lines[l]));
      for (const auto& p : set.lines[l].points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    lo.array() -= 1.2 * rmax;
    hi.array() += 1.2 * rmax;
    const double size = (hi - lo).norm();
    const int n = 160;
    int inside = 0, outside = 0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vector2d p = lo + Vector2d((hi - lo).x() * i / n, (hi - lo).y() * j / n);
        const NearestSite b = test::bruteNearest(set, p, r.lines);
        const NearestSite q = r.nearest(p);
        ASSERT_NEAR(q.distance, b.distance, 1e-12);
        const auto& pts = set.lines[q.line].points;
        ASSERT_NEAR(pointSegmentDistance(p, pts[q.segment], pts[q.segment + 1]), q.distance, 1e-12);
        double f = INFINITY;  // min over lines of d_l - R_l
        for (int l : r.lines) f = std::min(f, test::bruteNearest(set, p, {l}).distance - reachUv(set.lines[l]));
        if (std::abs(f) < 1e-9) continue;
        EXPECT_EQ(r.contains(p), f <= 0.0) << "at " << p.transpose();
        const bool in_poly = test::insideBoundary(r, p);
        if (f <= -r.arc_tolerance_uv) {
          EXPECT_TRUE(in_poly) << "at " << p.transpose() << " f=" << f;
          ++inside;
        } else if (f > 1e-9 * size) {
          EXPECT_FALSE(in_poly) << "at " << p.transpose() << " f=" << f;
          ++outside;
        }
      }
    EXPECT_GT(inside, 100);
    EXPECT_GT(outside, 100);
  }
}

// Contour level k is { p : min over l of d_l(p) / a_l = k } (over the lines whose reach is above
// k a_l), the reach's { p : min over l of (d_l(p) - R_l) = 0 }: every contour vertex lies on it,
// measured by brute force, or (where the chords of two lines' offsets cross) inside it by at most
// the chord tolerance.
TEST_P(RegionCase, ContourVerticesLieOnTheirLevel) {
  const LineSet set = validateLines(test::caseLines(GetParam()));
  for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
    const Region r = buildRegion(set, g);
    std::vector<int> seen(r.levels.size(), 0);
    int exact = 0, total = 0;
    double a_max = 0.0;
    for (int l : r.lines) a_max = std::max(a_max, halfWidthUv(set.lines[l]));
    for (const auto& c : r.contours) {
      ++seen[c.level];
      const Level& lev = r.levels[c.level];
      for (const auto& p : c.points) {
        double value = INFINITY, a = 0.0;
        for (int l : r.lines) {
          if (!lev.is_reach && lev.over_a * halfWidthUv(set.lines[l]) >= reachUv(set.lines[l])) continue;
          const double d = test::bruteNearest(set, p, {l}).distance;
          const double v = lev.is_reach ? d - reachUv(set.lines[l]) : d / halfWidthUv(set.lines[l]);
          if (v < value) value = v, a = halfWidthUv(set.lines[l]);
        }
        // Chords of a wider line's offset may cut a narrower line's level by up to their own error.
        const double target = lev.is_reach ? 0.0 : lev.over_a, unit = lev.is_reach ? a_max : a_max / a;
        const double tolerance = RegionOptions{}.arc_tolerance * unit;
        ASSERT_LE(value, target + 1e-9 / (lev.is_reach ? 1.0 : a)) << "level " << c.level << " at " << p.transpose();
        ASSERT_GE(value, target - tolerance) << "level " << c.level << " at " << p.transpose();
        exact += std::abs(value - target) <= 1e-9 / (lev.is_reach ? 1.0 : a);
        ++total;
      }
    }
    for (size_t k = 0; k < seen.size(); ++k) EXPECT_GT(seen[k], 0) << "level " << k << " has no contour";
    EXPECT_GE(exact, total * 98 / 100) << "contour vertices on their level to 1e-9";
    // Default levels: every x/a in {0.25, ..., 5} that lies below the reach of some line, then the reach.
    size_t expected = 0;
    for (double k : RegionOptions{}.levels) {
      bool used = false;
      for (int l : r.lines) used = used || k * halfWidthUv(set.lines[l]) < reachUv(set.lines[l]);
      expected += used;
    }
    ASSERT_EQ(r.levels.size(), expected + 1);
    EXPECT_TRUE(r.levels.back().is_reach);
  }
}

TEST_P(RegionCase, BoundaryRingsAreOrientedAndHolesMatchTheLoop) {
  const LineSet set = validateLines(test::caseLines(GetParam()));
  int holes = 0;
  for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
    const Region r = buildRegion(set, g);
    for (const auto& poly : r.boundary) {
      EXPECT_GT(test::ringArea(poly.outer), 0.0);
      for (const auto& h : poly.holes) EXPECT_LT(test::ringArea(h), 0.0);
      holes += static_cast<int>(poly.holes.size());
    }
  }
  // The region is the union of the lines' offsets: the only hole is the loop's.
  EXPECT_EQ(holes, GetParam().name == "closed_loop_hole" ? 1 : 0);
}

TEST_P(RegionCase, VoronoiEdgesAreEquidistantFromTheirSites) {
  const LineSet set = validateLines(test::caseLines(GetParam()));
  const Region r = buildRegion(set, 0);
  EXPECT_FALSE(r.voronoi_edges.empty());
  for (const auto& e : r.voronoi_edges)
    for (size_t k = 0; k < e.points.size(); ++k) {
      const double d = test::bruteNearest(set, e.points[k], r.lines).distance;
      ASSERT_NEAR(d, e.distance[k], 1e-9);
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, RegionCase, ::testing::ValuesIn(test::allCases()),
                         [](const auto& info) { return info.param.name; });

TEST(Region, IsDeterministic) {
  const LineSet set = validateLines(test::namedCases()[2].lines);
  const Region a = buildRegion(set, 0), b = buildRegion(set, 0);
  ASSERT_EQ(a.contours.size(), b.contours.size());
  for (size_t k = 0; k < a.contours.size(); ++k) EXPECT_EQ(a.contours[k].points, b.contours[k].points);
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  EXPECT_EQ(a.boundary[0].outer, b.boundary[0].outer);
}

TEST(Region, BadArguments) {
  const LineSet set = validateLines(test::namedCases()[0].lines);
  EXPECT_THROW(buildRegion(set, 1), std::invalid_argument);
  RegionOptions o;
  o.arc_tolerance = 0.0;
  EXPECT_THROW(buildRegion(set, 0, o), std::invalid_argument);
  o = RegionOptions{};
  o.levels = {0.5, -1.0};
  EXPECT_THROW(buildRegion(set, 0, o), std::invalid_argument);
}

}  // namespace
}  // namespace furrow::region
