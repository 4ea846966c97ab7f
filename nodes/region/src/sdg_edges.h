#pragma once
// Segment Voronoi diagram edges of a group (internal; the only CGAL Voronoi TU is sdg_edges.cpp).
#include "furrow/region/voronoi_region.h"

#include <Eigen/Core>

#include <vector>

namespace furrow::region::detail {

// One Voronoi edge between sites a and b, as a curve c(t), t in [0, 1].
// Straight: c(t) = v0 + t (v1 - v0). Parabola (a point site `focus` and a segment site whose
// supporting line is through `origin` with unit direction `u`, unit normal `n` towards the focus):
// c(t) = origin + s u + n y(s), s = s0 + t (s1 - s0), y(s) = ((s - sp)^2 + yp^2) / (2 yp).
// exact0 / exact1: the end is a Voronoi vertex (use v0 / v1 as is); otherwise it is a far point of
// a ray or line, beyond the larger reach of a and b.
struct RawEdge {
  SiteRef a, b;
  bool parabola = false;
  Eigen::Vector2d v0{0, 0}, v1{0, 0};
  bool exact0 = true, exact1 = true;
  Eigen::Vector2d focus{0, 0}, origin{0, 0}, u{1, 0}, n{0, 1};
  double sp = 0, yp = 1, s0 = 0, s1 = 0;

  Eigen::Vector2d at(double t) const {
    if (t == 0.0) return v0;
    if (t == 1.0) return v1;
    if (!parabola) return v0 + t * (v1 - v0);
    const double s = s0 + t * (s1 - s0);
    const double y = ((s - sp) * (s - sp) + yp * yp) / (2.0 * yp);
    return origin + s * u + y * n;
  }
};

// reach_uv: per line of `lines` (all lines), used to bound rays. Ends at distance ~0 from a site
// end point are snapped onto it exactly.
std::vector<RawEdge> segmentVoronoiEdges(const LineSet& lines, const std::vector<int>& group_lines,
                                         const std::vector<double>& reach_uv);

// Coordinates and distances of sites.
Eigen::Vector2d sitePoint(const LineSet& lines, const SiteRef& s);  // point sites
double siteDistance(const LineSet& lines, const SiteRef& s, const Eigen::Vector2d& p);

}  // namespace furrow::region::detail
