#include "merge_steps.h"

#include <algorithm>
#include <map>

namespace furrow::merge::detail {

std::vector<Edge> boundaryEdges(const mesh::Triangles& triangles, const std::vector<char>& keep) {
  std::vector<Edge> all;
  for (int f = 0; f < triangles.rows(); ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(f, k), b = triangles(f, (k + 1) % 3);
      all.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<Edge> out;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    if (j - i == 1) out.push_back(all[i]);
    i = j;
  }
  return out;
}

std::vector<Segment2> chartBoundarySegments(const mesh::Uvs& uvs, const mesh::UvChart& chart) {
  std::vector<Segment2> out;
  for (const mesh::ChartBoundaryLoop& loop : chart.boundary_loops) {
    const size_t n = loop.vertices.size();
    const size_t edges = loop.closed ? n : (n > 0 ? n - 1 : 0);
    for (size_t i = 0; i < edges; ++i)
      out.push_back({uvs.row(loop.vertices[i]).transpose(), uvs.row(loop.vertices[(i + 1) % n]).transpose()});
  }
  return out;
}

namespace {

std::array<Vec2, 3> corners(const region::RegionMesh& rm, const mesh::Triangles& tris, int f) {
  return {rm.uv.row(tris(f, 0)).transpose(), rm.uv.row(tris(f, 1)).transpose(), rm.uv.row(tris(f, 2)).transpose()};
}

// Vertices where the kept triangles meet only at the vertex (more than two boundary edges).
std::vector<int> pinchedVertices(const std::vector<Edge>& boundary, int vertex_count) {
  std::vector<int> degree(static_cast<size_t>(vertex_count), 0), out;
  for (const Edge& e : boundary) ++degree[static_cast<size_t>(e[0])], ++degree[static_cast<size_t>(e[1])];
  for (int v = 0; v < vertex_count; ++v)
    if (degree[static_cast<size_t>(v)] > 2) out.push_back(v);
  return out;
}

}  // namespace

SlitFans slitFans(const mesh::TriangleMesh& base, const mesh::UvCharts& charts, int chart) {
  const std::vector<int>& weld = charts.weld.class_id;
  std::vector<char> slit_end(static_cast<size_t>(base.vertexCount()), 0);  // by UV-vertex id
  bool any = false;
  for (const mesh::ChartBoundaryLoop& loop : charts.charts[static_cast<size_t>(chart)].boundary_loops) {
    const size_t n = loop.vertices.size();
    if (!loop.closed || n < 3) continue;
    for (size_t i = 0; i < n; ++i) {
      const size_t before = (i + n - 1) % n, after = (i + 1) % n;
      if (loop.on_seam[before] && loop.on_seam[i] &&
          weld[static_cast<size_t>(loop.vertices[before])] == weld[static_cast<size_t>(loop.vertices[after])])
        slit_end[static_cast<size_t>(loop.vertices[i])] = 1, any = true;
    }
  }
  SlitFans fans;
  std::vector<Segment2> edges;
  if (any)
    for (int f : charts.charts[static_cast<size_t>(chart)].triangles) {
      bool at_end = false;
      for (int k = 0; k < 3; ++k)
        at_end = at_end || slit_end[static_cast<size_t>(charts.uv_vertex[static_cast<size_t>(base.triangles(f, k))])];
      if (!at_end) continue;
      std::array<Vec2, 3> t;
      for (int k = 0; k < 3; ++k) t[static_cast<size_t>(k)] = base.uvs.row(base.triangles(f, k)).transpose();
      fans.triangles.push_back(t);
      for (int k = 0; k < 3; ++k) edges.push_back({t[static_cast<size_t>(k)], t[static_cast<size_t>((k + 1) % 3)]});
    }
  fans.edges = segmentGrid(edges);
  return fans;
}

void clipToChart(const region::RegionMesh& rm, const std::vector<Edge>& full_boundary, const mesh::UvLocator& base_locator,
                 const SegmentGrid& chart_boundary, double margin, const SlitFans& fans, double fan_clearance, GroupWork& work) {
  const auto nearAFan = [&](const std::array<Vec2, 3>& t) {
    if (fans.triangles.empty()) return false;
    if (triangleDistance(fans.edges, t, fan_clearance) < fan_clearance) return true;
    for (const auto& fan : fans.triangles)
      if (pointInTriangle(t[0], fan[0], fan[1], fan[2])) return true;
    return false;
  };
  const int nv = static_cast<int>(rm.uv.rows()), nf = static_cast<int>(rm.triangles.rows());
  const mesh::Triangles tris = rm.triangles;
  work.location.assign(static_cast<size_t>(nv), std::nullopt);
  for (int v = 0; v < nv; ++v) work.location[static_cast<size_t>(v)] = base_locator.locate(rm.uv.row(v).transpose(), work.chart);
  work.keep_triangle.assign(static_cast<size_t>(nf), 1);
  for (int f = 0; f < nf; ++f) {
    bool keep = true;
    for (int k = 0; k < 3 && keep; ++k) keep = work.location[static_cast<size_t>(tris(f, k))].has_value();
    const std::array<Vec2, 3> t = corners(rm, tris, f);
    if (keep) keep = base_locator.locate((t[0] + t[1] + t[2]) / 3.0, work.chart).has_value();
    if (keep) keep = !(triangleDistance(chart_boundary, t, margin) < margin);
    if (keep) keep = !nearAFan(t);
    work.keep_triangle[static_cast<size_t>(f)] = keep ? 1 : 0;
  }
  // The kept part must be edge-connected around each vertex, or the band would pinch there.
  const bool all_kept = std::count(work.keep_triangle.begin(), work.keep_triangle.end(), 0) == 0;
  work.boundary = all_kept ? full_boundary : boundaryEdges(tris, work.keep_triangle);
  for (std::vector<int> pinched = pinchedVertices(work.boundary, nv); !pinched.empty();
       pinched = pinchedVertices(work.boundary, nv)) {
    std::vector<char> drop(static_cast<size_t>(nv), 0);
    for (int v : pinched) drop[static_cast<size_t>(v)] = 1;
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        if (drop[static_cast<size_t>(tris(f, k))]) work.keep_triangle[static_cast<size_t>(f)] = 0;
    work.boundary = boundaryEdges(tris, work.keep_triangle);
  }
  work.clipped_triangles = static_cast<int>(std::count(work.keep_triangle.begin(), work.keep_triangle.end(), 0));
  work.keep_vertex.assign(static_cast<size_t>(nv), 0);
  work.box = Box{};
  mesh::Triangles kept(nf - work.clipped_triangles, 3);
  int row = 0;
  for (int f = 0; f < nf; ++f) {
    if (!work.keep_triangle[static_cast<size_t>(f)]) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = tris(f, k);
      work.keep_vertex[static_cast<size_t>(v)] = 1;
      work.box.add(rm.uv.row(v).transpose());
    }
    kept.row(row++) = tris.row(f);
  }
  work.exposed.clear();
  std::set_difference(work.boundary.begin(), work.boundary.end(), full_boundary.begin(), full_boundary.end(),
                      std::back_inserter(work.exposed));
  mesh::Uvs uvs = rm.uv;
  work.inside = std::make_shared<const mesh::UvLocator>(uvs, kept);
}

std::vector<int> cutTrianglesOfGroup(const mesh::TriangleMesh& base, const std::vector<int>& triangle_chart,
                                     const region::RegionMesh& rm, const GroupWork& w, double cut_margin) {
  const double margin = cut_margin * w.h;
  std::vector<Segment2> segs;
  for (const Edge& e : w.boundary) segs.push_back({rm.uv.row(e[0]).transpose(), rm.uv.row(e[1]).transpose()});
  const SegmentGrid grid = segmentGrid(segs);
  const Box reach = w.box.inflated(margin);
  std::vector<int> cut;
  for (int f = 0; f < base.triangleCount(); ++f) {
    if (triangle_chart[static_cast<size_t>(f)] != w.chart) continue;
    const std::array<Vec2, 3> t{base.uvs.row(base.triangles(f, 0)).transpose(), base.uvs.row(base.triangles(f, 1)).transpose(),
                                base.uvs.row(base.triangles(f, 2)).transpose()};
    Box box;
    for (const Vec2& p : t) box.add(p);
    if (!box.overlaps(reach)) continue;
    // Overlap or near: an edge within the margin (also a region boundary inside the triangle),
    // or the triangle inside the region.
    bool hit = triangleDistance(grid, t, margin) < margin;
    for (int k = 0; k < 3 && !hit; ++k) hit = w.inside->locate(t[static_cast<size_t>(k)]).has_value();
    if (hit) cut.push_back(f);
  }
  return cut;
}

}  // namespace furrow::merge::detail
