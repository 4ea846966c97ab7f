#include "group_part.h"

#include "merge_validate.h"
#include "skin_placement.h"

#include "furrow/merge/skin_distance.h"
#include "furrow/merge/surface_lift.h"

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

// Step 6 for one kept region vertex i, into row k of the part: position on the original base
// triangle under where it sits on the skin (skin_placement.h), normal, skin and wrinkle attributes.
void liftVertex(const LiftInputs& in, long i, const SkinPlacement& placed, long k, MergeGroupPart& part) {
  const mesh::TriangleMesh& base = in.base;
  const region::RegionMesh& rm = in.rm;
  const Eigen::Vector2d uv = placed.uv[static_cast<size_t>(k)];
  const mesh::UvLocation loc =
      uv == rm.uv.row(i).transpose() ? *part.work.location[static_cast<size_t>(i)] : locateInChart(in, uv);
  std::array<Eigen::Vector3d, 3> p, nn;
  for (int c = 0; c < 3; ++c) {
    p[static_cast<size_t>(c)] = base.positions.row(base.triangles(loc.triangle, c)).transpose();
    nn[static_cast<size_t>(c)] = base.normals.row(base.triangles(loc.triangle, c)).transpose();
  }
  const Eigen::Vector3d& b = loc.barycentric;
  const region::NearestSite& site = rm.site[static_cast<size_t>(i)];
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(site.line)];
  mesh::TriangleMesh& m = part.lifted;
  m.positions.row(k) = fadedPnPoint(p, nn, b, pnWeightOf(in, i)).transpose();
  m.normals.row(k) = blendNormal(p, nn, b).transpose();
  m.uvs.row(k) = uv.transpose();
  if (base.hasSkin()) {
    const SkinInfluences s = blendSkin(base, loc.triangle, b);
    for (int c = 0; c < 4; ++c)
      m.joints(k, c) = s.joints[static_cast<size_t>(c)], m.weights(k, c) = s.weights[static_cast<size_t>(c)];
  }
  WrinkleAttributes& wa = part.wrinkle;
  const size_t o = static_cast<size_t>(k);
  wa.line[o] = site.line, wa.segment[o] = site.segment, wa.t[o] = site.t, wa.endpoint[o] = site.vertex;
  const double x_uv = rm.distance_model(i);
  wa.distance(k) = in.options.profile_distance == ProfileDistance::Skin
                       ? profileDistance(x_uv, placed.distance[o], line.a0, region::reachModel(line))
                       : x_uv;
  const auto& cum = in.cumulative[static_cast<size_t>(site.line)];
  if (site.segment >= 0 && static_cast<size_t>(site.segment) + 1 < cum.size())
    wa.arc_length(k) = footArcUv(in, site) * region::alongScale(line);
  wa.clip_fade(k) = clipFadeOf(in, i);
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
  const SkinPlacement placed = placeOnSkin(in, part.kept, w.keep_triangle);
  for (long k = 0; k < nk; ++k) liftVertex(in, part.kept[static_cast<size_t>(k)], placed, k, part);
}

}  // namespace

MergeBaseIndex::MergeBaseIndex(const mesh::TriangleMesh& base, const mesh::UvChartOptions& options)
    : charts(mesh::computeUvCharts(base, options)), locator(base.uvs, base.triangles, charts.triangle_chart) {
  for (const mesh::UvChart& chart : charts.charts) chart_boundary.push_back(segmentGrid(chartBoundarySegments(base.uvs, chart)));
  for (int c = 0; c < static_cast<int>(charts.charts.size()); ++c) slit_fans.push_back(slitFans(base, charts, c));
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
  // A slit fan stays whole: the region keeps clear of it by more than the cut's margin.
  clipToChart(rm, full, index.locator, index.chart_boundary[static_cast<size_t>(w.chart)], options.clip_margin * w.h,
              index.slit_fans[static_cast<size_t>(w.chart)], (options.clip_margin + options.cut_margin) * w.h, w);
  // A region that lies all within the clip margin of its chart's border (a short line drawn beside
  // a seam) adds nothing: no cut, no vertex (MergeStats::group_clipped_away; the Merge node warns).
  if (w.clipped_triangles == rm.triangles.rows()) return part;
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
