// glTF 2.0 reader. libtinygltf (Debian) ships the implementation compiled into
// libtinygltf.so with its default options (stb_image, nlohmann json, file system callbacks),
// so this file only includes the header: no TINYGLTF_IMPLEMENTATION here.
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/vertex_normals.h"

#include "gltf_context.h"
#include "read_gltf_animations.h"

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
    } catch (const std::invalid_argument& e) {
      ctx.fail(who + ": " + e.what());
    }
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
      ctx.fail(who + ": " + std::to_string(ibm.rows()) + " inverse bind matrices for " +
               std::to_string(skin.joints.size()) + " joints");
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
  } catch (const std::invalid_argument& e) {
    ctx.fail(who + ": " + e.what());
  }
  return s;
}

/// Triangle list of one primitive, in primitive-local vertex indices.
std::vector<std::array<int, 3>> primitiveTriangles(const GltfContext& ctx, const tinygltf::Primitive& p,
                                                   const std::string& who, int vertex_count) {
  std::vector<int> idx;
  if (p.indices >= 0) {
    const RowMatrixXd raw = ctx.read(p.indices, who + " indices", TINYGLTF_TYPE_SCALAR,
                                     {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
    idx.resize(static_cast<size_t>(raw.rows()));
    for (Eigen::Index i = 0; i < raw.rows(); ++i) {
      if (raw(i, 0) >= vertex_count)
        ctx.fail(who + ": index " + std::to_string(i) + " is " + std::to_string(static_cast<long long>(raw(i, 0))) +
                 ", but the primitive has " + std::to_string(vertex_count) + " vertices");
      idx[static_cast<size_t>(i)] = static_cast<int>(raw(i, 0));
    }
  } else {
    idx.resize(static_cast<size_t>(vertex_count));
    std::iota(idx.begin(), idx.end(), 0);
  }
  std::vector<std::array<int, 3>> tris;
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  const size_t m = idx.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (m % 3 != 0) ctx.fail(who + ": TRIANGLES primitive has " + std::to_string(m) + " indices, not a multiple of 3");
    for (size_t i = 0; i + 2 < m; i += 3) tris.push_back({idx[i], idx[i + 1], idx[i + 2]});
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < m; ++i) {
      std::array<int, 3> t = (i % 2 == 0) ? std::array<int, 3>{idx[i], idx[i + 1], idx[i + 2]}
                                          : std::array<int, 3>{idx[i + 1], idx[i], idx[i + 2]};
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) tris.push_back(t);  // drop strip-joining degenerates
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (size_t i = 1; i + 1 < m; ++i) tris.push_back({idx[i], idx[i + 1], idx[0]});
  } else {
    static const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
    ctx.fail(who + " has mode " + (mode >= 0 && mode < 4 ? names[mode] : std::to_string(mode).c_str()) +
             ", which cannot be triangulated");
  }
  return tris;
}

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

constexpr std::initializer_list<int> kUvTypes = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
constexpr std::initializer_list<int> kJointTypes = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};

/// Reads JOINTS_0/WEIGHTS_0 (+ JOINTS_1/WEIGHTS_1) of one primitive into rows [offset, offset+count).
int readSkin(const GltfContext& ctx, const tinygltf::Primitive& p, const std::string& who, Eigen::Index offset,
             Eigen::Index count, double tol, TriangleMesh& mesh) {
  int truncated = 0;
  std::vector<RowMatrixXd> joints, weights;
  bool quantized = false;
  for (int set = 0; set < 2; ++set) {
    const std::string js = "JOINTS_" + std::to_string(set), ws = "WEIGHTS_" + std::to_string(set);
    const int ja = attribute(p, js.c_str()), wa = attribute(p, ws.c_str());
    if ((ja < 0) != (wa < 0)) ctx.fail(who + " has " + (ja >= 0 ? js : ws) + " without " + (ja >= 0 ? ws : js));
    if (ja < 0) break;
    joints.push_back(ctx.read(ja, who + " " + js, TINYGLTF_TYPE_VEC4, kJointTypes));
    weights.push_back(ctx.read(wa, who + " " + ws, TINYGLTF_TYPE_VEC4, kUvTypes, true));
    quantized = quantized || ctx.model().accessors[wa].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    if (joints.back().rows() != count || weights.back().rows() != count)
      ctx.fail(who + ": " + js + "/" + ws + " count differs from POSITION count " + std::to_string(count));
  }
  for (Eigen::Index v = 0; v < count; ++v) {
    std::vector<std::pair<double, int>> influences;  // (weight, joint), slot order
    for (size_t s = 0; s < joints.size(); ++s)
      for (int k = 0; k < 4; ++k) influences.emplace_back(weights[s](v, k), static_cast<int>(joints[s](v, k)));
    const auto all_influences = influences;
    bool dropped = false;
    if (influences.size() > 4) {
      std::stable_sort(influences.begin(), influences.end(), [](auto& a, auto& b) { return a.first > b.first; });
      dropped = influences[4].first > 0;
      truncated += dropped ? 1 : 0;
      influences.resize(4);
    }
    double kept = 0, all = 0;
    for (const auto& [w, j] : all_influences) all += w;
    for (const auto& [w, j] : influences) kept += w;
    // Renormalise only what quantisation or dropping influences explains; anything else is left
    // for validateMesh to report.
    const double tolerance = quantized ? std::max(tol, 4.0 / 255.0) : tol;
    const bool renormalise = kept > 0 && std::abs(all - 1) <= tolerance && (quantized || dropped);
    for (int k = 0; k < 4; ++k) {
      mesh.joints(offset + v, k) = influences[k].second;
      mesh.weights(offset + v, k) = renormalise ? influences[k].first / kept : influences[k].first;
    }
  }
  return truncated;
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
    throw MeshFileError(file, "is " + std::to_string(size) + " bytes; mesh files are limited to " +
                                  std::to_string(kMaxMeshFileBytes) + " bytes");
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
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  if (!ok) throw MeshFileError(file, std::string("not a readable glTF ") + (binary ? "binary (.glb)" : "JSON (.gltf)") +
                                         " file: " + (err.empty() ? "parse error" : err));
  GltfContext ctx(model, file);
  LoadedMesh result;
  if (!warn.empty()) result.warnings.push_back(file + ": tinygltf: " + warn);

  int chosen = -1;
  for (size_t i = 0; i < model.nodes.size() && chosen < 0; ++i)
    if (model.nodes[i].mesh >= 0 && model.nodes[i].skin >= 0) chosen = static_cast<int>(i);
  for (size_t i = 0; i < model.nodes.size() && chosen < 0; ++i)
    if (model.nodes[i].mesh >= 0) chosen = static_cast<int>(i);
  if (chosen < 0) ctx.fail("no node instantiates a mesh");
  const tinygltf::Node& node = model.nodes[chosen];
  if (node.mesh >= static_cast<int>(model.meshes.size())) ctx.fail("node " + std::to_string(chosen) + " refers to a missing mesh");
  if (node.skin >= static_cast<int>(model.skins.size())) ctx.fail("node " + std::to_string(chosen) + " refers to a missing skin");
  const tinygltf::Mesh& gmesh = model.meshes[node.mesh];
  result.mesh_name = gmesh.name;
  if (model.meshes.size() > 1)
    result.warnings.push_back(file + ": " + std::to_string(model.meshes.size() - 1) + " other mesh(es) ignored; using mesh " +
                              std::to_string(node.mesh) + " ('" + gmesh.name + "') of node " + std::to_string(chosen));
  if (gmesh.primitives.empty()) ctx.fail("mesh " + std::to_string(node.mesh) + " has no primitives");

  std::vector<Positions> positions;
  std::vector<Normals> normals;
  std::vector<Uvs> uvs;
  std::vector<std::vector<std::array<int, 3>>> tris;
  Eigen::Index total = 0;
  const bool skinned = attribute(gmesh.primitives[0], "JOINTS_0") >= 0 && node.skin >= 0;
  bool warned_targets = false;
  for (size_t pi = 0; pi < gmesh.primitives.size(); ++pi) {
    const tinygltf::Primitive& p = gmesh.primitives[pi];
    const std::string who = "mesh " + std::to_string(node.mesh) + " ('" + gmesh.name + "') primitive " + std::to_string(pi);
    const int pos = attribute(p, "POSITION");
    if (pos < 0) ctx.fail(who + " has no POSITION");
    positions.push_back(ctx.read(pos, who + " POSITION", TINYGLTF_TYPE_VEC3, kFloat));
    const Eigen::Index count = positions.back().rows();
    const int uv = attribute(p, "TEXCOORD_0");
    if (uv < 0) ctx.fail(who + " has no UVs (TEXCOORD_0)");
    uvs.push_back(ctx.read(uv, who + " TEXCOORD_0", TINYGLTF_TYPE_VEC2, kUvTypes, true));
    if (uvs.back().rows() != count) ctx.fail(who + ": TEXCOORD_0 count differs from POSITION count");
    tris.push_back(primitiveTriangles(ctx, p, who, static_cast<int>(count)));
    const int nor = attribute(p, "NORMAL");
    if (nor >= 0) {
      normals.push_back(ctx.read(nor, who + " NORMAL", TINYGLTF_TYPE_VEC3, kFloat));
      if (normals.back().rows() != count) ctx.fail(who + ": NORMAL count differs from POSITION count");
    } else {
      Triangles local(static_cast<Eigen::Index>(tris.back().size()), 3);
      for (size_t f = 0; f < tris.back().size(); ++f)
        for (int k = 0; k < 3; ++k) local(static_cast<Eigen::Index>(f), k) = tris.back()[f][k];
      normals.push_back(computeAreaWeightedNormals(positions.back(), local).normals);
      result.warnings.push_back(file + ": " + who + " has no NORMAL; computed area-weighted normals");
    }
    if ((attribute(p, "JOINTS_0") >= 0 && node.skin >= 0) != skinned)
      ctx.fail(who + " differs from primitive 0 in having JOINTS_0/WEIGHTS_0");
    if (!p.targets.empty() && !warned_targets) {
      result.warnings.push_back(file + ": morph targets ignored");
      warned_targets = true;
    }
    total += count;
  }

  TriangleMesh& mesh = result.mesh;
  mesh.positions.resize(total, 3);
  mesh.normals.resize(total, 3);
  mesh.uvs.resize(total, 2);
  Eigen::Index face_total = 0;
  for (auto& t : tris) face_total += static_cast<Eigen::Index>(t.size());
  mesh.triangles.resize(face_total, 3);
  if (skinned) {
    mesh.joints = JointIndices::Zero(total, 4);
    mesh.weights = JointWeights::Zero(total, 4);
  }
  Eigen::Index offset = 0, face = 0;
  int truncated = 0;
  for (size_t pi = 0; pi < positions.size(); ++pi) {
    const Eigen::Index count = positions[pi].rows();
    mesh.positions.middleRows(offset, count) = positions[pi];
    mesh.normals.middleRows(offset, count) = normals[pi];
    mesh.uvs.middleRows(offset, count) = uvs[pi];
    for (const auto& t : tris[pi]) {
      for (int k = 0; k < 3; ++k) mesh.triangles(face, k) = static_cast<int>(offset) + t[k];
      ++face;
    }
    if (skinned) {
      const std::string who = "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(pi);
      truncated += readSkin(ctx, gmesh.primitives[pi], who, offset, count, options.checks.weight_sum_tolerance, mesh);
    }
    offset += count;
  }
  if (truncated > 0)
    result.warnings.push_back(file + ": " + std::to_string(truncated) +
                              " vertices had more than 4 influences; kept the 4 largest, renormalised");

  if (skinned) {
    result.skeleton = readSkeleton(ctx, node.skin, chosen);
    result.animations = readGltfAnimations(ctx, *result.skeleton, chosen, static_cast<int>(gmesh.primitives[0].targets.size()),
                                           result.warnings);
  } else {
    if (!model.animations.empty()) result.warnings.push_back(file + ": animations of an unskinned mesh ignored");
    Skeleton scene;
    scene.nodes = readNodes(ctx);
    const Eigen::Matrix4d g = nodeGlobalTransforms(scene)[static_cast<size_t>(chosen)];
    if (!g.isIdentity(0)) {
      const Eigen::Matrix3d linear = g.topLeftCorner<3, 3>();
      const Eigen::Matrix3d normal_matrix = linear.inverse().transpose();
      for (Eigen::Index v = 0; v < total; ++v) {
        mesh.positions.row(v) = (linear * mesh.positions.row(v).transpose() + g.topRightCorner<3, 1>()).transpose();
        const Eigen::Vector3d nv = normal_matrix * mesh.normals.row(v).transpose();
        if (nv.norm() > 0) mesh.normals.row(v) = nv.normalized().transpose();
      }
      result.warnings.push_back(file + ": unskinned mesh node " + std::to_string(chosen) +
                                " has a transform; it was applied to positions and normals");
    }
  }
  try {
    validateMesh(mesh, result.skeleton ? &*result.skeleton : nullptr, "", options.checks);
  } catch (const std::invalid_argument& e) {
    throw MeshFileError(file, e.what());
  }
  return result;
}

LoadedMesh readMesh(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".gltf" || ext == ".glb") return readGltf(path, options);
  if (ext == ".obj") return readObj(path, options);
  throw MeshFileError(path.string(), "unknown mesh format '" + ext + "' (expected .gltf, .glb or .obj)");
}

}  // namespace furrow::mesh
