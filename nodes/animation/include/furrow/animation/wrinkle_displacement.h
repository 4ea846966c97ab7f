#pragma once
// The wrinkle displacement at a pose.
// Method: docs/method.md#displacement-at-a-pose and docs/method.md#wrinkle-modes
//
// A wrinkle vertex v of line l, at rest distance x0 from its site, moves by
//     d(v) = h_l(t) * phi(x0 / a0_l; k_l) * taper(v) * n(v)
// where phi is the normalised profile (furrow::profile::normalizedShape), h_l the line's current
// depth, a0 its rest half-width, k = A / a0 its reach ratio, taper in [0, 1] fades the depth out
// at free line ends and chart clips, and n the rest normal. Only h changes per frame (one depth per
// line, or per depth station along it: vertexDepth), so
// w(v) = phi(x0/a0) * taper is fixed at bind time and d(v) = h_l * u(v) with the per-unit-depth
// displacement u(v) = w(v) n(v) -- exactly the line's glTF morph target (wrinkle_morph_targets.h).
//
// Two modes (both below):
// 1. Rest space, before skinning (WrinkleMode::RestSpace, the default): p = skin(p0 + h u).
//    This is the order glTF applies morph targets (added in bind space, then skinned), so the
//    glTF export (one target per line, weights h(t)) reproduces this mode EXACTLY (to float).
//    Caveat: LBS blends the offset with M = sum w_i K_i, whose rotation part shrinks between
//    joints: at a 90 degree bend with 50/50 weights |M u| = cos(45 deg) |u|, a 29% shallower
//    crease right at the joint (tests/animation measure it); DQS keeps the length.
// 2. Along the skinned normal, after skinning (WrinkleMode::SkinnedNormal): p = skin(p0) + h w n_s
//    with n_s the skinned, renormalised normal: exactly depth h*w, whatever the blend, but glTF
//    cannot express it (a viewer playing the export shows mode 1).
// 3. At the posed distance (WrinkleMode::PosedDistance): as mode 2, but w is evaluated each frame
//    at the vertex's posed distance from its line, with the width the posed skin's own
//    compression across it (posed_distance.h), so the posed section is the profile whatever the
//    blend does within the reach. Needs WrinkleBinding::posed_distance (wrinkleDeformer builds
//    it); glTF cannot express it either.

#include "furrow/animation/posed_distance.h"
#include "furrow/mesh/types.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace furrow::animation {

enum class WrinkleMode { RestSpace, SkinnedNormal, PosedDistance };

/// The modes as wrinkleDeformer's `mode` plug and `furrow eval --mode` spell them, in enum order.
const std::vector<std::string>& wrinkleModeNames();
const std::string& wrinkleModeName(WrinkleMode mode);
/// The mode of one of wrinkleModeNames(). Errors: InvalidPoseInput naming any other name.
WrinkleMode wrinkleModeNamed(const std::string& name);

/// Per-vertex wrinkle attributes, from the region / merge stage. N = vertex count.
struct WrinkleVertexAttributes {
  Eigen::VectorXi line;           ///< N: line id in [0, L), -1 = not a wrinkle vertex
  Eigen::VectorXd rest_distance;  ///< N: x0 >= 0, model units (ignored where line = -1)
  mesh::Normals rest_normal;      ///< N x 3, unit (ignored where line = -1)
  Eigen::VectorXd taper;          ///< N: in [0, 1], end taper times clip fade (see wrinkleTaper)
  /// Depth along the line (optional: all three empty = one depth per line, entry = the line id).
  /// Per vertex the two depth entries it interpolates and the fraction towards the second,
  ///   h(v) = (1 - f) h[depth_first] + f h[depth_second],
  /// e.g. the stations of furrow/region/line_stations.h bracketing the vertex's foot point.
  /// Ignored where line = -1. Entries index bindWrinkles' depth_line.
  Eigen::VectorXi depth_first, depth_second;
  Eigen::VectorXd depth_fraction;
  /// The crease's half-width a at each vertex (model units; optional: empty = its line's a0), so
  /// that lines that meet can share one width at the meeting point (wrinkleDeformer takes it from
  /// furrow/region/meeting_widths.h at the vertex's arc length). The line's reach
  /// A = reach_ratio * a0 stays, so the profile still ends at the region boundary:
  /// w = phi(x0 / a; A / a) * taper. Ignored where line = -1; where a equals the line's a0 the
  /// weight is the same bits as without it.
  Eigen::VectorXd half_width;
};

/// Rest cross-section of one line (model units).
struct WrinkleLineShape {
  double half_width = 0.0;          ///< a0 > 0
  double reach_ratio = 20.0 / 3.0;  ///< k = A / a0 > 2 (default: volume preserving, Eq. 5)
};

/// What a frame needs, computed once at bind time.
struct WrinkleBinding {
  int line_count = 0;
  Eigen::VectorXi line;  ///< N, as the attributes
  /// Per depth entry, its line (a frame passes one depth per entry). One entry per line, in line
  /// order, unless the attributes gave depth along the lines.
  std::vector<int> depth_line;
  Eigen::VectorXi depth_first, depth_second;  ///< N: the entries a vertex interpolates (-1 where line = -1)
  Eigen::VectorXd depth_fraction;             ///< N: f in [0, 1] (0 where line = -1)
  Eigen::VectorXd weight;                     ///< N: w = phi(x0/a0) * taper, 0 where line = -1
  mesh::Displacements unit_displacement;      ///< N x 3: u = w * n (morph target per unit depth)
  mesh::Normals rest_normal;                  ///< N x 3: the attributes' rest normals (0 where line = -1)
  /// N x 3 or empty: change of the unit normal per unit depth, -grad_s(w) (see
  /// computeWrinkleNormalDeltas); the displaced normal is normalize(n + h * delta).
  mesh::Displacements normal_delta;
  std::vector<int> vertices;  ///< the wrinkle vertices (line >= 0), ascending
  /// What WrinkleMode::PosedDistance reads (its vertex order is `vertices`); empty: the mode is
  /// not available for this binding.
  PosedDistanceBinding posed_distance;

  int depthCount() const { return static_cast<int>(depth_line.size()); }
};

/// h(v) = (1 - f) h[first] + f h[second] for a wrinkle vertex v; exactly h[first] when the two
/// are equal (one depth per line, or a line driven uniformly: the same bits as a depth per line).
/// depths: depthCount() entries.
inline double interpolateDepth(double first, double second, double fraction) {
  return first == second ? first : (1.0 - fraction) * first + fraction * second;
}
inline double vertexDepth(const WrinkleBinding& b, const double* depths, int v) {
  return interpolateDepth(depths[b.depth_first[v]], depths[b.depth_second[v]], b.depth_fraction[v]);
}

/// The taper factor: smoothstep(min(1, distance_to_free_end / taper_length)) * clip_fade, so the
/// depth fades to 0 with zero slope at a free end and is untouched beyond the taper length.
/// distance_to_free_end: along the line from the nearest free end (model units, >= 0; pass
/// +infinity for a vertex of a line with no free end); taper_length > 0; clip_fade in [0, 1].
/// Errors: InvalidPoseInput for values out of range or NaN (names the parameter and value).
double wrinkleTaper(double distance_to_free_end, double taper_length, double clip_fade = 1.0);

/// Binds the attributes: w = phi(x0/a; A/a) * taper (phi from furrow::profile; a the vertex's
/// half_width or its line's a0, A = k a0 its line's reach), u = w n.
/// depth_line: per depth entry its line, when the attributes give depth along the lines (empty:
/// one entry per line). A vertex's two entries must belong to its own line.
/// Errors: InvalidPoseInput naming the vertex (line id out of [-1, L), x0 negative or NaN, taper
/// outside [0, 1], normal not unit within 1e-3, depth entries outside [0, E) or of another line,
/// fraction outside [0, 1], half-width not finite, <= 0 or >= A / 2) or the line (a0 <= 0, k <= 2,
/// non-finite); array sizes that disagree.
/// Complexity O(N).
WrinkleBinding bindWrinkles(const WrinkleVertexAttributes& attributes, const std::vector<WrinkleLineShape>& lines,
                            const std::vector<int>& depth_line = {});

/// Fills binding.normal_delta = -grad_s(w) per vertex: the area-weighted mean of the gradients of
/// the piecewise-linear w over the vertex's triangles, projected into its tangent plane. For a
/// height field h w on a flat base the displaced normal is exactly normalize(n - h grad w);
/// curvature terms of order h w / radius are neglected. On a crease line the two sides cancel, so
/// the normal there stays the rest normal (the bisector of the V). Vertices split at a seam see
/// only their own triangles. Errors: InvalidPoseInput for mismatched sizes or bad indices. O(N+F).
void computeWrinkleNormalDeltas(WrinkleBinding& binding, const mesh::Positions& rest_positions, const mesh::Triangles& triangles);

/// Checks a frame's depths: depthCount() entries, finite, >= 0. Throws InvalidPoseInput naming
/// the line (by line_names[l] too when given: L names) and, with depth along the lines, the entry.
void validateWrinkleDepths(const WrinkleBinding& binding, const Eigen::VectorXd& depths,
                           const std::vector<std::string>& line_names = {});

/// Per line, the largest of its depth entries (its deepest point; the line's depth with one entry
/// per line). depths: depthCount() entries (validateWrinkleDepths). O(entries).
Eigen::VectorXd deepestPerLine(const WrinkleBinding& binding, const Eigen::VectorXd& depths);

/// Mode 1 in place, on bind-space data: positions += h u; if normals is non-null and the binding
/// has normal deltas, normals = normalize(n + h delta). Only wrinkle vertices are touched.
/// Errors: validateWrinkleDepths, row counts. Complexity O(wrinkle vertices).
void displaceRestSpace(const WrinkleBinding& binding, const Eigen::VectorXd& depths, mesh::Positions& positions,
                       mesh::Normals* normals = nullptr);

/// Mode 2 in place, on skinned data: positions += h w n_s, n_s = skinned_normals (renormalised
/// here, so any skinned normals will do). Errors as displaceRestSpace. O(wrinkle vertices).
void displaceAlongSkinnedNormals(const WrinkleBinding& binding, const Eigen::VectorXd& depths,
                                 const mesh::Normals& skinned_normals, mesh::Positions& skinned_positions);

}  // namespace furrow::animation
