// Overlapping UV charts moved into UV tiles (furrow/mesh/uv_tiles.h) on synthetic mirrored
// layouts: two charts on the same UV square, and one chart folded onto itself at its mirror line.
#include "furrow/mesh/uv_tiles.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"
#include "furrow/mesh/uv_overlap.h"
#include "furrow/mesh/write_mesh.h"
#include "test_support.h"

#include <algorithm>
#include <random>

using namespace furrow::mesh;

namespace {

// A flat strip x in [-1, 1], y in [0, 1] (z = 0), n x n quads per half. The left half maps to UV
// (-x, y) and the right half to (x, y): mirrored, both on the unit square. shared_midline: the
// halves share the vertices at x = 0 (one UV chart folded at the mirror line); else the right
// half is moved 0.5 further right in 3-D (x in [0.5, 1.5]), so the halves are two meshes apart
// (two charts with the same UV square; touching at x = 0 they would weld into one chart).
TriangleMesh mirroredStrip(int n, bool shared_midline) {
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector2d> uv;
  std::vector<std::array<int, 3>> tris;
  const auto half = [&](int side) {  // side -1 left, +1 right
    std::vector<int> id((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double s = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
        if (shared_midline && side > 0 && i == 0) {
          id[j * (n + 1)] = j * (n + 1);  // the left half's x = 0 vertex of this row
          continue;
        }
        id[j * (n + 1) + i] = static_cast<int>(p.size());
        p.emplace_back(side * s + (shared_midline || side < 0 ? 0.0 : 0.5), y, 0);
        uv.emplace_back(s, y);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        int a = id[j * (n + 1) + i], b = id[j * (n + 1) + i + 1], c = id[(j + 1) * (n + 1) + i + 1],
            d = id[(j + 1) * (n + 1) + i];
        if (side < 0) std::swap(b, d);  // keep the 3-D winding facing +z
        tris.push_back({a, b, c});
        tris.push_back({a, c, d});
      }
  };
  half(-1);
  half(+1);
  TriangleMesh m;
  m.positions.resize(static_cast<Eigen::Index>(p.size()), 3);
  m.uvs.resize(static_cast<Eigen::Index>(p.size()), 2);
  m.normals.resize(static_cast<Eigen::Index>(p.size()), 3);
  for (size_t v = 0; v < p.size(); ++v) {
    m.positions.row(static_cast<Eigen::Index>(v)) = p[v].transpose();
    m.uvs.row(static_cast<Eigen::Index>(v)) = uv[v].transpose();
    m.normals.row(static_cast<Eigen::Index>(v)) = Eigen::RowVector3d(0, 0, 1);
  }
  m.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) m.triangles(static_cast<Eigen::Index>(f), k) = tris[f][static_cast<size_t>(k)];
  return m;
}

// Every UV point of the moved layout names one place: located in the tiled UVs, the 3-D point is
// the one the original UVs give on the same triangle.
void expectEveryPointUnique(const TriangleMesh& tiled) {
  const UvLocator locator(tiled.uvs, tiled.triangles);
  for (int f = 0; f < tiled.triangleCount(); ++f) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      centre += tiled.uvs.row(tiled.triangles(f, k)).transpose() / 3;
      p += tiled.positions.row(tiled.triangles(f, k)).transpose() / 3;
    }
    const auto loc = locator.locate(centre);
    ASSERT_TRUE(loc) << "triangle " << f;
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) q += loc->barycentric(k) * tiled.positions.row(tiled.triangles(loc->triangle, k)).transpose();
    EXPECT_LT((q - p).norm(), 1e-12) << "triangle " << f << "'s centre located on triangle " << loc->triangle;
  }
}

}  // namespace

TEST(UvTiles, TwoMirroredChartsOnOneSquare) {
  const TriangleMesh original = mirroredStrip(4, false);
  ASSERT_DOUBLE_EQ(measureUvOverlap(original.uvs, original.triangles).fraction(), 1.0);
  TriangleMesh m = original;
  const UvTileResult r = separateUvTiles(m);
  EXPECT_EQ(r.uv_charts, 2);
  EXPECT_EQ(r.charts, 2);
  EXPECT_EQ(r.moved_charts, 1);
  EXPECT_EQ(r.tiles, 2);
  EXPECT_EQ(r.tile_width, 1.0);
  EXPECT_EQ(r.chart_tile, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.duplicated_vertices, 0);
  // The first chart (file order) keeps its UVs; the second moves by exactly one in u.
  const int half = original.vertexCount() / 2;
  EXPECT_EQ(m.uvs.topRows(half), original.uvs.topRows(half));
  EXPECT_EQ(m.uvs.col(1), original.uvs.col(1));
  EXPECT_EQ(m.uvs.bottomRows(half).col(0), (original.uvs.bottomRows(half).col(0).array() + 1).matrix());
  EXPECT_EQ(m.positions, original.positions);
  EXPECT_EQ(m.triangles, original.triangles);
  EXPECT_EQ(measureUvOverlap(m.uvs, m.triangles).overlapped_cells, 0);
  expectEveryPointUnique(m);
  // Deterministic, and a separated layout stays as it is.
  TriangleMesh again = original;
  separateUvTiles(again);
  EXPECT_EQ(again.uvs, m.uvs);
  TriangleMesh twice = m;
  EXPECT_EQ(separateUvTiles(twice).moved_charts, 0);
  EXPECT_EQ(twice.uvs, m.uvs);
  EXPECT_EQ(describeUvTiles(r, 0, original.triangleCount(), "mesh 'Strip'"),
            "mesh 'Strip': 1 of its 2 UV charts overlapped other charts and were moved by whole UV tiles (u + 1) so that "
            "every chart has UV area of its own; Furrow uses no textures (uv_tiles, meshSource.separateUvTiles = false "
            "keeps the file's UVs)");
  EXPECT_EQ(describeUvTiles(r, 0, original.triangleCount() / 2, "first"), "");  // the first chart did not move
}

TEST(UvTiles, AChartFoldedAtItsMirrorLineIsSplitThere) {
  const TriangleMesh original = mirroredStrip(4, true);
  ASSERT_EQ(computeUvCharts(original).charts.size(), 1u);  // one chart, left on right
  TriangleMesh m = original;
  const UvTileResult r = separateUvTiles(m);
  EXPECT_EQ(r.uv_charts, 1);
  EXPECT_EQ(r.charts, 2);  // one per orientation
  EXPECT_EQ(r.moved_charts, 1);
  EXPECT_EQ(r.duplicated_vertices, 5);  // the midline, one copy per row, for the moved half
  ASSERT_EQ(m.vertexCount(), original.vertexCount() + 5);
  EXPECT_EQ(m.positions.topRows(original.vertexCount()), original.positions);
  for (int i = 0; i < 5; ++i) {
    const int copy = original.vertexCount() + i;
    EXPECT_EQ(m.positions(copy, 0), 0.0);
    EXPECT_EQ(m.uvs(copy, 0), 1.0);  // u = 0 on the midline, moved to tile 1
  }
  EXPECT_EQ(measureUvOverlap(m.uvs, m.triangles).overlapped_cells, 0);
  expectEveryPointUnique(m);
}

TEST(UvTiles, LayoutsWithoutOverlapAndOptions) {
  TriangleMesh m = mirroredStrip(3, false);
  for (Eigen::Index v = m.vertexCount() / 2; v < m.vertexCount(); ++v) m.uvs(v, 0) += 2.5;  // already apart
  const TriangleMesh before = m;
  const UvTileResult r = separateUvTiles(m);
  EXPECT_EQ(r.moved_charts, 0);
  EXPECT_EQ(m.uvs, before.uvs);  // bit for bit
  EXPECT_EQ(r.tile_width, 4.0);  // the layout spans u in [0, 3.5]
  UvTileOptions bad;
  bad.resolution = 0;
  EXPECT_THROW(separateUvTiles(m, bad), std::invalid_argument);
  bad = {};
  bad.tolerated_overlap = 1;
  EXPECT_THROW(separateUvTiles(m, bad), std::invalid_argument);
  // A layout wider than one unit moves by its width, so tiles never overlap.
  TriangleMesh wide = mirroredStrip(3, false);
  wide.uvs.col(0) *= 1.5;
  const UvTileResult w = separateUvTiles(wide);
  EXPECT_EQ(w.tile_width, 2.0);
  EXPECT_EQ(w.moved_charts, 1);
  EXPECT_EQ(measureUvOverlap(wide.uvs, wide.triangles).overlapped_cells, 0);
}

TEST(UvTiles, ReadersSeparateByDefaultAndKeepTheFileUvsWhenAsked) {
  const furrow::mesh::test::TempDir dir;
  const TriangleMesh original = mirroredStrip(4, false);
  writeObj(dir / "strip.obj", original, "Strip");
  const LoadedMesh tiled = readObj(dir / "strip.obj");
  EXPECT_EQ(measureUvOverlap(tiled.mesh.uvs, tiled.mesh.triangles).overlapped_cells, 0);
  EXPECT_EQ(std::count_if(tiled.warnings.begin(), tiled.warnings.end(),
                          [](const std::string& w) {
                            return w.find("strip.obj: the mesh: 1 of its 2 UV charts overlapped other charts") !=
                                   std::string::npos;
                          }),
            1);
  ReadOptions keep;
  keep.uv_tiles.enabled = false;
  const LoadedMesh kept = readObj(dir / "strip.obj", keep);
  // OBJ's v flip (1 - v) moves UVs by an ulp, enough to move a few cell centres across edges.
  EXPECT_GT(measureUvOverlap(kept.mesh.uvs, kept.mesh.triangles).fraction(), 0.99);
  EXPECT_TRUE(kept.warnings.empty());
  ReadOptions bad;
  bad.uv_tiles.resolution = 0;
  EXPECT_THROW(readObj(dir / "strip.obj", bad), MeshFileError);  // named with the file, as other read errors
  // glTF: one warning naming the mesh.
  writeGltf(dir / "strip.glb", original, nullptr);
  const LoadedMesh g = readGltf(dir / "strip.glb");
  EXPECT_EQ(measureUvOverlap(g.mesh.uvs, g.mesh.triangles).overlapped_cells, 0);
  EXPECT_EQ(std::count_if(g.warnings.begin(), g.warnings.end(),
                          [](const std::string& w) {
                            return w.find("strip.glb: mesh 0 (") != std::string::npos &&
                                   w.find("1 of its 2 UV charts") != std::string::npos;
                          }),
            1);
  EXPECT_EQ(std::count_if(g.warnings.begin(), g.warnings.end(),
                          [](const std::string& w) { return w.find("covered more than once") != std::string::npos; }),
            0);
  EXPECT_THROW(readGltf(dir / "strip.glb", bad), MeshFileError);
}

// N separate 3-D quads (one chart each) all mapped onto the whole unit square: every chart
// overlaps every other one.
TriangleMesh stackedCharts(int n) {
  TriangleMesh m;
  m.positions.resize(4 * n, 3), m.uvs.resize(4 * n, 2), m.normals.resize(4 * n, 3), m.triangles.resize(2 * n, 3);
  const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int q = 0; q < n; ++q) {
    for (int k = 0; k < 4; ++k) {
      m.positions.row(4 * q + k) = Eigen::RowVector3d(corner[k][0], corner[k][1], 2.0 * q);  // apart in z: no weld
      m.uvs.row(4 * q + k) = Eigen::RowVector2d(corner[k][0], corner[k][1]);
      m.normals.row(4 * q + k) = Eigen::RowVector3d(0, 0, 1);
    }
    m.triangles.row(2 * q) = Eigen::RowVector3i(4 * q, 4 * q + 1, 4 * q + 2);
    m.triangles.row(2 * q + 1) = Eigen::RowVector3i(4 * q, 4 * q + 2, 4 * q + 3);
  }
  return m;
}

// The limits bound memory and time on layouts nobody would draw on (a fuzzer's, stacked copies):
// past max_tiles the charts stay overlapping, past the scan budget nothing moves; both say so.
TEST(UvTiles, TileCapAndScanBudgetLeaveTheRestOverlappingAndSaySo) {
  UvTileOptions options;
  options.resolution = 64;
  options.max_tiles = 4;
  TriangleMesh m = stackedCharts(10);
  const UvTileResult capped = separateUvTiles(m, options);
  EXPECT_EQ(capped.tiles, 4);
  EXPECT_EQ(capped.moved_charts, 3);     // tiles 1, 2, 3
  EXPECT_EQ(capped.unplaced_charts, 6);  // the other six stay in tile 0
  EXPECT_NE(describeUvTileLimits(capped, options, "stack.obj").find("6 UV charts overlap charts in all 4 UV tiles"),
            std::string::npos);

  options.max_scanned_grids = 5;  // ten charts, each spanning the whole grid
  TriangleMesh again = stackedCharts(10);
  const TriangleMesh before = again;
  const UvTileResult over = separateUvTiles(again, options);
  EXPECT_TRUE(over.over_budget);
  EXPECT_EQ(over.moved_charts, 0);
  EXPECT_EQ(again.uvs, before.uvs);
  EXPECT_NE(describeUvTileLimits(over, options, "stack.obj").find("more than 5 grids"), std::string::npos);
  EXPECT_EQ(describeUvTileLimits(separateUvTiles(again), {}, "x"), "");  // the defaults: all 10 placed

  UvTileOptions bad;
  bad.max_tiles = 0;
  EXPECT_THROW(separateUvTiles(again, bad), std::invalid_argument);
  bad = {};
  bad.max_scanned_grids = 0;
  EXPECT_THROW(separateUvTiles(again, bad), std::invalid_argument);
}

TEST(UvOverlap, OverTheScanBudgetNothingIsCountedAndItSaysSo) {
  const TriangleMesh m = stackedCharts(10);
  UvOverlapOptions options;
  options.resolution = 32;
  EXPECT_GT(measureUvOverlap(m.uvs, m.triangles, options).fraction(), 0.99);  // ten layers
  options.max_scanned_grids = 5;
  const UvOverlap over = measureUvOverlap(m.uvs, m.triangles, options);
  EXPECT_FALSE(over.measured);
  EXPECT_EQ(over.covered_cells, 0);
  options.max_scanned_grids = 0;
  EXPECT_THROW(measureUvOverlap(m.uvs, m.triangles, options), std::invalid_argument);
}

// The raster scans each triangle row by row over its span only: on seeded random layouts (slivers
// across the square, tiny and large triangles, both orientations) it counts the same covered and
// overlapped cells as testing every cell of every triangle's bounding box.
TEST(UvOverlap, RowSpansCountWhatTheWholeBoundingBoxScanCounts) {
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int triangles = 1 + static_cast<int>(unit(rng) * 30), r = 8 + static_cast<int>(unit(rng) * 120);
    Uvs uvs(3 * triangles, 2);
    Triangles t(triangles, 3);
    for (int f = 0; f < triangles; ++f) {
      const Eigen::Vector2d a(unit(rng), unit(rng));
      const int kind = trial % 3;  // 0: any triangle; 1: a sliver; 2: a small one
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector2d p(unit(rng), unit(rng));
        if (kind == 1 && c == 2) p = uvs.row(3 * f + 1).transpose() + 1e-3 * Eigen::Vector2d(unit(rng), unit(rng));
        if (kind == 2) p = a + 0.03 * Eigen::Vector2d(unit(rng), unit(rng));
        uvs.row(3 * f + c) = p.transpose();
        t(f, c) = 3 * f + c;
      }
    }
    UvOverlapOptions options;
    options.resolution = r;
    options.fit_to_mesh = false;
    options.max_scanned_grids = 4096;
    const UvOverlap got = measureUvOverlap(uvs, t, options);
    // Brute force: every cell centre against every triangle (strictly inside, either orientation).
    const Eigen::Vector2d lo = uvs.colwise().minCoeff().transpose(), hi = uvs.colwise().maxCoeff().transpose();
    const Eigen::Vector2d cell = (hi - lo) / r;
    long long covered = 0, overlapped = 0;
    for (int y = 0; y < r; ++y)
      for (int x = 0; x < r; ++x) {
        const Eigen::Vector2d p = lo + Eigen::Vector2d((x + 0.5) * cell.x(), (y + 0.5) * cell.y());
        int count = 0;
        for (int f = 0; f < triangles; ++f) {
          const Eigen::Vector2d a = uvs.row(t(f, 0)).transpose(), b = uvs.row(t(f, 1)).transpose(),
                                c = uvs.row(t(f, 2)).transpose();
          const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
          if (area == 0) continue;
          const double e0 = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
          const double e1 = ((c - b).x() * (p - b).y() - (c - b).y() * (p - b).x()) / area;
          const double e2 = ((a - c).x() * (p - c).y() - (a - c).y() * (p - c).x()) / area;
          count += e0 > 0 && e1 > 0 && e2 > 0;
        }
        covered += count > 0, overlapped += count > 1;
      }
    ASSERT_TRUE(got.measured) << "trial " << trial;
    EXPECT_EQ(got.covered_cells, covered) << "trial " << trial;
    EXPECT_EQ(got.overlapped_cells, overlapped) << "trial " << trial;
  }
}

// Found by furrow_fuzz_gltf_reader (the sample hand with mutated UVs near 1e300): two overlapping
// charts and a third 1e300 away in u. The tile width would be 1e300, the shifts would not be
// whole numbers (and overflowed a cast in the warning): such a layout is left as it is.
TEST(UvTiles, ALayoutTooWideForWholeTileShiftsIsLeftAsItIs) {
  TriangleMesh m = stackedCharts(3);
  for (int k = 8; k < 12; ++k) m.uvs(k, 0) += 1e300;
  const TriangleMesh before = m;
  const UvTileResult r = separateUvTiles(m);
  EXPECT_EQ(r.moved_charts, 0);
  EXPECT_EQ(m.uvs, before.uvs);
  EXPECT_EQ(describeUvTiles(r, 0, m.triangleCount(), "wide"), "");
}
