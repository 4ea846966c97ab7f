#pragma once
// Loop subdivision of a triangle mesh with its per-vertex attributes (normals, uvs, skin).

#include "furrow/mesh/types.h"

namespace furrow::mesh {

struct LoopSubdivisionOptions {
  /// Weld tolerance in model units for merging seam / hard-edge splits before subdividing.
  /// Negative (default) = defaultWeldTolerance(mesh.positions).
  double weld_tolerance = -1.0;
};

/// Loop subdivision (CGAL::Subdivision_method_3::Loop_subdivision: Loop's original stencils,
/// beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n; border edges use the cubic B-spline rule).
///
/// Inputs: mesh: positions N x 3, triangles F x 3, and optionally normals N x 3, uvs N x 2,
///   joints/weights N x 4 (each either empty or with N rows); steps >= 0.
/// Output: a NEW mesh, welded: one vertex per position class of the input (weldByPosition), so
///   the output has no seams. Vertex and triangle counts after each step: V' = V + E, F' = 4 F
///   (E = edge count of the welded mesh). Vertex order: the welded input vertices first (class
///   order of weldByPosition, i.e. by smallest member index), then one vertex per edge; the
///   triangles keep the input's winding. steps = 0 returns the welded mesh.
///   Attributes get the same Loop averages as the positions (the stencils are affine, so each
///   attribute is subdivided as if it were a coordinate):
///   - normals: the Loop average, renormalised (an average of length < 1e-12 falls back to the
///     area-weighted normal of the subdivided surface);
///   - uvs: the Loop average. UV SEAMS ARE WELDED AWAY: a welded vertex takes the uv of its
///     smallest-index member, and uvs are averaged across a seam, so texture coordinates near a
///     seam are wrong (fine for skinning and shading, not for texturing across a chart border);
///   - skin: the weights are expanded to one dense weight per joint, Loop-averaged (convex
///     stencils: they stay >= 0 and sum to the input rows' sums), then each vertex keeps its 4
///     largest (ties: lower joint index), renormalised to sum 1, sorted by decreasing weight;
///     unused slots have joint 0 and weight 0. Welded members' weights are averaged.
/// Errors: std::invalid_argument for steps < 0, an empty mesh, attribute arrays of the wrong
///   size, non-finite values (names the attribute and vertex), a negative joint index or zero
///   weight row, an out-of-range triangle index, a triangle degenerate after welding, a
///   non-manifold edge or vertex, a vertex used by no triangle (each names the triangle or vertex).
/// Complexity: O(4^steps F (1 + J / 3)) time and memory, J = number of joints used by the skin.
/// Deterministic: the result depends only on the input values.
TriangleMesh loopSubdivide(const TriangleMesh& mesh, int steps, const LoopSubdivisionOptions& options = {});

}  // namespace furrow::mesh
