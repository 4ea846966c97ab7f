// glTF 2.0 reader. libtinygltf (Debian) ships the implementation compiled into
// libtinygltf.so with its default options (stb_image, nlohmann json, file system callbacks),
// so this file only includes the header: no TINYGLTF_IMPLEMENTATION here.
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_overlap.h"
#include "furrow/mesh/vertex_normals.h"

#include "gltf_context.h"
#include "read_gltf_animations.h"
#include "read_gltf_meshes.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numeric>

namespace furrow::mesh {
namespace {

using detail::GltfContext;
using detail::RowMatrixXd;

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // textures are not needed; do not decode (or fail on) them
}

constexpr std::initializer_list<int> kFloat = {TINYGLTF_COMPONENT_TYPE_FLOAT};

RestTransform nodeTransform(const GltfContext& ctx, const tinygltf::Node& node, int index) {
  const std::string who = "node " + std::to_string(index) + " ('" + node.name + "')";
  RestTransform t;
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) ctx.fail(who + ": matrix must have 16 numbers");
    try {
      t = RestTransform::fromMatrix(Eigen::Map<const Eigen::Matrix4d>(node.matrix.data()));
    } catch (const std::invalid_argument& e) { ctx.fail(who + ": " + e.what()); }
    return t;
  }
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) ctx.fail(who + ": translation must have 3 numbers");
    t.translation = Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]);
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) ctx.fail(who + ": rotation must have 4 numbers");
    t.rotation = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (!t.rotation.coeffs().allFinite() || std::abs(t.rotation.norm() - 1.0) > 1e-3)
      ctx.fail(who + ": rotation is not a unit quaternion");
    // Exporters round quaternions to float; within the 1e-3 accepted here, make it unit so the
    // skeleton's own check (1e-6) holds for every file this reader accepts.
    if (std::abs(t.rotation.norm() - 1.0) > 1e-6) t.rotation.normalize();
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) ctx.fail(who + ": scale must have 3 numbers");
    t.scale = Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]);
  }
  if (!t.translation.allFinite() || !t.scale.allFinite()) ctx.fail(who + ": transform is not finite");
  return t;
}

// With one parent per node, a cycle is a parent chain that comes back to itself. Each node's
// chain is walked once (nodes already known to reach a root stop the walk): O(nodes).
void refuseCycles(const GltfContext& ctx, const std::vector<SceneNode>& nodes) {
  const int n = static_cast<int>(nodes.size());
  std::vector<int> walk(static_cast<size_t>(n), -1);  // the start of the walk that visited a node
  std::vector<char> rooted(static_cast<size_t>(n), 0);
  for (int start = 0; start < n; ++start) {
    int j = start;
    while (j >= 0 && !rooted[static_cast<size_t>(j)] && walk[static_cast<size_t>(j)] != start) {
      walk[static_cast<size_t>(j)] = start;
      j = nodes[static_cast<size_t>(j)].parent;
    }
    if (j >= 0 && !rooted[static_cast<size_t>(j)])
      ctx.fail("node " + std::to_string(j) + " ('" + nodes[static_cast<size_t>(j)].name +
               "') is its own ancestor: the node hierarchy has a cycle");
    for (int k = start; k >= 0 && !rooted[static_cast<size_t>(k)]; k = nodes[static_cast<size_t>(k)].parent)
      rooted[static_cast<size_t>(k)] = 1;
  }
}

std::vector<SceneNode> readNodes(const GltfContext& ctx) {
  const auto& nodes = ctx.model().nodes;
  const int n = static_cast<int>(nodes.size());
  std::vector<SceneNode> out(n);
  for (int i = 0; i < n; ++i) {
    out[i].name = nodes[i].name;
    out[i].local = nodeTransform(ctx, nodes[i], i);
    out[i].children = nodes[i].children;
  }
  for (int i = 0; i < n; ++i)
    for (int c : out[i].children) {
      if (c < 0 || c >= n) ctx.fail("node " + std::to_string(i) + " has child " + std::to_string(c) + ", which does not exist");
      if (c == i) ctx.fail("node " + std::to_string(i) + " ('" + out[i].name + "') is its own child");
      if (out[c].parent >= 0) ctx.fail("node " + std::to_string(c) + " has more than one parent");
      out[c].parent = i;
    }
  refuseCycles(ctx, out);
  return out;
}

Skeleton readSkeleton(const GltfContext& ctx, int skin_index, int mesh_node) {
  const tinygltf::Skin& skin = ctx.model().skins[skin_index];
  const std::string who = "skin " + std::to_string(skin_index) + " ('" + skin.name + "')";
  Skeleton s;
  s.skin_name = skin.name;
  s.nodes = readNodes(ctx);
  s.mesh_node = mesh_node;
  s.skeleton_root = skin.skeleton;
  const int n = static_cast<int>(s.nodes.size());
  if (skin.joints.empty()) ctx.fail(who + " has no joints");
  if (s.skeleton_root < -1 || s.skeleton_root >= n) ctx.fail(who + ": skeleton node does not exist");
  RowMatrixXd ibm;
  if (skin.inverseBindMatrices >= 0) {
    ibm = ctx.read(skin.inverseBindMatrices, who + " inverseBindMatrices", TINYGLTF_TYPE_MAT4, kFloat);
    if (ibm.rows() != static_cast<Eigen::Index>(skin.joints.size()))
      ctx.fail(who + ": " + std::to_string(ibm.rows()) + " inverse bind matrices for " + std::to_string(skin.joints.size()) +
               " joints");
  }
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    if (node < 0 || node >= n) ctx.fail(who + ": joint " + std::to_string(j) + " refers to missing node " + std::to_string(node));
    Joint joint;
    joint.name = s.nodes[node].name;
    joint.node = node;
    if (ibm.rows() > 0) {
      Eigen::Matrix4d m;
      for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = ibm(static_cast<Eigen::Index>(j), k);  // column-major
      if (!m.allFinite()) ctx.fail(who + ": inverse bind matrix of joint " + std::to_string(j) + " is not finite");
      joint.inverse_bind = m;
    }
    s.joints.push_back(joint);
  }
  try {
    rebuildJointHierarchy(s);
  } catch (const std::invalid_argument& e) { ctx.fail(who + ": " + e.what()); }
  if (ibm.rows() > 0) refineInverseBindMatrices(s);  // float32 matrices -> exact inverses of the rest pose
  return s;
}

uint32_t littleEndian32(const unsigned char* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

// The GLB container (header, JSON chunk, optional BIN chunk) before tinygltf reads it: every
// length against the file's size, chunk types, so a truncated file or a garbage BIN chunk is
// refused naming what is wrong instead of being read as whatever bytes are there.
void checkGlbContainer(const std::filesystem::path& path, std::uintmax_t size) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  unsigned char header[20] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  if (size < 20 || !in) throw MeshFileError(file, "GLB: the file is shorter than its header (truncated)");
  if (littleEndian32(header + 4) != 2)
    throw MeshFileError(file, "GLB: container version " + std::to_string(littleEndian32(header + 4)) + " (expected 2)");
  const uint64_t declared = littleEndian32(header + 8), json_length = littleEndian32(header + 12);
  if (declared != size)
    throw MeshFileError(file, "GLB: the header declares " + std::to_string(declared) + " bytes, the file has " +
                                  std::to_string(size) + (declared > size ? " (truncated)" : ""));
  if (std::memcmp(header + 16, "JSON", 4) != 0) throw MeshFileError(file, "GLB: the first chunk is not JSON");
  const uint64_t bin_start = 20 + json_length;
  if (bin_start > size) throw MeshFileError(file, "GLB: the JSON chunk runs past the end of the file (truncated)");
  if (bin_start == size) return;
  unsigned char chunk[8] = {};
  in.seekg(static_cast<std::streamoff>(bin_start));
  in.read(reinterpret_cast<char*>(chunk), sizeof chunk);
  if (size - bin_start < 8 || !in) throw MeshFileError(file, "GLB: a chunk header after the JSON chunk is cut off (truncated)");
  if (std::memcmp(chunk + 4, "BIN\0", 4) != 0)
    throw MeshFileError(file, "GLB: the chunk after JSON is not a BIN chunk (garbage at byte " + std::to_string(bin_start) + ")");
  const uint64_t bin_length = littleEndian32(chunk);
  if (bin_start + 8 + bin_length > size)
    throw MeshFileError(file, "GLB: the BIN chunk declares " + std::to_string(bin_length) + " bytes, " +
                                  std::to_string(size - bin_start - 8) + " are in the file (truncated)");
}

// An unskinned mesh is placed by its node (a skinned one is not: glTF ignores a skinned mesh
// node's transform, the joints place it).
void transformUnskinned(const GltfContext& ctx, const detail::MeshInstance& instance, const Eigen::Matrix4d& g,
                        std::vector<detail::PrimitiveData>& prims, Warnings& warnings) {
  if (g.isIdentity(0)) return;
  const Eigen::Matrix3d linear = g.topLeftCorner<3, 3>();
  const Eigen::Matrix3d normal_matrix = linear.inverse().transpose();
  for (detail::PrimitiveData& p : prims)
    for (Eigen::Index v = 0; v < p.positions.rows(); ++v) {
      p.positions.row(v) = (linear * p.positions.row(v).transpose() + g.topRightCorner<3, 1>()).transpose();
      const Eigen::Vector3d nv = normal_matrix * p.normals.row(v).transpose();
      if (nv.norm() > 0) p.normals.row(v) = nv.normalized().transpose();
    }
  warnings.push_back(ctx.path() + ": unskinned mesh node " + std::to_string(instance.node) +
                     " has a transform; it was applied to positions and normals");
}

// The triangles each glTF mesh read contributed to the concatenated mesh, in order, with the name
// warnings give it: "mesh <index> ('<name>')".
struct MeshFaces {
  std::string name;
  Eigen::Index first = 0, count = 0;
};
std::vector<MeshFaces> facesPerMesh(const GltfContext& ctx, const detail::MeshSelection& pick,
                                    const std::vector<detail::PrimitiveData>& parts) {
  std::vector<MeshFaces> out;
  Eigen::Index face = 0;
  size_t part = 0;
  for (const detail::MeshInstance& instance : pick.instances) {
    const auto& gltfMesh = ctx.model().meshes[static_cast<size_t>(instance.mesh)];
    MeshFaces m{"mesh " + std::to_string(instance.mesh) + " ('" + gltfMesh.name + "')", face, 0};
    for (size_t k = 0; k < gltfMesh.primitives.size(); ++k) m.count += static_cast<Eigen::Index>(parts[part++].triangles.size());
    face += m.count;
    out.push_back(std::move(m));
  }
  return out;
}

// UV points covered twice name two places on the surface, and wrinkle lines are drawn in UV: say
// so, per glTF mesh (mirrored charts) and across the meshes read (layouts sharing the unit square).
// `whole`: the whole layout's overlap if already measured on these UVs (by the UV-tile step, when
// it moved nothing).
void warnUvOverlap(const GltfContext& ctx, const detail::MeshSelection& pick, const std::vector<detail::PrimitiveData>& parts,
                   const TriangleMesh& mesh, const std::optional<UvOverlap>& whole, Warnings& warnings) {
  constexpr double kReported = 0.01;  // below 1 % of the layout: slivers, not a second surface
  const auto percent = [](double f) { return std::to_string(static_cast<int>(std::lround(100 * f))) + "%"; };
  for (const MeshFaces& m : facesPerMesh(ctx, pick, parts)) {
    const UvOverlap overlap = measureUvOverlap(mesh.uvs, mesh.triangles.middleRows(m.first, m.count));
    if (!overlap.measured)
      warnings.push_back(ctx.path() + ": " + m.name +
                         ": its UV layout was not checked for overlap (its triangles "
                         "span more than UvOverlapOptions::max_scanned_grids grids of cells)");
    const double f = overlap.fraction();
    if (f >= kReported)
      warnings.push_back(ctx.path() + ": " + m.name + ": " + percent(f) +
                         " of its UV layout is covered more than once (overlapping or mirrored charts); a wrinkle line "
                         "drawn there in UV is ambiguous");
  }
  if (pick.instances.size() < 2) return;
  const double all = (whole ? *whole : measureUvOverlap(mesh.uvs, mesh.triangles)).fraction();
  if (all >= kReported)
    warnings.push_back(ctx.path() + ": the " + std::to_string(pick.instances.size()) + " meshes' UV layouts together: " +
                       percent(all) + " covered more than once; a wrinkle line drawn there in UV is ambiguous");
}

// Overlapping charts moved into UV tiles (ReadOptions::uv_tiles): one warning per glTF mesh that
// had charts moved, naming it, how many of its charts moved and to which tiles.
// Returns the whole layout's overlap when it was measured and nothing moved (the UVs unchanged).
std::optional<UvOverlap> separateTiles(const GltfContext& ctx, const detail::MeshSelection& pick,
                                       const std::vector<detail::PrimitiveData>& parts, const UvTileOptions& options,
                                       TriangleMesh& mesh, Warnings& warnings) {
  std::optional<UvOverlap> measured;
  const UvTileResult tiles = separateUvTilesOnRead(mesh, options, ctx.path(), warnings, &measured);
  if (tiles.moved_charts == 0) return measured;
  for (const MeshFaces& m : facesPerMesh(ctx, pick, parts)) {
    const std::string note = describeUvTiles(tiles, m.first, m.first + m.count, m.name);
    if (!note.empty()) warnings.push_back(ctx.path() + ": " + note);
  }
  return std::nullopt;
}

// Which vertex range of the one TriangleMesh came from which glTF mesh: what a user needs to find
// a vertex of the file again.
void noteConcatenation(const GltfContext& ctx, const detail::MeshSelection& pick, const std::vector<detail::PrimitiveData>& parts,
                       Warnings& warnings) {
  std::string ranges;
  size_t part = 0;
  Eigen::Index first = 0;
  for (const detail::MeshInstance& instance : pick.instances) {
    Eigen::Index count = 0;
    const size_t prims = ctx.model().meshes[static_cast<size_t>(instance.mesh)].primitives.size();
    for (size_t k = 0; k < prims; ++k) count += parts[part++].positions.rows();
    ranges += (ranges.empty() ? "" : ", ") + std::string("mesh ") + std::to_string(instance.mesh) + " ('" +
              ctx.model().meshes[static_cast<size_t>(instance.mesh)].name + "') of node " + std::to_string(instance.node) +
              ": vertices " + std::to_string(first) + ".." + std::to_string(first + count - 1);
    first += count;
  }
  warnings.push_back(ctx.path() + ": " + std::to_string(pick.instances.size()) + " meshes" +
                     (pick.skin >= 0 ? " sharing skin " + std::to_string(pick.skin) : std::string()) +
                     " concatenated into one (" + ranges + ")");
}

}  // namespace

std::uintmax_t checkMeshFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw MeshFileError(file, "is a directory, not a mesh file");
  if (!std::filesystem::is_regular_file(status)) throw MeshFileError(file, "file not found");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw MeshFileError(file, "cannot read the file size (" + ec.message() + ")");
  if (size > kMaxMeshFileBytes)
    throw MeshFileError(
        file, "is " + std::to_string(size) + " bytes; mesh files are limited to " + std::to_string(kMaxMeshFileBytes) + " bytes");
  return size;
}

LoadedMesh readGltf(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string file = path.string();
  const std::uintmax_t size = checkMeshFile(path);
  char magic[4] = {0, 0, 0, 0};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MeshFileError(file, "cannot open file");
    in.read(magic, 4);
  }
  if (std::memcmp(magic, "glTF", 4) == 0) checkGlbContainer(path, size);
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = std::memcmp(magic, "glTF", 4) == 0;
  const bool ok =
      binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file) : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  if (!ok)
    throw MeshFileError(file, std::string("not a readable glTF ") + (binary ? "binary (.glb)" : "JSON (.gltf)") +
                                  " file: " + (err.empty() ? "parse error" : err));
  GltfContext ctx(model, file);
  LoadedMesh result;
  if (!warn.empty()) result.warnings.push_back(file + ": tinygltf: " + warn);
  const detail::MeshSelection pick = detail::selectMeshes(ctx, result.warnings);
  const bool skinned = pick.skin >= 0;
  std::vector<detail::PrimitiveData> parts;
  std::string names;
  std::vector<Eigen::Matrix4d> globals;  // unskinned only: each mesh node's transform is applied
  if (!skinned) {
    Skeleton scene;
    scene.nodes = readNodes(ctx);
    globals = nodeGlobalTransforms(scene);
  }
  for (const detail::MeshInstance& instance : pick.instances) {
    auto prims = detail::readMeshPrimitives(ctx, instance, skinned, options.checks, result.warnings);
    if (!skinned) transformUnskinned(ctx, instance, globals[static_cast<size_t>(instance.node)], prims, result.warnings);
    for (auto& p : prims) parts.push_back(std::move(p));
    names += (names.empty() ? "" : "+") + model.meshes[static_cast<size_t>(instance.mesh)].name;
  }
  result.mesh = detail::concatenatePrimitives(parts, skinned);
  result.mesh_name = names;
  if (pick.instances.size() > 1) noteConcatenation(ctx, pick, parts, result.warnings);
  const std::optional<UvOverlap> whole = separateTiles(ctx, pick, parts, options.uv_tiles, result.mesh, result.warnings);
  warnUvOverlap(ctx, pick, parts, result.mesh, whole, result.warnings);
  if (skinned) {
    const int mesh_node = pick.instances.front().node;
    result.skeleton = readSkeleton(ctx, pick.skin, mesh_node);
    const int targets =
        static_cast<int>(model.meshes[static_cast<size_t>(pick.instances.front().mesh)].primitives[0].targets.size());
    result.animations = readGltfAnimations(ctx, *result.skeleton, mesh_node, targets, result.warnings);
  } else if (!model.animations.empty()) {
    result.warnings.push_back(file + ": animations of an unskinned mesh ignored");
  }
  try {
    validateMesh(result.mesh, result.skeleton ? &*result.skeleton : nullptr, "", options.checks);
  } catch (const std::invalid_argument& e) { throw MeshFileError(file, e.what()); }
  return result;
}

LoadedMesh readMesh(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".gltf" || ext == ".glb") return readGltf(path, options);
  if (ext == ".obj") return readObj(path, options);
  throw MeshFileError(path.string(), "unknown mesh format '" + ext + "' (expected .gltf, .glb or .obj)");
}

}  // namespace furrow::mesh
