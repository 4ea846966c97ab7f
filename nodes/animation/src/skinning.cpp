#include "furrow/animation/skinning.h"

#include "furrow/animation/dual_quaternion_skinning.h"
#include "furrow/animation/errors.h"
#include "furrow/animation/linear_blend_skinning.h"

namespace furrow::animation {

mesh::TriangleMesh skinMesh(const mesh::TriangleMesh& rest, const JointTransforms& skinning, const SkinningOptions& options) {
  if (!rest.hasSkin()) throw InvalidPoseInput("skinMesh: the mesh has no skin (joints / weights)");
  mesh::TriangleMesh out = rest;
  if (options.method == SkinningMethod::DualQuaternion)
    dualQuaternionSkinning(rest.positions, rest.normals, rest.joints, rest.weights, skinning, out.positions, out.normals,
                           options.rigidity_tolerance);
  else linearBlendSkinning(rest.positions, rest.normals, rest.joints, rest.weights, skinning, out.positions, out.normals);
  return out;
}

}  // namespace furrow::animation
