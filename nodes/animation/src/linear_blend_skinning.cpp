#include "furrow/animation/linear_blend_skinning.h"

#include "skin_kernels.h"
#include "skin_shapes.h"

namespace furrow::animation {

void linearBlendSkinning(const mesh::Positions& rest_positions, const mesh::Normals& rest_normals,
                         const mesh::JointIndices& joints, const mesh::JointWeights& weights, const JointTransforms& skinning,
                         mesh::Positions& positions, mesh::Normals& normals) {
  detail::requireSkinShapes("linear blend skinning", rest_positions, rest_normals, joints, weights);
  const int n = static_cast<int>(rest_positions.rows());
  const bool with_normals = rest_normals.rows() > 0;
  positions.resize(n, 3);
  if (with_normals) normals.resize(n, 3);
  Eigen::Matrix4d m;
  for (int v = 0; v < n; ++v) {
    const int* j = joints.data() + 4 * v;
    detail::requireJointIndices(j, v, skinning.size());
    detail::blendMatrices(skinning, j, weights.data() + 4 * v, m);
    positions.row(v) = detail::transformPoint(m, rest_positions.row(v).transpose()).transpose();
    if (with_normals) {
      const Eigen::Vector3d n0 = rest_normals.row(v).transpose();
      normals.row(v) = detail::transformNormal(m, n0, n0).transpose();
    }
  }
}

}  // namespace furrow::animation
