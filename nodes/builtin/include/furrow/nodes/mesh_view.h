#pragma once
// Zero-copy views of the mesh inside a graph object, for host adapters (C API, Python, Blender):
// pointers into the object's arrays, valid while the caller holds the object (graph::ObjectPtr).
#include <furrow/graph/value.h>

#include <optional>

namespace furrow::nodes {

/// Row-major arrays; every pointer is into the object, never a copy.
struct MeshView {
  int vertex_count = 0;               ///< N
  int triangle_count = 0;             ///< F
  const double* positions = nullptr;  ///< N x 3, model units (posed, for a PosedMesh)
  const double* normals = nullptr;    ///< N x 3, unit (null if the mesh has none)
  const double* uvs = nullptr;        ///< N x 2, glTF convention (null if none)
  const int* triangles = nullptr;     ///< F x 3, counter-clockwise, 32-bit indices
};

/// The view of a Mesh, MergedMesh or PosedMesh object; nullopt for any other object type.
std::optional<MeshView> meshViewOf(const graph::Object& object);

}  // namespace furrow::nodes
