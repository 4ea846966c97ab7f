#pragma once
// The UV -> 3-D map of one mesh triangle.
// Method: docs/method.md#units-and-sigma
//
// A triangle maps its UV affinely onto its 3-D plane: x(u) = x0 + J (u - u0) with
// J = E U^-1, E (3 x 2) its 3-D edges and U (2 x 2) its UV edges from corner 0. A UV direction d
// becomes the 3-D direction J d; |J d| is the model length per UV length along d.
//
// Inputs:  mesh (positions N x 3, uvs N x 2, triangles F x 3), a triangle index f in [0, F).
// Outputs: J, or nullopt when the triangle's UV area is zero (|det U| < 1e-300: no map exists).
// Complexity: O(1). Pure.
#include "furrow/mesh/types.h"

#include <Eigen/Core>

#include <optional>

namespace furrow::mesh {

using UvJacobian = Eigen::Matrix<double, 3, 2>;

std::optional<UvJacobian> uvJacobian(const TriangleMesh& mesh, int f);

}  // namespace furrow::mesh
