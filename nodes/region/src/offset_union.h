#pragma once
// Union of round-ended offsets of polylines (internal; the only Clipper translation unit).
//
// The region of a group and each of its contours are level sets of the form
// { p : min over lines l of d_l(p) / r_l <= 1 }, i.e. the union of every line's offset (its
// Minkowski sum with a disc of radius r_l). Clipper (libpolyclipping, integer coordinates)
// computes that union robustly: no assembly of pieces that could fail to close.
#include "furrow/region/voronoi_region.h"

#include <Eigen/Core>

#include <vector>

namespace furrow::region::detail {

struct OffsetPath {
  std::vector<Eigen::Vector2d> points;  // polyline; closed == true: a loop (no repeated point)
  bool closed = false;
  double radius = 0.0;           // UV, > 0
  double chord_tolerance = 0.0;  // UV, > 0: largest distance between the true arcs and their chords
};

// Frame of the integer grid Clipper works on: `extent` must bound every point of every offset.
struct OffsetFrame {
  Eigen::Vector2d centre{0.0, 0.0};
  double extent = 1.0;  // half-width of the square mapped onto the grid
};

// The union of the offsets, as polygons with holes: outer rings counter-clockwise, holes
// clockwise, no repeated closing point, points ordered deterministically. Ring points lie on the
// offset curves to the grid's resolution (extent * 2^-29, about 2e-9 of the extent).
// `merge_distance` (UV, >= 0): ring vertices closer than this to a neighbour are merged, so tiny
// features of a union (two offsets meeting almost tangentially) do not reach the mesher.
std::vector<BoundaryPolygon> unionOfOffsets(const std::vector<OffsetPath>& paths, const OffsetFrame& frame,
                                            double merge_distance);

}  // namespace furrow::region::detail
