#pragma once
// Lifting a UV point to 3-D from the base triangle that contains it: position on a PN triangle
// (or the flat triangle), interpolated normal and interpolated skin weights.
// Method: docs/method.md#smooth-lift
#include "furrow/mesh/types.h"

#include <Eigen/Core>

#include <array>

namespace furrow::merge {

// Cubic PN triangle (Vlachos, Peters, Boyd, Mitchell 2001) through corners p[0..2] with unit
// normals n[0..2], at barycentric coordinates b (b sums to 1). Interpolates the corners exactly,
// its edge curves depend only on that edge's two corners, so neighbouring patches meet; equals
// the flat triangle when every corner normal is the face normal. O(1).
Eigen::Vector3d pnTrianglePoint(const std::array<Eigen::Vector3d, 3>& p,
                                const std::array<Eigen::Vector3d, 3>& n, const Eigen::Vector3d& b);

// Barycentric blend of the corner normals, renormalised; the face normal if the blend vanishes.
Eigen::Vector3d blendNormal(const std::array<Eigen::Vector3d, 3>& p,
                            const std::array<Eigen::Vector3d, 3>& n, const Eigen::Vector3d& b);

struct SkinInfluences {
  std::array<int, 4> joints{0, 0, 0, 0};
  std::array<double, 4> weights{0, 0, 0, 0};  // descending, sum 1; unused slots joint 0, weight 0
};

// Skin of a point inside triangle `triangle` of `mesh` (which must have a skin): the corners'
// influences weighted by b (clamped to >= 0 and renormalised), summed per joint, the 4 largest
// kept (ties: smaller joint index first), renormalised to sum 1, as glTF wants.
// Errors: std::invalid_argument if the blended weights are all zero or not finite.
SkinInfluences blendSkin(const mesh::TriangleMesh& mesh, int triangle, const Eigen::Vector3d& b);

}  // namespace furrow::merge
