#pragma once
// The invariants every merge must keep, as GoogleTest expectations.
#include "merge_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

namespace furrow::merge::test {

inline bool sameBits(const double* a, const double* b, size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// Watertight (welded boundary and non-manifold edge counts as the input's), every chart free of
// flipped and zero-area triangles, the cut tiled exactly, base vertices bit-identical, skin
// weights normalised, attributes consistent.
inline void expectMergeInvariants(const mesh::TriangleMesh& base, const MergedMesh& m, const region::LineSet& lines) {
  const mesh::TriangleMesh& out = m.mesh;
  const int n = out.vertexCount();
  ASSERT_EQ(out.normals.rows(), n);
  ASSERT_EQ(out.uvs.rows(), n);
  ASSERT_EQ(m.origin.size(), static_cast<size_t>(n));
  ASSERT_EQ(m.triangle_origin.size(), static_cast<size_t>(out.triangleCount()));
  ASSERT_EQ(out.hasSkin(), base.hasSkin());

  // Watertightness after welding by 3-D position.
  const double tol = mesh::defaultWeldTolerance(base.positions);
  const mesh::EdgeTopology before = weldedTopology(base, tol), after = weldedTopology(out, tol);
  EXPECT_EQ(after.boundary_edges, before.boundary_edges);
  EXPECT_EQ(after.non_manifold_edges, before.non_manifold_edges);
  EXPECT_EQ(after.inconsistently_oriented_edges, before.inconsistently_oriented_edges);
  EXPECT_EQ(after.degenerate_triangles, 0);

  // UV: same charts, none flipped or degenerate, each oriented as the base chart it holds
  // triangles of (charts are numbered by their first triangle, so a chart whose first triangles
  // were cut can change places with another: they are matched by a kept base triangle).
  const mesh::UvCharts cb = mesh::computeUvCharts(base), co = mesh::computeUvCharts(out);
  ASSERT_EQ(co.charts.size(), cb.charts.size());
  for (size_t c = 0; c < co.charts.size(); ++c) {
    EXPECT_EQ(co.charts[c].flipped_triangles, 0) << "chart " << c;
    EXPECT_EQ(co.charts[c].degenerate_triangles, 0) << "chart " << c;
    for (int f : co.charts[c].triangles) {
      const TriangleOrigin& o = m.triangle_origin[static_cast<size_t>(f)];
      if (o.kind != TriangleOrigin::Kind::Base) continue;
      const int base_chart = cb.triangle_chart[static_cast<size_t>(o.index)];
      EXPECT_EQ(co.charts[c].orientation, cb.charts[static_cast<size_t>(base_chart)].orientation)
          << "chart " << c << " (base chart " << base_chart << ")";
      break;
    }
  }
  for (int f = 0; f < out.triangleCount(); ++f)
    EXPECT_GT(std::abs(uvArea(out.uvs, out.triangles(f, 0), out.triangles(f, 1), out.triangles(f, 2))), 0.0) << "triangle " << f;

  // The band and the region tile the removed area.
  const CutAreas a = cutAreas(base, m);
  EXPECT_NEAR(a.uv_added, a.uv_removed, 1e-9 * a.uv_removed);

  // Base vertices: bit-identical, and at their own index whenever the merge adds at least as many
  // vertices as it removes (MergeStats::base_indices_preserved; a small region on a coarse mesh,
  // as on the body, can remove more).
  if (m.stats.added_vertices >= m.stats.removed_base_vertices) EXPECT_TRUE(m.stats.base_indices_preserved);
  std::vector<char> kept_base(static_cast<size_t>(base.vertexCount()), 0);
  for (int v = 0; v < n; ++v) {
    const VertexOrigin& o = m.origin[static_cast<size_t>(v)];
    if (o.kind != VertexOrigin::Kind::Base) continue;
    const int b = o.base_vertex;
    if (m.stats.base_indices_preserved) ASSERT_EQ(b, v);
    ASSERT_TRUE(b >= 0 && b < base.vertexCount());
    kept_base[static_cast<size_t>(b)] = 1;
    EXPECT_TRUE(sameBits(&out.positions(v, 0), &base.positions(b, 0), 3)) << "position of base vertex " << b;
    EXPECT_TRUE(sameBits(&out.normals(v, 0), &base.normals(b, 0), 3)) << "normal of base vertex " << b;
    EXPECT_TRUE(sameBits(&out.uvs(v, 0), &base.uvs(b, 0), 2)) << "uv of base vertex " << b;
    if (base.hasSkin()) {
      EXPECT_TRUE(sameBits(&out.weights(v, 0), &base.weights(b, 0), 4)) << "weights of base vertex " << b;
      EXPECT_EQ(out.joints.row(v), base.joints.row(b)) << "joints of base vertex " << b;
    }
    EXPECT_EQ(m.wrinkle.line[static_cast<size_t>(v)], -1);
  }
  // Every vertex of a kept base triangle, and every chart-boundary (seam) vertex, is kept.
  std::vector<char> removed(static_cast<size_t>(base.triangleCount()), 0);
  for (int f : m.removed_triangles) removed[static_cast<size_t>(f)] = 1;
  for (int f = 0; f < base.triangleCount(); ++f)
    if (!removed[static_cast<size_t>(f)]) {
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(kept_base[static_cast<size_t>(base.triangles(f, k))]) << "base triangle " << f;
    }
  for (const mesh::UvChart& chart : cb.charts)
    for (const mesh::ChartBoundaryLoop& loop : chart.boundary_loops)
      for (int v : loop.vertices) EXPECT_TRUE(kept_base[static_cast<size_t>(v)]) << "chart boundary vertex " << v;

  // New vertices: skin weights sum to 1 with <= 4 influences; attributes consistent.
  for (int v = 0; v < n; ++v) {
    if (m.origin[static_cast<size_t>(v)].kind != VertexOrigin::Kind::Region) continue;
    if (out.hasSkin()) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) {
        EXPECT_GE(out.weights(v, k), 0.0);
        sum += out.weights(v, k);
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << "vertex " << v;
    }
    const int l = m.wrinkle.line[static_cast<size_t>(v)];
    ASSERT_GE(l, 0);
    ASSERT_LT(l, static_cast<int>(lines.lines.size()));
    EXPECT_GE(m.wrinkle.distance(v), 0.0);
    EXPECT_NEAR(m.wrinkle.rest_normal.row(v).norm(), 1.0, 1e-12);
    EXPECT_GE(m.wrinkle.clip_fade(v), 0.0);
    EXPECT_LE(m.wrinkle.clip_fade(v), 1.0);
    EXPECT_TRUE(
        std::binary_search(m.line_vertices[static_cast<size_t>(l)].begin(), m.line_vertices[static_cast<size_t>(l)].end(), v));
  }

  // The band is never displaced: each vertex of a band triangle is a base vertex, on the
  // region boundary (x0 at the reach, up to the arc tolerance) or on a clip (fade 0). The arc
  // tolerance is 0.01 a of the line whose offset the boundary follows there; where two lines'
  // offsets meet, their corner lies inside the narrower line's disc by up to the wider line's
  // chord error, so the bound takes the widest line's a0; and a ring vertex dropped beside a close
  // neighbour moves the ring inward by up to a tenth of the chord tolerance (0.001 a).
  double widest = 0;
  for (const region::WrinkleLine& line : lines.lines) widest = std::max(widest, line.a0);
  for (int f = 0; f < out.triangleCount(); ++f) {
    if (m.triangle_origin[static_cast<size_t>(f)].kind != TriangleOrigin::Kind::Band) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = out.triangles(f, k);
      const int l = m.wrinkle.line[static_cast<size_t>(v)];
      if (l < 0) continue;
      const region::WrinkleLine& line = lines.lines[static_cast<size_t>(l)];
      const bool at_reach = m.wrinkle.distance(v) >= region::reachModel(line) - 0.012 * widest;
      EXPECT_TRUE(at_reach || m.wrinkle.clip_fade(v) == 0.0)
          << "band vertex " << v << " x0 = " << m.wrinkle.distance(v) << " reach " << region::reachModel(line) << " fade "
          << m.wrinkle.clip_fade(v);
    }
  }
}

}  // namespace furrow::merge::test
