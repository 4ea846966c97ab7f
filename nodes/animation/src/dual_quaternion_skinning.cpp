#include "furrow/animation/dual_quaternion_skinning.h"

#include "skin_kernels.h"
#include "skin_shapes.h"

#include <vector>

namespace furrow::animation {

void dualQuaternionSkinning(const mesh::Positions& rest_positions, const mesh::Normals& rest_normals,
                            const mesh::JointIndices& joints, const mesh::JointWeights& weights, const JointTransforms& skinning,
                            mesh::Positions& positions, mesh::Normals& normals, double rigidity_tolerance) {
  detail::requireSkinShapes("dual quaternion skinning", rest_positions, rest_normals, joints, weights);
  std::vector<double> dqs(8 * skinning.size());
  for (size_t k = 0; k < skinning.size(); ++k)
    detail::toDualQuaternion(skinning[k], static_cast<int>(k), rigidity_tolerance, dqs.data() + 8 * k);
  const int n = static_cast<int>(rest_positions.rows());
  const bool with_normals = rest_normals.rows() > 0;
  positions.resize(n, 3);
  if (with_normals) normals.resize(n, 3);
  for (int v = 0; v < n; ++v) {
    const int* j = joints.data() + 4 * v;
    detail::requireJointIndices(j, v, skinning.size());
    const detail::RigidBlend b = detail::blendDualQuaternions(dqs.data(), j, weights.data() + 4 * v);
    positions.row(v) = (b.rotation * rest_positions.row(v).transpose() + b.translation).transpose();
    if (with_normals) normals.row(v) = (b.rotation * rest_normals.row(v).transpose()).normalized().transpose();
  }
}

}  // namespace furrow::animation
