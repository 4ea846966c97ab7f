#pragma once
// Internal: the UV sampling grid shared by measureUvOverlap and separateUvTiles. A cell counts as
// covered by a triangle when its centre is strictly inside it, so a centre on an edge shared by
// two triangles is counted once at most.

#include "furrow/mesh/types.h"

#include <algorithm>
#include <cmath>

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
  int index(double x, double origin, double size) const {
    const double q = std::floor((x - origin) / size);
    return q >= resolution - 1 ? resolution - 1 : q >= 0 ? static_cast<int>(q) : 0;
  }

  /// The cells the triangles' UV bounding boxes span (what forEachCoveredCell scans), summed;
  /// stops counting once above `budget`, so a caller can refuse the scan before doing it.
  long long boxCells(const Uvs& uvs, const Triangles& triangles, long long budget) const {
    long long total = 0;
    for (Eigen::Index f = 0; f < triangles.rows() && total <= budget; ++f) {
      Eigen::Vector2d tlo = uvs.row(triangles(f, 0)).transpose(), thi = tlo;
      for (int k = 1; k < 3; ++k) {
        tlo = tlo.cwiseMin(uvs.row(triangles(f, k)).transpose());
        thi = thi.cwiseMax(uvs.row(triangles(f, k)).transpose());
      }
      const long long nx = index(thi.x(), lo.x(), cell.x()) - index(tlo.x(), lo.x(), cell.x()) + 1;
      const long long ny = index(thi.y(), lo.y(), cell.y()) - index(tlo.y(), lo.y(), cell.y()) + 1;
      total += nx * ny;
    }
    return total;
  }

  /// Calls visit(cell id = y * resolution + x) for every cell whose centre is strictly inside
  /// triangle (a, b, c); nothing for a zero-area triangle.
  template <class Visit>
  void forEachCoveredCell(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, Visit&& visit) const {
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0) return;
    const Eigen::Vector2d tlo = a.cwiseMin(b).cwiseMin(c), thi = a.cwiseMax(b).cwiseMax(c);
    for (int y = index(tlo.y(), lo.y(), cell.y()); y <= index(thi.y(), lo.y(), cell.y()); ++y)
      for (int x = index(tlo.x(), lo.x(), cell.x()); x <= index(thi.x(), lo.x(), cell.x()); ++x) {
        const Eigen::Vector2d p = lo + Eigen::Vector2d((x + 0.5) * cell.x(), (y + 0.5) * cell.y());
        // Edge functions, signed by the triangle's orientation: inside when none is negative.
        const double e0 = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        const double e1 = ((c - b).x() * (p - b).y() - (c - b).y() * (p - b).x()) / area;
        const double e2 = ((a - c).x() * (p - c).y() - (a - c).y() * (p - c).x()) / area;
        if (e0 <= 0 || e1 <= 0 || e2 <= 0) continue;
        visit(static_cast<long long>(y) * resolution + x);
      }
  }
};

}  // namespace furrow::mesh::detail
