#include "furrow/mesh/vertex_normals.h"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

namespace furrow::mesh {

VertexNormalsResult computeAreaWeightedNormals(const Positions& positions, const Triangles& triangles) {
  const int n = static_cast<int>(positions.rows());
  VertexNormalsResult result;
  result.normals = Normals::Zero(n, 3);
  for (int f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (triangles(f, k) < 0 || triangles(f, k) >= n)
        throw std::invalid_argument("computeAreaWeightedNormals: triangle " + std::to_string(f) + " has vertex index " +
                                    std::to_string(triangles(f, k)) + " outside [0, " + std::to_string(n) + ")");
    const Eigen::Vector3d a = positions.row(triangles(f, 0)), b = positions.row(triangles(f, 1)),
                          c = positions.row(triangles(f, 2));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) result.normals.row(triangles(f, k)) += area_normal.transpose();
  }
  for (int v = 0; v < n; ++v) {
    const double len = result.normals.row(v).norm();
    if (len > 0 && std::isfinite(len)) {
      result.normals.row(v) /= len;
    } else {
      result.normals.row(v) << 0, 0, 1;
      result.fallback_vertices.push_back(v);
    }
  }
  return result;
}

}  // namespace furrow::mesh
