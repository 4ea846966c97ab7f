#include "furrow/nodes/remesh.h"

#include "furrow/nodes/objects.h"
#include "furrow/region/renumber_lines.h"
#include "registration.h"

#include <algorithm>

namespace furrow::nodes {
namespace {

// The mesh of group `g`. A region kept across a renumbering of the groups (voronoi_region.h)
// still carries the index it was built for; its errors name the group's index now.
region::RegionMesh remeshGroup(const region::Region& region, int g, const region::RemeshOptions& options) {
  if (region.group == g) return region::remeshRegion(region, options);
  region::Region renumbered = region;
  renumbered.group = g;
  return region::remeshRegion(renumbered, options);
}

bool sameOptions(const region::RemeshOptions& a, const region::RemeshOptions& b) {
  return a.spacing == b.spacing && a.growth == b.growth && a.max_size == b.max_size && a.angle_bound == b.angle_bound &&
         a.anisotropic == b.anisotropic;
}

// Refuses, before meshing anything, a rig whose meshes would pass the budget.
void checkVertexBudget(const RegionsObject& regions, const region::RemeshOptions& options) {
  double total = 0.0, worst = 0.0;
  size_t worst_group = 0;
  for (size_t g = 0; g < regions.groups.size(); ++g) {
    const double estimate = region::estimateRemeshVertices(*regions.groups[g].region, options);
    total += estimate;
    if (estimate > worst) worst = estimate, worst_group = g;
  }
  if (!(total <= static_cast<double>(Remesh::kVertexBudget)))
    throw std::invalid_argument("the region meshes would need about " +
                                std::to_string(static_cast<long long>(std::min(total, 9e18))) + " vertices, over the budget of " +
                                std::to_string(Remesh::kVertexBudget) + " per rig (group " + std::to_string(worst_group) +
                                " alone about " + std::to_string(static_cast<long long>(std::min(worst, 9e18))) +
                                "): raise plug 'spacing' or the lines' a0");
}

}  // namespace

void Remesh::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "Triangle mesh of each group's region: an edge loop on every line, vertices on every contour "
      "(paper section 3.3, Fig. 4).");
  t.objectInput(Plugs::regions).doc("Regions (voronoiRegion.regions).");
  t.input(Plugs::spacing, 0.0)
      .minimum(0.0)
      .doc("Edge length along the lines (model units); 0 = a0 / 2 (0.75 a0 when anisotropic).");
  t.input(Plugs::growth, 0.5).minimum(0.0).doc("Growth of the triangle size away from the line, per x / a.");
  t.input(Plugs::maxSize, 0.0).minimum(0.0).doc("Largest edge length (UV); 0 = none.");
  t.input(Plugs::angleBound, 0.125).range(1e-6, 0.125).doc("Bound on sin^2 of the smallest angle (0.125 ~ 20.7 deg).");
  // Version 2: anisotropic meshes became the default. A version-1 rig that did not set the plug
  // meant the isotropic mesh: it loads as it was made.
  t.migration([](int from, graph::Json& values) {
    if (from < 2 && !values.contains("anisotropic")) values["anisotropic"] = false;
  });
  t.input(Plugs::anisotropic, region::RemeshOptions{}.anisotropic)
      .doc(
          "Edges along the lines and contours as long as 'spacing' (growing away from the line), across them the "
          "gaps between contour levels; off: isotropic Delaunay refinement to 'angleBound'.");
  t.objectOutput(Plugs::regionMeshes).doc("Mesh of every group's region.");
  t.output(Plugs::vertexCount).doc("Vertices over all groups.");
  t.output(Plugs::triangleCount).doc("Triangles over all groups.");
  t.output(Plugs::minAngle).doc("Smallest triangle angle (degrees).");
  t.output(Plugs::rebuiltGroups).doc("Groups meshed anew by the last evaluation.");
  t.affects({Plugs::regions, Plugs::spacing, Plugs::growth, Plugs::maxSize, Plugs::angleBound, Plugs::anisotropic},
            {Plugs::regionMeshes, Plugs::vertexCount, Plugs::triangleCount, Plugs::minAngle, Plugs::rebuiltGroups});
}

void Remesh::compute(graph::ComputeContext& c) const {
  auto regions = c.get(Plugs::regions);
  region::RemeshOptions options;
  options.spacing = c.get(Plugs::spacing);
  options.growth = c.get(Plugs::growth);
  options.max_size = c.get(Plugs::maxSize);
  options.angle_bound = c.get(Plugs::angleBound);
  options.anisotropic = c.get(Plugs::anisotropic);
  std::shared_ptr<const RegionMeshesObject> previous = c.previous(Plugs::regionMeshes);
  if (previous && !sameOptions(previous->options, options)) previous = nullptr;
  auto result = std::make_shared<RegionMeshesObject>();
  result->regions = regions;
  result->options = options;
  checkVertexBudget(*regions, options);
  std::vector<graph::Int> rebuilt;
  graph::Int vertices = 0, triangles = 0;
  double minAngle = 180.0;
  for (size_t g = 0; g < regions->groups.size(); ++g) {
    const auto& region = regions->groups[g].region;
    std::shared_ptr<const region::RegionMesh> mesh, renumberedFrom;
    const auto& from = regions->groups[g].renumberedFrom;
    if (previous) {
      for (size_t k = 0; k < previous->meshes.size(); ++k) {
        const auto& before = previous->regions->groups[k].region;
        if (before == region) mesh = previous->meshes[k];
        else if (from && before == from && !mesh) renumberedFrom = previous->meshes[k];
      }
    }
    if (!mesh && renumberedFrom)
      mesh = std::make_shared<const region::RegionMesh>(region::renumberRegionMesh(*renumberedFrom, *from, *region));
    else renumberedFrom = nullptr;
    if (!mesh) {
      mesh = std::make_shared<const region::RegionMesh>(remeshGroup(*region, static_cast<int>(g), options));
      rebuilt.push_back(static_cast<graph::Int>(g));
    }
    vertices += mesh->uv.rows();
    triangles += mesh->triangles.rows();
    minAngle = std::min(minAngle, mesh->min_angle_deg);
    result->meshes.push_back(std::move(mesh));
    result->renumberedFrom.push_back(std::move(renumberedFrom));
  }
  c.set(Plugs::vertexCount, vertices);
  c.set(Plugs::triangleCount, triangles);
  c.set(Plugs::minAngle, minAngle);
  c.set(Plugs::rebuiltGroups, std::move(rebuilt));
  c.set(Plugs::regionMeshes, std::move(result));
}

FURROW_BUILTIN_NODE(Remesh, "remesh", 2)

}  // namespace furrow::nodes
