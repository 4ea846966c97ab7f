#include "furrow/nodes/voronoi_region.h"

#include "furrow/nodes/objects.h"
#include "furrow/region/renumber_lines.h"
#include "registration.h"

namespace furrow::nodes {
namespace {

// The group's lines are the same lines (in what a region reads of them), with the same ids, as in
// the set a region was built from; its index among the groups may differ (nothing in a region
// depends on it but its messages).
bool sameGroup(const region::LineSet& now, int group, const region::LineSet& before, const region::Region& built) {
  const auto& ids = now.groups[group];
  if (built.lines != ids) return false;
  for (int id : ids) {
    if (id >= static_cast<int>(before.lines.size()) || !region::sameRegionInputs(now.lines[id], before.lines[id])) return false;
  }
  return true;
}

}  // namespace

void VoronoiRegion::declare(graph::NodeTypeBuilder& t) {
  t.doc("Deformation region of each line group from the segment Voronoi diagram (paper section 3.2).");
  t.objectInput(Plugs::lineSet).doc("Validated lines (wrinkleLines.lineSet).");
  t.input(Plugs::levels, region::RegionOptions{}.levels).minimum(1e-9).doc("Contour levels x / a; the reach is always added.");
  t.input(Plugs::arcTolerance, 0.01).minimum(1e-6).doc("Chord error of arcs, as a fraction of a.");
  t.objectOutput(Plugs::regions).doc("Region of every group.");
  t.output(Plugs::groupCount).doc("Number of groups.");
  t.output(Plugs::rebuiltGroups).doc("Groups computed anew by the last evaluation.");
  t.affects({Plugs::lineSet, Plugs::levels, Plugs::arcTolerance}, {Plugs::regions, Plugs::groupCount, Plugs::rebuiltGroups});
}

void VoronoiRegion::compute(graph::ComputeContext& c) const {
  auto lines = c.get(Plugs::lineSet);
  region::RegionOptions options;
  options.levels = c.get(Plugs::levels);
  options.arc_tolerance = c.get(Plugs::arcTolerance);
  std::shared_ptr<const RegionsObject> previous = c.previous(Plugs::regions);
  if (previous && (previous->options.levels != options.levels || previous->options.arc_tolerance != options.arc_tolerance)) {
    previous = nullptr;
  }
  auto result = std::make_shared<RegionsObject>();
  result->options = options;
  result->lines = lines;
  std::vector<graph::Int> rebuilt;
  for (size_t g = 0; g < lines->set.groups.size(); ++g) {
    RegionsObject::Group group;
    if (previous) {
      for (const auto& old : previous->groups) {
        if (sameGroup(lines->set, static_cast<int>(g), old.builtFrom->set, *old.region)) {
          group = {old.region, old.builtFrom, nullptr, nullptr};
          break;
        }
      }
      // The same lines under new ids (a line before them deleted or inserted): a renumbered copy.
      for (size_t k = 0; !group.region && k < previous->groups.size(); ++k) {
        const auto& old = previous->groups[k];
        if (auto renumbered = region::renumberRegion(*old.region, lines->set, static_cast<int>(g)))
          group = {std::make_shared<const region::Region>(std::move(*renumbered)), lines, old.region, old.builtFrom};
      }
    }
    if (!group.region) {
      group.region = std::make_shared<const region::Region>(region::buildRegion(lines->set, static_cast<int>(g), options));
      group.builtFrom = lines;
      rebuilt.push_back(static_cast<graph::Int>(g));
    }
    result->groups.push_back(std::move(group));
  }
  c.set(Plugs::groupCount, graph::Int(result->groups.size()));
  c.set(Plugs::rebuiltGroups, std::move(rebuilt));
  c.set(Plugs::regions, std::move(result));
}

FURROW_BUILTIN_NODE(VoronoiRegion, "voronoiRegion", 1)

}  // namespace furrow::nodes
