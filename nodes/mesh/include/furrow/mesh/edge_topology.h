#pragma once
// Edge counts of a triangle mesh under a vertex relabelling (e.g. after welding), as the merge's
// watertightness tests need them.

#include "furrow/mesh/types.h"

#include <array>
#include <vector>

namespace furrow::mesh {

struct EdgeTopology {
  int edge_count = 0;          ///< distinct undirected edges (of non-degenerate triangles)
  int boundary_edges = 0;      ///< used by exactly one triangle
  int interior_edges = 0;      ///< used by exactly two triangles
  int non_manifold_edges = 0;  ///< used by three or more triangles
  /// Interior edges whose two triangles traverse them in the same direction (inconsistent winding).
  int inconsistently_oriented_edges = 0;
  int degenerate_triangles = 0;  ///< triangles with a repeated (relabelled) vertex, skipped
  /// Boundary edges as (from, to) in relabelled ids, in the direction of their triangle; sorted.
  std::vector<std::array<int, 2>> boundary;
};

/// Inputs: triangles F x 3; vertex_ids: relabelling of the vertex indices (e.g.
/// WeldResult::class_id), or empty for the identity.
/// Errors: std::invalid_argument if a triangle index is outside vertex_ids. Complexity O(F log F).
EdgeTopology countEdges(const Triangles& triangles, const std::vector<int>& vertex_ids = {});

}  // namespace furrow::mesh
