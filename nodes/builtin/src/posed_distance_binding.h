#pragma once
// Step of wrinkleDeformer's binding: what the posedDistance mode reads
// (furrow/animation/posed_distance.h), from the merged mesh and its lines. Internal header.
//
// Every noded segment of every line is split into pieces of at most half its a0 (3-D rest
// length), up to 4,096 per segment; each sample is located on its group's region triangles in UV,
// its anchors a0 either side across the line on the rest surface (one step along the rest
// binormal through the UV Jacobian of the sample's triangle; none where that falls outside the
// region). A wrinkle vertex's foot comes from the merge's segment and parameter, its rest chord
// from footChords on the rest positions.
#include <furrow/animation/wrinkle_displacement.h>
#include <furrow/merge/merged_mesh.h>
#include <furrow/region/wrinkle_lines.h>

namespace furrow::nodes::detail {

/// binding: bindWrinkles' on `attributes` (its vertices, weights). Fills binding.posed_distance.
/// Errors: InvalidPoseInput from validatePosedDistanceBinding (an internal error if it fires).
void bindPosedDistance(const merge::MergedMesh& merged, const region::LineSet& lines,
                       const animation::WrinkleVertexAttributes& attributes, animation::WrinkleBinding& binding);

}  // namespace furrow::nodes::detail
