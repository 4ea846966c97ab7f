#include "furrow/mesh/uv_tiles.h"

#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_overlap.h"

#include "uv_raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace furrow::mesh {

namespace {

int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x)
    x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
  return x;
}

// The pieces that are placed: each chart split where its UV orientation flips (a mirrored
// layout folded onto itself at its mirror line), i.e. triangles of one chart and one orientation
// joined through shared UV edges; numbered by smallest triangle. Zero-area triangles take their
// chart's orientation.
std::vector<std::vector<int>> orientationPieces(const TriangleMesh& mesh, const UvCharts& charts) {
  const int nf = mesh.triangleCount();
  std::vector<int> sign(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector2d a = mesh.uvs.row(mesh.triangles(f, 0)), b = mesh.uvs.row(mesh.triangles(f, 1)),
                          c = mesh.uvs.row(mesh.triangles(f, 2));
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    sign[static_cast<size_t>(f)] = area > 0   ? 1
                                   : area < 0 ? -1
                                              : charts.charts[static_cast<size_t>(charts.triangle_chart[f])].orientation;
  }
  std::map<std::array<int, 2>, int> first_on_edge;  // UV edge (uv_vertex ids lo, hi) -> a triangle on it
  std::vector<int> parent(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) parent[static_cast<size_t>(f)] = f;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int ua = charts.uv_vertex[mesh.triangles(f, k)], ub = charts.uv_vertex[mesh.triangles(f, (k + 1) % 3)];
      if (ua == ub) continue;
      const std::array<int, 2> key{std::min(ua, ub), std::max(ua, ub)};
      const auto [it, fresh] = first_on_edge.emplace(key, f);
      if (fresh || sign[static_cast<size_t>(it->second)] != sign[static_cast<size_t>(f)]) continue;
      const int ra = findRoot(parent, it->second), rb = findRoot(parent, f);
      if (ra != rb) parent[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  std::vector<std::vector<int>> pieces;
  std::vector<int> piece_of(static_cast<size_t>(nf), -1);
  for (int f = 0; f < nf; ++f) {
    const int root = findRoot(parent, f);
    if (piece_of[static_cast<size_t>(root)] < 0) {
      piece_of[static_cast<size_t>(root)] = static_cast<int>(pieces.size());
      pieces.emplace_back();
    }
    pieces[static_cast<size_t>(piece_of[static_cast<size_t>(root)])].push_back(f);
  }
  return pieces;
}

// The grid shared by every tile: the layout's bounding box (all charts), resolution^2 cells, so
// a cell of tile k is the same cell of tile 0 moved by k tile widths. False for a span that
// overflows (computeUvCharts already refused non-finite UVs) or so wide that 1024 tiles of it
// would not stay whole numbers in a double (2^53; found by furrow_fuzz_gltf_reader: UVs near
// 1e300 made the tile shift overflow): no grid, nothing moves.
bool layoutGrid(const UvCharts& charts, int resolution, detail::UvGrid& grid, double& tile_width) {
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const UvChart& c : charts.charts) {
    lo = lo.cwiseMin(c.uv_min);
    hi = hi.cwiseMax(c.uv_max);
  }
  if (!(hi - lo).allFinite()) return false;
  grid.lo = lo;
  grid.cell = ((hi - lo) / resolution).cwiseMax(Eigen::Vector2d::Constant(1e-300));
  grid.resolution = resolution;
  // A whole number, so a texture on the unit square still maps the same under REPEAT; at least
  // the u extent, so the tiles' layouts never reach into each other.
  tile_width = std::max(1.0, std::ceil(hi.x() - lo.x()));
  return tile_width * 1024 < 9007199254740992.0;
}

// First fit, in piece order (file order, so the same file gives the same tiles): each piece goes
// to the first tile where at most `tolerated` of its own cells are taken. Returns the tile of
// each piece; `tile_count` is the number of tiles used.
std::vector<int> assignTiles(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pieces, const detail::UvGrid& grid,
                             double tolerated, int max_tiles, int& tile_count, int& unplaced) {
  const size_t cells = static_cast<size_t>(grid.resolution) * static_cast<size_t>(grid.resolution);
  std::vector<std::vector<unsigned char>> tiles(1, std::vector<unsigned char>(cells, 0));
  std::vector<unsigned char> mark(cells, 0);  // a cell counts once per piece, even where the piece overlaps itself
  std::vector<long long> own;
  std::vector<int> tile_of(pieces.size(), 0);
  for (size_t pi = 0; pi < pieces.size(); ++pi) {
    own.clear();
    for (int f : pieces[pi])
      grid.forEachCoveredCell(mesh.uvs.row(mesh.triangles(f, 0)).transpose(), mesh.uvs.row(mesh.triangles(f, 1)).transpose(),
                              mesh.uvs.row(mesh.triangles(f, 2)).transpose(), [&](long long id) {
                                if (!mark[static_cast<size_t>(id)]) {
                                  mark[static_cast<size_t>(id)] = 1;
                                  own.push_back(id);
                                }
                              });
    for (long long id : own) mark[static_cast<size_t>(id)] = 0;
    const double allowed = tolerated * static_cast<double>(own.size());
    size_t k = 0;
    for (; k < static_cast<size_t>(max_tiles); ++k) {
      if (k == tiles.size()) tiles.emplace_back(cells, 0);  // an empty tile always takes the piece
      // Counted until it is over the allowance: a piece that overlaps many tiles costs the cells
      // it needs to be refused by each, not all its cells in every tile.
      const std::vector<unsigned char>& tile = tiles[k];
      long long taken = 0;
      bool fits = true;
      for (size_t i = 0; i < own.size() && fits; ++i)
        fits = static_cast<double>(taken += tile[static_cast<size_t>(own[i])]) <= allowed;
      if (fits) break;
    }
    if (k == static_cast<size_t>(max_tiles)) {  // every tile taken under it: it stays overlapping
      ++unplaced;
      continue;
    }
    for (long long id : own) tiles[k][static_cast<size_t>(id)] = 1;
    tile_of[pi] = static_cast<int>(k);
  }
  tile_count = static_cast<int>(tiles.size());
  return tile_of;
}

// Moves every piece's UVs to its tile. A vertex index belongs to the tile of the first piece
// using it; a later piece in another tile gets its own copy (one per vertex and tile, every
// attribute copied, appended), so a vertex shared across a tile boundary has a UV in each.
void moveToTiles(TriangleMesh& mesh, const std::vector<std::vector<int>>& pieces, UvTileResult& out) {
  const int n = mesh.vertexCount();
  std::vector<int> vertex_tile(static_cast<size_t>(n), -1);
  std::vector<std::vector<std::pair<int, int>>> copies(static_cast<size_t>(n));  // (tile, new index)
  std::vector<int> source, source_tile;  // per appended vertex: the vertex it copies, its tile
  for (size_t pi = 0; pi < pieces.size(); ++pi) {
    const int tile = out.chart_tile[pi];
    for (int f : pieces[pi])
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.triangles(f, k);
        if (vertex_tile[static_cast<size_t>(v)] < 0) vertex_tile[static_cast<size_t>(v)] = tile;
        if (vertex_tile[static_cast<size_t>(v)] == tile) continue;
        int copy = -1;
        for (const auto& [t, idx] : copies[static_cast<size_t>(v)])
          if (t == tile) copy = idx;
        if (copy < 0) {
          copy = n + static_cast<int>(source.size());
          source.push_back(v);
          source_tile.push_back(tile);
          copies[static_cast<size_t>(v)].emplace_back(tile, copy);
          ++out.chart_duplicated[pi];
        }
        mesh.triangles(f, k) = copy;
      }
  }
  out.duplicated_vertices = static_cast<int>(source.size());
  const Eigen::Index total = n + static_cast<Eigen::Index>(source.size());
  const auto grow = [&](auto& m) {
    if (m.rows() != n || source.empty()) return;  // empty skin stays empty
    m.conservativeResize(total, Eigen::NoChange);
    for (size_t i = 0; i < source.size(); ++i) m.row(n + static_cast<Eigen::Index>(i)) = m.row(source[i]);
  };
  grow(mesh.positions);
  grow(mesh.normals);
  grow(mesh.uvs);
  grow(mesh.joints);
  grow(mesh.weights);
  for (int v = 0; v < n; ++v)
    if (vertex_tile[static_cast<size_t>(v)] > 0) mesh.uvs(v, 0) += vertex_tile[static_cast<size_t>(v)] * out.tile_width;
  for (size_t i = 0; i < source.size(); ++i) mesh.uvs(n + static_cast<Eigen::Index>(i), 0) += source_tile[i] * out.tile_width;
}

}  // namespace

UvTileResult separateUvTiles(TriangleMesh& mesh, const UvTileOptions& options) {
  if (options.resolution < 1 || options.resolution > 4096)
    throw std::invalid_argument("separateUvTiles: resolution must be in [1, 4096], not " + std::to_string(options.resolution));
  const int r = detail::gridResolution(options.resolution, options.fit_to_mesh, mesh.triangleCount());
  if (!(options.tolerated_overlap >= 0 && options.tolerated_overlap < 1))
    throw std::invalid_argument("separateUvTiles: tolerated_overlap must be in [0, 1)");
  if (options.max_tiles < 1 || options.max_tiles > 1024)
    throw std::invalid_argument("separateUvTiles: max_tiles must be in [1, 1024], not " + std::to_string(options.max_tiles));
  if (options.max_scanned_grids < 1 || options.max_scanned_grids > 4096)
    throw std::invalid_argument("separateUvTiles: max_scanned_grids must be in [1, 4096], not " +
                                std::to_string(options.max_scanned_grids));
  UvTileResult out;
  out.vertex_count_before = mesh.vertexCount();
  if (mesh.triangleCount() == 0) return out;
  const UvCharts charts = computeUvCharts(mesh, options.charts);
  out.uv_charts = static_cast<int>(charts.charts.size());
  const std::vector<std::vector<int>> pieces = orientationPieces(mesh, charts);
  out.charts = static_cast<int>(pieces.size());
  out.chart_tile.assign(pieces.size(), 0);
  out.chart_duplicated.assign(pieces.size(), 0);
  for (const auto& piece : pieces) out.chart_first_triangle.push_back(piece.front());
  detail::UvGrid grid;
  if (pieces.size() < 2 || !layoutGrid(charts, r, grid, out.tile_width)) return out;
  const long long budget = static_cast<long long>(options.max_scanned_grids) * r * r;
  if (grid.scannedCells(mesh.uvs, mesh.triangles, budget) > budget) {
    out.over_budget = true;
    return out;
  }
  out.chart_tile = assignTiles(mesh, pieces, grid, options.tolerated_overlap, options.max_tiles, out.tiles, out.unplaced_charts);
  for (int t : out.chart_tile) out.moved_charts += t > 0 ? 1 : 0;
  // Nothing overlapped: the mesh is not touched at all (bit for bit, same vertex count).
  if (out.moved_charts > 0) moveToTiles(mesh, pieces, out);
  return out;
}

std::string describeUvTiles(const UvTileResult& result, long long first_triangle, long long end_triangle,
                            const std::string& what) {
  int charts = 0, moved = 0, lowest = 0, highest = 0, duplicated = 0;
  for (size_t c = 0; c < result.chart_tile.size(); ++c) {
    if (result.chart_first_triangle[c] < first_triangle || result.chart_first_triangle[c] >= end_triangle) continue;
    ++charts;
    duplicated += result.chart_duplicated[c];
    const int t = result.chart_tile[c];
    if (t == 0) continue;
    lowest = moved == 0 ? t : std::min(lowest, t);
    highest = std::max(highest, t);
    ++moved;
  }
  if (moved == 0) return "";
  const auto shift = [&](int t) {
    const double s = t * result.tile_width;
    return "u + " + (s == std::floor(s) ? std::to_string(static_cast<long long>(s)) : std::to_string(s));
  };
  std::string text = what + ": " + std::to_string(moved) + " of its " + std::to_string(charts) +
                     " UV charts overlapped other charts and were moved by whole UV tiles (" + shift(lowest) +
                     (highest > lowest ? " .. " + shift(highest) : std::string()) +
                     ") so that every chart has UV area of its own; Furrow uses no textures (uv_tiles, "
                     "meshSource.separateUvTiles = false keeps the file's UVs)";
  if (duplicated > 0)
    text += "; " + std::to_string(duplicated) +
            " vertices shared by charts in different tiles were "
            "duplicated (appended after vertex " +
            std::to_string(result.vertex_count_before - 1) + ")";
  return text;
}

std::string describeUvTileLimits(const UvTileResult& result, const UvTileOptions& options, const std::string& what) {
  if (result.over_budget)
    return what + ": the UV layout was not checked for overlapping charts: its triangles span more than " +
           std::to_string(options.max_scanned_grids) + " grids of " + std::to_string(options.resolution) +
           "^2 cells "
           "(UvTileOptions::max_scanned_grids); the file's UVs are kept, so a wrinkle line drawn where charts overlap "
           "is ambiguous";
  if (result.unplaced_charts > 0)
    return what + ": " + std::to_string(result.unplaced_charts) + " UV charts overlap charts in all " +
           std::to_string(options.max_tiles) +
           " UV tiles (UvTileOptions::max_tiles) and were left where they are; "
           "a wrinkle line drawn there in UV is ambiguous";
  return "";
}

UvTileResult separateUvTilesOnRead(TriangleMesh& mesh, const UvTileOptions& options, const std::string& file, Warnings& warnings,
                                   std::optional<UvOverlap>* measured) {
  if (!options.enabled) return {};
  const UvOverlap before = measureUvOverlap(mesh.uvs, mesh.triangles);
  if (measured) *measured = before;
  if (before.overlapped_cells == 0) return {};
  UvTileResult tiles;
  try {
    tiles = separateUvTiles(mesh, options);
  } catch (const std::invalid_argument& e) {  // options out of range: named with the file
    throw MeshFileError(file, std::string("UV tiles: ") + e.what());
  }
  const std::string limits = describeUvTileLimits(tiles, options, file);
  if (!limits.empty()) warnings.push_back(limits);
  return tiles;
}

}  // namespace furrow::mesh
