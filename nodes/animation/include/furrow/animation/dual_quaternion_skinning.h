#pragma once
// Dual quaternion skinning (DQS, Kavan et al. 2007): blends rigid transforms as unit dual
// quaternions, so a blended offset keeps its length (no LBS "candy wrapper" loss of volume).

#include "furrow/animation/forward_kinematics.h"
#include "furrow/mesh/types.h"

namespace furrow::animation {

/// Inputs and outputs as linearBlendSkinning. Each skinning matrix must be rigid (rotation +
/// translation: orthonormal 3x3 part with det +1 within `rigidity_tolerance`), since a dual
/// quaternion cannot carry scale or shear. Per vertex the influences' quaternions are first
/// brought into the hemisphere of the largest-weight influence (antipodality), blended, and the
/// result normalised; positions and normals are then transformed rigidly by it. A blend that
/// cancels to zero (opposite rotations with equal weights) falls back to the largest influence.
/// Errors: InvalidPoseInput for mismatched shapes, a joint index out of range, or a non-rigid
/// skinning matrix (names the joint and the deviation). Complexity O(N + J).
void dualQuaternionSkinning(const mesh::Positions& rest_positions, const mesh::Normals& rest_normals,
                            const mesh::JointIndices& joints, const mesh::JointWeights& weights, const JointTransforms& skinning,
                            mesh::Positions& positions, mesh::Normals& normals, double rigidity_tolerance = 1e-4);

}  // namespace furrow::animation
