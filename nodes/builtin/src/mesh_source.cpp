#include "furrow/nodes/mesh_source.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/mesh/read_mesh.h>

namespace furrow::nodes {

void MeshSource::declare(graph::NodeTypeBuilder& t) {
  t.doc("Reads a base mesh (glTF 2.0 .gltf/.glb with its skin, or OBJ) from a file.");
  t.input(Plugs::file, "").path().doc("Mesh file, relative to the rig file.");
  t.input(Plugs::requireSkin, false).doc("Fail unless the mesh is skinned.");
  t.input(Plugs::separateUvTiles, true)
      .doc(
          "Move UV charts that overlap other charts by whole UV tiles in u (furrow/mesh/uv_tiles.h), so every "
          "chart has UV area of its own; false keeps the file's UVs.");
  t.objectOutput(Plugs::mesh).doc("The triangle mesh with UVs and skin weights.");
  t.objectOutput(Plugs::skeleton).doc("The skin's joints and hierarchy.");
  t.affects({Plugs::file, Plugs::requireSkin, Plugs::separateUvTiles}, {Plugs::mesh, Plugs::skeleton});
}

void MeshSource::compute(graph::ComputeContext& c) const {
  const std::string& file = c.get(Plugs::file);
  if (file.empty()) throw std::invalid_argument("input 'file' is empty; name a .glb, .gltf or .obj file");
  mesh::ReadOptions options;
  options.uv_tiles.enabled = c.get(Plugs::separateUvTiles);
  mesh::LoadedMesh loaded = mesh::readMesh(c.resolvePath(file), options);
  for (auto& w : loaded.warnings) c.warn(std::move(w));
  const bool skinned = loaded.skeleton.has_value();
  if (!skinned && (c.get(Plugs::requireSkin) || c.isRequested(Plugs::skeleton))) {
    throw std::invalid_argument(c.resolvePath(file).string() + ": the mesh is not skinned (no glTF skin)");
  }
  c.set(Plugs::mesh, std::make_shared<MeshObject>(std::move(loaded.mesh)));
  if (skinned) c.set(Plugs::skeleton, std::make_shared<SkeletonObject>(std::move(*loaded.skeleton)));
}

FURROW_BUILTIN_NODE(MeshSource, "meshSource", 1)

}  // namespace furrow::nodes
