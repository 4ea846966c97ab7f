#include "furrow/region/renumber_lines.h"

#include <algorithm>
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
  Region out = built;
  out.group = group;
  out.lines = ids;
  out.line_set = &now;
  out.sites = std::make_shared<SiteIndex>(now, ids);
  for (VoronoiEdge& edge : out.voronoi_edges)
    for (SiteRef& site : edge.sites) site.line = renumberedLine(built.lines, ids, site.line);
  return out;
}

RegionMesh renumberRegionMesh(const RegionMesh& mesh, const Region& from, const Region& to) {
  if (from.lines.size() != to.lines.size())
    throw std::invalid_argument("renumberRegionMesh: the regions have " + std::to_string(from.lines.size()) + " and " +
                                std::to_string(to.lines.size()) + " lines");
  RegionMesh out = mesh;
  for (NearestSite& site : out.site) {
    const int renamed = renumberedLine(from.lines, to.lines, site.line);
    if (renamed < 0)
      throw std::invalid_argument("renumberRegionMesh: a vertex's site names line " + std::to_string(site.line) +
                                  ", not a line of the region");
    site.line = renamed;
  }
  return out;
}

int renumberedLine(const std::vector<int>& from, const std::vector<int>& to, int line) {
  if (from.size() != to.size()) return -1;
  const auto at = std::find(from.begin(), from.end(), line);
  return at == from.end() ? -1 : to[static_cast<size_t>(at - from.begin())];
}

}  // namespace furrow::region
