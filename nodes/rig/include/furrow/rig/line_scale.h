#pragma once
// UV-to-model scale of a wrinkle line on its base mesh.
// Method: docs/method.md#units-and-sigma
//
// A line is drawn in UV, its profile is in model units: sigma = 3-D length / UV length converts
// between them. Each base triangle maps UV to 3-D by an affine map J (3x2); a UV length L in
// direction d becomes |J d| L. The line's sigma is the isotropic scale sqrt(area_3d / area_uv)
// of the triangles it crosses, averaged with the UV length of the line inside each. Anisotropy
// (the largest over the smallest singular value of J, averaged the same way) says how far the
// UV layout is from conformal there: distances across the line are off by up to that factor.
// `along` is the scale along the line itself, |J t| for its UV direction t averaged the same way
// (the lifted line's 3-D length over its UV length): the scale of arc lengths along it, which
// sigma gets wrong by up to sqrt(anisotropy) (on the sample body's inner elbows sigma is 1.39x
// it). (A scale across the line, |J t x J n| / |J t|, sized the hand's regions better but the
// body's worse, where it varies 2-2.6x along a line: measured, not used.)
//
// Inputs:  mesh (positions N x 3, uvs N x 2, triangles F x 3), its UvLocator (built on the same
//          uvs/triangles, labels = UV chart per triangle), the line's UV points (>= 2),
//          `samples_per_segment` points per segment (midpoints of equal sub-segments).
// Outputs: LineScale: sigma and along (model units per UV unit), anisotropy (>= 1), chart (the UV
//          chart every sample lies in).
// Errors:  std::invalid_argument naming the line and point: a sample outside every triangle of
//          the mesh ("outside the UV chart"), samples in different charts (the line crosses a
//          seam), a degenerate (zero-area) triangle under the line.
// Complexity: O(points * samples_per_segment) locator queries.
#include <furrow/mesh/types.h>
#include <furrow/mesh/uv_locator.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace furrow::rig {

struct LineScale {
  double sigma = 1.0;
  double anisotropy = 1.0;
  int chart = -1;
  double along = 1.0;
};

LineScale estimateLineScale(const mesh::TriangleMesh& mesh, const mesh::UvLocator& locator,
                            const std::vector<int>& triangle_chart, const std::string& line_name,
                            const std::vector<Eigen::Vector2d>& points, int samples_per_segment = 16);

}  // namespace furrow::rig
