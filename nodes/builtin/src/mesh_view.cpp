#include "furrow/nodes/mesh_view.h"

#include "furrow/nodes/objects.h"

namespace furrow::nodes {

std::optional<MeshView> meshViewOf(const graph::Object& object) {
  const mesh::TriangleMesh* rest = restMeshOf(object);
  if (!rest) return std::nullopt;
  MeshView view;
  view.vertex_count = rest->vertexCount();
  view.triangle_count = rest->triangleCount();
  view.triangles = rest->triangles.data();
  view.uvs = rest->uvs.rows() == rest->vertexCount() && rest->vertexCount() > 0 ? rest->uvs.data() : nullptr;
  if (auto* posed = dynamic_cast<const PosedMeshObject*>(&object)) {
    view.positions = posed->positions.data();
    view.normals = posed->normals.rows() ? posed->normals.data() : nullptr;
  } else {
    view.positions = rest->positions.data();
    view.normals = rest->normals.rows() == rest->vertexCount() && rest->vertexCount() > 0 ? rest->normals.data() : nullptr;
  }
  return view;
}

}  // namespace furrow::nodes
