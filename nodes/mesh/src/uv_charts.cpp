#include "furrow/mesh/uv_charts.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace furrow::mesh {
namespace {

int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

struct BoundaryEdge {
  int from, to;  // uv-vertex ids
  bool on_seam;
  bool used = false;
};

/// Chains a chart's boundary half-edges into loops.
std::vector<ChartBoundaryLoop> chainLoops(std::vector<BoundaryEdge> edges, const Uvs& uvs, int orientation) {
  std::sort(edges.begin(), edges.end(),
            [](const BoundaryEdge& a, const BoundaryEdge& b) { return std::tie(a.from, a.to) < std::tie(b.from, b.to); });
  std::multimap<int, size_t> outgoing;
  for (size_t i = 0; i < edges.size(); ++i) outgoing.emplace(edges[i].from, i);
  std::vector<ChartBoundaryLoop> loops;
  for (size_t start = 0; start < edges.size(); ++start) {
    if (edges[start].used) continue;
    ChartBoundaryLoop loop;
    size_t e = start;
    while (true) {
      edges[e].used = true;
      loop.vertices.push_back(edges[e].from);
      loop.on_seam.push_back(edges[e].on_seam);
      const int v = edges[e].to;
      if (v == edges[start].from) break;
      // Next edge: the unused outgoing edge first met turning from the reversed incoming edge
      // towards the chart's interior (clockwise for a counter-clockwise chart).
      const Eigen::Vector2d back = uvs.row(edges[e].from) - uvs.row(v);
      size_t best = edges.size();
      double best_angle = 0;
      for (auto [it, end] = outgoing.equal_range(v); it != end; ++it) {
        if (edges[it->second].used) continue;
        const Eigen::Vector2d out = uvs.row(edges[it->second].to) - uvs.row(v);
        double angle = std::atan2(cross2(out, back), out.dot(back)) * orientation;  // clockwise from back
        if (angle <= 0) angle += 2 * M_PI;
        if (best == edges.size() || angle < best_angle) best = it->second, best_angle = angle;
      }
      if (best == edges.size()) {
        loop.closed = false;
        break;
      }
      e = best;
    }
    const size_t n = loop.vertices.size();
    for (size_t i = 0; i < n; ++i)
      loop.signed_uv_area += 0.5 * cross2(uvs.row(loop.vertices[i]), uvs.row(loop.vertices[(i + 1) % n]));
    loops.push_back(std::move(loop));
  }
  std::stable_sort(loops.begin(), loops.end(), [](const ChartBoundaryLoop& a, const ChartBoundaryLoop& b) {
    return std::abs(a.signed_uv_area) > std::abs(b.signed_uv_area);
  });
  return loops;
}

// Throws std::invalid_argument on a UV row count unlike the positions', a non-finite UV or an
// out-of-range triangle index.
void checkChartInputs(const Positions& positions, const Uvs& uvs, const Triangles& triangles) {
  const int n = static_cast<int>(positions.rows()), nf = static_cast<int>(triangles.rows());
  if (uvs.rows() != n)
    throw std::invalid_argument("computeUvCharts: uvs has " + std::to_string(uvs.rows()) + " rows, positions " +
                                std::to_string(n));
  for (int v = 0; v < n; ++v)
    if (!uvs.row(v).allFinite())
      throw std::invalid_argument("computeUvCharts: UV of vertex " + std::to_string(v) + " is not finite");
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (triangles(f, k) < 0 || triangles(f, k) >= n)
        throw std::invalid_argument("computeUvCharts: triangle " + std::to_string(f) + " has vertex index " +
                                    std::to_string(triangles(f, k)));
}

// UV vertices: within each 3-D class, the first member whose UV matches (uv_vertex); the seam
// vertices and the count of 3-D classes split in UV.
void assignUvVertices(const Uvs& uvs, double uv_tolerance, UvCharts& r) {
  const int n = static_cast<int>(uvs.rows());
  std::vector<std::vector<int>> reps(static_cast<size_t>(r.weld.class_count));
  r.uv_vertex.resize(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) {
    auto& list = reps[static_cast<size_t>(r.weld.class_id[v])];
    int match = -1;
    for (int w : list)
      if ((uvs.row(v) - uvs.row(w)).cwiseAbs().maxCoeff() <= uv_tolerance) {
        match = w;
        break;
      }
    if (match < 0) list.push_back(v), match = v;
    r.uv_vertex[v] = match;
  }
  for (int v = 0; v < n; ++v)
    if (reps[static_cast<size_t>(r.weld.class_id[v])].size() > 1) r.seam_vertices.push_back(v);
  for (const auto& list : reps) r.seam_positions += list.size() > 1 ? 1 : 0;
}

using EdgeKey = std::array<int, 2>;  // vertex ids lo, hi

// The triangles on each UV edge (UV-vertex ids lo, hi), grouped by edge in key order; within an
// edge in file order (triangle, then its edge). Sorted arrays rather than a map: the 96k-triangle
// merged hand has 290k edge uses, and a tree node with its own vector per edge made building
// charts (every surface projector, every file read) spend most of its time allocating and
// walking the tree.
struct UvEdges {
  std::vector<EdgeKey> keys;  // sorted, unique
  std::vector<int> first;     // keys.size() + 1 offsets into triangles
  std::vector<int> triangles;
  size_t size() const { return keys.size(); }
  int count(size_t e) const { return first[e + 1] - first[e]; }
  int triangle(size_t e, int i) const { return triangles[static_cast<size_t>(first[e] + i)]; }
};

// How many triangle edges use each 3-D edge (3-D class ids lo, hi), sorted by key.
struct Edges3d {
  std::vector<EdgeKey> keys;
  std::vector<int> uses;
  int usesOf(const EdgeKey& key) const {
    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
    return it != keys.end() && *it == key ? uses[static_cast<size_t>(it - keys.begin())] : 0;
  }
};

// Every triangle edge keyed in UV-vertex ids and in 3-D class ids (degenerate keys left out).
void collectEdges(const Triangles& triangles, const UvCharts& r, UvEdges& uv_edges, Edges3d& edges_3d) {
  std::vector<std::pair<EdgeKey, int>> uv_uses;  // (key, triangle), pushed in file order
  std::vector<EdgeKey> uses_3d;
  uv_uses.reserve(static_cast<size_t>(3 * triangles.rows()));
  uses_3d.reserve(static_cast<size_t>(3 * triangles.rows()));
  for (int f = 0; f < static_cast<int>(triangles.rows()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(f, k), b = triangles(f, (k + 1) % 3);
      const int ua = r.uv_vertex[a], ub = r.uv_vertex[b];
      const int ca = r.weld.class_id[a], cb = r.weld.class_id[b];
      if (ua != ub) uv_uses.push_back({{std::min(ua, ub), std::max(ua, ub)}, f});
      if (ca != cb) uses_3d.push_back({std::min(ca, cb), std::max(ca, cb)});
    }
  std::stable_sort(uv_uses.begin(), uv_uses.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (size_t i = 0; i < uv_uses.size(); ++i) {
    if (i == 0 || uv_uses[i].first != uv_uses[i - 1].first) {
      uv_edges.keys.push_back(uv_uses[i].first);
      uv_edges.first.push_back(static_cast<int>(i));
    }
    uv_edges.triangles.push_back(uv_uses[i].second);
  }
  uv_edges.first.push_back(static_cast<int>(uv_uses.size()));
  std::sort(uses_3d.begin(), uses_3d.end());
  for (size_t i = 0; i < uses_3d.size(); ++i) {
    if (i == 0 || uses_3d[i] != uses_3d[i - 1]) {
      edges_3d.keys.push_back(uses_3d[i]);
      edges_3d.uses.push_back(0);
    }
    ++edges_3d.uses.back();
  }
}

// Charts: triangles joined through shared UV edges, numbered by smallest triangle (triangle_chart,
// one empty chart each).
void numberCharts(int nf, const UvEdges& uv_edges, UvCharts& r) {
  std::vector<int> parent(static_cast<size_t>(nf));
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t e = 0; e < uv_edges.size(); ++e)
    for (int i = 1; i < uv_edges.count(e); ++i) {
      const int a = findRoot(parent, uv_edges.triangle(e, 0)), b = findRoot(parent, uv_edges.triangle(e, i));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  r.triangle_chart.assign(static_cast<size_t>(nf), -1);
  for (int f = 0; f < nf; ++f) {
    const int root = findRoot(parent, f);
    if (root == f) {
      r.triangle_chart[f] = static_cast<int>(r.charts.size());
      r.charts.emplace_back();
    } else {
      r.triangle_chart[f] = r.triangle_chart[root];
    }
  }
}

// Each chart's triangles, vertices, areas (UV and 3-D), UV box, orientation and its flipped and
// degenerate triangles; each vertex's (smallest) chart.
void measureCharts(const Positions& positions, const Uvs& uvs, const Triangles& triangles, UvCharts& r) {
  const int nf = static_cast<int>(triangles.rows());
  r.vertex_chart.assign(static_cast<size_t>(positions.rows()), -1);
  std::vector<double> signed_area(r.charts.size(), 0.0);
  std::vector<double> tri_area(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    UvChart& chart = r.charts[r.triangle_chart[f]];
    chart.triangles.push_back(f);
    const int a = triangles(f, 0), b = triangles(f, 1), c = triangles(f, 2);
    tri_area[f] = 0.5 * cross2(uvs.row(b) - uvs.row(a), uvs.row(c) - uvs.row(a));
    signed_area[r.triangle_chart[f]] += tri_area[f];
    chart.uv_area += std::abs(tri_area[f]);
    const Eigen::Vector3d pa = positions.row(a), pb = positions.row(b), pc = positions.row(c);
    chart.area_3d += 0.5 * (pb - pa).cross(pc - pa).norm();
    for (int k = 0; k < 3; ++k) {
      const int v = triangles(f, k);
      chart.vertices.push_back(v);
      if (r.vertex_chart[v] < 0 || r.vertex_chart[v] > r.triangle_chart[f]) r.vertex_chart[v] = r.triangle_chart[f];
    }
  }
  for (size_t c = 0; c < r.charts.size(); ++c) {
    UvChart& chart = r.charts[c];
    std::sort(chart.vertices.begin(), chart.vertices.end());
    chart.vertices.erase(std::unique(chart.vertices.begin(), chart.vertices.end()), chart.vertices.end());
    chart.orientation = signed_area[c] >= 0 ? 1 : -1;
    chart.uv_min = chart.uv_max = uvs.row(chart.vertices.front()).transpose();
    for (int v : chart.vertices) {
      chart.uv_min = chart.uv_min.cwiseMin(uvs.row(v).transpose());
      chart.uv_max = chart.uv_max.cwiseMax(uvs.row(v).transpose());
    }
    for (int f : chart.triangles) {
      if (tri_area[f] == 0) ++chart.degenerate_triangles;
      else if ((tri_area[f] > 0 ? 1 : -1) != chart.orientation) ++chart.flipped_triangles;
    }
  }
}

// Boundary half-edges per chart (UV edges of one triangle), each flagged a seam when its 3-D edge
// is used twice or more, chained into each chart's loops; the sorted seam edges.
void chartBoundaries(const Uvs& uvs, const Triangles& triangles, const UvEdges& uv_edges, const Edges3d& edges_3d, UvCharts& r) {
  std::vector<std::vector<BoundaryEdge>> boundary(r.charts.size());
  std::vector<EdgeKey> seams;
  for (size_t e = 0; e < uv_edges.size(); ++e) {
    if (uv_edges.count(e) != 1) continue;
    const EdgeKey& edge = uv_edges.keys[e];
    const int f = uv_edges.triangle(e, 0);
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(f, k), b = triangles(f, (k + 1) % 3);
      const int ua = r.uv_vertex[a], ub = r.uv_vertex[b];
      if (std::min(ua, ub) != edge[0] || std::max(ua, ub) != edge[1]) continue;
      const int ca = r.weld.class_id[a], cb = r.weld.class_id[b];
      const EdgeKey key{std::min(ca, cb), std::max(ca, cb)};
      const bool on_seam = edges_3d.usesOf(key) >= 2;
      if (on_seam) seams.push_back(key);
      boundary[r.triangle_chart[f]].push_back({ua, ub, on_seam});
      break;
    }
  }
  std::sort(seams.begin(), seams.end());
  seams.erase(std::unique(seams.begin(), seams.end()), seams.end());
  r.seam_edges = std::move(seams);
  for (size_t c = 0; c < r.charts.size(); ++c)
    r.charts[c].boundary_loops = chainLoops(std::move(boundary[c]), uvs, r.charts[c].orientation);
}

}  // namespace

UvCharts computeUvCharts(const Positions& positions, const Uvs& uvs, const Triangles& triangles, const UvChartOptions& options) {
  checkChartInputs(positions, uvs, triangles);
  UvCharts r;
  r.weld = weldByPosition(positions, options.weld_tolerance < 0 ? defaultWeldTolerance(positions) : options.weld_tolerance);
  assignUvVertices(uvs, options.uv_tolerance, r);
  UvEdges uv_edges;
  Edges3d edges_3d;
  collectEdges(triangles, r, uv_edges, edges_3d);
  numberCharts(static_cast<int>(triangles.rows()), uv_edges, r);
  measureCharts(positions, uvs, triangles, r);
  chartBoundaries(uvs, triangles, uv_edges, edges_3d, r);
  return r;
}

}  // namespace furrow::mesh
