#pragma once
// Chaining polyline pieces that share end points into curves (internal).
#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace furrow::region::detail {

struct Piece {
  int level = -1;
  std::vector<Eigen::Vector2d> points;
};

struct Chain {
  bool closed = false;
  std::vector<Eigen::Vector2d> points;  // closed chains do not repeat the first point
};

inline double signedArea(const std::vector<Eigen::Vector2d>& ring) {
  double a = 0.0;
  for (size_t i = 0, n = ring.size(); i < n; ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

inline bool insideRing(const std::vector<Eigen::Vector2d>& ring, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const auto& a = ring[j];
    const auto& b = ring[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

// End points closer than eps are one node. Pieces are followed head to tail in index order;
// a chain that returns to its first node is closed. Deterministic.
inline std::vector<Chain> chainPieces(const std::vector<Piece>& pieces, double eps) {
  using Cell = std::pair<int64_t, int64_t>;
  std::map<Cell, std::vector<int>> grid;
  std::vector<Eigen::Vector2d> nodes;
  auto nodeOf = [&](const Eigen::Vector2d& p) {
    const int64_t cx = static_cast<int64_t>(std::floor(p.x() / eps)), cy = static_cast<int64_t>(std::floor(p.y() / eps));
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (int n : it->second)
          if ((nodes[n] - p).norm() <= eps) return n;
      }
    nodes.push_back(p);
    grid[{cx, cy}].push_back(static_cast<int>(nodes.size()) - 1);
    return static_cast<int>(nodes.size()) - 1;
  };
  const int n = static_cast<int>(pieces.size());
  std::vector<int> head(n), tail(n);
  std::multimap<int, int> starting, ending;  // node -> piece
  for (int i = 0; i < n; ++i) {
    head[i] = nodeOf(pieces[i].points.front());
    tail[i] = nodeOf(pieces[i].points.back());
    starting.insert({head[i], i});
    ending.insert({tail[i], i});
  }
  std::vector<bool> used(n, false);
  auto take = [&](int node) {
    auto range = starting.equal_range(node);
    for (auto it = range.first; it != range.second; ++it)
      if (!used[it->second]) return it->second;
    return -1;
  };
  std::vector<Chain> out;
  for (int i = 0; i < n; ++i) {
    if (used[i]) continue;
    Chain c;
    std::vector<int> order{i};
    used[i] = true;
    for (int cur = i;;) {
      if (tail[cur] == head[i]) {
        c.closed = true;
        break;
      }
      const int next = take(tail[cur]);
      if (next < 0) break;
      used[next] = true;
      order.push_back(next);
      cur = next;
    }
    if (!c.closed) {  // extend backwards from the first piece
      for (;;) {
        int prev = -1;
        auto range = ending.equal_range(head[order.front()]);
        for (auto it = range.first; it != range.second && prev < 0; ++it)
          if (!used[it->second]) prev = it->second;
        if (prev < 0) break;
        used[prev] = true;
        order.insert(order.begin(), prev);
      }
    }
    for (size_t k = 0; k < order.size(); ++k) {
      const auto& pts = pieces[order[k]].points;
      c.points.insert(c.points.end(), pts.begin() + (k == 0 ? 0 : 1), pts.end());
    }
    if (c.closed && c.points.size() > 1) c.points.pop_back();
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace furrow::region::detail
