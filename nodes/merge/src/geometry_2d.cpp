#include "geometry_2d.h"

namespace furrow::merge::detail {

SegmentGrid segmentGrid(const std::vector<Segment2>& segments) {
  std::vector<region::detail::GridSegment> cells;
  cells.reserve(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) cells.push_back({segments[i].a, segments[i].b, -1, static_cast<int>(i)});
  SegmentGrid grid;
  grid.build(std::move(cells));
  return grid;
}

namespace {

// The smallest distance(segment) over the segments whose box meets `box`, +inf above `radius`.
template <class Distance>
double nearestWithin(const SegmentGrid& grid, const Box& box, double radius, Distance&& distance) {
  double best = std::numeric_limits<double>::infinity();
  grid.visitBox(box.lo, box.hi, [&](int k) {
    const region::detail::GridSegment& g = grid.segments()[static_cast<size_t>(k)];
    if (!Segment2{g.a, g.b}.box().overlaps(box)) return;
    best = std::min(best, distance(g.a, g.b));
  });
  return best <= radius ? best : std::numeric_limits<double>::infinity();
}

}  // namespace

double triangleDistance(const SegmentGrid& grid, const std::array<Vec2, 3>& t, double radius) {
  Box box;
  for (const Vec2& p : t) box.add(p);
  return nearestWithin(grid, box.inflated(radius), radius,
                       [&](const Vec2& a, const Vec2& b) { return triangleSegmentDistance(t, a, b); });
}

double pointDistance(const SegmentGrid& grid, const Vec2& p, double radius) {
  Box box;
  box.add(p);
  return nearestWithin(grid, box.inflated(radius), radius,
                       [&](const Vec2& a, const Vec2& b) { return pointSegmentDistance(p, a, b); });
}

}  // namespace furrow::merge::detail
