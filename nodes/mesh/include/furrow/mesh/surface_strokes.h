#pragma once
// Surface strokes -> UV polylines: 3-D polylines drawn on or near the REST base mesh (model
// space; what a DCC's surface-snapped curve or annotation stroke gives) become UV polylines, the
// form wrinkle lines are authored in (region/wrinkle_lines.h).
//
// Per stroke point: the closest point on the mesh's 3-D triangles (an AABB tree over them, built
// once), its UV by barycentric interpolation of that triangle's corner UVs, and its distance to
// the surface. Widths are not touched: a line's a0 / h0 / reach are model units already, and the
// wrinkleLines node measures each line's UV-to-model scale sigma on the mesh itself
// (rig/line_scale.h: sqrt(area_3d / area_uv) of the triangles under the line, isotropic). The
// stroke's own scale (3-D length of its closest-point polyline over its UV length, the scale
// ALONG the line) is reported here as a cross-check, not used: widths are measured across the
// line. Measured on the sample hand (tests/cli/lines_cli_test.sh's strokes): wrist 0.304 along
// vs 0.348 isotropic, back of the hand 0.290 vs 0.276 (5-13 %, the UV layout's anisotropy).
//
// Not handled (issue 14 item 2): strokes across a UV seam. A stroke whose consecutive points fall
// in different UV charts, or jump across a seam of one chart (the procedural finger's side chart
// meets itself at u = 0 / 1), is refused naming the stroke and the point.
//
// Threading: a SurfaceProjector is immutable after construction; const queries are safe from
// several threads. Determinism: same mesh and strokes, bit-identical results (ties between
// triangles at the same distance are broken by chart, then by triangle index; see closest()).

#include "furrow/mesh/types.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"

#include <Eigen/Core>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace furrow::mesh {

/// A 3-D polyline in the base mesh's model space.
struct SurfaceStroke {
  std::string name;                     ///< names the stroke in errors ("" = by index only)
  std::vector<Eigen::Vector3d> points;  ///< >= 2 points, model units
};

struct SurfaceStrokeOptions {
  /// Largest distance (model units) of a stroke point from the surface; a farther point refuses
  /// its stroke. <= 0 (default) = max_distance_fraction x the mesh's bounding-box diagonal.
  double max_distance = 0;
  /// Default of max_distance, as a fraction of the bounding-box diagonal: 1/100 (2.3 mm on the
  /// 0.23 m sample hand, about twice its creases' a0: a stroke snapped to the surface is within
  /// float rounding of it, one drawn in the air beside it is not).
  double max_distance_fraction = 0.01;
  /// A seam jump inside one chart: consecutive points whose UV step, times the larger local scale
  /// sqrt(area_3d / area_uv) of their two triangles, is more than seam_jump_ratio times their 3-D
  /// distance (plus 1e-9 of the diagonal). On one side of a seam the ratio is at most the UV
  /// layout's anisotropy times the arc/chord ratio of the surface between the points (1.57 for two
  /// points half a cylinder apart); across a seam it is about the chart's width over the step.
  /// Default 4. Must be > 1.
  double seam_jump_ratio = 4.0;
};

/// The closest surface point of one query point.
struct SurfacePoint {
  int triangle = -1;                                      ///< index into the mesh's triangles
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();  ///< weights of corners 0,1,2; in [0, 1], sum 1
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     ///< the closest point, model units
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();           ///< barycentric interpolation of the corner UVs
  double distance = 0;                                    ///< |query - position|, model units
  int chart = -1;                                         ///< UvCharts::triangle_chart of the triangle
};

/// A stroke mapped onto the surface.
struct StrokeOnSurface {
  std::string name;
  /// One per stroke point, same order, plus, where the straight UV segment between two would leave
  /// their chart (its border bends between them), the 3-D segment's midpoints snapped to the
  /// surface (recursively, at most SurfaceProjector::kMaxChartSplits deep), so the UV polyline
  /// stays in its chart and follows the stroke on the surface.
  std::vector<SurfacePoint> points;
  int chart = -1;           ///< the UV chart every point lies in
  double max_distance = 0;  ///< largest point distance to the surface, model units
  double length_3d = 0;     ///< length of the closest-point polyline, model units
  double length_uv = 0;     ///< length of the UV polyline
  double scale() const { return length_uv > 0 ? length_3d / length_uv : 0; }  ///< model units per UV unit
  std::vector<Eigen::Vector2d> uvPoints() const;
};

/// Bad stroke. what() names the stroke (index and name), the point (index and coordinates) and
/// the distance or chart at fault.
struct StrokeError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Closest-point queries on one mesh. Reads positions, uvs, triangles (copied in: the projector
/// does not refer to `mesh` afterwards). Triangles of zero 3-D area are skipped (never returned).
/// Errors: std::invalid_argument if the mesh has no triangle of non-zero area, lacks UVs, or has
/// an out-of-range index / non-finite coordinate (computeUvCharts' checks).
/// Complexity: build O(F log F); a query O(log F) expected.
class SurfaceProjector {
 public:
  explicit SurfaceProjector(const TriangleMesh& mesh, const UvChartOptions& chart_options = {});
  ~SurfaceProjector();
  SurfaceProjector(const SurfaceProjector&) = delete;
  SurfaceProjector& operator=(const SurfaceProjector&) = delete;

  /// The closest surface point of `query` (finite). Ties (triangles within 1e-12 of the diagonal
  /// of the smallest distance: the query is closest to a shared edge or vertex) go, when
  /// `previous` is given, to a triangle of previous->chart, then to the UV nearest previous->uv;
  /// then to the smallest triangle index. So a stroke running along a seam stays on the side of
  /// the seam it started on.
  SurfacePoint closest(const Eigen::Vector3d& query, const SurfacePoint* previous = nullptr) const;

  /// Maps one stroke (`index` names it in errors). Errors (StrokeError): fewer than 2 points, a
  /// non-finite coordinate, a point farther than the distance limit from the surface (its
  /// distance and the limit given), consecutive points in different charts or across a seam of
  /// one chart (see SurfaceStrokeOptions::seam_jump_ratio), a segment whose UV chord leaves the
  /// chart through another chart or after kMaxChartSplits halvings, all points on one surface point;
  /// invalid options (std::invalid_argument).
  StrokeOnSurface map(const SurfaceStroke& stroke, int index, const SurfaceStrokeOptions& options = {}) const;

  /// The distance limit `options` gives on this mesh (model units).
  double distanceLimit(const SurfaceStrokeOptions& options) const;
  double boundingBoxDiagonal() const;
  const UvCharts& charts() const;

  /// Halvings of one stroke segment whose UV chord leaves its chart before the stroke is refused.
  static constexpr int kMaxChartSplits = 12;

 private:
  void followChart(const SurfaceStroke& stroke, int index, size_t k, const SurfacePoint& from, const SurfacePoint& to, int depth,
                   std::vector<SurfacePoint>& out) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Every stroke mapped with one projector, in order; the first bad stroke throws (StrokeError).
std::vector<StrokeOnSurface> mapStrokesToUv(const TriangleMesh& mesh, const std::vector<SurfaceStroke>& strokes,
                                            const SurfaceStrokeOptions& options = {});

/// The 3-D point of a UV point on `mesh` (rest positions): the UV triangle of `chart` nearest to
/// it (UvLocator::nearest, so a point a rounding error outside its chart still lifts), then the
/// same barycentric weights on the 3-D corners. The inverse of the mapping above on one chart.
/// `locator` must be built on mesh.uvs / mesh.triangles with triangle labels = charts.
/// Errors: std::invalid_argument naming `what` if no triangle has that chart label.
Eigen::Vector3d liftUvPoint(const TriangleMesh& mesh, const UvLocator& locator, const Eigen::Vector2d& uv, int chart,
                            const std::string& what);

}  // namespace furrow::mesh
