#include "furrow/region/renumber_lines.h"

#include <stdexcept>
#include <string>

namespace furrow::region {

std::optional<Region> renumberRegion(const Region& built, const LineSet& now, int group) {
  if (group < 0 || static_cast<size_t>(group) >= now.groups.size() || !built.line_set) return std::nullopt;
  const std::vector<int>& ids = now.groups[static_cast<size_t>(group)];
  if (ids.size() != built.lines.size() || ids == built.lines) return std::nullopt;
  const LineSet& before = *built.line_set;
  for (size_t i = 0; i < ids.size(); ++i) {
    const int old_id = built.lines[i];
    if (static_cast<size_t>(old_id) >= before.lines.size() || static_cast<size_t>(ids[i]) >= now.lines.size() ||
        !sameRegionInputs(now.lines[static_cast<size_t>(ids[i])], before.lines[static_cast<size_t>(old_id)]))
      return std::nullopt;
  }
  const auto renamed = [&](int old_id) {
    for (size_t i = 0; i < built.lines.size(); ++i)
      if (built.lines[i] == old_id) return ids[i];
    return -1;  // not a line of the group: cannot happen for a region buildRegion made
  };
  Region out = built;
  out.group = group;
  out.lines = ids;
  out.line_set = &now;
  out.sites = std::make_shared<SiteIndex>(now, ids);
  for (VoronoiEdge& edge : out.voronoi_edges)
    for (SiteRef& site : edge.sites) site.line = renamed(site.line);
  return out;
}

RegionMesh renumberRegionMesh(const RegionMesh& mesh, const Region& from, const Region& to) {
  if (from.lines.size() != to.lines.size())
    throw std::invalid_argument("renumberRegionMesh: the regions have " + std::to_string(from.lines.size()) + " and " +
                                std::to_string(to.lines.size()) + " lines");
  RegionMesh out = mesh;
  for (NearestSite& site : out.site) {
    size_t i = 0;
    while (i < from.lines.size() && from.lines[i] != site.line) ++i;
    if (i == from.lines.size())
      throw std::invalid_argument("renumberRegionMesh: a vertex's site names line " + std::to_string(site.line) +
                                  ", not a line of the region");
    site.line = to.lines[i];
  }
  return out;
}

}  // namespace furrow::region
