#pragma once
// glTF morph targets that reproduce the rest-space wrinkle displacement (WrinkleMode::RestSpace).
// Method: docs/method.md#skinning-and-export

#include "furrow/animation/wrinkle_displacement.h"
#include "furrow/mesh/write_mesh.h"

#include <string>
#include <vector>

namespace furrow::animation {

/// The export's channels: groups of depth entries that share one morph target and one weight.
/// Per line, one channel holding all its entries when they have the same depth at every frame
/// (one depth per line, or a uniformly driven line), else one channel per entry. `name` is the
/// line's name (names[l], or "wrinkle_<l>") for a whole line, "<name>@<k>" for its entry k.
struct WrinkleChannel {
  std::string name;
  std::vector<int> entries;  ///< depth entries, ascending; all of one line
};

/// Inputs: the frames' depths (validateWrinkleDepths each), names (L entries or empty).
/// Errors: InvalidPoseInput for invalid depths or a wrong number of names. O(frames x entries).
std::vector<WrinkleChannel> wrinkleChannels(const WrinkleBinding& binding, const std::vector<Eigen::VectorXd>& depths,
                                            const std::vector<std::string>& names = {});

/// One target per channel c: positions = sum over its entries e of B_e(v) u(v), with B_e(v) the
/// vertex's interpolation weight of entry e (1 - f for depth_first, f for depth_second, exactly 1
/// when both are in c), and exactly 0 elsewhere; normals = the same weights times
/// binding.normal_delta (empty if the binding has none). With morph weights = the channel's depth
/// h_c(t) a glTF viewer computes skin(p0 + sum_c h_c u_c) = skin(p0 + h(v) u(v)), what
/// displaceRestSpace + skinning computes (to float precision after export; bit-for-bit in double
/// where a vertex's entries are in one channel). Normals: viewers renormalise n + sum h delta
/// after morphing, the same formula as the evaluator.
/// Errors: InvalidPoseInput for entries outside the binding's. Complexity O(N C) memory (glTF
/// targets are dense; the writer stores them sparse).
std::vector<mesh::MorphTarget> wrinkleMorphTargets(const WrinkleBinding& binding, const std::vector<WrinkleChannel>& channels);

/// The weights track of an animation: frame times (seconds) and one row of depths per frame (the
/// binding's entries); channel c's weight is the depth of its first entry.
/// Errors: InvalidPoseInput for mismatched sizes, non-increasing times or invalid depths.
mesh::MorphWeightTrack wrinkleWeightTrack(const WrinkleBinding& binding, const std::vector<WrinkleChannel>& channels,
                                          const std::vector<double>& times, const std::vector<Eigen::VectorXd>& depths);

}  // namespace furrow::animation
