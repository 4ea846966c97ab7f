#pragma once
// UV charts (connected components in UV), seams (vertices shared in 3-D but split in UV) and
// chart boundary loops.

#include "furrow/mesh/types.h"
#include "furrow/mesh/weld.h"

#include <array>
#include <vector>

namespace furrow::mesh {

struct UvChartOptions {
  double weld_tolerance = -1;  ///< 3-D weld, model units; < 0 = defaultWeldTolerance(positions)
  double uv_tolerance = 1e-9;  ///< within one 3-D class, UVs this close (max norm) are one UV vertex
};

/// A closed loop of chart-boundary edges, in the direction the chart's triangles traverse them
/// (so the chart lies to the left for a counter-clockwise chart).
struct ChartBoundaryLoop {
  std::vector<int> vertices;  ///< UV-vertex ids (UvCharts::uv_vertex values), loop order, not repeated
  /// Per edge (vertices[i] -> vertices[i+1 mod n]): true if the edge is interior in 3-D (a UV
  /// seam: the other side is another chart or the same chart's other border); false if it is
  /// a boundary of the 3-D mesh too.
  std::vector<bool> on_seam;
  double signed_uv_area = 0;  ///< shoelace area in (u, v); same sign as the chart's orientation for the outer loop
  bool closed = true;         ///< false only for broken (non-manifold) boundaries
};

struct UvChart {
  std::vector<int> triangles;  ///< sorted triangle indices
  std::vector<int> vertices;   ///< sorted vertex indices used by those triangles
  double uv_area = 0;          ///< sum of |triangle area| in UV
  double area_3d = 0;          ///< sum of triangle areas in 3-D (model units^2)
  Eigen::Vector2d uv_min = Eigen::Vector2d::Zero(), uv_max = Eigen::Vector2d::Zero();
  /// +1 if the (u, v) signed area of the triangles is positive (counter-clockwise in u-right /
  /// v-up axes), -1 otherwise. glTF's v points down, so an unmirrored chart is usually -1.
  int orientation = 1;
  int flipped_triangles = 0;     ///< non-degenerate triangles whose UV orientation differs from `orientation`
  int degenerate_triangles = 0;  ///< zero UV area
  /// Sorted by |signed_uv_area|, largest first: loop 0 is the outer boundary of a disc-like chart.
  std::vector<ChartBoundaryLoop> boundary_loops;
};

struct UvCharts {
  WeldResult weld;                  ///< 3-D weld of the vertices
  std::vector<int> uv_vertex;       ///< N: smallest vertex index with the same 3-D class and UV
  std::vector<int> triangle_chart;  ///< F: chart of each triangle
  std::vector<int> vertex_chart;  ///< N: chart of each vertex (smallest, if a vertex index is shared by two charts); -1 if unused
  std::vector<UvChart> charts;    ///< numbered by smallest triangle index
  std::vector<int> seam_vertices;  ///< sorted vertex indices whose 3-D class has more than one UV vertex
  int seam_positions = 0;          ///< number of 3-D classes split in UV
  /// 3-D edges (pairs of WeldResult::class_id, lo < hi, sorted) interior in 3-D but on a chart
  /// boundary in UV.
  std::vector<std::array<int, 2>> seam_edges;
};

/// Inputs: positions N x 3, uvs N x 2, triangles F x 3.
/// Charts: triangles are connected if they share a UV edge, i.e. both endpoints after welding
/// UV-identical vertices (same 3-D class and UV within uv_tolerance). Triangles sharing only a
/// UV vertex are separate charts. Boundary loops follow UV-boundary edges; at a vertex with several
/// outgoing boundary edges the one hugging the current triangle fan is taken.
/// Errors: std::invalid_argument on shape mismatch, out-of-range index, non-finite data.
/// Complexity O(N + F log F).
UvCharts computeUvCharts(const Positions& positions, const Uvs& uvs, const Triangles& triangles,
                         const UvChartOptions& options = {});

inline UvCharts computeUvCharts(const TriangleMesh& mesh, const UvChartOptions& options = {}) {
  return computeUvCharts(mesh.positions, mesh.uvs, mesh.triangles, options);
}

}  // namespace furrow::mesh
