#pragma once
// Linear blend skinning (LBS) of positions and normals.

#include "furrow/animation/forward_kinematics.h"
#include "furrow/mesh/types.h"

namespace furrow::animation {

/// Inputs (N vertices, J = skinning.size()):
///   rest_positions N x 3 (model units, bind space), rest_normals N x 3 unit or empty (0 rows),
///   joints / weights N x 4 (indices into `skinning`; zero weights are allowed on any index in
///   range), skinning J matrices from skinningMatrices().
/// Outputs: per vertex the blended matrix M = sum_i w_i K(j_i);
///   positions N x 3: M * p;
///   normals N x 3 (only if rest_normals is non-empty): the inverse transpose of M's 3x3 part
///   applied to n, renormalised (computed as the cofactor matrix times sign(det), so a singular
///   blend stays finite); a normal that maps to zero is left at the rest normal.
/// Outputs are resized (no allocation when they already have N rows); they must not alias inputs.
/// Weights are not renormalised: they are assumed to sum to 1 (mesh::validateMesh checks it).
/// Errors: InvalidPoseInput for mismatched row counts or a joint index outside [0, J) (names the
/// vertex and the index). Complexity O(N); no allocation beyond the outputs.
void linearBlendSkinning(const mesh::Positions& rest_positions, const mesh::Normals& rest_normals,
                         const mesh::JointIndices& joints, const mesh::JointWeights& weights, const JointTransforms& skinning,
                         mesh::Positions& positions, mesh::Normals& normals);

}  // namespace furrow::animation
