// UV charts, seams, boundary loops, welding and edge counts on the procedural finger, whose
// counts follow in closed form from its construction (procedural_finger.h).
#include "furrow/mesh/edge_topology.h"
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/weld.h"
#include "test_support.h"

#include <cmath>
#include <random>
#include <set>

using namespace furrow::mesh;

TEST(MeshWeld, ClassesAreTransitiveAndNumberedBySmallestMember) {
  Positions p(5, 3);
  p << 0, 0, 0,   //
      5, 5, 5,    //
      0.6, 0, 0,  //
      1.2, 0, 0,  //
      5, 5, 5.5;
  const WeldResult r = weldByPosition(p, 0.7);
  EXPECT_EQ(r.class_count, 2);
  EXPECT_EQ(r.canonical, (std::vector<int>{0, 1, 0, 0, 1}));
  EXPECT_EQ(r.class_id, (std::vector<int>{0, 1, 0, 0, 1}));
  const WeldResult exact = weldByPosition(p, 0.0);
  EXPECT_EQ(exact.class_count, 5);
  EXPECT_THROW(weldByPosition(p, -1.0), std::invalid_argument);
}

// Brute force: every pair within the tolerance joined, classes numbered by smallest member.
std::vector<int> bruteForceWeld(const Positions& p, double tolerance) {
  const int n = static_cast<int>(p.rows());
  std::vector<int> parent(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) parent[v] = v;
  const auto find = [&](int v) {
    while (parent[v] != v) v = parent[v];
    return v;
  };
  for (int v = 0; v < n; ++v)
    for (int w = v + 1; w < n; ++w)
      if ((p.row(v) - p.row(w)).squaredNorm() <= tolerance * tolerance) {
        const int a = find(v), b = find(w);
        parent[std::max(a, b)] = std::min(a, b);
      }
  std::vector<int> canonical(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) canonical[v] = find(v);
  return canonical;
}

// Clusters of points (duplicates, partners just inside and just outside the tolerance) at
// scales and offsets from the unit box to coordinates near 1e300, with tolerances from 1e-3 of
// the extent down to far below a cell coordinate's range (p / tolerance once overflowed a long
// long: a fuzzed OBJ far from the origin against its size). Seeded; against brute force.
TEST(MeshWeld, AgreesWithBruteForceAtEveryScaleAndOffset) {
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int cases = 0;
  for (const double scale : {1e-3, 1.0, 1e6, 1e150})
    for (const double offset : {0.0, 1e3, 1e12, 1e20})
      for (const double relative_tolerance : {1e-3, 1e-9, 1e-16, 1e-25}) {
        const double tolerance = relative_tolerance * scale;
        Positions p(60, 3);
        for (int v = 0; v < 20; ++v) p.row(v) = Eigen::RowVector3d(unit(rng), unit(rng), unit(rng)) * scale;
        for (int v = 20; v < 60; ++v) {
          const Eigen::RowVector3d direction = Eigen::RowVector3d(unit(rng), unit(rng), unit(rng)).normalized();
          const double step = v % 4 == 0 ? 0.0 : v % 4 == 1 ? 0.5 : v % 4 == 2 ? 0.999 : 1.5;  // of the tolerance
          p.row(v) = p.row(v % 20) + step * tolerance * direction;
        }
        p.col(0).array() += offset * scale;
        EXPECT_EQ(weldByPosition(p, tolerance).canonical, bruteForceWeld(p, tolerance))
            << "scale " << scale << " offset " << offset << " tolerance " << tolerance;
        ++cases;
      }
  EXPECT_EQ(cases, 64);
}

TEST(MeshWeld, JitterBelowToleranceIsWeldedAboveIsNot) {
  ProceduralFinger finger = makeProceduralFinger();
  const WeldResult exact = weldByPosition(finger.mesh.positions, 0.0);
  Positions jittered = finger.mesh.positions;
  for (int v = 0; v < jittered.rows(); ++v) jittered(v, 0) += 1e-9 * ((v * 7919) % 13) / 13.0;
  EXPECT_EQ(weldByPosition(jittered, 1e-7).class_id, exact.class_id);
  EXPECT_GT(weldByPosition(jittered, 0.0).class_count, exact.class_count);
}

TEST(MeshEdgeTopology, ClosedFingerHasNoBoundaryAfterWelding) {
  const FingerOptions o;
  const ProceduralFinger finger = makeProceduralFinger(o);
  const WeldResult weld = weldByPosition(finger.mesh.positions, 1e-9);
  EXPECT_EQ(weld.class_count, o.around * (o.along + 1) + 2);
  const EdgeTopology welded = countEdges(finger.mesh.triangles, weld.class_id);
  EXPECT_EQ(welded.boundary_edges, 0);
  EXPECT_EQ(welded.non_manifold_edges, 0);
  EXPECT_EQ(welded.inconsistently_oriented_edges, 0);
  EXPECT_EQ(welded.degenerate_triangles, 0);
  // Euler: a closed genus-0 surface has V - E + F = 2.
  EXPECT_EQ(weld.class_count - welded.edge_count + finger.mesh.triangleCount(), 2);
  // Unwelded, the seam column (2 * along edges) and the 2 end rings (2 * 2 * around edges) are open.
  EXPECT_EQ(countEdges(finger.mesh.triangles).boundary_edges, 2 * o.along + 4 * o.around);
}

TEST(MeshEdgeTopology, OpenFingerAndAddedNonManifoldFin) {
  FingerOptions o;
  o.caps = false;
  ProceduralFinger finger = makeProceduralFinger(o);
  const WeldResult weld = weldByPosition(finger.mesh.positions, 1e-9);
  const EdgeTopology open = countEdges(finger.mesh.triangles, weld.class_id);
  EXPECT_EQ(open.boundary_edges, 2 * o.around);
  EXPECT_EQ(open.non_manifold_edges, 0);
  // Every boundary edge lies on one of the two end rings (y = 0 or y = length).
  std::vector<int> some_vertex(static_cast<size_t>(weld.class_count));
  for (int v = 0; v < finger.mesh.vertexCount(); ++v) some_vertex[static_cast<size_t>(weld.class_id[v])] = v;
  for (const auto& e : open.boundary) {
    const double y0 = finger.mesh.positions(some_vertex[static_cast<size_t>(e[0])], 1);
    const double y1 = finger.mesh.positions(some_vertex[static_cast<size_t>(e[1])], 1);
    EXPECT_EQ(y0, y1);
    EXPECT_TRUE(y0 == 0.0 || y0 == o.length);
  }
  // A third triangle on an interior edge makes it non-manifold.
  Triangles fin(finger.mesh.triangles.rows() + 1, 3);
  fin.topRows(finger.mesh.triangles.rows()) = finger.mesh.triangles;
  fin.row(fin.rows() - 1) << finger.mesh.triangles(0, 0), finger.mesh.triangles(0, 2), finger.mesh.triangles(5, 1);
  const EdgeTopology with_fin = countEdges(fin, weld.class_id);
  EXPECT_EQ(with_fin.non_manifold_edges, 1);
  EXPECT_EQ(with_fin.boundary_edges, open.boundary_edges + 2);
}

TEST(MeshUvCharts, CappedFingerChartsSeamsAndLoops) {
  const FingerOptions o;
  const ProceduralFinger finger = makeProceduralFinger(o);
  const UvCharts charts = computeUvCharts(finger.mesh);
  ASSERT_EQ(charts.charts.size(), 3u);
  const UvChart& side = charts.charts[0];
  EXPECT_EQ(static_cast<int>(side.triangles.size()), 2 * o.around * o.along);
  EXPECT_NEAR(side.uv_area, 0.5, 1e-12);
  EXPECT_NEAR(side.area_3d, o.length * o.around * 2 * o.radius * std::sin(M_PI / o.around), 1e-12);
  EXPECT_EQ(side.flipped_triangles, 0);
  EXPECT_EQ(charts.seam_positions, (o.along + 1) + 2 * o.around - 2);
  EXPECT_EQ(static_cast<int>(charts.seam_vertices.size()), 2 * (o.along + 1) + 2 * (2 * o.around - 1));
  // Seam edges: the seam column plus both end rings, all closed in 3-D.
  EXPECT_EQ(static_cast<int>(charts.seam_edges.size()), o.along + 2 * o.around);
  // Side chart: one loop around the rectangle, entirely on seams; its area is the chart's.
  ASSERT_EQ(side.boundary_loops.size(), 1u);
  const ChartBoundaryLoop& loop = side.boundary_loops[0];
  EXPECT_TRUE(loop.closed);
  EXPECT_EQ(static_cast<int>(loop.vertices.size()), 2 * o.around + 2 * o.along);
  EXPECT_EQ(std::count(loop.on_seam.begin(), loop.on_seam.end(), true), static_cast<long>(loop.vertices.size()));
  EXPECT_NEAR(loop.signed_uv_area, side.orientation * side.uv_area, 1e-12);
  for (int c = 1; c <= 2; ++c) {
    const UvChart& cap = charts.charts[c];
    EXPECT_EQ(static_cast<int>(cap.triangles.size()), o.around);
    ASSERT_EQ(cap.boundary_loops.size(), 1u);
    EXPECT_EQ(static_cast<int>(cap.boundary_loops[0].vertices.size()), o.around);
    const double polygon = 0.5 * o.around * 0.04 * std::sin(2 * M_PI / o.around);
    EXPECT_NEAR(cap.uv_area, polygon, 1e-12);
    EXPECT_NEAR(cap.boundary_loops[0].signed_uv_area, cap.orientation * polygon, 1e-12);
  }
  // Every vertex is in the chart of its triangles.
  for (int f = 0; f < finger.mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(charts.vertex_chart[finger.mesh.triangles(f, k)], charts.triangle_chart[f]);
}

TEST(MeshUvCharts, OpenFingerLoopSeparatesSeamFromMeshBoundary) {
  FingerOptions o;
  o.caps = false;
  const ProceduralFinger finger = makeProceduralFinger(o);
  const UvCharts charts = computeUvCharts(finger.mesh);
  ASSERT_EQ(charts.charts.size(), 1u);
  const ChartBoundaryLoop& loop = charts.charts[0].boundary_loops.at(0);
  // The two seam columns are 3-D interior (on_seam); the end rows are the mesh's own boundary.
  EXPECT_EQ(std::count(loop.on_seam.begin(), loop.on_seam.end(), true), 2 * o.along);
  EXPECT_EQ(std::count(loop.on_seam.begin(), loop.on_seam.end(), false), 2 * o.around);
  // Consecutive loop vertices share a triangle edge traversed in that direction.
  std::set<std::pair<int, int>> directed;
  for (int f = 0; f < finger.mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k)
      directed.insert({charts.uv_vertex[finger.mesh.triangles(f, k)], charts.uv_vertex[finger.mesh.triangles(f, (k + 1) % 3)]});
  for (size_t i = 0; i < loop.vertices.size(); ++i)
    EXPECT_TRUE(directed.count({loop.vertices[i], loop.vertices[(i + 1) % loop.vertices.size()]}));
}

TEST(MeshUvCharts, TrianglesTouchingAtOneUvVertexAreSeparateCharts) {
  Positions p(5, 3);
  p << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
  const Uvs uv = p.leftCols<2>();
  Triangles t(2, 3);
  t << 0, 1, 2, 0, 3, 4;
  const UvCharts charts = computeUvCharts(p, uv, t);
  EXPECT_EQ(charts.charts.size(), 2u);
  for (const UvChart& c : charts.charts) {
    ASSERT_EQ(c.boundary_loops.size(), 1u);
    EXPECT_EQ(c.boundary_loops[0].vertices.size(), 3u);
  }
}

TEST(MeshUvCharts, ChartWithAHoleHasAnOuterAndAnInnerLoop) {
  // A 4x4 vertex grid of unit squares (3x3 cells) without the centre cell.
  Positions p(16, 3);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) p.row(4 * y + x) << x, y, 0;
  std::vector<Eigen::RowVector3i> tris;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      if (x == 1 && y == 1) continue;
      const int a = 4 * y + x;
      tris.emplace_back(a, a + 1, a + 5);
      tris.emplace_back(a, a + 5, a + 4);
    }
  Triangles t(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i) t.row(static_cast<Eigen::Index>(i)) = tris[i];
  const UvCharts charts = computeUvCharts(p, p.leftCols<2>(), t);
  ASSERT_EQ(charts.charts.size(), 1u);
  const auto& loops = charts.charts[0].boundary_loops;
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0].vertices.size(), 12u);
  EXPECT_NEAR(loops[0].signed_uv_area, 9.0, 1e-12);  // outer, counter-clockwise like the triangles
  EXPECT_EQ(loops[1].vertices.size(), 4u);
  EXPECT_NEAR(loops[1].signed_uv_area, -1.0, 1e-12);  // hole, clockwise
  EXPECT_NEAR(loops[0].signed_uv_area + loops[1].signed_uv_area, charts.charts[0].uv_area, 1e-12);
  EXPECT_EQ(std::count(loops[0].on_seam.begin(), loops[0].on_seam.end(), true), 0);
}

TEST(MeshUvCharts, RejectsBadInput) {
  const ProceduralFinger finger = makeProceduralFinger();
  Uvs short_uvs = finger.mesh.uvs.topRows(3);
  EXPECT_THROW(computeUvCharts(finger.mesh.positions, short_uvs, finger.mesh.triangles), std::invalid_argument);
  Uvs nan_uvs = finger.mesh.uvs;
  nan_uvs(4, 1) = std::nan("");
  EXPECT_THROW_WITH(computeUvCharts(finger.mesh.positions, nan_uvs, finger.mesh.triangles), std::invalid_argument, "vertex 4");
}
