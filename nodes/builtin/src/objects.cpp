#include "furrow/nodes/objects.h"

#include <algorithm>

namespace furrow::nodes {

std::string MeshObject::summary() const {
  return "Mesh: " + std::to_string(mesh.vertexCount()) + " vertices, " + std::to_string(mesh.triangleCount()) + " triangles" +
         (mesh.hasSkin() ? ", skinned" : "");
}

std::string SkeletonObject::summary() const { return "Skeleton: " + std::to_string(skeleton.jointCount()) + " joints"; }

std::string LineSetObject::summary() const {
  return "LineSet: " + std::to_string(set.lines.size()) + " lines in " + std::to_string(set.groups.size()) + " groups, " +
         std::to_string(set.junctions.size()) + " junctions";
}

std::string RegionsObject::summary() const {
  size_t contours = 0, edges = 0;
  for (const auto& g : groups) {
    contours += g.region->contours.size();
    edges += g.region->voronoi_edges.size();
  }
  return "Regions: " + std::to_string(groups.size()) + " groups, " + std::to_string(contours) + " contours, " +
         std::to_string(edges) + " Voronoi edges";
}

std::string RegionMeshesObject::summary() const {
  long vertices = 0, triangles = 0;
  double minAngle = 180;
  for (const auto& m : meshes) {
    vertices += m->uv.rows();
    triangles += m->triangles.rows();
    minAngle = std::min(minAngle, m->min_angle_deg);
  }
  // An anisotropic mesh's smallest angle is its long triangles' along the lines, by design.
  const std::string shape =
      options.anisotropic ? "anisotropic (long along the lines)" : "min angle " + std::to_string(minAngle) + " deg";
  return "RegionMeshes: " + std::to_string(meshes.size()) + " groups, " + std::to_string(vertices) + " vertices, " +
         std::to_string(triangles) + " triangles, " + shape;
}

std::string MergedMeshObject::summary() const {
  return "MergedMesh: " + std::to_string(merged.mesh.vertexCount()) + " vertices (" +
         std::to_string(merged.stats.added_vertices) + " added, " + std::to_string(merged.stats.removed_base_vertices) +
         " removed), " + std::to_string(merged.mesh.triangleCount()) + " triangles";
}

}  // namespace furrow::nodes

namespace furrow::nodes {

std::string PoseObject::summary() const {
  size_t set = 0;
  for (const auto& j : pose.joints) set += (j.rotation || j.translation) ? 1 : 0;
  return "Pose: " + std::to_string(set) + " of " + std::to_string(pose.joints.size()) + " joints set, frame " +
         std::to_string(frame);
}

std::string WrinkleBindingObject::summary() const {
  return "WrinkleBinding: " + std::to_string(binding.line_count) + " lines, " + std::to_string(binding.vertices.size()) +
         " wrinkle vertices";
}

std::string WrinkleDeformationObject::summary() const {
  return "WrinkleDeformation: " + std::to_string(depths.size()) + " line depths, max " +
         std::to_string(depths.size() ? depths.maxCoeff() : 0.0) +
         (mode == animation::WrinkleMode::RestSpace ? ", rest space" : ", along skinned normals");
}

std::string PosedMeshObject::summary() const {
  return "PosedMesh: " + std::to_string(positions.rows()) + " vertices" + (deformation ? ", wrinkled" : "");
}

const mesh::TriangleMesh* restMeshOf(const graph::Object& object) {
  if (auto* m = dynamic_cast<const MeshObject*>(&object)) return &m->mesh;
  if (auto* m = dynamic_cast<const MergedMeshObject*>(&object)) return &m->merged.mesh;
  if (auto* m = dynamic_cast<const PosedMeshObject*>(&object)) return m->restMesh;
  return nullptr;
}

}  // namespace furrow::nodes
