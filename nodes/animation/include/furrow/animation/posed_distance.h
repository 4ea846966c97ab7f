#pragma once
// The posedDistance wrinkle mode's weights (WrinkleMode::PosedDistance).
// Method: docs/method.md#posed-distance-mode
//
// restSpace and skinnedNormal fix each vertex's weight w = phi(x0 / a) taper at bind time, so
// the crease rides the material: posed, its section is phi of the REST distance, and wherever
// linear blend skinning compresses the skin unevenly across the reach (one side of a palm crease
// 1.5x the other) the posed section is not h phi(x / (S a)) for any one S. This mode evaluates
// the profile each frame at the POSED distance instead:
//   x(v) = x0(v) c(v),   c(v) = |posed chord across the line from its foot| / |rest chord|,
//   S    = the posed skin's compression across the line at the foot: the chords from the foot to
//          two anchors a0 either side of it at rest, posed over rest (chords measured across the
//          posed tangent, so skin sliding along the line is not read as stretch),
//   w(v) = [(1 - beta) phi(x / (S a); k) + beta phi(x0 / a; k)] taper,
// a and k = A / a the vertex's rest half-width and reach ratio, beta a smoothstep from 0 at
// x0 = fade_start A to 1 at the region boundary x0 = A, where the region meets skin that does not
// move (so the wrinkle stays continuous there whatever the posed reach is). At rest c = S = 1 and
// w is the bind-time weight; under a uniform compression S across the line, likewise.
// The displacement is along the skinned normal, as skinnedNormal's: p = skin(p0) + h w n_s.
//
// The foot of a vertex and the anchors are surface points (triangle corners and barycentric
// weights), so a frame only blends posed vertex positions: the lines are sampled at bind time
// (wrinkleDeformer: every segment split into pieces of at most half a0), a vertex's foot is
// interpolated between the two samples bracketing it, the posed tangent between theirs. A vertex
// whose nearest site is a line point (a line's end, the outer side of a bend) measures its
// chord to the foot itself, not across the tangent.
//
// Inputs: a PosedDistanceBinding (validatePosedDistanceBinding), the bare skinned positions of
// every vertex (N x 3, row-major). Output: w per wrinkle vertex, in the binding's order.
// Complexity: O(samples + wrinkle vertices) per frame, nothing allocated after the first.
// Threading: pure; one workspace per thread.

#include <array>
#include <vector>

namespace furrow::animation {

/// A point of a mesh: three corner vertices and their barycentric weights (sum 1).
struct SurfacePoint {
  std::array<int, 3> corner{};
  std::array<double, 3> weight{};
};

/// What the mode reads, fixed at bind time. Plain arrays, so that a test can make one by hand.
struct PosedDistanceBinding {
  /// Per line sample: where it is on the mesh, the samples whose posed difference is its tangent,
  /// and its anchors a0 across the line on either side (has_anchor 0: none on that side, e.g.
  /// beyond the UV layout) with their rest chords from the foot (> 0 where present).
  std::vector<SurfacePoint> foot;
  std::vector<int> tangent_from, tangent_to;
  std::array<std::vector<SurfacePoint>, 2> anchor;
  std::array<std::vector<char>, 2> has_anchor;
  std::array<std::vector<double>, 2> anchor_rest_chord;

  /// Per wrinkle vertex, in WrinkleBinding::vertices order: its vertex, the two samples its foot
  /// lies between and the fraction towards the second, whether its site is a line point, its rest
  /// chord from the foot (across the tangent, or to the point), x0, a, k = A / a, the taper and
  /// the bind-time weight phi(x0 / a; k) taper.
  std::vector<int> vertex;
  std::vector<int> sample_first, sample_second;
  std::vector<double> fraction;
  std::vector<char> to_point;
  std::vector<double> rest_chord, rest_distance, half_width, reach_ratio, taper, rest_weight;

  /// The profile fades into the bind-time one from x0 = fade_start * A to the reach (0 < . < 1).
  double fade_start = 0.5;

  int sampleCount() const { return static_cast<int>(foot.size()); }
  int vertexCount() const { return static_cast<int>(vertex.size()); }
  bool empty() const { return vertex.empty() && foot.empty(); }
};

/// Checks sizes, indices in [0, vertex_count) and [0, samples), weights and lengths finite,
/// rest chords of anchors > 0, half-widths > 0, reach ratios > 2, fade_start in (0, 1).
/// Errors: InvalidPoseInput naming the sample or the vertex.
void validatePosedDistanceBinding(const PosedDistanceBinding& binding, int vertex_count);

/// The frame's posed line samples (sized on first use).
struct PosedDistanceWorkspace {
  std::vector<double> foot, tangent;  // 3 per sample: posed position, unit tangent
  std::vector<double> anchor_chord;   // 2 per sample: its anchors' chords across the tangent
};

/// w per wrinkle vertex (binding order) into `weights` (vertexCount() entries) from the bare
/// skinned positions (3 doubles per mesh vertex). A sample with no anchor takes S = 1; a chord
/// of zero rest length keeps x = x0. Deterministic.
void posedDistanceWeights(const PosedDistanceBinding& binding, const double* bare_positions, PosedDistanceWorkspace& work,
                          double* weights);

/// Fills the binding's rest chords (every vertex's rest_chord, every anchor's anchor_rest_chord)
/// from the rest positions (3 doubles per mesh vertex), measured as posedDistanceWeights measures
/// the posed ones, so that at rest c = S = 1 exactly. Needs everything else filled in.
void bindRestChords(PosedDistanceBinding& binding, const double* rest_positions);

}  // namespace furrow::animation
