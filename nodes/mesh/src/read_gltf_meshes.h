#pragma once
// Internal to furrow_mesh: which of a glTF file's meshes readGltf reads, and reading their
// primitives (geometry, UVs, skin) into one TriangleMesh. readGltf (read_mesh.h) documents the
// behaviour the user sees; this is its implementation, split from the container and node code.
#include "furrow/mesh/mesh_checks.h"
#include "furrow/mesh/types.h"
#include "gltf_context.h"

#include <array>
#include <vector>

namespace furrow::mesh::detail {

/// A node that instantiates a mesh.
struct MeshInstance {
  int node = -1;
  int mesh = -1;
};

/// What readGltf reads: every mesh bound to `skin` (skinned file), or every mesh node (no skin).
struct MeshSelection {
  int skin = -1;                        ///< -1: the file has no skinned mesh node
  std::vector<MeshInstance> instances;  ///< node order; a skinned mesh used by two nodes once
};

/// Skinned: the skin of the first node (node order) with a mesh and a skin; every node with a mesh
/// and that skin is read (a mesh instantiated twice with the same skin is read once: glTF ignores
/// a skinned mesh node's transform, so both copies would coincide); nodes with a mesh and no or
/// another skin are ignored. Unskinned: every node with a mesh. Warnings name what was ignored.
/// Errors (MeshFileError): no node instantiates a mesh; a node's mesh or skin index out of range.
MeshSelection selectMeshes(const GltfContext& ctx, Warnings& warnings);

/// One primitive, in primitive-local vertex indices.
struct PrimitiveData {
  Positions positions;
  Normals normals;
  Uvs uvs;
  std::vector<std::array<int, 3>> triangles;
  JointIndices joints;   ///< empty unless skinned
  JointWeights weights;  ///< empty unless skinned
};

/// What was repaired in a mesh's skin weights (summed over its primitives).
struct SkinRepairs {
  int off_vertices = 0;       ///< weight sums off by more than float storage explains
  double max_deviation = 0;   ///< the largest |sum - 1| among them
  int truncated = 0;          ///< vertices with more than 4 influences (4 largest kept)
  int merged_duplicates = 0;  ///< vertices naming one joint in two slots (merged into one)
};

/// Reads every primitive of mesh instance `instance` (POSITION, NORMAL or computed, TEXCOORD_0,
/// indices / strips / fans, JOINTS_n / WEIGHTS_n when `skinned`). Normals must be unit length
/// within checks.normal_length_tolerance. Skin weights the validator would reject are
/// renormalised when their sum is within checks.weight_sum_tolerance (4/255 at least for
/// quantised weights), refused naming the mesh, primitive and vertex otherwise. Appends notes to
/// `warnings` (computed normals, morph targets ignored, the SkinRepairs of the mesh).
/// Errors: MeshFileError naming mesh, primitive and field (see readGltf).
std::vector<PrimitiveData> readMeshPrimitives(const GltfContext& ctx, const MeshInstance& instance, bool skinned,
                                              const MeshCheckOptions& checks, Warnings& warnings);

/// Concatenates primitives (vertex indices offset), in order. Complexity O(total size).
TriangleMesh concatenatePrimitives(const std::vector<PrimitiveData>& parts, bool skinned);

}  // namespace furrow::mesh::detail
