// The shared segment grid (furrow/region/segment_grid.h, used by region and merge): box queries
// reach every segment whose bounding box meets the box, and the ring search finds the nearest
// segment, against brute force on random segments, for queries inside and far outside the grid.
#include "furrow/region/segment_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace furrow::region {
namespace {

using detail::GridSegment;
using Eigen::Vector2d;

double pointSegment(const Vector2d& p, const GridSegment& s) {
  const Vector2d ab = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (s.a + t * ab)).norm();
}

std::vector<GridSegment> randomSegments(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> where(0.0, 1.0), step(-0.05, 0.05);
  std::vector<GridSegment> segs;
  for (int i = 0; i < n; ++i) {
    const Vector2d a(where(rng), 0.3 * where(rng));  // a flat extent: cells differ per axis
    segs.push_back({a, a + Vector2d(step(rng), step(rng)), i % 7, i});
  }
  return segs;
}

TEST(SegmentGrid, BoxQueriesReachEverySegmentWhoseBoxMeetsTheBox) {
  std::mt19937 rng(7);
  const std::vector<GridSegment> segs = randomSegments(rng, 400);
  detail::SegmentGrid grid;
  grid.build(segs);
  ASSERT_EQ(grid.segments().size(), segs.size());
  std::uniform_real_distribution<double> where(-0.5, 1.5), size(0.0, 0.2);
  for (int q = 0; q < 300; ++q) {
    const Vector2d lo(where(rng), where(rng)), hi = lo + Vector2d(size(rng), size(rng));
    std::set<int> seen;
    grid.visitBox(lo, hi, [&](int k) { seen.insert(k); });
    for (int k = 0; k < static_cast<int>(segs.size()); ++k) {
      const Vector2d slo = segs[k].a.cwiseMin(segs[k].b), shi = segs[k].a.cwiseMax(segs[k].b);
      const bool meets = (slo.array() <= hi.array()).all() && (lo.array() <= shi.array()).all();
      if (meets) { EXPECT_TRUE(seen.count(k)) << "query " << q << " missed segment " << k; }
    }
  }
}

TEST(SegmentGrid, RingSearchFindsTheNearestSegment) {
  std::mt19937 rng(11);
  const std::vector<GridSegment> segs = randomSegments(rng, 300);
  detail::SegmentGrid grid;
  grid.build(segs);
  std::uniform_real_distribution<double> where(-3.0, 4.0);
  for (int q = 0; q < 300; ++q) {
    const Vector2d p(where(rng), where(rng));
    double best = INFINITY;
    int best_segment = -1;
    grid.visitNearest(p, [&](const GridSegment& s) {
      const double d = pointSegment(p, s);
      if (d < best) best = d, best_segment = s.segment;
      return best;
    });
    double truth = INFINITY;
    for (const GridSegment& s : segs) truth = std::min(truth, pointSegment(p, s));
    EXPECT_EQ(best, truth) << "query " << q << " at (" << p.x() << ", " << p.y() << ")";
    EXPECT_GE(best_segment, 0);
  }
}

TEST(SegmentGrid, AnEmptyGridVisitsNothing) {
  detail::SegmentGrid grid;
  grid.build({});
  int visits = 0;
  grid.visitBox(Vector2d(0, 0), Vector2d(1, 1), [&](int) { ++visits; });
  grid.visitNearest(Vector2d(0.5, 0.5), [&](const GridSegment&) {
    ++visits;
    return 0.0;
  });
  EXPECT_EQ(visits, 0);
}

}  // namespace
}  // namespace furrow::region
