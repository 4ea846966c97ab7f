#pragma once
// Area-weighted vertex normals.

#include "furrow/mesh/types.h"

#include <vector>

namespace furrow::mesh {

struct VertexNormalsResult {
  Normals normals;                     ///< N x 3, unit length
  std::vector<int> fallback_vertices;  ///< vertices with no non-degenerate triangle: normal (0,0,1)
};

/// Inputs: positions N x 3, triangles F x 3 (indices in [0, N)).
/// Output: per vertex the normalised sum of its triangles' cross products (each weighted by the
/// triangle's area, since |cross| = 2 area), counter-clockwise winding = outward.
/// Vertices are NOT welded: a vertex split at a seam gets only its own triangles' contribution.
/// Errors: std::invalid_argument on an out-of-range index. Complexity O(N + F).
VertexNormalsResult computeAreaWeightedNormals(const Positions& positions, const Triangles& triangles);

}  // namespace furrow::mesh
