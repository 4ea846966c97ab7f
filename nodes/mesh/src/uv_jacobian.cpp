#include "furrow/mesh/uv_jacobian.h"

#include <Eigen/LU>

#include <cmath>

namespace furrow::mesh {

std::optional<UvJacobian> uvJacobian(const TriangleMesh& mesh, int f) {
  const auto corner = [&](int k) { return mesh.triangles(f, k); };
  Eigen::Matrix2d uv_edges;
  uv_edges.col(0) = (mesh.uvs.row(corner(1)) - mesh.uvs.row(corner(0))).transpose();
  uv_edges.col(1) = (mesh.uvs.row(corner(2)) - mesh.uvs.row(corner(0))).transpose();
  if (!(std::abs(uv_edges.determinant()) >= 1e-300)) return std::nullopt;
  UvJacobian edges;
  edges.col(0) = (mesh.positions.row(corner(1)) - mesh.positions.row(corner(0))).transpose();
  edges.col(1) = (mesh.positions.row(corner(2)) - mesh.positions.row(corner(0))).transpose();
  return UvJacobian(edges * uv_edges.inverse());
}

}  // namespace furrow::mesh
