// Mesh selection and primitive reading for readGltf (read_gltf.cpp has the container, the node
// hierarchy and the skeleton). The Debian tinygltf library carries the implementation.
#include "read_gltf_meshes.h"

#include "furrow/mesh/mesh_checks.h"
#include "furrow/mesh/vertex_normals.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace furrow::mesh::detail {
namespace {

constexpr std::initializer_list<int> kFloat = {TINYGLTF_COMPONENT_TYPE_FLOAT};
constexpr std::initializer_list<int> kUvTypes = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
constexpr std::initializer_list<int> kJointTypes = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};

std::string meshName(const GltfContext& ctx, int mesh) {
  return "mesh " + std::to_string(mesh) + " ('" + ctx.model().meshes[static_cast<size_t>(mesh)].name + "')";
}

std::string nodeName(const GltfContext& ctx, int node) {
  return "node " + std::to_string(node) + " ('" + ctx.model().nodes[static_cast<size_t>(node)].name + "')";
}

std::string shortNumber(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

/// Triangle list of one primitive, in primitive-local vertex indices.
std::vector<std::array<int, 3>> primitiveTriangles(const GltfContext& ctx, const tinygltf::Primitive& p, const std::string& who,
                                                   int vertex_count) {
  std::vector<int> idx;
  if (p.indices >= 0) {
    const RowMatrixXd raw = ctx.read(
        p.indices, who + " indices", TINYGLTF_TYPE_SCALAR,
        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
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
      std::array<int, 3> t =
          (i % 2 == 0) ? std::array<int, 3>{idx[i], idx[i + 1], idx[i + 2]} : std::array<int, 3>{idx[i + 1], idx[i], idx[i + 2]};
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

/// One vertex's influences (weight, joint) in slot order: a joint named in two slots is merged
/// into the first (the validator's ACCESSOR_JOINTS_INDEX_DUPLICATE). Returns whether it merged.
bool mergeDuplicateJoints(std::vector<std::pair<double, int>>& influences) {
  bool merged = false;
  for (size_t a = 0; a < influences.size(); ++a)
    for (size_t b = a + 1; b < influences.size(); ++b)
      if (influences[a].first > 0 && influences[b].first > 0 && influences[a].second == influences[b].second) {
        influences[a].first += influences[b].first;
        influences[b].first = 0;
        merged = true;
      }
  return merged;
}

/// Reads JOINTS_0/WEIGHTS_0 (+ JOINTS_1/WEIGHTS_1) of one primitive into out.joints / weights.
void readSkin(const GltfContext& ctx, const tinygltf::Primitive& p, const std::string& who, double tol, PrimitiveData& out,
              SkinRepairs& repairs) {
  const Eigen::Index count = out.positions.rows();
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
  // Quantised weights are renormalised as a matter of course (their sums are off by rounding).
  const double tolerance = quantized ? std::max(tol, 4.0 / 255.0) : tol;
  out.joints = JointIndices::Zero(count, 4);
  out.weights = JointWeights::Zero(count, 4);
  for (Eigen::Index v = 0; v < count; ++v) {
    std::vector<std::pair<double, int>> influences;  // (weight, joint), slot order
    for (size_t s = 0; s < joints.size(); ++s)
      for (int k = 0; k < 4; ++k) influences.emplace_back(weights[s](v, k), static_cast<int>(joints[s](v, k)));
    double all = 0;
    std::vector<double> stored;
    for (const auto& [w, j] : influences) {
      if (!std::isfinite(w) || w < 0)
        ctx.fail(who + ": skin weight of vertex " + std::to_string(v) + " is negative or not finite (" + std::to_string(w) + ")");
      all += w;
      stored.push_back(w);
    }
    const bool merged = mergeDuplicateJoints(influences);
    bool dropped = false;
    if (influences.size() > 4) {
      std::stable_sort(influences.begin(), influences.end(), [](auto& a, auto& b) { return a.first > b.first; });
      dropped = influences[4].first > 0;
      influences.resize(4);
    }
    double kept = 0;
    for (const auto& [w, j] : influences) kept += w;
    if (!(std::abs(all - 1) <= tolerance) || !(kept > 0)) {
      std::ostringstream s;
      s.precision(9);
      s << who << ": skin weights of vertex " << v << " sum to " << all << ", not 1 (tolerance " << tolerance << ")";
      ctx.fail(s.str());
    }
    // Rows the validator accepts are kept bit for bit (a round trip is exact); the others, and
    // quantised or truncated rows, are renormalised.
    const bool off = !quantized && !floatWeightSumIsOne(stored.data(), static_cast<int>(stored.size()));
    if (off) {
      ++repairs.off_vertices;
      repairs.max_deviation = std::max(repairs.max_deviation, std::abs(all - 1));
    }
    repairs.truncated += dropped ? 1 : 0;
    repairs.merged_duplicates += merged ? 1 : 0;
    const bool renormalise = off || quantized || dropped;
    for (int k = 0; k < 4; ++k) {
      out.joints(v, k) = influences[static_cast<size_t>(k)].second;
      out.weights(v, k) =
          renormalise ? influences[static_cast<size_t>(k)].first / kept : influences[static_cast<size_t>(k)].first;
    }
  }
}

void warnRepairs(const GltfContext& ctx, const std::string& who, Eigen::Index vertices, const SkinRepairs& r,
                 Warnings& warnings) {
  const std::string of = " of " + std::to_string(vertices) + " vertices";
  if (r.off_vertices > 0)
    warnings.push_back(ctx.path() + ": " + who + ": the skin weights of " + std::to_string(r.off_vertices) + of +
                       " summed to 1 only within " + shortNumber(r.max_deviation) +
                       " (more than float storage explains); renormalised");
  if (r.truncated > 0)
    warnings.push_back(ctx.path() + ": " + who + ": " + std::to_string(r.truncated) + of +
                       " had more than 4 influences; kept the 4 largest, renormalised");
  if (r.merged_duplicates > 0)
    warnings.push_back(ctx.path() + ": " + who + ": " + std::to_string(r.merged_duplicates) + of +
                       " named one joint in two influence slots; merged into one");
}

PrimitiveData readPrimitive(const GltfContext& ctx, const tinygltf::Primitive& p, const std::string& who, double normal_tolerance,
                            Warnings& warnings) {
  PrimitiveData out;
  const int pos = attribute(p, "POSITION");
  if (pos < 0) ctx.fail(who + " has no POSITION");
  out.positions = ctx.read(pos, who + " POSITION", TINYGLTF_TYPE_VEC3, kFloat);
  const Eigen::Index count = out.positions.rows();
  const int uv = attribute(p, "TEXCOORD_0");
  if (uv < 0) ctx.fail(who + " has no UVs (TEXCOORD_0)");
  out.uvs = ctx.read(uv, who + " TEXCOORD_0", TINYGLTF_TYPE_VEC2, kUvTypes, true);
  if (out.uvs.rows() != count) ctx.fail(who + ": TEXCOORD_0 count differs from POSITION count");
  out.triangles = primitiveTriangles(ctx, p, who, static_cast<int>(count));
  const int nor = attribute(p, "NORMAL");
  if (nor >= 0) {
    out.normals = ctx.read(nor, who + " NORMAL", TINYGLTF_TYPE_VEC3, kFloat);
    if (out.normals.rows() != count) ctx.fail(who + ": NORMAL count differs from POSITION count");
    // Checked here, before the skin, so a file of zeros is refused for its first bad attribute.
    for (Eigen::Index v = 0; v < count; ++v) {
      const double len = out.normals.row(v).norm();
      if (!std::isfinite(len) || std::abs(len - 1.0) > normal_tolerance) {
        std::ostringstream m;
        m.precision(9);
        m << who << ": normal of vertex " << v << " is not unit length (" << out.normals(v, 0) << ", " << out.normals(v, 1)
          << ", " << out.normals(v, 2) << ")";
        ctx.fail(m.str());
      }
    }
  } else {
    Triangles local(static_cast<Eigen::Index>(out.triangles.size()), 3);
    for (size_t f = 0; f < out.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) local(static_cast<Eigen::Index>(f), k) = out.triangles[f][k];
    out.normals = computeAreaWeightedNormals(out.positions, local).normals;
    warnings.push_back(ctx.path() + ": " + who + " has no NORMAL; computed area-weighted normals");
  }
  return out;
}

}  // namespace

MeshSelection selectMeshes(const GltfContext& ctx, Warnings& warnings) {
  const tinygltf::Model& model = ctx.model();
  const int node_count = static_cast<int>(model.nodes.size());
  MeshSelection pick;
  for (int i = 0; i < node_count; ++i) {
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(i)];
    if (node.mesh >= static_cast<int>(model.meshes.size())) ctx.fail(nodeName(ctx, i) + " refers to a missing mesh");
    if (node.skin >= static_cast<int>(model.skins.size())) ctx.fail(nodeName(ctx, i) + " refers to a missing skin");
    if (pick.skin < 0 && node.mesh >= 0 && node.skin >= 0) pick.skin = node.skin;
  }
  std::string ignored;
  for (int i = 0; i < node_count; ++i) {
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(i)];
    if (node.mesh < 0) continue;
    if (node.skin != pick.skin) {  // unskinned next to a skinned mesh, or another skin
      ignored += (ignored.empty() ? "" : ", ") + meshName(ctx, node.mesh) + " of " + nodeName(ctx, i);
      continue;
    }
    const bool again =
        std::any_of(pick.instances.begin(), pick.instances.end(), [&](const MeshInstance& m) { return m.mesh == node.mesh; });
    if (again && pick.skin >= 0) {
      warnings.push_back(ctx.path() + ": " + nodeName(ctx, i) + " instantiates " + meshName(ctx, node.mesh) +
                         " with the same skin again; read once");
      continue;
    }
    pick.instances.push_back({i, node.mesh});
  }
  if (pick.instances.empty()) ctx.fail("no node instantiates a mesh");
  if (!ignored.empty())
    warnings.push_back(ctx.path() + ": ignored (not bound to skin " + std::to_string(pick.skin) + "): " + ignored);
  return pick;
}

std::vector<PrimitiveData> readMeshPrimitives(const GltfContext& ctx, const MeshInstance& instance, bool skinned,
                                              const MeshCheckOptions& checks, Warnings& warnings) {
  const tinygltf::Mesh& gmesh = ctx.model().meshes[static_cast<size_t>(instance.mesh)];
  const std::string mesh_who = meshName(ctx, instance.mesh);
  if (gmesh.primitives.empty()) ctx.fail(mesh_who + " has no primitives");
  std::vector<PrimitiveData> parts;
  SkinRepairs repairs;
  Eigen::Index vertices = 0;
  bool warned_targets = false, warned_unbound = false;
  for (size_t pi = 0; pi < gmesh.primitives.size(); ++pi) {
    const tinygltf::Primitive& p = gmesh.primitives[pi];
    const std::string who = mesh_who + " primitive " + std::to_string(pi);
    parts.push_back(readPrimitive(ctx, p, who, checks.normal_length_tolerance, warnings));
    const bool has_skin = attribute(p, "JOINTS_0") >= 0;
    if (skinned && !has_skin)
      ctx.fail(who + " has no JOINTS_0/WEIGHTS_0, but its node has a skin: the skinned mesh's primitives must all be skinned");
    if (!skinned && has_skin && !warned_unbound) {
      warnings.push_back(ctx.path() + ": " + mesh_who + " has JOINTS_0/WEIGHTS_0 but " + nodeName(ctx, instance.node) +
                         " has no skin; read as a static mesh");
      warned_unbound = true;
    }
    if (skinned) readSkin(ctx, p, who, checks.weight_sum_tolerance, parts.back(), repairs);
    if (!p.targets.empty() && !warned_targets) {
      warnings.push_back(ctx.path() + ": " + mesh_who + ": morph targets ignored");
      warned_targets = true;
    }
    vertices += parts.back().positions.rows();
  }
  warnRepairs(ctx, mesh_who, vertices, repairs, warnings);
  return parts;
}

TriangleMesh concatenatePrimitives(const std::vector<PrimitiveData>& parts, bool skinned) {
  Eigen::Index total = 0, face_total = 0;
  for (const PrimitiveData& p : parts) {
    total += p.positions.rows();
    face_total += static_cast<Eigen::Index>(p.triangles.size());
  }
  TriangleMesh mesh;
  mesh.positions.resize(total, 3);
  mesh.normals.resize(total, 3);
  mesh.uvs.resize(total, 2);
  mesh.triangles.resize(face_total, 3);
  if (skinned) {
    mesh.joints.resize(total, 4);
    mesh.weights.resize(total, 4);
  }
  Eigen::Index offset = 0, face = 0;
  for (const PrimitiveData& p : parts) {
    const Eigen::Index count = p.positions.rows();
    mesh.positions.middleRows(offset, count) = p.positions;
    mesh.normals.middleRows(offset, count) = p.normals;
    mesh.uvs.middleRows(offset, count) = p.uvs;
    if (skinned) {
      mesh.joints.middleRows(offset, count) = p.joints;
      mesh.weights.middleRows(offset, count) = p.weights;
    }
    for (const auto& t : p.triangles) {
      for (int k = 0; k < 3; ++k) mesh.triangles(face, k) = static_cast<int>(offset) + t[k];
      ++face;
    }
    offset += count;
  }
  return mesh;
}

}  // namespace furrow::mesh::detail
