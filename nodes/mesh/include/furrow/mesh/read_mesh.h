#pragma once
// Mesh input: glTF 2.0 (.gltf / .glb, via tinygltf) and Wavefront OBJ (via tinyobjloader).

#include "furrow/mesh/mesh_checks.h"
#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/write_mesh.h"
#include "furrow/mesh/types.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace furrow::mesh {

/// What a reader returns. The graph wraps mesh and skeleton into shared_ptr<const T>.
struct LoadedMesh {
  TriangleMesh mesh;
  std::optional<Skeleton> skeleton;  ///< set iff the mesh is skinned (glTF only)
  /// glTF only, skinned meshes: the file's animations (joint channels; morph weights of the mesh
  /// node), in file order. LINEAR / STEP samplers; CUBICSPLINE channels are skipped (warning).
  std::vector<Animation> animations;
  std::string mesh_name;             ///< glTF mesh name / first OBJ object name
  Warnings warnings;                 ///< non-fatal notes, in the order they arose
};

struct ReadOptions {
  /// Applied to the result (UVs required, weight-sum tolerance 1e-3, unit normals, ...).
  MeshCheckOptions checks;
};

/// The largest mesh file read (.glb, .gltf, .obj): 2 GiB. Readers hold the whole file in memory; a
/// larger file is refused before it is read. (A .gltf's external .bin buffers are not checked
/// against it: tinygltf reads them as they are.)
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{2} << 30;

/// Elements of a glTF accessor without a bufferView (it reads as zeros and costs no file bytes,
/// so its count is bounded here instead of by the buffer): 16,777,216.
inline constexpr std::uint64_t kMaxZeroAccessorElements = std::uint64_t{1} << 24;

/// What every reader checks first: `path` is a regular file (MeshFileError "is a directory" or
/// "file not found" otherwise) of at most kMaxMeshFileBytes. Returns its size in bytes.
std::uintmax_t checkMeshFile(const std::filesystem::path& path);

/// glTF 2.0 reader, .gltf (with external or data-URI buffers) or .glb.
///
/// Which mesh: the first node (in node order) that has both a mesh and a skin; if none, the first
/// node with a mesh (then the result has no skeleton and positions/normals are transformed by the
/// node's global transform, with a warning if that is not the identity). All primitives of that
/// mesh are concatenated (vertex indices offset); other meshes are ignored with a warning.
/// Primitives: TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (strips and fans triangulated, windings
/// kept, degenerate strip triangles dropped); non-indexed primitives are supported.
/// Attributes: POSITION, NORMAL (computed if missing, warning), TEXCOORD_0 (required), JOINTS_0
/// (unsigned byte/short) and WEIGHTS_0 (float or normalised unsigned byte/short). JOINTS_1 /
/// WEIGHTS_1: the four largest influences are kept and renormalised, with a warning. Morph targets
/// are ignored (warning); animations of a skinned mesh are read (LoadedMesh::animations), those
/// of an unskinned one ignored (warning). Images are not decoded.
/// Skeleton: the skin's joints in skin order, inverse bind matrices (identity if absent), the
/// whole node hierarchy with rest TRS (node matrices decomposed).
/// Errors (MeshFileError naming the file and the field): missing/unreadable file, a directory,
/// a file over kMaxMeshFileBytes, not glTF, a GLB container whose lengths disagree with the file
/// size (truncated) or whose second chunk is not BIN, truncated or corrupt buffers, accessors
/// whose count * stride runs past their bufferView (checked before anything is allocated), an
/// accessor without bufferView of more than kMaxZeroAccessorElements, a node hierarchy with a
/// cycle (names the node), points/lines primitives, missing
/// POSITION or TEXCOORD_0, sparse accessors, primitives that differ in skinning, joint index
/// outside the skin, weights not summing to 1 (ReadOptions::checks tolerance; first bad vertex),
/// non-finite positions, indices out of range.
/// Complexity O(file size).
LoadedMesh readGltf(const std::filesystem::path& path, const ReadOptions& options = {});

/// OBJ reader: v / vt / vn / f (polygons fan-triangulated by tinyobjloader); every shape merged;
/// a vertex per distinct (position, uv, normal) index triple. No skin, no skeleton. UVs converted
/// to glTF's convention (v flipped). Normals computed (warning) if any face corner lacks one.
/// Lines and points are ignored with a warning; materials are not read.
/// Errors (MeshFileError): missing file, no faces, a face corner without a UV (names the face),
/// indices out of range, non-finite values.
LoadedMesh readObj(const std::filesystem::path& path, const ReadOptions& options = {});

/// Dispatches on the extension (.gltf, .glb, .obj; case-insensitive). MeshFileError otherwise.
LoadedMesh readMesh(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace furrow::mesh
