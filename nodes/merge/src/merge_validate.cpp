#include "merge_validate.h"

#include <sstream>

namespace furrow::merge::detail {

std::string formatUv(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

void validateOptions(const MergeOptions& o) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw MergeError(std::string("merge: option ") + name + " = " + std::to_string(v) + " must be finite and > 0");
  };
  positive(o.cut_margin, "cut_margin");
  positive(o.clip_margin, "clip_margin");
  if (!(o.clip_fade_length >= 0) || !std::isfinite(o.clip_fade_length))
    throw MergeError("merge: option clip_fade_length = " + std::to_string(o.clip_fade_length) + " must be finite and >= 0");
}

void validateBase(const mesh::TriangleMesh& base) {
  const int n = base.vertexCount();
  if (n == 0 || base.triangleCount() == 0) throw MergeError("merge: the base mesh has no vertices or no triangles");
  if (base.uvs.rows() == 0) throw MergeError("merge: the base mesh has no UVs (TEXCOORD_0); the merge works in UV space");
  if (base.uvs.rows() != n)
    throw MergeError("merge: the base mesh has " + std::to_string(n) + " positions but " + std::to_string(base.uvs.rows()) +
                     " UVs");
  if (base.normals.rows() != n)
    throw MergeError("merge: the base mesh has " + std::to_string(n) + " positions but " + std::to_string(base.normals.rows()) +
                     " normals (compute vertex normals first)");
  if (base.joints.rows() != base.weights.rows() || (base.hasSkin() && base.joints.rows() != n))
    throw MergeError("merge: the base mesh's joints (" + std::to_string(base.joints.rows()) + " rows) and weights (" +
                     std::to_string(base.weights.rows()) + " rows) must both be empty or both have one row per vertex");
  for (int v = 0; v < n; ++v) {
    if (!base.positions.row(v).allFinite() || !base.normals.row(v).allFinite() || !base.uvs.row(v).allFinite())
      throw MergeError("merge: base vertex " + std::to_string(v) + " has a non-finite position, normal or UV");
    if (base.hasSkin() && !base.weights.row(v).allFinite())
      throw MergeError("merge: base vertex " + std::to_string(v) + " has non-finite skin weights");
  }
  for (int f = 0; f < base.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k)
      if (base.triangles(f, k) < 0 || base.triangles(f, k) >= n)
        throw MergeError("merge: base triangle " + std::to_string(f) + " has vertex index " +
                         std::to_string(base.triangles(f, k)) + " outside [0, " + std::to_string(n) + ")");
}

const region::LineSet& validateGroups(const std::vector<MergeGroup>& groups, const region::LineSet* current) {
  const region::LineSet* lines = current;
  for (size_t g = 0; g < groups.size(); ++g) {
    const std::string at = "merge: group " + std::to_string(g);
    const MergeGroup& group = groups[g];
    if (!group.region || !group.mesh) throw MergeError(at + ": region and mesh must both be set");
    if (!group.region->line_set) throw MergeError(at + ": the region has no line set");
    if (lines && lines != group.region->line_set) {
      if (!current) throw MergeError(at + ": its region refers to another LineSet than group 0's (one merge, one line set)");
      for (int l : group.region->lines) {
        const auto& built = group.region->line_set->lines;
        if (l < 0 || static_cast<size_t>(l) >= built.size() || static_cast<size_t>(l) >= current->lines.size() ||
            !region::sameRegionInputs(built[static_cast<size_t>(l)], current->lines[static_cast<size_t>(l)]))
          throw MergeError(at + ": its region was built from other lines than the current line set's (line " + std::to_string(l) +
                           "); rebuild the region");
      }
    }
    if (!lines) lines = group.region->line_set;
    const region::RegionMesh& rm = *group.mesh;
    const long nv = rm.uv.rows();
    if (rm.uv.cols() != 2 || rm.triangles.cols() != 3 || static_cast<long>(rm.site.size()) != nv ||
        rm.distance_model.size() != nv)
      throw MergeError(at + ": region mesh arrays disagree (uv " + std::to_string(nv) + " x " + std::to_string(rm.uv.cols()) +
                       ", sites " + std::to_string(rm.site.size()) + ", distances " + std::to_string(rm.distance_model.size()) +
                       ")");
    if (rm.triangles.rows() == 0) throw MergeError(at + ": the region mesh has no triangles");
    for (long v = 0; v < nv; ++v) {
      if (!rm.uv.row(v).allFinite() || !std::isfinite(rm.distance_model(v)))
        throw MergeError(at + ": region vertex " + std::to_string(v) + " has a non-finite UV or distance");
      const int l = rm.site[static_cast<size_t>(v)].line;
      if (l < 0 || l >= static_cast<int>(lines->lines.size()))
        throw MergeError(at + ": region vertex " + std::to_string(v) + " has no valid nearest line (" + std::to_string(l) + ")");
    }
    for (long f = 0; f < rm.triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        if (rm.triangles(f, k) < 0 || rm.triangles(f, k) >= nv)
          throw MergeError(at + ": region triangle " + std::to_string(f) + " has vertex index " +
                           std::to_string(rm.triangles(f, k)));
  }
  static const region::LineSet empty;
  return lines ? *lines : empty;
}

int chartOfGroup(const region::Region& region, int group, const mesh::UvLocator& locator, const mesh::UvCharts& charts) {
  const region::LineSet& ls = *region.line_set;
  int chart = -1, chart_line = -1;
  if (region.lines.empty()) throw MergeError("merge: group " + std::to_string(group) + " has no lines");
  for (int l : region.lines) {
    const region::WrinkleLine& line = ls.lines.at(static_cast<size_t>(l));
    for (size_t i = 0; i < line.points.size(); ++i) {
      const int source = (static_cast<size_t>(l) < ls.source_index.size() && i < ls.source_index[static_cast<size_t>(l)].size())
                             ? ls.source_index[static_cast<size_t>(l)][i]
                             : static_cast<int>(i);
      const std::string where = "merge: group " + std::to_string(group) + ", line '" + line.name + "' (index " +
                                std::to_string(l) + "), " + (source >= 0 ? "point " + std::to_string(source) : "junction point") +
                                " " + formatUv(line.points[i]);
      const auto loc = locator.locate(line.points[i]);
      if (!loc) throw MergeError(where + " lies outside every UV chart of the base mesh");
      const int c = charts.triangle_chart[static_cast<size_t>(loc->triangle)];
      if (chart < 0) chart = c, chart_line = l;
      else if (c != chart)
        throw MergeError(where + " lies in UV chart " + std::to_string(c) + " but line '" +
                         ls.lines[static_cast<size_t>(chart_line)].name + "' lies in chart " + std::to_string(chart) +
                         ": a wrinkle group must lie in one chart");
    }
  }
  return chart;
}

}  // namespace furrow::merge::detail
