#pragma once
#include <furrow/graph/errors.h>
// Mesh data types shared by the mesh kernels. Plain values: the graph passes them as
// std::shared_ptr<const T>, so nothing here holds hidden state or caches.

#include <Eigen/Core>

#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace furrow::mesh {

/// Row-major arrays, one row per vertex / triangle. N = vertex count, F = triangle count.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;      ///< N x 3, model units
using Normals = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;        ///< N x 3, unit length
using Uvs = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;            ///< N x 2, TEXCOORD_0
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;         ///< F x 3, vertex indices
using JointIndices = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;      ///< N x 4, into Skeleton::joints
using JointWeights = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;   ///< N x 4, rows sum to 1
using Displacements = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  ///< N x 3, model units

/// An indexed triangle mesh, as glTF stores it: every attribute is per vertex, so a vertex on a
/// UV seam or a hard edge is split into several vertices with the same position.
///
/// UV convention: glTF's (u right, v down, origin at the image's top-left). The OBJ reader and
/// writer convert (OBJ's v points up: v_gltf = 1 - v_obj).
/// Winding: triangles are counter-clockwise seen from the side their normals point to.
/// Skin: joints/weights are either both empty (static mesh) or both N x 4; joint indices refer to
/// Skeleton::joints (the glTF skin's joint order); unused influences have weight 0.
struct TriangleMesh {
  Positions positions;
  Normals normals;
  Uvs uvs;
  Triangles triangles;
  JointIndices joints;
  JointWeights weights;

  int vertexCount() const { return static_cast<int>(positions.rows()); }
  int triangleCount() const { return static_cast<int>(triangles.rows()); }
  bool hasSkin() const { return joints.rows() > 0; }
};

/// A file's extension in lower case, with its dot (".glb"; "" if none): what the readers and
/// writers choose the format by.
inline std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

/// Non-fatal notes from a reader or kernel (e.g. "normals missing, computed"). Libraries never
/// print; callers decide what to show.
using Warnings = std::vector<std::string>;

/// A file could not be read or written, or its content is invalid. what() names the file and the
/// field at fault; path() gives the file alone. The SDK's one file error type (graph/errors.h),
/// so the atomic writers of the graph library and the mesh readers report the same way.
using MeshFileError = graph::FileError;

}  // namespace furrow::mesh
