#pragma once
// Point location in UV: which triangle contains a UV point, with barycentric coordinates.

#include "furrow/mesh/types.h"

#include <optional>
#include <vector>

namespace furrow::mesh {

struct UvLocation {
  int triangle = -1;                                      ///< index into the mesh's triangles
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();  ///< weights of the triangle's corners 0,1,2; sum 1
  double distance = 0;                                    ///< UV distance from the query to the triangle (0 when inside)
};

struct UvLocatorOptions {
  /// A point counts as inside a triangle if every barycentric coordinate is >= -edge_tolerance
  /// (dimensionless). Points on shared edges / vertices are then inside several triangles.
  double edge_tolerance = 1e-12;
  /// Grid resolution: about cells_per_triangle cells per triangle over the UV bounding box.
  double cells_per_triangle = 1.0;
};

/// Uniform grid over the UV bounding box; each cell lists the triangles whose UV bounding box
/// overlaps it, in increasing triangle index.
///
/// Tie-break (deterministic): among triangles containing the point, the one with the largest
/// smallest barycentric coordinate wins if it is strictly inside (> edge_tolerance); a point on
/// an edge or vertex (no strictly-inside triangle) goes to the smallest triangle index among
/// those containing it. Overlapping UV triangles: the strictly-deepest, then the smallest index.
/// Degenerate (zero-UV-area) triangles are never returned.
/// Complexity: build O(N + F * cells overlapped); query O(triangles per cell) expected.
/// The locator owns copies of its inputs; const queries are safe from several threads.
class UvLocator {
 public:
  /// triangle_label: optional F labels (e.g. UvCharts::triangle_chart) for label-restricted queries.
  /// Errors: std::invalid_argument on shape mismatch, out-of-range index, non-finite UVs.
  UvLocator(const Uvs& uvs, const Triangles& triangles, std::vector<int> triangle_label = {},
            const UvLocatorOptions& options = {});

  /// The containing triangle, or nullopt outside every triangle (label = -1: any label).
  std::optional<UvLocation> locate(const Eigen::Vector2d& uv, int label = -1) const;

  /// The triangle nearest to the point (distance 0 and same result as locate() when inside),
  /// with the barycentric coordinates of the nearest point; nullopt only if no triangle has the
  /// label. Ties in distance go to the smallest triangle index. Cost grows with the distance.
  std::optional<UvLocation> nearest(const Eigen::Vector2d& uv, int label = -1) const;

  int degenerateTriangleCount() const { return degenerate_count_; }

 private:
  void cellRange(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int& x0, int& y0, int& x1, int& y1) const;
  bool barycentric(int f, const Eigen::Vector2d& p, Eigen::Vector3d& out) const;
  UvLocation closestOnTriangle(int f, const Eigen::Vector2d& p) const;

  Uvs uvs_;
  Triangles triangles_;
  std::vector<int> labels_;
  UvLocatorOptions options_;
  std::vector<char> degenerate_;
  int degenerate_count_ = 0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero(), cell_size_ = Eigen::Vector2d::Ones();
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_start_;  ///< nx*ny+1 offsets into cell_triangles_
  std::vector<int> cell_triangles_;
};

}  // namespace furrow::mesh
