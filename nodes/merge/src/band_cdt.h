#pragma once
// Constrained Delaunay triangulation of the merge band (CGAL behind a plain interface, so that
// only band_cdt.cpp pays CGAL's compile cost). Private to furrow_merge.
#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace furrow::merge::detail {

struct BandInput {
  std::vector<Eigen::Vector2d> points;          // distinct UV points
  std::vector<std::array<int, 2>> constraints;  // indices into points; must not cross each other
};

// Triangulates the points with the constraints as edges, and returns the faces of the
// constraint-bounded components (faces connected across unconstrained edges) that do not reach
// the convex hull and whose largest face's centroid passes `keep`, as point-index triples counter-clockwise in (u, v), sorted
// (lexicographically after rotating the smallest index first). Errors: std::runtime_error naming the points if two points
// coincide, if constraints cross (CGAL would insert a point), or if a constraint does not survive as an edge (a point on it).
std::vector<std::array<int, 3>> triangulateBand(const BandInput& input, const std::function<bool(const Eigen::Vector2d&)>& keep);

}  // namespace furrow::merge::detail
