#include "furrow/merge/merge_regions.h"

#include "band_cdt.h"
#include "merge_steps.h"
#include "merge_validate.h"

#include "furrow/merge/surface_lift.h"
#include "furrow/mesh/uv_locator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace furrow::merge {

using namespace detail;

namespace {

double medianLength(const Eigen::MatrixXd& uv, const std::vector<Edge>& edges) {
  std::vector<double> len;
  for (const Edge& e : edges) len.push_back((uv.row(e[0]) - uv.row(e[1])).norm());
  std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
  return len[len.size() / 2];
}

double signedArea(const Vec2& a, const Vec2& b, const Vec2& c) { return 0.5 * orient(a, b, c); }

// Output slot of every kept base vertex and new vertex (see MergeStats::base_indices_preserved).
struct Numbering {
  std::vector<int> base_out;  // per base vertex, -1 if removed
  std::vector<int> new_out;   // per new vertex
  int count = 0;
  bool preserved = true;
};

Numbering numberVertices(const std::vector<char>& keep_base, int new_count) {
  const int n = static_cast<int>(keep_base.size());
  std::vector<int> holes;
  for (int v = 0; v < n; ++v)
    if (!keep_base[static_cast<size_t>(v)]) holes.push_back(v);
  const int slots = n + std::max(0, new_count - static_cast<int>(holes.size()));
  std::vector<char> occupied(static_cast<size_t>(slots), 0);
  std::vector<int> new_slot(static_cast<size_t>(new_count));
  for (int v = 0; v < n; ++v) occupied[static_cast<size_t>(v)] = keep_base[static_cast<size_t>(v)];
  for (int k = 0; k < new_count; ++k) {
    const int s = k < static_cast<int>(holes.size()) ? holes[static_cast<size_t>(k)] : n + k - static_cast<int>(holes.size());
    new_slot[static_cast<size_t>(k)] = s;
    occupied[static_cast<size_t>(s)] = 1;
  }
  std::vector<int> rank(static_cast<size_t>(slots), -1);
  Numbering out;
  for (int s = 0; s < slots; ++s)
    if (occupied[static_cast<size_t>(s)]) rank[static_cast<size_t>(s)] = out.count++;
  out.preserved = new_count >= static_cast<int>(holes.size());
  out.base_out.assign(static_cast<size_t>(n), -1);
  for (int v = 0; v < n; ++v)
    if (keep_base[static_cast<size_t>(v)]) out.base_out[static_cast<size_t>(v)] = rank[static_cast<size_t>(v)];
  for (int k = 0; k < new_count; ++k) out.new_out.push_back(rank[static_cast<size_t>(new_slot[static_cast<size_t>(k)])]);
  return out;
}


}  // namespace

MergedMesh mergeRegions(const mesh::TriangleMesh& base, const std::vector<MergeGroup>& groups, const MergeOptions& options) {
  validateOptions(options);
  validateBase(base);
  const region::LineSet& lines = validateGroups(groups, options.line_set);
  const int n = base.vertexCount(), nf = base.triangleCount(), ng = static_cast<int>(groups.size());
  const mesh::UvCharts charts = mesh::computeUvCharts(base, options.charts);
  const mesh::UvLocator locator(base.uvs, base.triangles, charts.triangle_chart);

  // 1-2. Chart of each group, and the clip to it.
  std::vector<GroupWork> work(static_cast<size_t>(ng));
  std::map<int, SegmentGrid> chart_boundary;
  for (int g = 0; g < ng; ++g) {
    const region::RegionMesh& rm = *groups[static_cast<size_t>(g)].mesh;
    GroupWork& w = work[static_cast<size_t>(g)];
    w.chart = chartOfGroup(*groups[static_cast<size_t>(g)].region, g, locator, charts);
    const std::vector<Edge> full = boundaryEdges(rm.triangles, std::vector<char>(static_cast<size_t>(rm.triangles.rows()), 1));
    if (full.empty()) throw MergeError("merge: group " + std::to_string(g) + ": the region mesh has no boundary");
    w.h = medianLength(rm.uv, full);
    if (!chart_boundary.count(w.chart))
      chart_boundary.emplace(w.chart, segmentGrid(chartBoundarySegments(base.uvs, charts.charts[static_cast<size_t>(w.chart)])));
    clipToChart(rm, full, locator, chart_boundary.at(w.chart), options.clip_margin * w.h, w);
    if (w.clipped_triangles == rm.triangles.rows())
      throw MergeError("merge: group " + std::to_string(g) + ": no region triangle lies inside UV chart " + std::to_string(w.chart) +
                       " away from its boundary (the whole region was clipped)");
  }

  // 3. Cut: base triangles of each group's chart overlapping its kept region or within the margin.
  std::vector<const region::RegionMesh*> meshes;
  for (const MergeGroup& g : groups) meshes.push_back(g.mesh);
  const std::vector<char> removed = cutBaseTriangles(base, charts.triangle_chart, meshes, work, options.cut_margin);

  // Cut boundary per chart, in UV-vertex ids (vertices split only in normals are one point).
  const std::vector<int>& uv_id = charts.uv_vertex;
  std::vector<std::tuple<int, int, int>> directed;  // (chart, from, to) of removed triangles
  for (int f = 0; f < nf; ++f)
    if (removed[static_cast<size_t>(f)])
      for (int k = 0; k < 3; ++k)
        directed.emplace_back(charts.triangle_chart[static_cast<size_t>(f)], uv_id[static_cast<size_t>(base.triangles(f, k))],
                              uv_id[static_cast<size_t>(base.triangles(f, (k + 1) % 3))]);
  std::sort(directed.begin(), directed.end());
  std::map<int, std::vector<Edge>> cut_edges;
  std::vector<char> on_cut(static_cast<size_t>(n), 0);
  for (const auto& [c, a, b] : directed)
    if (!std::binary_search(directed.begin(), directed.end(), std::make_tuple(c, b, a))) {
      cut_edges[c].push_back({a, b});
      on_cut[static_cast<size_t>(a)] = on_cut[static_cast<size_t>(b)] = 1;
    }

  // Vertex numbering: kept base vertices, then the kept region vertices of each group.
  std::vector<char> used_kept(static_cast<size_t>(n), 0), used(static_cast<size_t>(n), 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      used[static_cast<size_t>(base.triangles(f, k))] = 1;
      if (!removed[static_cast<size_t>(f)]) used_kept[static_cast<size_t>(base.triangles(f, k))] = 1;
    }
  std::vector<char> keep_base(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
    keep_base[static_cast<size_t>(v)] = used_kept[static_cast<size_t>(v)] || on_cut[static_cast<size_t>(v)] || !used[static_cast<size_t>(v)];
  std::vector<std::pair<int, int>> added;  // (group, region vertex)
  for (int g = 0; g < ng; ++g)
    for (size_t i = 0; i < work[static_cast<size_t>(g)].keep_vertex.size(); ++i)
      if (work[static_cast<size_t>(g)].keep_vertex[i]) added.emplace_back(g, static_cast<int>(i));
  const Numbering num = numberVertices(keep_base, static_cast<int>(added.size()));
  std::vector<std::vector<int>> region_out(static_cast<size_t>(ng));
  for (int g = 0; g < ng; ++g) region_out[static_cast<size_t>(g)].assign(work[static_cast<size_t>(g)].keep_vertex.size(), -1);
  for (size_t k = 0; k < added.size(); ++k)
    region_out[static_cast<size_t>(added[k].first)][static_cast<size_t>(added[k].second)] = num.new_out[k];

  MergedMesh out;
  mesh::TriangleMesh& m = out.mesh;
  const int nout = num.count;
  m.positions.resize(nout, 3), m.normals.resize(nout, 3), m.uvs.resize(nout, 2);
  if (base.hasSkin()) m.joints.resize(nout, 4), m.weights.resize(nout, 4);
  out.origin.assign(static_cast<size_t>(nout), {});
  WrinkleAttributes& wa = out.wrinkle;
  wa.line.assign(static_cast<size_t>(nout), -1), wa.segment.assign(static_cast<size_t>(nout), -1);
  wa.t.assign(static_cast<size_t>(nout), 0.0), wa.endpoint.assign(static_cast<size_t>(nout), -1);
  wa.distance = Eigen::VectorXd::Zero(nout), wa.arc_length = Eigen::VectorXd::Zero(nout), wa.clip_fade = Eigen::VectorXd::Zero(nout);
  wa.rest_normal.resize(nout, 3);
  for (int v = 0; v < n; ++v) {
    const int o = num.base_out[static_cast<size_t>(v)];
    if (o < 0) continue;
    m.positions.row(o) = base.positions.row(v), m.normals.row(o) = base.normals.row(v), m.uvs.row(o) = base.uvs.row(v);
    if (base.hasSkin()) m.joints.row(o) = base.joints.row(v), m.weights.row(o) = base.weights.row(v);
    wa.rest_normal.row(o) = base.normals.row(v);
    out.origin[static_cast<size_t>(o)] = {VertexOrigin::Kind::Base, v, -1, -1};
  }

  // 6. Lift the new vertices from the original base triangles; wrinkle attributes.
  std::vector<std::vector<double>> cumulative(lines.lines.size());  // UV arc length at each line point
  for (size_t l = 0; l < lines.lines.size(); ++l) {
    cumulative[l].push_back(0.0);
    for (size_t i = 1; i < lines.lines[l].points.size(); ++i)
      cumulative[l].push_back(cumulative[l].back() + (lines.lines[l].points[i] - lines.lines[l].points[i - 1]).norm());
  }
  for (int g = 0; g < ng; ++g) {
    const GroupWork& w = work[static_cast<size_t>(g)];
    const region::RegionMesh& rm = *groups[static_cast<size_t>(g)].mesh;
    std::vector<Segment2> exposed;
    for (const Edge& e : w.exposed) exposed.push_back({rm.uv.row(e[0]).transpose(), rm.uv.row(e[1]).transpose()});
    const SegmentGrid fade_grid = segmentGrid(exposed);
    for (size_t i = 0; i < w.keep_vertex.size(); ++i) {
      const int o = region_out[static_cast<size_t>(g)][i];
      if (o < 0) continue;
      const mesh::UvLocation& loc = *w.location[i];
      std::array<Eigen::Vector3d, 3> p, nn;
      for (int k = 0; k < 3; ++k) {
        p[static_cast<size_t>(k)] = base.positions.row(base.triangles(loc.triangle, k)).transpose();
        nn[static_cast<size_t>(k)] = base.normals.row(base.triangles(loc.triangle, k)).transpose();
      }
      const Eigen::Vector3d& b = loc.barycentric;
      const region::WrinkleLine& lifted_line = lines.lines[static_cast<size_t>(rm.site[i].line)];
      const double reach = region::reachModel(lifted_line);
      // Distance to the region boundary: to the reach of the nearest line, or to a clip edge.
      const double to_clip = pointDistance(fade_grid, rm.uv.row(static_cast<long>(i)).transpose(), reach / lifted_line.sigma);
      const double to_boundary = std::min(reach - rm.distance_model(static_cast<long>(i)), to_clip * lifted_line.sigma);
      const double pn_weight = options.lift == LiftMode::PnTriangles ? pnLiftWeight(to_boundary, reach) : 0.0;
      m.positions.row(o) = fadedPnPoint(p, nn, b, pn_weight).transpose();
      const Eigen::Vector3d normal = blendNormal(p, nn, b);
      m.normals.row(o) = normal.transpose(), wa.rest_normal.row(o) = normal.transpose();
      m.uvs.row(o) = rm.uv.row(static_cast<long>(i));
      if (base.hasSkin()) {
        const SkinInfluences s = blendSkin(base, loc.triangle, b);
        for (int k = 0; k < 4; ++k) m.joints(o, k) = s.joints[static_cast<size_t>(k)], m.weights(o, k) = s.weights[static_cast<size_t>(k)];
      }
      out.origin[static_cast<size_t>(o)] = {VertexOrigin::Kind::Region, -1, g, static_cast<int>(i)};
      const region::NearestSite& site = rm.site[i];
      const region::WrinkleLine& line = lines.lines[static_cast<size_t>(site.line)];
      wa.line[static_cast<size_t>(o)] = site.line, wa.segment[static_cast<size_t>(o)] = site.segment;
      wa.t[static_cast<size_t>(o)] = site.t, wa.endpoint[static_cast<size_t>(o)] = site.vertex;
      wa.distance(o) = rm.distance_model(static_cast<long>(i));
      if (site.segment >= 0 && static_cast<size_t>(site.segment) + 1 < cumulative[static_cast<size_t>(site.line)].size()) {
        const auto& cum = cumulative[static_cast<size_t>(site.line)];
        const size_t s = static_cast<size_t>(site.segment);
        wa.arc_length(o) = (cum[s] + site.t * (cum[s + 1] - cum[s])) * line.sigma;
      }
      const double fade_uv = (options.clip_fade_length > 0 ? options.clip_fade_length : region::reachModel(line)) / line.sigma;
      const double d = pointDistance(fade_grid, rm.uv.row(static_cast<long>(i)).transpose(), fade_uv);
      const double s = std::isfinite(d) ? std::min(d / fade_uv, 1.0) : 1.0;
      wa.clip_fade(o) = s * s * (3.0 - 2.0 * s);
    }
  }

  // Triangles: kept base triangles in input order, each group's region triangles, each chart's band.
  std::vector<std::array<int, 3>> tris;
  const auto orientToChart = [&](std::array<int, 3> t, int chart) {
    const double a = signedArea(m.uvs.row(t[0]).transpose(), m.uvs.row(t[1]).transpose(), m.uvs.row(t[2]).transpose());
    if ((a > 0) != (charts.charts[static_cast<size_t>(chart)].orientation > 0)) std::swap(t[1], t[2]);
    return t;
  };
  for (int f = 0; f < nf; ++f) {
    if (removed[static_cast<size_t>(f)]) {
      out.removed_triangles.push_back(f);
      continue;
    }
    tris.push_back({num.base_out[static_cast<size_t>(base.triangles(f, 0))], num.base_out[static_cast<size_t>(base.triangles(f, 1))],
                    num.base_out[static_cast<size_t>(base.triangles(f, 2))]});
    out.triangle_origin.push_back({TriangleOrigin::Kind::Base, f});
  }
  for (int g = 0; g < ng; ++g) {
    const GroupWork& w = work[static_cast<size_t>(g)];
    const region::RegionMesh& rm = *groups[static_cast<size_t>(g)].mesh;
    for (long f = 0; f < rm.triangles.rows(); ++f) {
      if (!w.keep_triangle[static_cast<size_t>(f)]) continue;
      std::array<int, 3> t;
      for (int k = 0; k < 3; ++k) t[static_cast<size_t>(k)] = region_out[static_cast<size_t>(g)][static_cast<size_t>(rm.triangles(f, k))];
      tris.push_back(orientToChart(t, w.chart));
      out.triangle_origin.push_back({TriangleOrigin::Kind::Region, g});
      ++out.stats.region_triangles;
    }
  }

  // 4. Band per chart: constrained Delaunay triangulation between the cut and region boundaries.
  std::vector<int> removed_label(static_cast<size_t>(nf), -1);
  for (int f = 0; f < nf; ++f)
    if (removed[static_cast<size_t>(f)]) removed_label[static_cast<size_t>(f)] = charts.triangle_chart[static_cast<size_t>(f)];
  const mesh::UvLocator removed_locator(base.uvs, base.triangles, removed_label);
  for (const auto& [chart, edges] : cut_edges) {
    BandInput band;
    std::vector<int> point_out;
    std::map<int, int> base_point;  // UV-vertex id -> point index
    for (const Edge& e : edges)
      for (int v : e)
        if (!base_point.count(v)) base_point.emplace(v, 0);
    for (auto& [v, index] : base_point) {
      index = static_cast<int>(band.points.size());
      band.points.push_back(base.uvs.row(v).transpose());
      point_out.push_back(num.base_out[static_cast<size_t>(v)]);
    }
    for (const Edge& e : edges) band.constraints.push_back({base_point.at(e[0]), base_point.at(e[1])});
    std::vector<int> chart_groups;
    for (int g = 0; g < ng; ++g) {
      const GroupWork& w = work[static_cast<size_t>(g)];
      if (w.chart != chart) continue;
      chart_groups.push_back(g);
      const region::RegionMesh& rm = *groups[static_cast<size_t>(g)].mesh;
      std::map<int, int> region_point;
      for (const Edge& e : w.boundary)
        for (int v : e)
          if (!region_point.count(v)) region_point.emplace(v, 0);
      for (auto& [v, index] : region_point) {
        index = static_cast<int>(band.points.size());
        band.points.push_back(rm.uv.row(v).transpose());
        point_out.push_back(region_out[static_cast<size_t>(g)][static_cast<size_t>(v)]);
      }
      for (const Edge& e : w.boundary) band.constraints.push_back({region_point.at(e[0]), region_point.at(e[1])});
    }
    const auto inBand = [&, chart = chart](const Eigen::Vector2d& c) {  // clang 14 cannot capture a structured binding
      if (!removed_locator.locate(c, chart)) return false;
      for (int g : chart_groups)
        if (work[static_cast<size_t>(g)].inside->locate(c)) return false;
      return true;
    };
    for (const auto& t : triangulateBand(band, inBand)) {
      tris.push_back(orientToChart({point_out[static_cast<size_t>(t[0])], point_out[static_cast<size_t>(t[1])],
                                    point_out[static_cast<size_t>(t[2])]}, chart));
      out.triangle_origin.push_back({TriangleOrigin::Kind::Band, chart});
      ++out.stats.band_triangles;
    }
  }
  m.triangles.resize(static_cast<long>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) m.triangles(static_cast<long>(f), k) = tris[f][static_cast<size_t>(k)];

  out.line_vertices.assign(lines.lines.size(), {});
  for (int o = 0; o < nout; ++o)
    if (wa.line[static_cast<size_t>(o)] >= 0) out.line_vertices[static_cast<size_t>(wa.line[static_cast<size_t>(o)])].push_back(o);
  for (const GroupWork& w : work) {
    out.group_chart.push_back(w.chart);
    out.stats.group_clipped.push_back(w.clipped_triangles > 0 ? 1 : 0);
    out.stats.clipped_region_triangles += w.clipped_triangles;
  }
  out.stats.removed_base_triangles = static_cast<int>(out.removed_triangles.size());
  out.stats.removed_base_vertices = static_cast<int>(std::count(keep_base.begin(), keep_base.end(), 0));
  out.stats.added_vertices = static_cast<int>(added.size());
  out.stats.base_indices_preserved = num.preserved;
  return out;
}

}  // namespace furrow::merge
