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

// Inside iff the distance to the nearest segment <= the reach of its line; the boundary polygon
// agrees up to the arc tolerance; the nearest-site query is exact.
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
    const int n = 160;
    int inside = 0, band = 0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vector2d p = lo + Vector2d((hi - lo).x() * i / n, (hi - lo).y() * j / n);
        const NearestSite b = test::bruteNearest(set, p, r.lines);
        const NearestSite q = r.nearest(p);
        ASSERT_NEAR(q.distance, b.distance, 1e-12);
        const auto& pts = set.lines[q.line].points;
        ASSERT_NEAR(pointSegmentDistance(p, pts[q.segment], pts[q.segment + 1]), q.distance, 1e-12);
        const double reach = reachUv(set.lines[q.line]);
        if (std::abs(q.distance - reach) < 1e-9) continue;
        // Near a wall between lines of different reach the polygon follows the sampled
        // Voronoi edge, which is exact up to the arc tolerance: skip that band.
        bool near_wall = false;
        for (int l : r.lines)
          near_wall = near_wall || (reachUv(set.lines[l]) != reach &&
                                    test::bruteNearest(set, p, {l}).distance - q.distance <= 2.0 * r.arc_tolerance_uv);
        if (near_wall) {
          ++band;
          continue;
        }
        EXPECT_EQ(r.contains(p), q.distance <= reach);
        const bool in_poly = test::insideBoundary(r, p);
        if (q.distance <= reach - r.arc_tolerance_uv) {
          EXPECT_TRUE(in_poly) << "at " << p.transpose() << " d=" << q.distance;
          ++inside;
        } else if (q.distance > reach) {
          EXPECT_FALSE(in_poly) << "at " << p.transpose() << " d=" << q.distance;
        } else {
          ++band;
        }
      }
    EXPECT_GT(inside, 100);
  }
}

TEST_P(RegionCase, ContourVerticesLieOnTheirLevel) {
  const LineSet set = validateLines(test::caseLines(GetParam()));
  for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
    const Region r = buildRegion(set, g);
    std::vector<int> seen(r.levels.size(), 0);
    for (const auto& c : r.contours) {
      ++seen[c.level];
      for (const auto& p : c.points)
        ASSERT_NEAR(test::bruteNearest(set, p, r.lines).distance, r.levels[c.level].distance, 1e-9)
            << "level " << c.level << " at " << p.transpose();
    }
    for (size_t k = 0; k < seen.size(); ++k) EXPECT_GT(seen[k], 0) << "level " << k << " has no contour";
    // Default levels: x/a in {0.25, ..., 5} below the reach 20/3 a, plus the reach.
    for (int l : r.lines) {
      int own = 0;
      for (const auto& lev : r.levels)
        if (std::abs(lev.distance / halfWidthUv(set.lines[l]) - lev.over_a) < 1e-12) ++own;
      EXPECT_GE(own, 1);
    }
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
  // With one reach per group the region is the union of offsets: the only hole is the loop's.
  // (With different reaches, points nearer to a short-reach line beyond its reach are outside,
  // which can leave small holes where three lines meet: not counted here.)
  bool one_reach = true;
  for (const auto& l : set.lines) one_reach = one_reach && reachUv(l) == reachUv(set.lines[0]);
  if (one_reach) EXPECT_EQ(holes, GetParam().name == "closed_loop_hole" ? 1 : 0);
}

TEST_P(RegionCase, VoronoiEdgesAreEquidistantFromTheirSites) {
  const LineSet set = validateLines(test::caseLines(GetParam()));
  const Region r = buildRegion(set, 0);
  EXPECT_FALSE(r.voronoi_edges.empty());
  for (const auto& e : r.voronoi_edges)
    for (size_t k = 0; k < e.points.size(); ++k) {
      const double d = test::bruteNearest(set, e.points[k], r.lines).distance;
      ASSERT_NEAR(d, e.distance[k], 1e-9);
      if (e.level[k] >= 0) {
        ASSERT_NEAR(d, r.levels[e.level[k]].distance, 1e-9);
      }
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
