#pragma once
// How much of a mesh's UV layout is covered more than once (mirrored or overlapping charts, or
// several meshes laid out in the same unit square). Wrinkle lines are drawn in UV, so a UV point
// covered twice names two places on the surface: readers warn about it.

#include "furrow/mesh/types.h"

namespace furrow::mesh {

struct UvOverlapOptions {
  /// Sampling grid: resolution x resolution cells over the UV bounding box; a cell counts as
  /// covered by a triangle when its centre is strictly inside it (a centre on a shared edge is
  /// not counted twice). Default 256.
  int resolution = 256;
  /// A mesh of F triangles samples at most 8 sqrt(F) cells a side (at least 16), as
  /// UvTileOptions::fit_to_mesh. Default true; false samples at `resolution` whatever the mesh.
  bool fit_to_mesh = true;
  /// At most this many grids' worth of cells are scanned (each triangle scans its span on each
  /// grid row it crosses: about its area in cells plus a few per row); a layout that would need
  /// more is not measured (UvOverlap::measured false).
  /// Bounds the time on dense meshes with UVs all over the square. Default 64, in [1, 4096].
  int max_scanned_grids = 64;
};

struct UvOverlap {
  long long covered_cells = 0;     ///< cells covered by at least one triangle
  long long overlapped_cells = 0;  ///< cells covered by two or more
  bool measured = true;            ///< false: over max_scanned_grids, nothing counted
  /// overlapped / covered (0 when nothing is covered): the share of the layout's area that maps
  /// to more than one place on the surface, to the grid's resolution.
  double fraction() const { return covered_cells ? static_cast<double>(overlapped_cells) / covered_cells : 0.0; }
};

/// Samples triangles `triangles` (rows of F x 3 indices into `uvs`) on the grid. Degenerate
/// (zero-area) UV triangles cover nothing. Deterministic. Errors: std::invalid_argument for a
/// resolution or max_scanned_grids outside [1, 4096] or an index out of range. Complexity
/// O(F + resolution^2 + the cells and grid rows under the triangles), the last at most
/// max_scanned_grids x resolution^2.
UvOverlap measureUvOverlap(const Uvs& uvs, const Triangles& triangles, const UvOverlapOptions& options = {});

}  // namespace furrow::mesh
