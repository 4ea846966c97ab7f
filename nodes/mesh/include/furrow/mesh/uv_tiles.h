#pragma once
// Separating overlapping UV charts into UV tiles. Wrinkle lines are drawn in UV and located on the
// surface by UV point location (UvLocator), so a UV point covered by two charts (mirrored limbs,
// several meshes laid out in the same unit square) names two places. separateUvTiles moves every
// chart that overlaps an earlier one by whole tiles in u (UDIM-style: u + k W), so every chart
// has UV area of its own. The readers call it (ReadOptions::uv_tiles, on by default).
//
// Textures: Furrow samples no texture, so moving charts changes nothing it computes except where
// the charts sit in UV. A texture painted for the original layout still maps the same under
// glTF's default REPEAT wrapping when the tile width is 1 (a layout inside the unit square);
// with CLAMP_TO_EDGE or MIRRORED_REPEAT samplers, or a wider layout, it does not: turn the
// option off (ReadOptions::uv_tiles.enabled = false, meshSource.separateUvTiles = false) to keep
// the file's UVs.

#include "furrow/mesh/types.h"
#include "furrow/mesh/uv_charts.h"

#include <string>
#include <vector>

namespace furrow::mesh {

struct UvTileOptions {
  /// Readers only: separate overlapping charts (true) or keep the file's UVs (false). Default true;
  /// a layout without overlap is left exactly as it is either way.
  bool enabled = true;
  /// Sampling grid: resolution x resolution cells over the layout's UV bounding box; a chart
  /// covers a cell when the cell's centre is strictly inside one of its triangles (as
  /// measureUvOverlap). Charts covering no cell centre (smaller than a cell) never move.
  /// Default 512, in [1, 4096].
  int resolution = 512;
  /// A mesh of F triangles samples at most 8 sqrt(F) cells a side (at least 16): the grid follows
  /// the mesh's detail, and a file of a few triangles does not scan 512^2 cells. Default true.
  bool fit_to_mesh = true;
  /// A chart stays in a tile when at most this share of its cells is already covered there by
  /// earlier charts. Default 0.002 (a few cells of a large chart: slivers where two charts meet
  /// along a seam with slightly different UVs are not a second surface), in [0, 1).
  double tolerated_overlap = 0.002;
  /// At most this many tiles (tile 0 included): a chart that overlaps every one of them stays in
  /// tile 0 (UvTileResult::unplaced_charts, and the readers warn). Bounds the memory
  /// (max_tiles x resolution^2 bytes). Default 32, in [1, 1024].
  int max_tiles = 32;
  /// At most this many grids' worth of cells are scanned for the charts' triangles (each scans
  /// its span on each grid row it crosses); a layout that would need more (a dense mesh with UVs all
  /// over the square, stacked copies) is left as it is (UvTileResult::over_budget, and the readers
  /// warn). Bounds the time (a normal layout scans about one grid). Default 64, in [1, 4096].
  int max_scanned_grids = 64;
  /// How the charts are found (3-D weld, UV tolerance): computeUvCharts.
  UvChartOptions charts;
};

/// What is placed are "charts" in the sense below: UV charts (computeUvCharts) split where their
/// UV orientation flips, so a mirrored layout folded onto itself at its mirror line (two legs
/// sharing one chart, left on right) is two charts here, one per orientation.
struct UvTileResult {
  int charts = 0;        ///< charts placed (UV charts split by orientation)
  int uv_charts = 0;     ///< UV charts as computeUvCharts finds them
  int moved_charts = 0;  ///< charts moved out of tile 0
  int tiles = 1;         ///< tiles used (1 = nothing moved)
  /// Tile width W in u: the smallest whole number >= the layout's u extent (1 for a layout in
  /// the unit square), so tiles never overlap each other.
  double tile_width = 1;
  int duplicated_vertices = 0;            ///< vertices split because charts in different tiles shared them
  std::vector<int> chart_tile;            ///< per chart (numbered by smallest triangle): its tile k (u moved by k W)
  std::vector<int> chart_first_triangle;  ///< per chart: its smallest triangle index (increasing)
  std::vector<int> chart_duplicated;      ///< per chart: the copies made for it (sum = duplicated_vertices)
  int vertex_count_before = 0;            ///< vertices before the split (duplicates are appended after them)
  int unplaced_charts = 0;                ///< charts left in tile 0 because all max_tiles tiles were taken under them
  bool over_budget = false;               ///< the layout needed more than max_scanned_grids: nothing moved
};

/// Moves overlapping charts of `mesh` into tiles, in place. Charts (see UvTileResult) are taken
/// by smallest triangle index (file order); each goes to the first tile k = 0, 1, ... where
/// at most tolerated_overlap of its cells are covered by the charts already placed there, and its
/// vertices' u grows by k * tile_width. A vertex index used by charts that end in different tiles
/// is duplicated (all attributes copied, appended after the existing vertices, the later chart's
/// triangles renumbered). Overlap within one chart (a chart folded onto itself) cannot be
/// separated by moving it and is left as it is; so is a copy of a surface at the same 3-D place
/// with the same UVs (it welds into the same chart: a UV point there still names one place).
/// Positions, normals, skin and triangle order are unchanged; when no chart moves, the mesh is
/// not touched at all (bit for bit). Deterministic.
/// Errors: std::invalid_argument for options out of range and as computeUvCharts (shapes,
/// indices, non-finite data). Complexity O(N + F log F + resolution^2 * tiles + the cells under
/// the triangles).
UvTileResult separateUvTiles(TriangleMesh& mesh, const UvTileOptions& options = {});

/// The readers' warning for the charts whose smallest triangle is in [first_triangle,
/// end_triangle) (one glTF mesh of several): "`what`: 3 of its 6 UV charts overlapped other
/// charts and were moved by whole UV tiles (u + 1 .. u + 2) ...", with the vertices duplicated
/// for those charts, or "" if none of them moved. Whole-mesh notes (over_budget, charts left
/// unplaced) come from describeUvTileLimits.
std::string describeUvTiles(const UvTileResult& result, long long first_triangle, long long end_triangle,
                            const std::string& what);

/// The readers' warning when separateUvTiles stopped at a limit (over_budget, unplaced_charts),
/// naming `what` (the file), the limit and what was left overlapping; "" if none was reached.
std::string describeUvTileLimits(const UvTileResult& result, const UvTileOptions& options, const std::string& what);

}  // namespace furrow::mesh
