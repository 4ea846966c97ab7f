#include "furrow/merge/merge_regions.h"

#include "band_cdt.h"
#include "group_part.h"
#include "merge_steps.h"
#include "merge_validate.h"

#include "furrow/mesh/uv_locator.h"
#include "furrow/region/renumber_lines.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

namespace furrow::merge {

using namespace detail;

namespace {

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

bool sameChartOptions(const mesh::UvChartOptions& a, const mesh::UvChartOptions& b) {
  return a.weld_tolerance == b.weld_tolerance && a.uv_tolerance == b.uv_tolerance;
}

bool sameOptions(const MergeOptions& a, const MergeOptions& b) {
  return a.lift == b.lift && a.profile_distance == b.profile_distance && a.cut_margin == b.cut_margin &&
         a.clip_margin == b.clip_margin && a.clip_fade_length == b.clip_fade_length && sameChartOptions(a.charts, b.charts);
}

// A part computed for the region and mesh `group` was renumbered from, under the new line ids
// (a line at the same position of both regions' lines is the same line).
MergeGroupPart renumberedPart(const MergeGroupPart& old, const MergeGroup& group) {
  MergeGroupPart part = old;
  part.region = group.region, part.mesh = group.mesh;
  for (int& line : part.wrinkle.line) {
    if (line < 0) continue;
    line = region::renumberedLine(old.region->lines, group.region->lines, line);
    if (line < 0) throw MergeError("merge: a renumbered region's lines do not match the ones it was renumbered from");
  }
  return part;
}

// Every group's part: the previous merge's where it applies (merge_regions.h), else computed.
void collectParts(const mesh::TriangleMesh& base, const std::vector<MergeGroup>& groups, const region::LineSet& lines,
                  const MergeOptions& options, const MergeReuse* previous, IncrementalMerge& result) {
  MergeReuse& reuse = result.reuse;
  reuse.base = &base, reuse.options = options, reuse.options.line_set = nullptr;
  const bool same_base =
      previous && previous->base == &base && previous->base_index && sameChartOptions(previous->options.charts, options.charts);
  reuse.base_index = same_base ? previous->base_index : std::make_shared<const MergeBaseIndex>(base, options.charts);
  const bool same_parts = same_base && sameOptions(previous->options, options);
  for (size_t g = 0; g < groups.size(); ++g) {
    const MergeGroup& group = groups[g];
    std::shared_ptr<const MergeGroupPart> part;
    if (same_parts)
      for (const auto& old : previous->parts) {
        if (old->region == group.region && old->mesh == group.mesh) part = old;
        else if (group.renumbered_from_region && old->region == group.renumbered_from_region &&
                 old->mesh == group.renumbered_from_mesh)
          part = std::make_shared<const MergeGroupPart>(renumberedPart(*old, group));
      }
    if (!part) {
      part = std::make_shared<const MergeGroupPart>(
          mergeGroupPart(base, *reuse.base_index, groups[g], static_cast<int>(g), lines, options));
      result.merged_groups.push_back(static_cast<int>(g));
    }
    reuse.parts.push_back(std::move(part));
  }
}

// 3. The union of the groups' cuts, each chart's cut boundary (in UV-vertex ids: vertices split
// only in normals are one point) and the base vertices the merge keeps.
struct Cut {
  std::vector<char> removed;               // per base triangle
  std::map<int, std::vector<Edge>> edges;  // per chart: cut boundary edges
  std::vector<char> keep_base;             // per base vertex
};

Cut cutOf(const mesh::TriangleMesh& base, const mesh::UvCharts& charts, const MergeReuse& reuse) {
  const int n = base.vertexCount(), nf = base.triangleCount();
  Cut cut;
  cut.removed.assign(static_cast<size_t>(nf), 0);
  for (const auto& part : reuse.parts)
    for (int f : part->cut) cut.removed[static_cast<size_t>(f)] = 1;
  const std::vector<int>& uv_id = charts.uv_vertex;
  std::vector<std::tuple<int, int, int>> directed;  // (chart, from, to) of removed triangles
  for (int f = 0; f < nf; ++f)
    if (cut.removed[static_cast<size_t>(f)])
      for (int k = 0; k < 3; ++k)
        directed.emplace_back(charts.triangle_chart[static_cast<size_t>(f)], uv_id[static_cast<size_t>(base.triangles(f, k))],
                              uv_id[static_cast<size_t>(base.triangles(f, (k + 1) % 3))]);
  std::sort(directed.begin(), directed.end());
  std::vector<char> on_cut(static_cast<size_t>(n), 0);
  for (const auto& [c, a, b] : directed)
    if (!std::binary_search(directed.begin(), directed.end(), std::make_tuple(c, b, a))) {
      cut.edges[c].push_back({a, b});
      on_cut[static_cast<size_t>(a)] = on_cut[static_cast<size_t>(b)] = 1;
    }
  std::vector<char> used_kept(static_cast<size_t>(n), 0), used(static_cast<size_t>(n), 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      used[static_cast<size_t>(base.triangles(f, k))] = 1;
      if (!cut.removed[static_cast<size_t>(f)]) used_kept[static_cast<size_t>(base.triangles(f, k))] = 1;
    }
  cut.keep_base.resize(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
    cut.keep_base[static_cast<size_t>(v)] =
        used_kept[static_cast<size_t>(v)] || on_cut[static_cast<size_t>(v)] || !used[static_cast<size_t>(v)];
  return cut;
}

// Output arrays sized for `count` vertices; wrinkle attributes at their base-vertex values.
void allocate(MergedMesh& out, int count, bool skin) {
  mesh::TriangleMesh& m = out.mesh;
  m.positions.resize(count, 3), m.normals.resize(count, 3), m.uvs.resize(count, 2);
  if (skin) m.joints.resize(count, 4), m.weights.resize(count, 4);
  out.origin.assign(static_cast<size_t>(count), {});
  WrinkleAttributes& wa = out.wrinkle;
  wa.line.assign(static_cast<size_t>(count), -1), wa.segment.assign(static_cast<size_t>(count), -1);
  wa.t.assign(static_cast<size_t>(count), 0.0), wa.endpoint.assign(static_cast<size_t>(count), -1);
  wa.distance = Eigen::VectorXd::Zero(count), wa.arc_length = Eigen::VectorXd::Zero(count),
  wa.clip_fade = Eigen::VectorXd::Zero(count);
  wa.rest_normal.resize(count, 3);
}

// Kept base vertices (bit-identical data) and every group's lifted vertices, at their slots.
void copyVertices(const mesh::TriangleMesh& base, const Numbering& num, const MergeReuse& reuse,
                  const std::vector<std::vector<int>>& region_out, MergedMesh& out) {
  mesh::TriangleMesh& m = out.mesh;
  WrinkleAttributes& wa = out.wrinkle;
  for (int v = 0; v < base.vertexCount(); ++v) {
    const int o = num.base_out[static_cast<size_t>(v)];
    if (o < 0) continue;
    m.positions.row(o) = base.positions.row(v), m.normals.row(o) = base.normals.row(v), m.uvs.row(o) = base.uvs.row(v);
    if (base.hasSkin()) m.joints.row(o) = base.joints.row(v), m.weights.row(o) = base.weights.row(v);
    wa.rest_normal.row(o) = base.normals.row(v);
    out.origin[static_cast<size_t>(o)] = {VertexOrigin::Kind::Base, v, -1, -1};
  }
  for (size_t g = 0; g < reuse.parts.size(); ++g) {
    const MergeGroupPart& part = *reuse.parts[g];
    const mesh::TriangleMesh& lifted = part.lifted;
    const WrinkleAttributes& pw = part.wrinkle;
    for (size_t k = 0; k < part.kept.size(); ++k) {
      const long r = static_cast<long>(k);
      const int o = region_out[g][static_cast<size_t>(part.kept[k])];
      m.positions.row(o) = lifted.positions.row(r), m.normals.row(o) = lifted.normals.row(r), m.uvs.row(o) = lifted.uvs.row(r);
      if (base.hasSkin()) m.joints.row(o) = lifted.joints.row(r), m.weights.row(o) = lifted.weights.row(r);
      wa.rest_normal.row(o) = lifted.normals.row(r);
      out.origin[static_cast<size_t>(o)] = {VertexOrigin::Kind::Region, -1, static_cast<int>(g), part.kept[k]};
      const size_t s = static_cast<size_t>(o);
      wa.line[s] = pw.line[k], wa.segment[s] = pw.segment[k], wa.t[s] = pw.t[k], wa.endpoint[s] = pw.endpoint[k];
      wa.distance(o) = pw.distance(r), wa.arc_length(o) = pw.arc_length(r), wa.clip_fade(o) = pw.clip_fade(r);
    }
  }
}

using TriangleList = std::vector<std::array<int, 3>>;

// Kept base triangles in input order, then each group's region triangles.
void addBaseAndRegionTriangles(const mesh::TriangleMesh& base, const Cut& cut, const Numbering& num, const MergeReuse& reuse,
                               const std::vector<std::vector<int>>& region_out, TriangleList& tris, MergedMesh& out) {
  for (int f = 0; f < base.triangleCount(); ++f) {
    if (cut.removed[static_cast<size_t>(f)]) {
      out.removed_triangles.push_back(f);
      continue;
    }
    tris.push_back({num.base_out[static_cast<size_t>(base.triangles(f, 0))],
                    num.base_out[static_cast<size_t>(base.triangles(f, 1))],
                    num.base_out[static_cast<size_t>(base.triangles(f, 2))]});
    out.triangle_origin.push_back({TriangleOrigin::Kind::Base, f});
  }
  for (size_t g = 0; g < reuse.parts.size(); ++g)
    for (const auto& t : reuse.parts[g]->triangles) {
      tris.push_back({region_out[g][static_cast<size_t>(t[0])], region_out[g][static_cast<size_t>(t[1])],
                      region_out[g][static_cast<size_t>(t[2])]});
      out.triangle_origin.push_back({TriangleOrigin::Kind::Region, static_cast<int>(g)});
      ++out.stats.region_triangles;
    }
}

// The band input of one chart: its cut boundary's points and edges, then each of its groups'
// region boundary points and edges; point_out: each point's output vertex.
BandInput bandInput(const mesh::TriangleMesh& base, int chart, const std::vector<Edge>& edges, const Numbering& num,
                    const MergeReuse& reuse, const std::vector<std::vector<int>>& region_out, std::vector<int>& point_out) {
  BandInput band;
  std::map<int, int> base_point;  // UV-vertex id -> point index
  for (const Edge& e : edges)
    for (int v : e) base_point.emplace(v, 0);
  for (auto& [v, index] : base_point) {
    index = static_cast<int>(band.points.size());
    band.points.push_back(base.uvs.row(v).transpose());
    point_out.push_back(num.base_out[static_cast<size_t>(v)]);
  }
  for (const Edge& e : edges) band.constraints.push_back({base_point.at(e[0]), base_point.at(e[1])});
  for (size_t g = 0; g < reuse.parts.size(); ++g) {
    const MergeGroupPart& part = *reuse.parts[g];
    if (part.work.chart != chart) continue;
    std::map<int, int> region_point;
    for (const Edge& e : part.work.boundary)
      for (int v : e) region_point.emplace(v, 0);
    for (auto& [v, index] : region_point) {
      index = static_cast<int>(band.points.size());
      band.points.push_back(part.mesh->uv.row(v).transpose());
      point_out.push_back(region_out[g][static_cast<size_t>(v)]);
    }
    for (const Edge& e : part.work.boundary) band.constraints.push_back({region_point.at(e[0]), region_point.at(e[1])});
  }
  return band;
}

// Two base triangles of `chart` near the cut whose UV interiors overlap (the chart's UV map folds
// over itself there), as a message naming them and a UV point inside both; "" if none. Near the
// cut: their UV boxes meet the removed triangles' box. O(k^2) for k such triangles, run only
// after a band failed.
std::string uvFoldUnderTheCut(const mesh::TriangleMesh& base, const mesh::UvCharts& charts, const Cut& cut, int chart) {
  const auto corner = [&](int f, int k) -> Eigen::Vector2d { return base.uvs.row(base.triangles(f, k)).transpose(); };
  Box cutBox;
  for (size_t f = 0; f < cut.removed.size(); ++f)
    if (cut.removed[f] && charts.triangle_chart[f] == chart)
      for (int k = 0; k < 3; ++k) cutBox.add(corner(static_cast<int>(f), k));
  std::vector<int> faces;
  for (int f = 0; f < base.triangleCount(); ++f) {
    if (charts.triangle_chart[static_cast<size_t>(f)] != chart) continue;
    Box box;
    for (int k = 0; k < 3; ++k) box.add(corner(f, k));
    if (box.overlaps(cutBox)) faces.push_back(f);
  }
  const auto inside = [&](int f, const Eigen::Vector2d& p) {  // strictly inside
    const double o0 = orient(corner(f, 0), corner(f, 1), p), o1 = orient(corner(f, 1), corner(f, 2), p),
                 o2 = orient(corner(f, 2), corner(f, 0), p);
    return (o0 > 0 && o1 > 0 && o2 > 0) || (o0 < 0 && o1 < 0 && o2 < 0);
  };
  const auto report = [&](int f, int h, const Eigen::Vector2d& p) {
    std::ostringstream s;
    s.precision(9);
    s << "the base mesh's UV map folds over itself under the region: triangles " << f << " and " << h << " of UV chart " << chart
      << " both cover (" << p.x() << ", " << p.y() << "); the merge needs a one-to-one UV map there "
      << "(unfold the UVs there, or keep the lines' regions off that place)";
    return s.str();
  };
  for (size_t i = 0; i < faces.size(); ++i)
    for (size_t j = i + 1; j < faces.size(); ++j) {
      const int f = faces[i], h = faces[j];
      int shared = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) shared += corner(f, a) == corner(h, b);
      if (shared >= 2) continue;  // across an edge: a fold there is a flipped triangle, counted by the charts
      for (int k = 0; k < 3; ++k) {
        if (inside(h, corner(f, k))) return report(f, h, corner(f, k));
        if (inside(f, corner(h, k))) return report(f, h, corner(h, k));
      }
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const Eigen::Vector2d p = corner(f, a), q = corner(f, (a + 1) % 3), u = corner(h, b), v = corner(h, (b + 1) % 3);
          const double o1 = orient(p, q, u), o2 = orient(p, q, v), o3 = orient(u, v, p), o4 = orient(u, v, q);
          if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
            const Eigen::Vector2d x = p + (q - p) * (o3 / (o3 - o4));
            return report(f, h, x);
          }
        }
    }
  return "";
}

// 4. Band per chart: constrained Delaunay triangulation between the cut and region boundaries.
void addBands(const mesh::TriangleMesh& base, const mesh::UvCharts& charts, const Cut& cut, const Numbering& num,
              const MergeReuse& reuse, const std::vector<std::vector<int>>& region_out, TriangleList& tris, MergedMesh& out) {
  std::vector<int> removed_label(cut.removed.size(), -1);
  for (size_t f = 0; f < cut.removed.size(); ++f)
    if (cut.removed[f]) removed_label[f] = charts.triangle_chart[f];
  const mesh::UvLocator removed_locator(base.uvs, base.triangles, removed_label);
  for (const auto& [chart, edges] : cut.edges) {
    std::vector<int> point_out;
    const BandInput band = bandInput(base, chart, edges, num, reuse, region_out, point_out);
    const auto inBand = [&, chart = chart](const Eigen::Vector2d& c) {  // clang 14 cannot capture a structured binding
      if (!removed_locator.locate(c, chart)) return false;
      for (const auto& part : reuse.parts)
        if (part->work.chart == chart && part->work.inside->locate(c)) return false;
      return true;
    };
    const bool ccw = charts.charts[static_cast<size_t>(chart)].orientation > 0;
    std::vector<std::array<int, 3>> triangles;
    try {
      triangles = triangulateBand(band, inBand);
    } catch (const std::runtime_error& e) {
      const std::string fold = uvFoldUnderTheCut(base, charts, cut, chart);
      if (!fold.empty()) throw MergeError("merge: " + fold + " (" + e.what() + ")");
      throw;
    }
    for (const auto& t : triangles) {
      std::array<int, 3> o{point_out[static_cast<size_t>(t[0])], point_out[static_cast<size_t>(t[1])],
                           point_out[static_cast<size_t>(t[2])]};
      const auto& uv = out.mesh.uvs;
      if (!turnsLike(uv.row(o[0]).transpose(), uv.row(o[1]).transpose(), uv.row(o[2]).transpose(), ccw)) std::swap(o[1], o[2]);
      tris.push_back(o);
      out.triangle_origin.push_back({TriangleOrigin::Kind::Band, chart});
      ++out.stats.band_triangles;
    }
  }
}

}  // namespace

IncrementalMerge mergeRegionsReusing(const mesh::TriangleMesh& base, const std::vector<MergeGroup>& groups,
                                     const MergeOptions& options, const MergeReuse* previous) {
  validateOptions(options);
  validateBase(base);
  const region::LineSet& lines = validateGroups(groups, options.line_set);
  IncrementalMerge result;
  collectParts(base, groups, lines, options, previous, result);
  const MergeReuse& reuse = result.reuse;
  const mesh::UvCharts& charts = reuse.base_index->charts;
  const Cut cut = cutOf(base, charts, reuse);

  // Vertex numbering: kept base vertices, then the kept region vertices of each group.
  int added = 0;
  for (const auto& part : reuse.parts) added += static_cast<int>(part->kept.size());
  const Numbering num = numberVertices(cut.keep_base, added);
  std::vector<std::vector<int>> region_out(groups.size());
  for (size_t g = 0, k = 0; g < groups.size(); ++g) {
    const MergeGroupPart& part = *reuse.parts[g];
    region_out[g].assign(part.work.keep_vertex.size(), -1);
    for (int v : part.kept) region_out[g][static_cast<size_t>(v)] = num.new_out[k++];
  }

  MergedMesh& out = result.merged;
  allocate(out, num.count, base.hasSkin());
  copyVertices(base, num, reuse, region_out, out);
  TriangleList tris;
  addBaseAndRegionTriangles(base, cut, num, reuse, region_out, tris, out);
  addBands(base, charts, cut, num, reuse, region_out, tris, out);
  out.mesh.triangles.resize(static_cast<long>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) out.mesh.triangles(static_cast<long>(f), k) = tris[f][static_cast<size_t>(k)];

  out.line_vertices.assign(lines.lines.size(), {});
  for (int o = 0; o < num.count; ++o)
    if (out.wrinkle.line[static_cast<size_t>(o)] >= 0)
      out.line_vertices[static_cast<size_t>(out.wrinkle.line[static_cast<size_t>(o)])].push_back(o);
  for (const auto& part : reuse.parts) {
    out.group_chart.push_back(part->work.chart);
    out.stats.group_clipped.push_back(part->work.clipped_triangles > 0 ? 1 : 0);
    out.stats.group_clipped_away.push_back(part->triangles.empty() ? 1 : 0);
    out.stats.clipped_region_triangles += part->work.clipped_triangles;
  }
  out.stats.removed_base_triangles = static_cast<int>(out.removed_triangles.size());
  out.stats.removed_base_vertices = static_cast<int>(std::count(cut.keep_base.begin(), cut.keep_base.end(), 0));
  out.stats.added_vertices = added;
  out.stats.base_indices_preserved = num.preserved;
  return result;
}

MergedMesh mergeRegions(const mesh::TriangleMesh& base, const std::vector<MergeGroup>& groups, const MergeOptions& options) {
  return mergeRegionsReusing(base, groups, options, nullptr).merged;
}

}  // namespace furrow::merge
