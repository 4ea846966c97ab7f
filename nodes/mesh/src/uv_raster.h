#pragma once
// Internal: the UV sampling grid shared by measureUvOverlap and separateUvTiles. A cell counts as
// covered by a triangle when its centre is strictly inside it, so a centre on an edge shared by
// two triangles is counted once at most.

#include "furrow/mesh/types.h"

#include "grid_cell.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow::mesh::detail {

/// The grid's resolution for a layout of `triangles` triangles: the requested one, or (fit_to_mesh) fewer cells
/// for a small mesh (8 sqrt(F) a side, at least 16), so that sampling follows the mesh's own detail
/// and a mesh of a few triangles does not scan a grid of a quarter of a million cells (what made
/// reading tiny files, and fuzzing the readers, a hundred times slower). The sample hand (2,314
/// triangles) and body (5,126) keep the requested resolution.
inline int gridResolution(int requested, bool fit_to_mesh, Eigen::Index triangles) {
  if (!fit_to_mesh) return requested;
  const double side = std::ceil(8.0 * std::sqrt(static_cast<double>(triangles)));
  return side >= requested ? requested : side <= 16 ? std::min(16, requested) : static_cast<int>(side);
}

struct UvGrid {
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), cell = Eigen::Vector2d::Ones();
  int resolution = 1;

  /// The cell of x along one axis, clamped to the grid in double before the cast.
  int index(double x, double origin, double size) const { return clampedCell(std::floor((x - origin) / size), resolution); }

  /// An upper bound of the cells forEachCoveredCell scans for the triangles, summed: per triangle
  /// its area in cells plus its width in cells plus four per row it spans, at most its bounding
  /// box's cells; stops counting once above `budget`, so a caller can refuse the scan before
  /// doing it.
  long long scannedCells(const Uvs& uvs, const Triangles& triangles, long long budget) const {
    long long total = 0;
    for (Eigen::Index f = 0; f < triangles.rows() && total <= budget; ++f) {
      const Eigen::Vector2d a = uvs.row(triangles(f, 0)).transpose(), b = uvs.row(triangles(f, 1)).transpose(),
                            c = uvs.row(triangles(f, 2)).transpose();
      const Eigen::Vector2d tlo = a.cwiseMin(b).cwiseMin(c), thi = a.cwiseMax(b).cwiseMax(c);
      const long long nx = index(thi.x(), lo.x(), cell.x()) - index(tlo.x(), lo.x(), cell.x()) + 1;
      const long long ny = index(thi.y(), lo.y(), cell.y()) - index(tlo.y(), lo.y(), cell.y()) + 1;
      const double area = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) / (cell.x() * cell.y());
      // The box bounds it too; and is the bound where the area overflows (or is NaN) in doubles.
      const long long box = nx * ny;
      total += area < static_cast<double>(box) ? std::min(box, static_cast<long long>(area) + nx + 4 * ny) : box;
    }
    return total;
  }

  /// Calls visit(cell id = y * resolution + x) for every cell whose centre is strictly inside
  /// triangle (a, b, c); nothing for a zero-area triangle. Row by row: only the cells of the
  /// triangle's span on each row (plus a rounding margin) are tested, so a long thin triangle
  /// costs its rows and cells, not its bounding box (a sliver across the layout scanned the whole
  /// grid, which made reading fuzzed files 10x slower).
  template <class Visit>
  void forEachCoveredCell(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, Visit&& visit) const {
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0) return;
    const Eigen::Vector2d tlo = a.cwiseMin(b).cwiseMin(c), thi = a.cwiseMax(b).cwiseMax(c);
    const int x_lo = index(tlo.x(), lo.x(), cell.x()), x_hi = index(thi.x(), lo.x(), cell.x());
    const Eigen::Vector2d* corners[3] = {&a, &b, &c};
    // The span's rounding error is a few ulps of the coordinates involved; a margin of many more,
    // and one cell, keeps every cell the edge test accepts.
    const double margin = 64 * std::numeric_limits<double>::epsilon() *
                          (std::abs(tlo.x()) + std::abs(thi.x()) + std::abs(lo.x()) + resolution * cell.x());
    for (int y = index(tlo.y(), lo.y(), cell.y()); y <= index(thi.y(), lo.y(), cell.y()); ++y) {
      const double py = lo.y() + (y + 0.5) * cell.y();
      double left = INFINITY, right = -INFINITY;  // where the row's centre line meets the triangle
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector2d &p = *corners[e], &q = *corners[(e + 1) % 3];
        if (!((p.y() <= py && py <= q.y()) || (q.y() <= py && py <= p.y()))) continue;
        const double x = p.y() == q.y() ? p.x() : p.x() + (py - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
        left = std::min({left, x, p.y() == q.y() ? q.x() : x});
        right = std::max({right, x, p.y() == q.y() ? q.x() : x});
      }
      if (!(left <= right)) continue;
      const int x0 = std::max(x_lo, index(left - margin, lo.x(), cell.x()) - 1);
      const int x1 = std::min(x_hi, index(right + margin, lo.x(), cell.x()) + 1);
      // Edge functions, signed by the triangle's orientation: inside when none is negative. In
      // scalars, with the row's and the triangle's terms hoisted into locals: the same arithmetic
      // as the vector form, so the same bits, at a fraction of the cost in instrumented (fuzzing)
      // builds, where every Eigen accessor in this loop was an instrumented call.
      const double ay = py - a.y(), by = py - b.y(), cy = py - c.y();
      const double ax = a.x(), bx = b.x(), cx = c.x(), abx = bx - ax, bcx = cx - bx, cax = ax - cx;
      const double aby = b.y() - a.y(), bcy = c.y() - b.y(), cay = a.y() - c.y(), lox = lo.x(), cellx = cell.x();
      for (int x = x0; x <= x1; ++x) {
        const double px = lox + (x + 0.5) * cellx;
        const double e0 = (abx * ay - aby * (px - ax)) / area;
        const double e1 = (bcx * by - bcy * (px - bx)) / area;
        const double e2 = (cax * cy - cay * (px - cx)) / area;
        if (e0 <= 0 || e1 <= 0 || e2 <= 0) continue;
        visit(static_cast<long long>(y) * resolution + x);
      }
    }
  }
};

}  // namespace furrow::mesh::detail
