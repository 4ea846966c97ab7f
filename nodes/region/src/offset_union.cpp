// The only translation unit that includes Clipper (libpolyclipping 6.4).
#include "offset_union.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace furrow::region::detail {
namespace {

using ClipperLib::cInt;
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;
using Eigen::Vector2d;

// 2^29 grid units for the half extent: coordinates stay below Clipper's loRange (2^30), where it
// uses 64-bit arithmetic only.
constexpr double kGridHalfUnits = 536870912.0;

class Grid {
 public:
  explicit Grid(const OffsetFrame& f) : centre_(f.centre), scale_(kGridHalfUnits / f.extent) {}
  IntPoint toGrid(const Vector2d& p) const {
    const Vector2d q = (p - centre_) * scale_;
    return {static_cast<cInt>(std::llround(q.x())), static_cast<cInt>(std::llround(q.y()))};
  }
  Vector2d fromGrid(const IntPoint& p) const {
    return centre_ + Vector2d(static_cast<double>(p.X), static_cast<double>(p.Y)) / scale_;
  }
  double toUnits(double uv) const { return uv * scale_; }

 private:
  Vector2d centre_;
  double scale_;
};

Paths offsetOne(const OffsetPath& path, const Grid& grid) {
  Path in;
  in.reserve(path.points.size());
  for (const Vector2d& p : path.points) {
    const IntPoint q = grid.toGrid(p);
    if (in.empty() || in.back().X != q.X || in.back().Y != q.Y) in.push_back(q);
  }
  ClipperLib::ClipperOffset offset;
  // Clipper rounds the number of chords of a join to the nearest integer, so a chord can span up
  // to 1.5 of its nominal angle and err by up to 1.5^2 = 2.25 times ArcTolerance.
  offset.ArcTolerance = grid.toUnits(path.chord_tolerance / 2.25);
  offset.AddPath(in, ClipperLib::jtRound, path.closed ? ClipperLib::etClosedLine : ClipperLib::etOpenRound);
  Paths out;
  offset.Execute(out, grid.toUnits(path.radius));
  return out;
}

// Rotates a ring so that it starts at its lexicographically smallest point: the same union gives
// the same ring whatever Clipper's internal order.
std::vector<Vector2d> canonicalRing(const Path& ring, const Grid& grid, bool counter_clockwise) {
  std::vector<Vector2d> pts;
  pts.reserve(ring.size());
  for (const IntPoint& p : ring) pts.push_back(grid.fromGrid(p));
  double area2 = 0.0;
  for (size_t k = 0; k < pts.size(); ++k) {
    const Vector2d& a = pts[k];
    const Vector2d& b = pts[(k + 1) % pts.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if ((area2 > 0.0) != counter_clockwise) std::reverse(pts.begin(), pts.end());
  const auto first = std::min_element(pts.begin(), pts.end(), [](const Vector2d& a, const Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::rotate(pts.begin(), first, pts.end());
  return pts;
}

void collect(const ClipperLib::PolyNode& node, const Grid& grid, double merge_units, std::vector<BoundaryPolygon>& out) {
  for (const ClipperLib::PolyNode* outer : node.Childs) {
    Path ring = outer->Contour;
    ClipperLib::CleanPolygon(ring, merge_units);
    if (ring.size() < 3) continue;
    BoundaryPolygon poly;
    poly.outer = canonicalRing(ring, grid, true);
    for (const ClipperLib::PolyNode* hole : outer->Childs) {
      Path h = hole->Contour;
      ClipperLib::CleanPolygon(h, merge_units);
      if (h.size() >= 3) poly.holes.push_back(canonicalRing(h, grid, false));
      collect(*hole, grid, merge_units, out);  // islands inside the hole
    }
    out.push_back(std::move(poly));
  }
}

}  // namespace

std::vector<BoundaryPolygon> unionOfOffsets(const std::vector<OffsetPath>& paths, const OffsetFrame& frame,
                                            double merge_distance) {
  if (!(frame.extent > 0.0) || !std::isfinite(frame.extent))
    throw std::invalid_argument("unionOfOffsets: the frame extent must be finite and > 0");
  const Grid grid(frame);
  ClipperLib::Clipper clipper;
  for (const OffsetPath& path : paths) {
    if (!(path.radius > 0.0) || !(path.chord_tolerance > 0.0))
      throw std::invalid_argument("unionOfOffsets: radius and chord tolerance must be > 0");
    const Paths offset = offsetOne(path, grid);
    clipper.AddPaths(offset, ClipperLib::ptSubject, true);
  }
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  std::vector<BoundaryPolygon> out;
  // CleanPolygon's default (1.415 units) removes only grid-rounding duplicates and spikes.
  collect(tree, grid, std::max(1.415, grid.toUnits(merge_distance)), out);
  std::sort(out.begin(), out.end(), [](const BoundaryPolygon& a, const BoundaryPolygon& b) {
    const Vector2d& p = a.outer.front();
    const Vector2d& q = b.outer.front();
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  return out;
}

}  // namespace furrow::region::detail
