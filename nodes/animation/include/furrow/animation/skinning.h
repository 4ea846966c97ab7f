#pragma once
// Skinning of a whole TriangleMesh, LBS or DQS.

#include "furrow/animation/forward_kinematics.h"
#include "furrow/mesh/types.h"

namespace furrow::animation {

enum class SkinningMethod {
  LinearBlend,     ///< linearBlendSkinning: glTF's own method, what every viewer plays
  DualQuaternion,  ///< dualQuaternionSkinning: keeps blended offsets' lengths near bent joints
};

struct SkinningOptions {
  SkinningMethod method = SkinningMethod::LinearBlend;
  double rigidity_tolerance = 1e-4;  ///< DQS only, see dualQuaternionSkinning
};

/// A copy of `rest` (bind pose) with positions and normals skinned by `skinning`; uvs, triangles,
/// joints and weights unchanged. Errors: InvalidPoseInput if the mesh has no skin, else as the
/// chosen kernel. Complexity O(N).
mesh::TriangleMesh skinMesh(const mesh::TriangleMesh& rest, const JointTransforms& skinning, const SkinningOptions& options = {});

}  // namespace furrow::animation
