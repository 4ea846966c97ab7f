#pragma once
// Internal: the cell index of a grid coordinate, shared by the UV raster (uv_raster.h) and the UV
// locator.

namespace furrow::mesh::detail {

/// floor(t) clamped to [0, n - 1], compared in double before the cast: t may be far outside the
/// grid (a query point far from the layout, a UV of 1e30), where casting first is undefined
/// behaviour. NaN gives 0.
inline int clampedCell(double t, int n) { return t >= n - 1 ? n - 1 : t >= 0 ? static_cast<int>(t) : 0; }

}  // namespace furrow::mesh::detail
