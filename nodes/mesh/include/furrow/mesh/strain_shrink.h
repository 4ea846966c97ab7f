#pragma once
// The strain driver's kernel (docs/method.md#strain-driver): the skin shrink ratio S across each
// wrinkle line measured on a deformed copy of the base mesh, instead of from a joint's bend.
//
// At a sample x of a line, with the line's unit tangent t (UV) mapped to the rest surface through
// the UV -> 3-D Jacobian of the rest triangle containing x (t3 = J t, normalised):
//   for every rest triangle i of the neighbourhood N(x) (below), d_i is the unit vector of the
//   triangle's plane perpendicular to t3 (t3 projected into the plane, then turned by 90 degrees
//   about the triangle's normal), F_i the triangle's deformation gradient (rest -> deformed, in
//   its own plane), and
//     S_raw(x) = sum_i A_i |F_i d_i| / sum_i A_i           (A_i the rest area of triangle i).
//   So S is the stretch of the skin ACROSS the line in the rest 3-D metric (model units, not UV):
//   S < 1 compressed, S > 1 stretched, S = 1 at rest; a stretch along the line (F t3 = k t3)
//   leaves it unchanged. For an affine deformation of a flat sheet S_raw is exact to round-off.
//   t3 is transported into the neighbour triangles by projection (not through each triangle's
//   own Jacobian) so that a neighbourhood crossing a UV seam stays consistent.
// Neighbourhood N(x): the rest triangles reachable from the containing triangle through shared
//   (welded: seams do not stop it) vertices whose centroid lies within `neighbourhood * reach`
//   of x in rest 3-D; the containing triangle always belongs to it. Zero-area rest triangles and
//   triangles whose plane is perpendicular to t3 do not count.
// Sampling: every line point is a sample; each segment is subdivided so that samples are at
//   most `sample_spacing * reach` apart (rest 3-D chord). Tangent: the segment's direction; at an
//   interior line point the mean of its two unit segment directions.
// Smoothing along the line: S(x_k) = sum_j w_kj S_raw(x_j) / sum_j w_kj with the triangle kernel
//   w_kj = max(0, 1 - |s_j - s_k| / (smoothing * reach)) ds_j (s: rest arc length, ds_j the
//   sample's share of it); smoothing = 0 keeps S_raw.
// Per line: shrink = sum_k ds_k S(x_k) / sum_k ds_k, the arc-length mean (a line has one depth).
//
// Two steps, because the neighbourhoods depend only on the rest mesh and the lines:
//   bindStrainShrink  (once per rest mesh / line set): samples, neighbourhoods, d_i per triangle;
//   measureStrainShrink (per frame): O(sum of neighbourhood sizes), no allocation beyond outputs.
//
// Inputs: rest TriangleMesh (positions, uvs, triangles; normals and skin unused), the lines (UV
//   polylines of >= 2 points with their reach in model units and the triangle label - e.g. UV
//   chart - they lie in), triangle_label (F labels, or empty when every line has label -1),
//   options; per frame the deformed positions N x 3 over the rest mesh's topology.
// Outputs: StrainShrinkBinding; per line LineStrainShrink (per sample and per line point values,
//   the line's mean).
// Errors (std::invalid_argument, naming the line (name and index) and the sample / point at fault):
//   a rest mesh without UVs or with a non-finite position, a bad triangle index; triangle_label
//   of the wrong size; a line with < 2 points or a non-finite point; reach, neighbourhood,
//   sample_spacing not finite or <= 0, smoothing < 0; a sample with no triangle of its label (a
//   sample off its chart is projected onto the nearest triangle of the chart, as wrinkleLines
//   lifts its points); a sample whose neighbourhood has no usable triangle. Per frame: deformed
//   positions with another row count or a non-finite row (vertex named); S = 0 at a sample (the
//   skin across the line collapsed to a point).
// Determinism: no hashing on the result path; the same inputs give bit-identical outputs.
// Threading: pure functions; a binding is immutable and may be measured from several threads.
#include "furrow/mesh/types.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace furrow::mesh {

struct StrainLine {
  std::vector<Eigen::Vector2d> points;  ///< the line in UV (glTF convention), >= 2 points
  double reach = 0;                     ///< model units > 0: the line's reach A (region::reachModel)
  int label = -1;                       ///< triangle label the line lies in (UV chart); -1 = any
  std::string name;                     ///< for messages; empty = "#index"
};

struct StrainShrinkOptions {
  double neighbourhood = 1.0;   ///< radius of N(x) as a multiple of the line's reach (> 0)
  double sample_spacing = 0.5;  ///< largest gap between samples as a multiple of the reach (> 0)
  double smoothing = 1.0;       ///< half-width of the smoothing kernel as a multiple of the reach (>= 0)
  double weld_tolerance = -1;   ///< model units; < 0 = defaultWeldTolerance(rest positions)
};

/// One triangle of a sample's neighbourhood: d_i written in the rest edges e1 = x1 - x0,
/// e2 = x2 - x0 (d_i = alpha e1 + beta e2), so that F_i d_i = alpha e1' + beta e2'.
struct StrainStencilEntry {
  int triangle = -1;
  double weight = 0;  ///< A_i / sum A (sums to 1 over the sample)
  double alpha = 0, beta = 0;
};

struct StrainSample {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  Eigen::Vector3d rest_position = Eigen::Vector3d::Zero();  ///< on the rest mesh, model units
  Eigen::Vector3d rest_across = Eigen::Vector3d::Zero();    ///< d at the containing triangle (unit)
  double arc = 0;                                           ///< rest arc length s from the line's first point (model units)
  double arc_share = 0;                                     ///< ds: half the rest length of the sample's adjacent intervals
  int point = -1;                                           ///< index of the line point this sample is, or -1 (a subdivision)
  int triangle = -1;                                        ///< containing rest triangle
  std::vector<StrainStencilEntry> stencil;                  ///< N(x), in increasing triangle index
};

struct StrainLineBinding {
  std::string name;                   ///< StrainLine::name
  std::vector<StrainSample> samples;  ///< in line order
  std::vector<int> point_sample;      ///< per line point, its sample index
  double smoothing_width = 0;         ///< smoothing * reach (model units; 0 = no smoothing)
};

struct StrainShrinkBinding {
  int vertex_count = 0;
  Triangles triangles;  ///< the rest topology (deformed meshes must share it)
  std::vector<StrainLineBinding> lines;
};

struct LineStrainShrink {
  std::vector<double> sample_raw;     ///< S_raw per sample
  std::vector<double> sample_shrink;  ///< S per sample, smoothed along the line
  std::vector<double> point_shrink;   ///< S at each line point (its sample's smoothed value)
  double shrink = 1;                  ///< arc-length mean of sample_shrink
};

/// Samples the lines on the rest mesh and gathers each sample's neighbourhood.
/// Complexity: O(N + F) for the welding and the UV locator, plus O(|N(x)|) per sample.
StrainShrinkBinding bindStrainShrink(const TriangleMesh& rest, const std::vector<StrainLine>& lines,
                                     const std::vector<int>& triangle_label = {}, const StrainShrinkOptions& options = {});

/// S per sample, per line point and per line for one deformed pose of the rest mesh.
std::vector<LineStrainShrink> measureStrainShrink(const StrainShrinkBinding& binding, const Positions& deformed);

/// Both steps at once (tests, one-off measures).
std::vector<LineStrainShrink> strainShrinkRatios(const TriangleMesh& rest, const Positions& deformed,
                                                 const std::vector<StrainLine>& lines,
                                                 const std::vector<int>& triangle_label = {},
                                                 const StrainShrinkOptions& options = {});

}  // namespace furrow::mesh
