#pragma once
// Deformation region of one group of wrinkle lines (paper section 3.2, Fig. 2-3).
// Method: docs/method.md#deformation-region-and-contours
//
// The region of a group is the set of points within the reach of some line of the group,
// { p : min over lines l of (d_l(p) - R_l) <= 0 }, R = A / sigma (UV): the union of every line's
// round-ended offset at its reach. Contour level k is { p : min over l of d_l(p) / a_l = k }: the
// boundary of the union of the offsets at k a_l (lines whose reach is below k a_l drop out).
// Both are computed as Boolean unions of offsets (Clipper, integer coordinates): there is no
// assembly step that could fail, whatever the lines (shared ends, T-junctions, crossings, close
// parallels, nearly collinear points, lines of different widths and reaches).
//
// Offsets are polygons inscribed in the true curves: straight parts lie at the exact distance,
// arcs are chords with error <= arc_tolerance * a (UV), ring vertices are moved onto their exact
// level (to ~1e-15) where they were built for their nearest line. So the region polygon lies inside
// the true region and contains every point with d <= R - tolerance.
//
// The segment Voronoi diagram of the lines (CGAL Segment_Delaunay_graph_hierarchy_2) is kept
// clipped to the region for pictures and statistics; the mesh does not depend on it.
#include "furrow/region/nearest_site.h"
#include "furrow/region/wrinkle_lines.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace furrow::region {

struct RegionOptions {
  // Contour levels in units of the line's half-width a (x / a). Levels at or beyond the reach are
  // dropped; the reach itself is always a level (the region boundary).
  // Default: with the line (0) and the reach A = 20a/3, 10 intervals that equidistribute
  // sqrt|phi''| over [0, A/a] (phi'' = (15t - 29)/16 on [0, 2], 3(2t - 2 - k)/(4 (k - 2)^3) beyond),
  // which nearly minimises the largest error of the piecewise-linear profile for their number
  // (0.177, 0.363, 0.561, 0.774, 1.009, 1.28, 1.628, 2.655, 5.118; rounded to 2 decimals here):
  // at most 0.73 % of h between levels (the previous 0.25, 0.5, 0.75, 1, 1.5, 2, 3, 4, 5: 2.0 %),
  // checked on plane sections of the sample rig (tests/nodes/rest_crease_test.cpp). Dense where
  // phi bends (near the line), sparse on the shallow foot; the last level, 5.12 a, lies in the
  // flat-lift zone of merge::LiftFade (x > 0.75 A). The rounding is deliberate: the unrounded list
  // makes remeshRegion crash in CGAL on set 11 of tests/region's generated sets.
  std::vector<double> levels{0.18, 0.36, 0.56, 0.77, 1.0, 1.28, 1.63, 2.66, 5.12};
  // Maximum chord error of arc approximations, as a fraction of the line's a (UV). Default 0.01,
  // range [kMinArcTolerance, 0.5].
  double arc_tolerance = 0.01;
  static constexpr double kMinArcTolerance = 1e-4;
};

// A site of the segment Voronoi diagram: a segment interior (segment >= 0, vertex == -1) or an
// end point (vertex >= 0, segment == -1) of line `line` (noded point indices).
struct SiteRef {
  int line = -1;
  int segment = -1;
  int vertex = -1;
};

struct Level {
  double distance = 0.0;  // UV
  double over_a = 0.0;    // distance / a of the first line that uses it
  bool is_reach = false;
};

// A Voronoi edge clipped to the region (d <= the larger reach of its two sites), as a polyline.
// Parabolic arcs are sampled within the arc tolerance.
struct VoronoiEdge {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> distance;  // UV distance to the two sites at each point
  SiteRef sites[2];
  bool parabolic = false;
};

// A contour ring at one level (closed, no repeated point). Oriented with the lines on the left:
// outer rings counter-clockwise, rings around holes clockwise.
struct Contour {
  int level = -1;
  bool closed = false;
  std::vector<Eigen::Vector2d> points;
};

// Region boundary: outer ring counter-clockwise, holes clockwise, no repeated closing point.
struct BoundaryPolygon {
  std::vector<Eigen::Vector2d> outer;
  std::vector<std::vector<Eigen::Vector2d>> holes;
};

struct Region {
  int group = -1;  // the index in LineSet::groups it was built for (messages; a reused region may have moved since)
  std::vector<int> lines;
  std::vector<Level> levels;  // ascending distance
  std::vector<VoronoiEdge> voronoi_edges;
  std::vector<Contour> contours;           // every level, including the reach (the boundary's rings)
  std::vector<BoundaryPolygon> boundary;   // ordered by the first point of the outer ring
  double arc_tolerance_uv = 0.0;           // largest chord error used (UV)
  std::shared_ptr<const SiteIndex> sites;  // refers to the LineSet: keep it alive
  const LineSet* line_set = nullptr;

  NearestSite nearest(const Eigen::Vector2d& p) const { return sites->nearest(p); }
  // d_l(p) <= R_l for some line l of the group (brute force over its segments).
  bool contains(const Eigen::Vector2d& p) const;
};

// Builds the region of `lines.groups[group]`.
// Errors: std::invalid_argument for a bad group index or options (a level <= 0 or not finite,
// arc_tolerance outside [1e-4, 0.5]). Any LineSet that validateLines accepts gives a region.
// Complexity: O((n + m) log (n + m)) per level for n segments and m arc points (Clipper's sweep).
Region buildRegion(const LineSet& lines, int group, const RegionOptions& options = {});

}  // namespace furrow::region
