#include "furrow/nodes/merge.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/merge/merge_regions.h>

namespace furrow::nodes {

void Merge::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "Puts the region meshes into the base mesh: cut, band triangulation, lift to 3-D "
      "(paper section 3.3, Fig. 5). The result is watertight where the base was.");
  t.objectInput(Plugs::mesh).doc("The base mesh.");
  t.objectInput(Plugs::regionMeshes).doc("Region meshes (remesh.regionMeshes).");
  t.input(Plugs::lift, "pn").choices({"pn", "flat"}).doc("pn: on the smooth PN-triangle surface; flat: on the base triangles.");
  t.input(Plugs::distance, "skin")
      .choices({"skin", "uv"})
      .doc(
          "What the profile's x0 measures. skin: the distance on the rest surface, so the crease is a0 wide "
          "however the UV map stretches; uv: UV distance times the line's sigma.");
  t.input(Plugs::cutMargin, 0.5).minimum(0.0).doc("Cut margin around the region, times its boundary edge length.");
  t.input(Plugs::clipMargin, 0.5).minimum(0.0).doc("Clip margin at chart boundaries, times the boundary edge length.");
  t.input(Plugs::clipFadeLength, 0.0).minimum(0.0).doc("Depth fade length at a chart clip (model units); 0 = the reach.");
  t.objectOutput(Plugs::merged).doc("The merged mesh with wrinkle attributes.");
  t.output(Plugs::vertexCount).doc("Vertices of the merged mesh.");
  t.output(Plugs::addedVertices).doc("Region vertices added.");
  t.output(Plugs::removedVertices).doc("Base vertices removed under the regions.");
  t.output(Plugs::clippedGroups).doc("Groups clipped at their chart boundary.");
  t.output(Plugs::rebuiltGroups).doc("Groups merged anew by the last evaluation (the others reused).");
  t.affects({Plugs::mesh, Plugs::regionMeshes, Plugs::lift, Plugs::distance, Plugs::cutMargin, Plugs::clipMargin,
             Plugs::clipFadeLength},
            {Plugs::merged, Plugs::vertexCount, Plugs::addedVertices, Plugs::removedVertices, Plugs::clippedGroups,
             Plugs::rebuiltGroups});
}

void Merge::compute(graph::ComputeContext& c) const {
  auto base = c.get(Plugs::mesh);
  auto meshes = c.get(Plugs::regionMeshes);
  std::vector<merge::MergeGroup> groups;
  for (size_t g = 0; g < meshes->meshes.size(); ++g) {
    const auto& group = meshes->regions->groups[g];
    const auto& renumberedFrom = g < meshes->renumberedFrom.size() ? meshes->renumberedFrom[g] : nullptr;
    groups.push_back({group.region.get(), meshes->meshes[g].get(), renumberedFrom ? group.renumberedFrom.get() : nullptr,
                      renumberedFrom.get()});
  }
  merge::MergeOptions options;
  options.lift = c.get(Plugs::lift) == "flat" ? merge::LiftMode::Flat : merge::LiftMode::PnTriangles;
  options.profile_distance = c.get(Plugs::distance) == "uv" ? merge::ProfileDistance::Uv : merge::ProfileDistance::Skin;
  options.cut_margin = c.get(Plugs::cutMargin);
  options.clip_margin = c.get(Plugs::clipMargin);
  options.clip_fade_length = c.get(Plugs::clipFadeLength);
  options.line_set = &meshes->regions->lines->set;  // unchanged groups keep regions of an older set
  const std::shared_ptr<const MergedMeshObject> previous = c.previous(Plugs::merged);
  auto merged = merge::mergeRegionsReusing(base->mesh, groups, options, previous ? &previous->reuse : nullptr);
  auto result = std::make_shared<MergedMeshObject>();
  result->merged = std::move(merged.merged);
  result->reuse = std::move(merged.reuse);
  result->regionMeshes = meshes;
  result->base = base;
  const auto& stats = result->merged.stats;
  std::vector<graph::Int> clipped;
  for (size_t g = 0; g < stats.group_clipped.size(); ++g) {
    if (stats.group_clipped[g]) clipped.push_back(static_cast<graph::Int>(g));
    if (g < stats.group_clipped_away.size() && stats.group_clipped_away[g]) {
      std::string names;
      for (int l : meshes->regions->groups[g].region->lines)
        names += (names.empty() ? "'" : ", '") + meshes->regions->lines->set.lines[static_cast<size_t>(l)].name + "'";
      c.warn("group " + std::to_string(g) + " (line " + names + ") lies within the clip margin of its UV chart's border " +
             "everywhere (a seam): its whole region was clipped away, so it makes no wrinkle");
    }
  }
  c.set(Plugs::vertexCount, graph::Int(result->merged.mesh.vertexCount()));
  c.set(Plugs::addedVertices, graph::Int(stats.added_vertices));
  c.set(Plugs::removedVertices, graph::Int(stats.removed_base_vertices));
  c.set(Plugs::clippedGroups, std::move(clipped));
  c.set(Plugs::rebuiltGroups, std::vector<graph::Int>(merged.merged_groups.begin(), merged.merged_groups.end()));
  c.set(Plugs::merged, std::move(result));
}

FURROW_BUILTIN_NODE(Merge, "merge", 1)

}  // namespace furrow::nodes
