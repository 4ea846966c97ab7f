#pragma once
// MeshSource ("meshSource", version 1): reads a base mesh from a file.
//
// Reads:    file (path, resolved relative to the rig file): glTF 2.0 (.gltf, .glb) or OBJ;
//           requireSkin (fail if the mesh is not skinned); separateUvTiles (default true: UV
//           charts overlapping other charts are moved by whole UV tiles in u, with a warning per
//           mesh, so a UV point names one place on the surface; furrow/mesh/uv_tiles.h).
// Computes: mesh (a Mesh object: positions, normals, UVs, triangles, skin weights) and skeleton
//           (a Skeleton object; glTF skins only) from one read (furrow::mesh::readMesh).
// Affects:  file, requireSkin and separateUvTiles affect both outputs. The file's content is not
//           watched: touch the plug (or reload the rig) after changing the file on disk.
// Errors:   missing or corrupt file, no UVs, non-triangle primitives, weights not summing to 1,
//           ... (furrow/mesh/read_mesh.h), and asking for the skeleton of an unskinned mesh.
// Warnings: the reader's notes (e.g. "normals missing, computed").
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct MeshObject;
struct SkeletonObject;

class MeshSource final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::Input<std::string> file{"file"};
    static constexpr graph::Input<bool> requireSkin{"requireSkin"};
    static constexpr graph::Input<bool> separateUvTiles{"separateUvTiles"};
    static constexpr graph::ObjectOutput<MeshObject> mesh{"mesh"};
    static constexpr graph::ObjectOutput<SkeletonObject> skeleton{"skeleton"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
