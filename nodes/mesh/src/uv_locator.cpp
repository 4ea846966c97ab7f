#include "furrow/mesh/uv_locator.h"

#include "grid_cell.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace furrow::mesh {

UvLocator::UvLocator(const Uvs& uvs, const Triangles& triangles, std::vector<int> triangle_label, const UvLocatorOptions& options)
    : uvs_(uvs), triangles_(triangles), labels_(std::move(triangle_label)), options_(options) {
  const int n = static_cast<int>(uvs.rows()), nf = static_cast<int>(triangles.rows());
  if (!labels_.empty() && static_cast<int>(labels_.size()) != nf)
    throw std::invalid_argument("UvLocator: " + std::to_string(labels_.size()) + " labels for " + std::to_string(nf) +
                                " triangles");
  if (!(options.edge_tolerance >= 0) || !(options.cells_per_triangle > 0))
    throw std::invalid_argument("UvLocator: edge_tolerance must be >= 0 and cells_per_triangle > 0");
  for (int v = 0; v < n; ++v)
    if (!uvs.row(v).allFinite()) throw std::invalid_argument("UvLocator: UV of vertex " + std::to_string(v) + " is not finite");
  degenerate_.assign(static_cast<size_t>(nf), 0);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k)
      if (triangles(f, k) < 0 || triangles(f, k) >= n)
        throw std::invalid_argument("UvLocator: triangle " + std::to_string(f) + " has vertex index " +
                                    std::to_string(triangles(f, k)));
    const Eigen::Vector2d a = uvs.row(triangles(f, 0)), b = uvs.row(triangles(f, 1)), c = uvs.row(triangles(f, 2));
    const Eigen::Vector2d ab = b - a, ac = c - a;
    if (ab.x() * ac.y() - ab.y() * ac.x() == 0) {
      degenerate_[f] = 1;
      ++degenerate_count_;
      continue;
    }
    lo = lo.cwiseMin(a.cwiseMin(b).cwiseMin(c));
    hi = hi.cwiseMax(a.cwiseMax(b).cwiseMax(c));
  }
  const int usable = nf - degenerate_count_;
  if (usable == 0) {
    cell_start_.assign(2, 0);
    return;
  }
  Eigen::Vector2d extent = (hi - lo).cwiseMax(1e-12 * std::max(1.0, (hi - lo).maxCoeff()));
  const double cells = std::max(1.0, options.cells_per_triangle * usable);
  // Clamped in double, then cast: a huge mesh of extreme aspect would overflow an int first.
  nx_ = static_cast<int>(std::clamp(std::ceil(std::sqrt(cells * extent.x() / extent.y())), 1.0, 4096.0));
  ny_ = static_cast<int>(std::clamp(std::ceil(cells / nx_), 1.0, 4096.0));
  origin_ = lo;
  cell_size_ = Eigen::Vector2d(extent.x() / nx_, extent.y() / ny_);
  // Two passes (count, fill) into one flat array; triangles enter cells in index order.
  std::vector<int> count(static_cast<size_t>(nx_ * ny_) + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      cell_start_.assign(count.size(), 0);
      for (size_t i = 0; i + 1 < count.size(); ++i) cell_start_[i + 1] = cell_start_[i] + count[i];
      cell_triangles_.resize(static_cast<size_t>(cell_start_.back()));
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (int f = 0; f < nf; ++f) {
      if (degenerate_[f]) continue;
      const Eigen::Vector2d a = uvs.row(triangles(f, 0)), b = uvs.row(triangles(f, 1)), c = uvs.row(triangles(f, 2));
      int x0, y0, x1, y1;
      cellRange(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), x0, y0, x1, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const int cell = y * nx_ + x;
          if (pass == 0) ++count[static_cast<size_t>(cell)];
          else cell_triangles_[static_cast<size_t>(fill[static_cast<size_t>(cell)]++)] = f;
        }
    }
  }
}

void UvLocator::cellRange(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int& x0, int& y0, int& x1, int& y1) const {
  // Widened by one cell's rounding so that points on a cell border find triangles on both sides.
  x0 = detail::clampedCell((lo.x() - origin_.x()) / cell_size_.x() - 1e-9, nx_);
  y0 = detail::clampedCell((lo.y() - origin_.y()) / cell_size_.y() - 1e-9, ny_);
  x1 = detail::clampedCell((hi.x() - origin_.x()) / cell_size_.x() + 1e-9, nx_);
  y1 = detail::clampedCell((hi.y() - origin_.y()) / cell_size_.y() + 1e-9, ny_);
}

bool UvLocator::barycentric(int f, const Eigen::Vector2d& p, Eigen::Vector3d& out) const {
  const Eigen::Vector2d a = uvs_.row(triangles_(f, 0)), b = uvs_.row(triangles_(f, 1)), c = uvs_.row(triangles_(f, 2));
  const Eigen::Vector2d v0 = b - a, v1 = c - a, v2 = p - a;
  const double det = v0.x() * v1.y() - v0.y() * v1.x();
  const double l1 = (v2.x() * v1.y() - v2.y() * v1.x()) / det;
  const double l2 = (v0.x() * v2.y() - v0.y() * v2.x()) / det;
  out = Eigen::Vector3d(1.0 - l1 - l2, l1, l2);
  return out.minCoeff() >= -options_.edge_tolerance;
}

std::optional<UvLocation> UvLocator::locate(const Eigen::Vector2d& p, int label) const {
  if (cell_triangles_.empty() || !p.allFinite()) return std::nullopt;
  const Eigen::Vector2d rel = (p - origin_).cwiseQuotient(cell_size_);
  // Outside the grid (with a rounding margin) nothing can contain the point.
  if (rel.x() < -1e-9 || rel.y() < -1e-9 || rel.x() > nx_ + 1e-9 || rel.y() > ny_ + 1e-9) return std::nullopt;
  int x0, y0, x1, y1;
  cellRange(p, p, x0, y0, x1, y1);
  std::optional<UvLocation> inside, on_edge;
  double inside_depth = 0;
  // A point on a cell border is looked up in all cells touching it (x0..x1, y0..y1), so the
  // candidate set, and hence the answer, does not depend on which side rounding puts it.
  std::vector<int> candidates;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const int cell = y * nx_ + x;
      candidates.insert(candidates.end(), cell_triangles_.begin() + cell_start_[static_cast<size_t>(cell)],
                        cell_triangles_.begin() + cell_start_[static_cast<size_t>(cell) + 1]);
    }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (int f : candidates) {
    if (label >= 0 && !labels_.empty() && labels_[static_cast<size_t>(f)] != label) continue;
    Eigen::Vector3d bary;
    if (!barycentric(f, p, bary)) continue;
    const double depth = bary.minCoeff();
    if (depth > options_.edge_tolerance) {
      if (!inside || depth > inside_depth) inside = UvLocation{f, bary, 0.0}, inside_depth = depth;
    } else if (!on_edge) {
      on_edge = UvLocation{f, bary, 0.0};
    }
  }
  return inside ? inside : on_edge;
}

UvLocation UvLocator::closestOnTriangle(int f, const Eigen::Vector2d& p) const {
  Eigen::Vector3d bary;
  if (barycentric(f, p, bary)) return UvLocation{f, bary, 0.0};
  UvLocation best{f, Eigen::Vector3d::Zero(), std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const Eigen::Vector2d a = uvs_.row(triangles_(f, i)), b = uvs_.row(triangles_(f, j));
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d = (a + t * ab - p).norm();
    if (d < best.distance) {
      best.distance = d;
      best.barycentric.setZero();
      best.barycentric(i) = 1.0 - t;
      best.barycentric(j) = t;
    }
  }
  return best;
}

std::optional<UvLocation> UvLocator::nearest(const Eigen::Vector2d& p, int label) const {
  if (!p.allFinite()) return std::nullopt;
  if (auto hit = locate(p, label)) return hit;
  if (cell_triangles_.empty()) return std::nullopt;
  const Eigen::Vector2d rel = (p - origin_).cwiseQuotient(cell_size_);
  const int cx = detail::clampedCell(rel.x(), nx_), cy = detail::clampedCell(rel.y(), ny_);
  std::optional<UvLocation> best;
  for (int r = 0;; ++r) {
    const int x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
    for (int y = std::max(y0, 0); y <= std::min(y1, ny_ - 1); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x1, nx_ - 1); ++x) {
        if (std::max(std::abs(x - cx), std::abs(y - cy)) != r) continue;  // ring cells only
        const int cell = y * nx_ + x;
        for (int i = cell_start_[static_cast<size_t>(cell)]; i < cell_start_[static_cast<size_t>(cell) + 1]; ++i) {
          const int f = cell_triangles_[static_cast<size_t>(i)];
          if (label >= 0 && !labels_.empty() && labels_[static_cast<size_t>(f)] != label) continue;
          const UvLocation c = closestOnTriangle(f, p);
          if (!best || c.distance < best->distance || (c.distance == best->distance && f < best->triangle)) best = c;
        }
      }
    // Unsearched cells lie beyond the square's sides that are not on the grid border.
    double bound = std::numeric_limits<double>::infinity();
    if (x0 > 0) bound = std::min(bound, p.x() - (origin_.x() + x0 * cell_size_.x()));
    if (x1 < nx_ - 1) bound = std::min(bound, origin_.x() + (x1 + 1) * cell_size_.x() - p.x());
    if (y0 > 0) bound = std::min(bound, p.y() - (origin_.y() + y0 * cell_size_.y()));
    if (y1 < ny_ - 1) bound = std::min(bound, origin_.y() + (y1 + 1) * cell_size_.y() - p.y());
    if (std::isinf(bound)) break;  // every cell searched
    if (best && best->distance < bound) break;
  }
  return best;
}

}  // namespace furrow::mesh
