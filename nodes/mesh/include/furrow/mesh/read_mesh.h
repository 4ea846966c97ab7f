#pragma once
// Mesh input: glTF 2.0 (.gltf / .glb, via tinygltf) and Wavefront OBJ (via tinyobjloader).

#include "furrow/mesh/mesh_checks.h"
#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/types.h"
#include "furrow/mesh/uv_overlap.h"
#include "furrow/mesh/uv_tiles.h"
#include "furrow/mesh/write_mesh.h"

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
  std::string mesh_name;  ///< glTF mesh name / first OBJ object name
  Warnings warnings;      ///< non-fatal notes, in the order they arose
};

struct ReadOptions {
  /// Applied to the result (UVs required, weight-sum tolerance 1e-3, unit normals, ...).
  MeshCheckOptions checks;
  /// UV charts that overlap earlier charts (mirrored limbs, meshes sharing the unit square) are
  /// moved by whole tiles in u (separateUvTiles, furrow/mesh/uv_tiles.h), with a warning per
  /// glTF mesh (per OBJ file) naming how many charts moved; on by default, a layout without
  /// overlap is kept as it is. enabled = false keeps the file's UVs.
  UvTileOptions uv_tiles;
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

/// What every reader does last (ReadOptions::uv_tiles): nothing when `options.enabled` is false or
/// the layout has no UV area covered twice (measureUvOverlap: the charts, a weld of the whole
/// mesh, are computed only then); else separateUvTiles, its option errors as MeshFileError
/// naming `file`, and the warning of any limit it reached (describeUvTileLimits) appended.
/// Returns its result (nothing moved when skipped); each reader words the per-mesh warning.
/// `measured`, when given, receives the whole layout's overlap as measured before any move (left
/// as it was when `options.enabled` is false), so a reader warning about it need not measure again.
UvTileResult separateUvTilesOnRead(TriangleMesh& mesh, const UvTileOptions& options, const std::string& file, Warnings& warnings,
                                   std::optional<UvOverlap>* measured = nullptr);

/// glTF 2.0 reader, .gltf (with external or data-URI buffers) or .glb.
///
/// Which meshes: skinned files (some node has a mesh and a skin) read every node whose mesh is
/// bound to the skin of the first such node (node order), e.g. a body split into torso, head and
/// legs; a mesh instantiated twice with that skin is read once (warning). Their primitives are
/// concatenated into one TriangleMesh, in node then primitive order (vertex indices offset; a
/// warning gives each glTF mesh's vertex range); Skeleton::mesh_node is the first node, and the
/// mesh name the glTF mesh names joined by '+'. glTF ignores a skinned mesh node's own transform
/// (the joints place the mesh), and so does this reader. Meshes on nodes without that skin are
/// ignored (one warning naming them). Unskinned files read every node with a mesh, each
/// transformed by its node's global transform (warning when that is not the identity); skin
/// attributes on a node without a skin are ignored (warning).
/// Primitives: TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (strips and fans triangulated, windings
/// kept, degenerate strip triangles dropped); non-indexed primitives are supported.
/// Attributes: POSITION, NORMAL (computed if missing, warning), TEXCOORD_0 (required), JOINTS_0
/// (unsigned byte/short) and WEIGHTS_0 (float or normalised unsigned byte/short).
/// Skin weights, per vertex: a joint named in two slots is merged into one (warning); with
/// JOINTS_1 / WEIGHTS_1 the four largest influences are kept (warning); the sum must be 1 within
/// ReadOptions::checks.weight_sum_tolerance (4/255 for quantised weights), else the file is
/// refused naming mesh, primitive and vertex. Rows whose float32 sum the Khronos validator calls
/// non-normalised (floatWeightSumIsOne) are renormalised, with one warning per glTF mesh saying
/// how many vertices and how far off the worst was; quantised and truncated rows are renormalised
/// too; every other row is kept bit for bit.
/// UVs: overlapping charts moved into tiles (ReadOptions::uv_tiles), before the overlap that
/// remains (a chart folded onto itself, or every overlap when uv_tiles is off) is measured and
/// reported per glTF mesh and across the meshes (warnings, furrow/mesh/uv_overlap.h).
/// Morph targets are ignored (warning); animations of a skinned mesh are read
/// (LoadedMesh::animations; channels on nodes that are not joints are skipped, one warning per
/// animation), those of an unskinned one ignored (warning). Images are not decoded.
/// Skeleton: the skin's joints in skin order, inverse bind matrices (identity if absent), the
/// whole node hierarchy with rest TRS (node matrices decomposed), each joint's parent the nearest
/// ancestor node that is a joint.
/// Errors (MeshFileError naming the file and the field): missing/unreadable file, a directory,
/// a file over kMaxMeshFileBytes, not glTF, a GLB container whose lengths disagree with the file
/// size (truncated) or whose second chunk is not BIN, truncated or corrupt buffers, accessors
/// whose count * stride runs past their bufferView (checked before anything is allocated), an
/// accessor without bufferView of more than kMaxZeroAccessorElements, a node hierarchy with a
/// cycle (names the node), a node's mesh or skin index out of range, points/lines primitives,
/// missing POSITION or TEXCOORD_0, sparse accessors, a primitive without JOINTS_0 in a skinned
/// mesh, joint index outside the skin, negative or non-finite weights, weights not summing to 1
/// (see above), non-finite positions, indices out of range.
/// Complexity O(file size).
LoadedMesh readGltf(const std::filesystem::path& path, const ReadOptions& options = {});

/// OBJ reader: v / vt / vn / f (polygons fan-triangulated by tinyobjloader); every shape merged;
/// a vertex per distinct (position, uv, normal) index triple. No skin, no skeleton. UVs converted
/// to glTF's convention (v flipped). Normals computed (warning) if any face corner lacks one.
/// Lines and points are ignored with a warning; materials are not read. Overlapping UV charts are
/// moved into tiles as for glTF (ReadOptions::uv_tiles; one warning for the file).
/// Errors (MeshFileError): missing file, no faces, a face corner without a UV (names the face),
/// indices out of range, non-finite values.
LoadedMesh readObj(const std::filesystem::path& path, const ReadOptions& options = {});

/// Dispatches on the extension (.gltf, .glb, .obj; case-insensitive). MeshFileError otherwise.
LoadedMesh readMesh(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace furrow::mesh
