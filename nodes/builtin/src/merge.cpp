#include "furrow/nodes/merge.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/merge/merge_regions.h>

namespace furrow::nodes {

void Merge::declare(graph::NodeTypeBuilder& t) {
  t.doc("Puts the region meshes into the base mesh: cut, band triangulation, lift to 3-D "
        "(paper section 3.3, Fig. 5). The result is watertight where the base was.");
  t.objectInput("mesh", std::string(MeshObject::kTypeName)).doc("The base mesh.");
  t.objectInput("regionMeshes", std::string(RegionMeshesObject::kTypeName)).doc("Region meshes (remesh.regionMeshes).");
  t.input("lift", "pn").choices({"pn", "flat"}).doc("pn: on the smooth PN-triangle surface; flat: on the base triangles.");
  t.input("distance", "skin").choices({"skin", "uv"}).doc(
      "What the profile's x0 measures. skin: the distance on the rest surface, so the crease is a0 wide "
      "however the UV map stretches; uv: UV distance times the line's sigma.");
  t.input("cutMargin", 0.5).minimum(0.0).doc("Cut margin around the region, times its boundary edge length.");
  t.input("clipMargin", 0.5).minimum(0.0).doc("Clip margin at chart boundaries, times the boundary edge length.");
  t.input("clipFadeLength", 0.0).minimum(0.0).doc("Depth fade length at a chart clip (model units); 0 = the reach.");
  t.objectOutput("merged", std::string(MergedMeshObject::kTypeName)).doc("The merged mesh with wrinkle attributes.");
  t.output("vertexCount", graph::ValueType::Int).doc("Vertices of the merged mesh.");
  t.output("addedVertices", graph::ValueType::Int).doc("Region vertices added.");
  t.output("removedVertices", graph::ValueType::Int).doc("Base vertices removed under the regions.");
  t.output("clippedGroups", graph::ValueType::IntArray).doc("Groups clipped at their chart boundary.");
  t.output("rebuiltGroups", graph::ValueType::IntArray).doc("Groups merged anew by the last evaluation (the others reused).");
  t.affects({"mesh", "regionMeshes", "lift", "distance", "cutMargin", "clipMargin", "clipFadeLength"},
            {"merged", "vertexCount", "addedVertices", "removedVertices", "clippedGroups", "rebuiltGroups"});
}

void Merge::compute(graph::ComputeContext& c) const {
  auto base = c.getObject<MeshObject>("mesh");
  auto meshes = c.getObject<RegionMeshesObject>("regionMeshes");
  std::vector<merge::MergeGroup> groups;
  for (size_t g = 0; g < meshes->meshes.size(); ++g) {
    groups.push_back({meshes->regions->groups[g].region.get(), meshes->meshes[g].get()});
  }
  merge::MergeOptions options;
  options.lift = c.get<std::string>("lift") == "flat" ? merge::LiftMode::Flat : merge::LiftMode::PnTriangles;
  options.profile_distance = c.get<std::string>("distance") == "uv" ? merge::ProfileDistance::Uv : merge::ProfileDistance::Skin;
  options.cut_margin = c.get<double>("cutMargin");
  options.clip_margin = c.get<double>("clipMargin");
  options.clip_fade_length = c.get<double>("clipFadeLength");
  options.line_set = &meshes->regions->lines->set;  // unchanged groups keep regions of an older set
  const MergedMeshObject* previous = nullptr;
  if (const auto* p = std::get_if<graph::ObjectPtr>(&c.previous("merged")); p && *p)
    previous = static_cast<const MergedMeshObject*>(p->get());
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
  }
  c.set("vertexCount", graph::Int(result->merged.mesh.vertexCount()));
  c.set("addedVertices", graph::Int(stats.added_vertices));
  c.set("removedVertices", graph::Int(stats.removed_base_vertices));
  c.set("clippedGroups", std::move(clipped));
  c.set("rebuiltGroups", std::vector<graph::Int>(merged.merged_groups.begin(), merged.merged_groups.end()));
  c.set("merged", graph::ObjectPtr(std::move(result)));
}

FURROW_BUILTIN_NODE(Merge, "merge", 1)

}  // namespace furrow::nodes
