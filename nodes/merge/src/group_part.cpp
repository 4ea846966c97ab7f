#include "group_part.h"

#include "merge_validate.h"

#include "furrow/merge/skin_distance.h"
#include "furrow/merge/surface_lift.h"
#include "furrow/mesh/uv_jacobian.h"

#include <algorithm>
#include <cmath>

namespace furrow::merge {

using namespace detail;

namespace {

double medianLength(const Eigen::MatrixXd& uv, const std::vector<Edge>& edges) {
  std::vector<double> len;
  for (const Edge& e : edges) len.push_back((uv.row(e[0]) - uv.row(e[1])).norm());
  std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
  return len[len.size() / 2];
}

// UV arc length at each point of a line.
std::vector<double> cumulativeLength(const region::WrinkleLine& line) {
  std::vector<double> cumulative{0.0};
  for (size_t i = 1; i < line.points.size(); ++i)
    cumulative.push_back(cumulative.back() + (line.points[i] - line.points[i - 1]).norm());
  return cumulative;
}

// What step 6 reads for every vertex of a group.
struct LiftInputs {
  const mesh::TriangleMesh& base;
  const MergeBaseIndex& index;
  int chart;  // the group's UV chart
  const region::RegionMesh& rm;
  const region::LineSet& lines;
  std::vector<std::vector<double>> cumulative;  // per line of the group: UV arc length at its points
  SegmentGrid fade_grid;                        // the clip edges
  const MergeOptions& options;
};

// The base triangle of the group's chart under UV point `uv` (the nearest one for a clipped
// vertex past the chart's edge).
mesh::UvLocation locateInChart(const LiftInputs& in, const Eigen::Vector2d& uv) {
  std::optional<mesh::UvLocation> loc = in.index.locator.locate(uv, in.chart);
  return loc ? *loc : *in.index.locator.nearest(uv, in.chart);
}

// The point of the lifted rest surface (PN weight `pn`) over UV point `uv`.
Eigen::Vector3d liftedPoint(const LiftInputs& in, const Eigen::Vector2d& uv, double pn) {
  const mesh::UvLocation loc = locateInChart(in, uv);
  std::array<Eigen::Vector3d, 3> p, n;
  for (int c = 0; c < 3; ++c) {
    p[static_cast<size_t>(c)] = in.base.positions.row(in.base.triangles(loc.triangle, c)).transpose();
    n[static_cast<size_t>(c)] = in.base.normals.row(in.base.triangles(loc.triangle, c)).transpose();
  }
  return fadedPnPoint(p, n, loc.barycentric, pn);
}

// Step 6, x0 on the rest skin (skin_distance.h), on the surface the vertices are lifted onto:
// the length of the lifted UV segment from the vertex's foot on its line to the vertex (kSkinSteps
// chords), times the part of it across the line (skinOffsetLength over |J offset|, J the base
// triangles' UV -> 3-D maps averaged at the chords' midpoints), which removes a shear's share.
constexpr int kSkinSteps = 4;
double skinDistance(const LiftInputs& in, const region::NearestSite& site, const region::WrinkleLine& line,
                    const Eigen::Vector2d& uv, double pn) {
  const Eigen::Vector2d offset = uv - site.foot;
  if (offset.squaredNorm() == 0) return 0.0;
  Eigen::Matrix<double, 3, 2> jacobian = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector3d previous = liftedPoint(in, site.foot, pn);
  double path = 0;
  for (int j = 1; j <= kSkinSteps; ++j) {
    const Eigen::Vector3d next = liftedPoint(in, site.foot + static_cast<double>(j) / kSkinSteps * offset, pn);
    path += (next - previous).norm(), previous = next;
    const int mid = locateInChart(in, site.foot + (j - 0.5) / kSkinSteps * offset).triangle;
    jacobian += *mesh::uvJacobian(in.base, mid) / kSkinSteps;  // the locator skips zero UV areas
  }
  const double chord = (jacobian * offset).norm();
  if (site.isEndpoint() || !(chord > 0)) return path;
  const size_t s = static_cast<size_t>(site.segment);
  const Eigen::Vector2d tangent = line.points[s + 1] - line.points[s];
  return path * skinOffsetLength(jacobian, offset, &tangent) / chord;
}

// Step 6 for one kept region vertex i, into row k of the part: position on the original base
// triangle under its UV, normal, skin and wrinkle attributes.
void liftVertex(const LiftInputs& in, long i, const mesh::UvLocation& loc, long k, MergeGroupPart& part) {
  const mesh::TriangleMesh& base = in.base;
  const region::RegionMesh& rm = in.rm;
  std::array<Eigen::Vector3d, 3> p, nn;
  for (int c = 0; c < 3; ++c) {
    p[static_cast<size_t>(c)] = base.positions.row(base.triangles(loc.triangle, c)).transpose();
    nn[static_cast<size_t>(c)] = base.normals.row(base.triangles(loc.triangle, c)).transpose();
  }
  const Eigen::Vector3d& b = loc.barycentric;
  const region::NearestSite& site = rm.site[static_cast<size_t>(i)];
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(site.line)];
  const double reach = region::reachModel(line);
  // Distance to the region boundary: to the reach of the nearest line, or to a clip edge.
  const Eigen::Vector2d uv = rm.uv.row(i).transpose();
  const double to_clip = pointDistance(in.fade_grid, uv, reach / line.sigma);
  const double to_boundary = std::min(reach - rm.distance_model(i), to_clip * line.sigma);
  const double pn_weight = in.options.lift == LiftMode::PnTriangles ? pnLiftWeight(to_boundary, reach) : 0.0;
  mesh::TriangleMesh& m = part.lifted;
  m.positions.row(k) = fadedPnPoint(p, nn, b, pn_weight).transpose();
  m.normals.row(k) = blendNormal(p, nn, b).transpose();
  m.uvs.row(k) = rm.uv.row(i);
  if (base.hasSkin()) {
    const SkinInfluences s = blendSkin(base, loc.triangle, b);
    for (int c = 0; c < 4; ++c) m.joints(k, c) = s.joints[static_cast<size_t>(c)], m.weights(k, c) = s.weights[static_cast<size_t>(c)];
  }
  WrinkleAttributes& wa = part.wrinkle;
  const size_t o = static_cast<size_t>(k);
  wa.line[o] = site.line, wa.segment[o] = site.segment, wa.t[o] = site.t, wa.endpoint[o] = site.vertex;
  const double x_uv = rm.distance_model(i);
  wa.distance(k) = in.options.profile_distance == ProfileDistance::Skin
                       ? profileDistance(x_uv, skinDistance(in, site, line, uv, pn_weight), line.a0, reach)
                       : x_uv;
  const auto& cum = in.cumulative[static_cast<size_t>(site.line)];
  if (site.segment >= 0 && static_cast<size_t>(site.segment) + 1 < cum.size()) {
    const size_t s = static_cast<size_t>(site.segment);
    wa.arc_length(k) = (cum[s] + site.t * (cum[s + 1] - cum[s])) * line.sigma;
  }
  const double fade_uv = (in.options.clip_fade_length > 0 ? in.options.clip_fade_length : reach) / line.sigma;
  const double d = pointDistance(in.fade_grid, uv, fade_uv);
  const double s = std::isfinite(d) ? std::min(d / fade_uv, 1.0) : 1.0;
  wa.clip_fade(k) = s * s * (3.0 - 2.0 * s);
}

// Step 6 for every kept vertex of the part.
void liftGroup(const mesh::TriangleMesh& base, const MergeBaseIndex& index, const region::RegionMesh& rm,
               const region::LineSet& lines, const MergeOptions& options, MergeGroupPart& part) {
  const GroupWork& w = part.work;
  for (size_t i = 0; i < w.keep_vertex.size(); ++i)
    if (w.keep_vertex[i]) part.kept.push_back(static_cast<int>(i));
  const long nk = static_cast<long>(part.kept.size());
  mesh::TriangleMesh& m = part.lifted;
  m.positions.resize(nk, 3), m.normals.resize(nk, 3), m.uvs.resize(nk, 2);
  if (base.hasSkin()) m.joints.resize(nk, 4), m.weights.resize(nk, 4);
  WrinkleAttributes& wa = part.wrinkle;
  wa.line.assign(static_cast<size_t>(nk), -1), wa.segment.assign(static_cast<size_t>(nk), -1);
  wa.t.assign(static_cast<size_t>(nk), 0.0), wa.endpoint.assign(static_cast<size_t>(nk), -1);
  wa.distance = Eigen::VectorXd::Zero(nk), wa.arc_length = Eigen::VectorXd::Zero(nk), wa.clip_fade = Eigen::VectorXd::Zero(nk);
  std::vector<std::vector<double>> cumulative(lines.lines.size());
  for (const region::NearestSite& site : rm.site)  // the lines of the group's sites, once each
    if (cumulative[static_cast<size_t>(site.line)].empty())
      cumulative[static_cast<size_t>(site.line)] = cumulativeLength(lines.lines[static_cast<size_t>(site.line)]);
  std::vector<Segment2> exposed;
  for (const Edge& e : w.exposed) exposed.push_back({rm.uv.row(e[0]).transpose(), rm.uv.row(e[1]).transpose()});
  const LiftInputs in{base, index, w.chart, rm, lines, std::move(cumulative), segmentGrid(exposed), options};
  for (long k = 0; k < nk; ++k) {
    const long i = part.kept[static_cast<size_t>(k)];
    liftVertex(in, i, *w.location[static_cast<size_t>(i)], k, part);
  }
}

}  // namespace

MergeBaseIndex::MergeBaseIndex(const mesh::TriangleMesh& base, const mesh::UvChartOptions& options)
    : charts(mesh::computeUvCharts(base, options)), locator(base.uvs, base.triangles, charts.triangle_chart) {
  for (const mesh::UvChart& chart : charts.charts) chart_boundary.push_back(segmentGrid(chartBoundarySegments(base.uvs, chart)));
}

MergeGroupPart mergeGroupPart(const mesh::TriangleMesh& base, const MergeBaseIndex& index, const MergeGroup& group, int g,
                              const region::LineSet& lines, const MergeOptions& options) {
  MergeGroupPart part;
  part.region = group.region, part.mesh = group.mesh;
  const region::RegionMesh& rm = *group.mesh;
  GroupWork& w = part.work;
  // 1-2. Chart of the group, and the clip to it.
  w.chart = chartOfGroup(*group.region, g, index.locator, index.charts);
  const std::vector<Edge> full = boundaryEdges(rm.triangles, std::vector<char>(static_cast<size_t>(rm.triangles.rows()), 1));
  if (full.empty()) throw MergeError("merge: group " + std::to_string(g) + ": the region mesh has no boundary");
  w.h = medianLength(rm.uv, full);
  clipToChart(rm, full, index.locator, index.chart_boundary[static_cast<size_t>(w.chart)], options.clip_margin * w.h, w);
  if (w.clipped_triangles == rm.triangles.rows())
    throw MergeError("merge: group " + std::to_string(g) + ": no region triangle lies inside UV chart " + std::to_string(w.chart) +
                     " away from its boundary (the whole region was clipped)");
  // 3. The base triangles it cuts; 6. its lifted vertices; its triangles, oriented like the chart.
  part.cut = cutTrianglesOfGroup(base, index.charts.triangle_chart, rm, w, options.cut_margin);
  liftGroup(base, index, rm, lines, options, part);
  const bool ccw = index.charts.charts[static_cast<size_t>(w.chart)].orientation > 0;
  for (long f = 0; f < rm.triangles.rows(); ++f) {
    if (!w.keep_triangle[static_cast<size_t>(f)]) continue;
    std::array<int, 3> t{rm.triangles(f, 0), rm.triangles(f, 1), rm.triangles(f, 2)};
    if (!turnsLike(rm.uv.row(t[0]).transpose(), rm.uv.row(t[1]).transpose(), rm.uv.row(t[2]).transpose(), ccw))
      std::swap(t[1], t[2]);
    part.triangles.push_back(t);
  }
  return part;
}

}  // namespace furrow::merge
