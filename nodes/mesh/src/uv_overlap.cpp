#include "furrow/mesh/uv_overlap.h"

#include "uv_raster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace furrow::mesh {

UvOverlap measureUvOverlap(const Uvs& uvs, const Triangles& triangles, const UvOverlapOptions& options) {
  if (options.resolution < 1 || options.resolution > 4096)
    throw std::invalid_argument("measureUvOverlap: resolution must be in [1, 4096]");
  const int r = detail::gridResolution(options.resolution, options.fit_to_mesh, triangles.rows());
  if (options.max_scanned_grids < 1 || options.max_scanned_grids > 4096)
    throw std::invalid_argument("measureUvOverlap: max_scanned_grids must be in [1, 4096]");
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
  detail::UvGrid grid;
  grid.lo = lo;
  grid.cell = ((hi - lo) / r).cwiseMax(Eigen::Vector2d::Constant(1e-300));
  grid.resolution = r;
  const long long budget = static_cast<long long>(options.max_scanned_grids) * r * r;
  if (grid.scannedCells(uvs, triangles, budget) > budget) {
    out.measured = false;
    return out;
  }
  std::vector<unsigned char> count(static_cast<size_t>(r) * static_cast<size_t>(r), 0);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    grid.forEachCoveredCell(uvs.row(triangles(f, 0)).transpose(), uvs.row(triangles(f, 1)).transpose(),
                            uvs.row(triangles(f, 2)).transpose(), [&](long long id) {
                              unsigned char& n = count[static_cast<size_t>(id)];
                              n = static_cast<unsigned char>(std::min(2, n + 1));
                            });
  for (unsigned char n : count) {
    out.covered_cells += n > 0 ? 1 : 0;
    out.overlapped_cells += n > 1 ? 1 : 0;
  }
  return out;
}

}  // namespace furrow::mesh
