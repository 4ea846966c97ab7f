#pragma once
// glTF morph targets that reproduce the rest-space wrinkle displacement (WrinkleMode::RestSpace).
// Method: docs/method.md#skinning-and-export

#include "furrow/animation/wrinkle_displacement.h"
#include "furrow/mesh/write_mesh.h"

#include <string>
#include <vector>

namespace furrow::animation {

/// One target per line l: positions = u(v) = phi(x0/a0) * taper * n(v) for the vertices of line
/// l and exactly 0 elsewhere; normals = binding.normal_delta on those vertices (empty if the
/// binding has none). With morph weights w_l = h_l(t) a glTF viewer computes
/// skin(p0 + sum_l h_l u_l), which is bit-for-bit what displaceRestSpace + skinning computes in
/// double (each vertex has one non-zero target); positions to float precision after export.
/// Normals: viewers renormalise n + sum h delta after morphing, the same formula as the
/// evaluator. A line whose depth varies along it would need one target per segment; the
/// per-line depth here is uniform.
/// Inputs: names (L entries, or empty for "wrinkle_<l>"). Errors: InvalidPoseInput if names has
/// the wrong size. Complexity O(N L) memory (glTF targets are dense).
std::vector<mesh::MorphTarget> wrinkleMorphTargets(const WrinkleBinding& binding,
                                                   const std::vector<std::string>& names = {});

/// The weights track of an animation: frame times (seconds) and one row of depths per frame.
/// Errors: InvalidPoseInput for mismatched sizes, non-increasing times or invalid depths.
mesh::MorphWeightTrack wrinkleWeightTrack(const WrinkleBinding& binding, const std::vector<double>& times,
                                          const std::vector<Eigen::VectorXd>& depths);

}  // namespace furrow::animation
