#include "furrow/mesh/uv_overlap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace furrow::mesh {

UvOverlap measureUvOverlap(const Uvs& uvs, const Triangles& triangles, const UvOverlapOptions& options) {
  const int r = options.resolution;
  if (r < 1 || r > 4096) throw std::invalid_argument("measureUvOverlap: resolution must be in [1, 4096]");
  UvOverlap out;
  if (triangles.rows() == 0) return out;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (triangles(f, k) < 0 || triangles(f, k) >= uvs.rows())
        throw std::invalid_argument("measureUvOverlap: triangle " + std::to_string(f) + " has an index out of range");
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(uvs.row(triangles(f, k)).transpose());
      hi = hi.cwiseMax(uvs.row(triangles(f, k)).transpose());
    }
  // A layout with non-finite UVs or a span that overflows has no meaningful grid: nothing is
  // reported (the reader checks UVs elsewhere; this is a warning's statistic).
  if (!lo.allFinite() || !hi.allFinite() || !(hi - lo).allFinite()) return out;
  const Eigen::Vector2d cell = ((hi - lo) / r).cwiseMax(Eigen::Vector2d::Constant(1e-300));
  std::vector<unsigned char> count(static_cast<size_t>(r) * static_cast<size_t>(r), 0);
  // The cell of x, clamped to the grid in double before the cast (no float-to-int overflow).
  const auto index = [&](double x, double origin, double size) {
    const double q = std::floor((x - origin) / size);
    return q >= r - 1 ? r - 1 : q >= 0 ? static_cast<int>(q) : 0;
  };
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector2d a = uvs.row(triangles(f, 0)), b = uvs.row(triangles(f, 1)), c = uvs.row(triangles(f, 2));
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0) continue;
    const Eigen::Vector2d tlo = a.cwiseMin(b).cwiseMin(c), thi = a.cwiseMax(b).cwiseMax(c);
    for (int y = index(tlo.y(), lo.y(), cell.y()); y <= index(thi.y(), lo.y(), cell.y()); ++y)
      for (int x = index(tlo.x(), lo.x(), cell.x()); x <= index(thi.x(), lo.x(), cell.x()); ++x) {
        const Eigen::Vector2d p = lo + Eigen::Vector2d((x + 0.5) * cell.x(), (y + 0.5) * cell.y());
        // Edge functions, signed by the triangle's orientation: inside when none is negative.
        const double e0 = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        const double e1 = ((c - b).x() * (p - b).y() - (c - b).y() * (p - b).x()) / area;
        const double e2 = ((a - c).x() * (p - c).y() - (a - c).y() * (p - c).x()) / area;
        if (e0 <= 0 || e1 <= 0 || e2 <= 0) continue;  // strict: a centre on a shared edge counts once at most
        unsigned char& n = count[static_cast<size_t>(y) * static_cast<size_t>(r) + static_cast<size_t>(x)];
        n = static_cast<unsigned char>(std::min(2, n + 1));
      }
  }
  for (unsigned char n : count) {
    out.covered_cells += n > 0 ? 1 : 0;
    out.overlapped_cells += n > 1 ? 1 : 0;
  }
  return out;
}

}  // namespace furrow::mesh
