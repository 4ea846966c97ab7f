#pragma once
// Uniform grid over UV segments: nearest-segment search in growing rings and box queries. Shared
// by furrow::region (line validation, constraints, remesh) and furrow::merge (distances to the
// region boundary and the chart boundary); namespace detail: an SDK-internal helper, not API.
// Cells hold about one segment each (no smaller than a typical segment, at most 4096 per axis);
// queries outside the grid clamp to its border cells. Built once, then read-only: thread-safe.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace furrow::region::detail {

struct GridSegment {
  Eigen::Vector2d a, b;
  int line = -1;
  int segment = -1;
};

class SegmentGrid {
 public:
  void build(std::vector<GridSegment> segments) {
    segs_ = std::move(segments);
    cells_.clear();
    if (segs_.empty()) return;
    lo_ = segs_[0].a;
    Eigen::Vector2d hi = lo_;
    double total = 0.0;
    for (const auto& s : segs_) {
      lo_ = lo_.cwiseMin(s.a).cwiseMin(s.b);
      hi = hi.cwiseMax(s.a).cwiseMax(s.b);
      total += (s.b - s.a).norm();
    }
    const Eigen::Vector2d ext = (hi - lo_).cwiseMax(1e-12);
    const double n = static_cast<double>(segs_.size());
    // About one segment per cell, but cells no smaller than a typical segment.
    cell_ = std::max({total / n, std::sqrt(ext.x() * ext.y() / n), 1e-12 * ext.maxCoeff()});
    nx_ = std::clamp(static_cast<int>(ext.x() / cell_) + 1, 1, 4096);
    ny_ = std::clamp(static_cast<int>(ext.y() / cell_) + 1, 1, 4096);
    cell_ = std::max(ext.x() / (nx_ - 0.5), ext.y() / (ny_ - 0.5));
    std::vector<std::vector<int>> buckets(static_cast<size_t>(nx_) * ny_);
    for (int i = 0; i < static_cast<int>(segs_.size()); ++i) {
      const auto& s = segs_[i];
      const int x0 = cx(std::min(s.a.x(), s.b.x())), x1 = cx(std::max(s.a.x(), s.b.x()));
      const int y0 = cy(std::min(s.a.y(), s.b.y())), y1 = cy(std::max(s.a.y(), s.b.y()));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) buckets[static_cast<size_t>(y) * nx_ + x].push_back(i);
    }
    start_.assign(buckets.size() + 1, 0);
    for (size_t c = 0; c < buckets.size(); ++c) start_[c + 1] = start_[c] + buckets[c].size();
    cells_.reserve(start_.back());
    for (auto& b : buckets) cells_.insert(cells_.end(), b.begin(), b.end());
  }

  const std::vector<GridSegment>& segments() const { return segs_; }

  // Calls f(segment) for candidates in growing rings around p until no unvisited segment can be
  // closer than the distance f returns (f returns the best distance found so far). A segment
  // spanning several cells may be visited more than once. Thread-safe (no mutable state).
  template <class F>
  void visitNearest(const Eigen::Vector2d& p, F&& f) const {
    if (segs_.empty()) return;
    const int px = rawCell(p.x() - lo_.x()), py = rawCell(p.y() - lo_.y());
    const int r0 = std::max({0, -px, px - (nx_ - 1), -py, py - (ny_ - 1)});
    const int rmax = r0 + std::max(nx_, ny_) + 1;
    double best = INFINITY;
    auto visitCell = [&](int x, int y) {
      const size_t c = static_cast<size_t>(y) * nx_ + x;
      for (size_t k = start_[c]; k < start_[c + 1]; ++k) best = f(segs_[cells_[k]]);
    };
    for (int r = r0; r <= rmax; ++r) {
      // Every cell at ring r is at least (r - 1) * cell_ away from p.
      if (r >= 1 && best <= (r - 1) * cell_) break;
      const int xa = std::max(px - r, 0), xb = std::min(px + r, nx_ - 1);
      for (int y = std::max(py - r, 0); y <= std::min(py + r, ny_ - 1); ++y) {
        if (y == py - r || y == py + r) {
          for (int x = xa; x <= xb; ++x) visitCell(x, y);
        } else {
          if (px - r >= 0 && px - r < nx_) visitCell(px - r, y);
          if (r > 0 && px + r >= 0 && px + r < nx_) visitCell(px + r, y);
        }
      }
    }
  }

  // Calls f(index) for every segment whose cells overlap the box [lo, hi] (maybe repeatedly).
  template <class F>
  void visitBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) const {
    if (segs_.empty()) return;
    for (int y = cy(lo.y()); y <= cy(hi.y()); ++y)
      for (int x = cx(lo.x()); x <= cx(hi.x()); ++x) {
        const size_t c = static_cast<size_t>(y) * nx_ + x;
        for (size_t k = start_[c]; k < start_[c + 1]; ++k) f(cells_[k]);
      }
  }

 private:
  int rawCell(double v) const {
    const double c = std::floor(v / cell_);
    return static_cast<int>(std::clamp(c, -1e8, 1e8));
  }
  int cx(double x) const { return std::clamp(rawCell(x - lo_.x()), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(rawCell(y - lo_.y()), 0, ny_ - 1); }

  std::vector<GridSegment> segs_;
  std::vector<int> cells_;
  std::vector<size_t> start_;
  Eigen::Vector2d lo_{0, 0};
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
};

}  // namespace furrow::region::detail
