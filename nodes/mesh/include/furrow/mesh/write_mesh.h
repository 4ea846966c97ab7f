#pragma once
// Mesh output: glTF 2.0 (.glb / .gltf) with skin, morph targets and animations; Wavefront OBJ.

#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/types.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furrow::mesh {

/// A morph target: per-vertex displacement in rest (bind) space, added before skinning.
struct MorphTarget {
  std::string name;         ///< written to mesh.extras.targetNames (three.js / Blender convention)
  Displacements positions;  ///< N x 3, model units
  Displacements normals;    ///< N x 3 or empty: normal deltas (glTF NORMAL target)
};

enum class Interpolation { Linear, Step };

/// Samples of one joint's local rotation / translation / scale over time (glTF channel).
struct JointTrack {
  int joint = -1;  ///< index into Skeleton::joints
  enum class Path { Rotation, Translation, Scale } path = Path::Rotation;
  std::vector<double> times;  ///< seconds, strictly increasing
  /// K x 4 quaternions (x, y, z, w) for Rotation, K x 3 for Translation / Scale, K = times.size().
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values;
  Interpolation interpolation = Interpolation::Linear;
};

/// Morph-target weights over time (one glTF "weights" channel on the mesh node).
struct MorphWeightTrack {
  std::vector<double> times;                                                       ///< seconds, strictly increasing
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weights;  ///< K x targets
  Interpolation interpolation = Interpolation::Linear;
};

struct Animation {
  std::string name;
  std::vector<JointTrack> joint_tracks;
  std::optional<MorphWeightTrack> morph_weights;
};

/// Optional content beyond the mesh and its skeleton.
struct GltfExtras {
  std::vector<MorphTarget> morph_targets;
  std::vector<double> default_morph_weights;  ///< empty = all 0; else one per target
  std::vector<Animation> animations;
};

struct GltfWriteOptions {
  /// Binary (.glb) or JSON (.gltf); by default chosen from the file extension.
  std::optional<bool> binary;
  /// .gltf only: buffers as a base64 data URI inside the JSON (true) or a .bin file beside it.
  bool embed_buffers = true;
  bool pretty_print = true;  ///< .gltf only
  std::string mesh_name = "Mesh";
  /// Morph targets that move fewer than half the vertices are written as sparse accessors (their
  /// rows only; glTF 2.0 sparse, read by three.js, Blender, Babylon, the Khronos validator).
  bool sparse_targets = true;
  std::string generator = "Furrow";
};

/// Writes a glTF 2.0 file. Vertex data is written as float (indices as unsigned short/int, joints
/// as unsigned byte/short), so a round trip is exact to float precision. Joint slots with weight 0
/// are written as joint 0 (what the validator expects); node transforms as JSON doubles (exact).
/// Skin weights whose float32 sum the validator would call non-normalised (floatWeightSumIsOne)
/// are divided by their sum first; the others are written as they are.
///
/// Inputs: mesh (validated with validateMesh: UVs and unit normals required); skeleton required
/// iff the mesh has a skin. With a skeleton the whole node hierarchy is re-emitted (names, rest
/// TRS, children order), the mesh and skin go on skeleton->mesh_node (or a new root node named
/// options.mesh_name if it is -1), inverse bind matrices as given. Scene roots: nodes without
/// parent, in order. Morph targets go into the one primitive; animations become glTF animations
/// targeting the joint nodes / the mesh node.
/// Errors: std::invalid_argument for inconsistent inputs (names the target / track / vertex);
/// MeshFileError if the file cannot be written.
/// Output is deterministic: same inputs give byte-identical files. Complexity O(N + F + samples).
void writeGltf(const std::filesystem::path& path, const TriangleMesh& mesh, const Skeleton* skeleton,
               const GltfExtras& extras = {}, const GltfWriteOptions& options = {});

/// Writes v / vt / vn / f with 17 significant digits (readObj gets them back to a few ulps:
/// tinyobjloader parses numbers itself, not correctly rounded);
/// vt uses OBJ's convention (v flipped). Skin data is not written (OBJ has none).
/// Errors: std::invalid_argument for an invalid mesh, MeshFileError if the file cannot be written.
void writeObj(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& object_name = "Mesh");

}  // namespace furrow::mesh
