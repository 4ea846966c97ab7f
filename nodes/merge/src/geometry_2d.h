#pragma once
// Small 2-D predicates and distances for the merge (UV space). Private to furrow_merge.
#include "furrow/region/segment_grid.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace furrow::merge::detail {

using Vec2 = Eigen::Vector2d;

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross2(b - a, c - a); }
// True if the UV triangle (a, b, c) turns like a chart of orientation `ccw` (counter-clockwise
// in (u, v)); the merge swaps the last two corners of a triangle that does not.
inline bool turnsLike(const Vec2& a, const Vec2& b, const Vec2& c, bool ccw) { return (0.5 * orient(a, b, c) > 0) == ccw; }

inline double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
  if (t <= 0) return (p - a).norm();  // exact 0 at the end points
  if (t >= 1) return (p - b).norm();
  return (p - (a + t * ab)).norm();
}

// True if the closed segments [a, b] and [c, d] share a point (orientation signs; collinear
// overlaps counted).
inline bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto onSegment = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on [p, q], given collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) || (d3 == 0 && onSegment(a, b, c)) ||
         (d4 == 0 && onSegment(a, b, d));
}

inline double segmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

// Closed triangle (either orientation).
inline bool pointInTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double o1 = orient(a, b, p), o2 = orient(b, c, p), o3 = orient(c, a, p);
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}

// Distance between a closed triangle and a segment (0 if they meet).
inline double triangleSegmentDistance(const std::array<Vec2, 3>& t, const Vec2& p, const Vec2& q) {
  if (pointInTriangle(p, t[0], t[1], t[2]) || pointInTriangle(q, t[0], t[1], t[2])) return 0.0;
  double d = segmentSegmentDistance(t[0], t[1], p, q);
  d = std::min(d, segmentSegmentDistance(t[1], t[2], p, q));
  return std::min(d, segmentSegmentDistance(t[2], t[0], p, q));
}

// Axis-aligned box in UV.
struct Box {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  void add(const Vec2& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  Box inflated(double r) const { return {(lo.array() - r).matrix(), (hi.array() + r).matrix()}; }
  bool overlaps(const Box& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
};

struct Segment2 {
  Vec2 a, b;
  Box box() const {
    Box x;
    x.add(a), x.add(b);
    return x;
  }
};

// Distances to the nearest of a set of segments, on region's uniform grid (one grid in the SDK).
using region::detail::SegmentGrid;
SegmentGrid segmentGrid(const std::vector<Segment2>& segments);
// Smallest distance from the closed triangle / the point to a segment whose bounding box meets
// the query's box inflated by `radius`, or +inf when none is within `radius`. Exact: the result
// does not depend on the grid's cells.
double triangleDistance(const SegmentGrid& grid, const std::array<Vec2, 3>& t, double radius);
double pointDistance(const SegmentGrid& grid, const Vec2& p, double radius);

}  // namespace furrow::merge::detail
