#pragma once
// Deformation region of one group of wrinkle lines (paper section 3.2, Fig. 2-3).
//
// The segment Voronoi diagram of the group's lines (CGAL Segment_Delaunay_graph_hierarchy_2 with
// the filtered traits; sites: every noded segment and its end points) gives, for every point,
// its nearest site. The region is the set of points within the reach of their nearest site's
// line, R = A / sigma (UV): { p : d(p) <= R(line(site(p))) }, which is the union of the lines'
// offsets at their reach when the lines of a group share one reach.
//
// Contours are built exactly inside each Voronoi cell, as the paper's diagram allows: the level
// set at distance x is a parallel line piece in a segment's cell and a circular arc in an end
// point's cell. Crossing points with Voronoi edges are computed once and shared by the edge and
// both cells' contour pieces, so every contour vertex is at distance x from its site to ~1e-15.
// Arcs are polygons inscribed in the true arc with chord error <= arc_tolerance * a (UV): the
// region polygon lies inside the true region and contains every point with d <= R - tolerance.
#include "furrow/region/nearest_site.h"
#include "furrow/region/wrinkle_lines.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace furrow::region {

struct RegionOptions {
  // Contour levels in units of the line's half-width a (x / a). Levels at or beyond the reach are
  // dropped; the reach itself is always a level (the region boundary).
  std::vector<double> levels{0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0};
  // Maximum chord error of arc approximations, as a fraction of the line's a (UV). Default 0.01.
  double arc_tolerance = 0.01;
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
// Parabolic arcs are sampled within the arc tolerance; every level crossing is a vertex.
struct VoronoiEdge {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> distance;  // UV distance to the two sites at each point
  std::vector<int> level;        // Region::levels index of a crossing point, else -1
  SiteRef sites[2];
  bool parabolic = false;
  // Separates an end point from one of its own segments (starts at that point, points[0]).
  bool incident = false;
};

// A contour polyline at one level; closed curves repeat no point (closed == true). Oriented with
// the nearer sites on the left.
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
  int group = -1;
  std::vector<int> lines;
  std::vector<Level> levels;  // ascending distance
  std::vector<VoronoiEdge> voronoi_edges;
  std::vector<Contour> contours;  // every level, including the reach
  std::vector<BoundaryPolygon> boundary;
  double arc_tolerance_uv = 0.0;  // largest chord error used (UV)
  std::shared_ptr<const SiteIndex> sites;  // refers to the LineSet: keep it alive
  const LineSet* line_set = nullptr;

  NearestSite nearest(const Eigen::Vector2d& p) const { return sites->nearest(p); }
  // d(p) <= reach of the nearest site's line.
  bool contains(const Eigen::Vector2d& p) const;
};

// Builds the region of `lines.groups[group]`.
// Errors: std::invalid_argument for a bad group index or options (levels <= 0, tolerance <= 0);
// std::runtime_error if the boundary cannot be closed (a bug or a degenerate input: please report).
// Complexity: O(n log n) for n segments (Voronoi diagram), plus O(n * levels) contour pieces.
Region buildRegion(const LineSet& lines, int group, const RegionOptions& options = {});

}  // namespace furrow::region
