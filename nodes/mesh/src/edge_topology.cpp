#include "furrow/mesh/edge_topology.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>

namespace furrow::mesh {

EdgeTopology countEdges(const Triangles& triangles, const std::vector<int>& ids) {
  struct HalfEdge {
    int lo, hi;
    bool forward;  // traversed lo -> hi
    int from, to;
  };
  std::vector<HalfEdge> half;
  half.reserve(static_cast<size_t>(3 * triangles.rows()));
  EdgeTopology t;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    int v[3];
    for (int k = 0; k < 3; ++k) {
      const int i = triangles(f, k);
      if (!ids.empty() && (i < 0 || i >= static_cast<int>(ids.size())))
        throw std::invalid_argument("countEdges: triangle " + std::to_string(f) + " has vertex " + std::to_string(i) +
                                    " outside the relabelling of size " + std::to_string(ids.size()));
      v[k] = ids.empty() ? i : ids[static_cast<size_t>(i)];
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++t.degenerate_triangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), a < b, a, b});
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return std::tie(x.lo, x.hi, x.forward) < std::tie(y.lo, y.hi, y.forward);
  });
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    const size_t uses = j - i;
    ++t.edge_count;
    if (uses == 1) {
      ++t.boundary_edges;
      t.boundary.push_back({half[i].from, half[i].to});
    } else if (uses == 2) {
      ++t.interior_edges;
      if (half[i].forward == half[i + 1].forward) ++t.inconsistently_oriented_edges;
    } else {
      ++t.non_manifold_edges;
    }
    i = j;
  }
  std::sort(t.boundary.begin(), t.boundary.end());
  return t;
}

}  // namespace furrow::mesh
