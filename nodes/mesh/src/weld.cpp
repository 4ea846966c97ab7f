#include "furrow/mesh/weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace furrow::mesh {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // root = smallest index
  }
};

struct CellHash {
  size_t operator()(const std::array<long long, 3>& c) const {
    return static_cast<size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
  }
};

}  // namespace

WeldResult weldByPosition(const Positions& p, double tolerance) {
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    throw std::invalid_argument("weldByPosition: tolerance must be finite and >= 0, got " + std::to_string(tolerance));
  const int n = static_cast<int>(p.rows());
  for (int v = 0; v < n; ++v)
    if (!p.row(v).allFinite())
      throw std::invalid_argument("weldByPosition: position of vertex " + std::to_string(v) + " is not finite");
  UnionFind uf(n);
  if (tolerance == 0) {
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    auto key = [&](int v) { return std::array<double, 3>{p(v, 0), p(v, 1), p(v, 2)}; };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
    for (size_t i = 1; i < order.size(); ++i)
      if (key(order[i]) == key(order[i - 1])) uf.unite(order[i], order[i - 1]);
  } else {
    // Cell size = tolerance: partners of a vertex lie in its own or the 26 neighbouring cells.
    // Pairs are tested in a fixed order; union-find makes the classes independent of that order.
    std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> grid;
    std::vector<std::array<long long, 3>> cell(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) {
      for (int k = 0; k < 3; ++k) cell[v][k] = static_cast<long long>(std::floor(p(v, k) / tolerance));
      grid[cell[v]].push_back(v);
    }
    const double tol2 = tolerance * tolerance;
    for (int v = 0; v < n; ++v)
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy)
          for (long long dz = -1; dz <= 1; ++dz) {
            const auto it = grid.find({cell[v][0] + dx, cell[v][1] + dy, cell[v][2] + dz});
            if (it == grid.end()) continue;
            for (int w : it->second)
              if (w > v && (p.row(v) - p.row(w)).squaredNorm() <= tol2) uf.unite(v, w);
          }
  }
  WeldResult r;
  r.canonical.resize(static_cast<size_t>(n));
  r.class_id.assign(static_cast<size_t>(n), -1);
  for (int v = 0; v < n; ++v) {
    r.canonical[v] = uf.find(v);
    if (r.canonical[v] == v) r.class_id[v] = r.class_count++;
  }
  for (int v = 0; v < n; ++v) r.class_id[v] = r.class_id[r.canonical[v]];
  return r;
}

double defaultWeldTolerance(const Positions& p) {
  if (p.rows() == 0) return 0;
  const double diag = (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm();
  return 1e-6 * diag;
}

}  // namespace furrow::mesh
