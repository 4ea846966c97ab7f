#include "furrow/mesh/weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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

// Each coordinate goes through a full 64-bit mixer (splitmix64's finaliser): the cells of a
// regular mesh lie on a lattice, and with a linear hash of them (XOR of products) the charts of
// a 98k-triangle procedural finger took 119 ms (89 ms with the mixer; furrow_mesh_bench).
struct CellHash {
  static uint64_t mix(uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  size_t operator()(const std::array<long long, 3>& c) const {
    return static_cast<size_t>(
        mix(mix(mix(static_cast<uint64_t>(c[0])) ^ static_cast<uint64_t>(c[1])) ^ static_cast<uint64_t>(c[2])));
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
  } else if (n > 0) {
    // Cells at least the tolerance wide, so the partners of a vertex lie in its own or the 26
    // neighbouring cells. The vertices sorted by cell, each cell a run of them; every pair of
    // neighbouring cells is visited once (a cell and the 13 neighbours after it in (x, y, z)
    // order), so a cell costs 13 lookups (27 per vertex before) and nothing is allocated per
    // cell. Union-find makes the classes independent of the order pairs are tested in.
    // Cells are counted from the lowest corner and are at least 2^-39 of the half extent, so a
    // cell coordinate stays below 2^40 whatever the coordinates (p / tolerance overflowed a long
    // long for a mesh far from the origin against its size: found by furrow_fuzz_obj_reader);
    // halves keep p - lo finite. The 1.001 keeps a pair within the tolerance in neighbouring
    // cells despite the division's rounding (below 1e-3 of a cell at 2^40).
    using Cell = std::array<long long, 3>;
    const Eigen::RowVector3d half_lo = 0.5 * p.colwise().minCoeff(), half_hi = 0.5 * p.colwise().maxCoeff();
    const double cell_size = 1.001 * std::max(tolerance, 0x1p-39 * (half_hi - half_lo).maxCoeff());
    std::vector<Cell> cell(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v)
      for (int k = 0; k < 3; ++k)
        cell[v][k] = static_cast<long long>(std::floor(2.0 * ((0.5 * p(v, k) - half_lo[k]) / cell_size)));
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return cell[a] != cell[b] ? cell[a] < cell[b] : a < b; });
    std::unordered_map<Cell, std::pair<int, int>, CellHash> runs;  // cell -> [begin, end) in order
    runs.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n;) {
      int j = i + 1;
      while (j < n && cell[order[j]] == cell[order[i]]) ++j;
      runs.emplace(cell[order[i]], std::pair{i, j});
      i = j;
    }
    const double tol2 = tolerance * tolerance;
    const auto near = [&](int v, int w) { return (p.row(v) - p.row(w)).squaredNorm() <= tol2; };
    for (const auto& [c, run] : runs) {
      for (int i = run.first; i < run.second; ++i)
        for (int j = i + 1; j < run.second; ++j)
          if (near(order[i], order[j])) uf.unite(order[i], order[j]);
      for (long long dx = 0; dx <= 1; ++dx)
        for (long long dy = dx == 0 ? 0 : -1; dy <= 1; ++dy)
          for (long long dz = dx == 0 && dy == 0 ? 1 : -1; dz <= 1; ++dz) {
            const auto it = runs.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == runs.end()) continue;
            for (int i = run.first; i < run.second; ++i)
              for (int j = it->second.first; j < it->second.second; ++j)
                if (near(order[i], order[j])) uf.unite(order[i], order[j]);
          }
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
