// glTF 2.0 writer (tinygltf; the Debian library carries the implementation, see read_gltf.cpp).
#include "furrow/mesh/atomic_file.h"
#include "furrow/mesh/mesh_checks.h"
#include "furrow/mesh/write_mesh.h"

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace furrow::mesh {
namespace {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

[[noreturn]] void invalid(const std::string& what) { throw std::invalid_argument("writeGltf: " + what); }

/// Packs arrays into one buffer, one bufferView per array, 4-byte aligned.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  template <typename T>
  int addView(const std::vector<T>& values, int target) {
    auto& data = model_.buffers[0].data;
    data.resize((data.size() + 3) & ~size_t{3}, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  /// Float accessor over a K x C array (C = 1, 2, 3, 4 or 16), optionally with min/max.
  int addFloat(const RowMatrixXd& values, int type, int target, bool bounds) {
    std::vector<float> flat(static_cast<size_t>(values.size()));
    for (Eigen::Index i = 0; i < values.rows(); ++i)
      for (Eigen::Index c = 0; c < values.cols(); ++c)
        flat[static_cast<size_t>(i * values.cols() + c)] = static_cast<float>(values(i, c));
    tinygltf::Accessor a;
    a.bufferView = addView(flat, target);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = static_cast<size_t>(values.rows());
    a.type = type;
    if (bounds) {
      // Bounds of the float values actually stored, as the validator recomputes them.
      a.minValues.assign(static_cast<size_t>(values.cols()), INFINITY);
      a.maxValues.assign(static_cast<size_t>(values.cols()), -INFINITY);
      for (size_t i = 0; i < flat.size(); ++i) {
        const size_t c = i % static_cast<size_t>(values.cols());
        a.minValues[c] = std::min<double>(a.minValues[c], flat[i]);
        a.maxValues[c] = std::max<double>(a.maxValues[c], flat[i]);
      }
    }
    return push(a);
  }

  /// Sparse float accessor of `count` rows that are zero except `rows` (ascending), whose values
  /// are `values` (rows.size() x C). No base bufferView: the zeros are implicit. min/max count
  /// the implicit zeros when `bounds` (the validator checks them over all rows).
  int addSparseFloat(const std::vector<std::uint32_t>& rows, const RowMatrixXd& values, size_t count, int type, bool bounds,
                     int* shared_indices_view) {
    std::vector<float> flat(static_cast<size_t>(values.size()));
    for (Eigen::Index i = 0; i < values.rows(); ++i)
      for (Eigen::Index c = 0; c < values.cols(); ++c)
        flat[static_cast<size_t>(i * values.cols() + c)] = static_cast<float>(values(i, c));
    tinygltf::Accessor a;
    a.bufferView = -1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = count;
    a.type = type;
    if (*shared_indices_view < 0) *shared_indices_view = addView(rows, 0);
    a.sparse.isSparse = true;
    a.sparse.count = static_cast<int>(rows.size());
    a.sparse.indices.bufferView = *shared_indices_view;
    a.sparse.indices.byteOffset = 0;
    a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.sparse.values.bufferView = addView(flat, 0);
    a.sparse.values.byteOffset = 0;
    if (bounds) {
      const bool implicitZeros = rows.size() < count;
      a.minValues.assign(static_cast<size_t>(values.cols()), implicitZeros ? 0.0 : INFINITY);
      a.maxValues.assign(static_cast<size_t>(values.cols()), implicitZeros ? 0.0 : -INFINITY);
      for (size_t i = 0; i < flat.size(); ++i) {
        const size_t c = i % static_cast<size_t>(values.cols());
        a.minValues[c] = std::min<double>(a.minValues[c], flat[i]);
        a.maxValues[c] = std::max<double>(a.maxValues[c], flat[i]);
      }
    }
    return push(a);
  }

  template <typename T>
  int addInteger(const std::vector<T>& values, int component, int type, int count, int target) {
    tinygltf::Accessor a;
    a.bufferView = addView(values, target);
    a.componentType = component;
    a.count = static_cast<size_t>(count);
    a.type = type;
    return push(a);
  }

 private:
  int push(const tinygltf::Accessor& a) {
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }
  tinygltf::Model& model_;
};

/// Skin weights as the file will hold them: a row whose float32 sum the validator would call
/// non-normalised (floatWeightSumIsOne) is divided by its sum (validateMesh accepted the sum as 1
/// within its tolerance); every other row is written as it is, so a read-write round trip is exact.
RowMatrixXd storedWeights(const JointWeights& weights) {
  RowMatrixXd out = weights;
  for (Eigen::Index v = 0; v < weights.rows(); ++v) {
    const Eigen::RowVector4d row = weights.row(v);
    if (!floatWeightSumIsOne(row.data(), 4)) out.row(v) = row / row.sum();
  }
  return out;
}

std::vector<double> vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

tinygltf::Node toNode(const SceneNode& n) {
  tinygltf::Node out;
  out.name = n.name;
  out.children = n.children;
  if (!n.local.translation.isZero(0)) out.translation = vec(n.local.translation);
  const Eigen::Quaterniond& q = n.local.rotation;
  if (!(q.x() == 0 && q.y() == 0 && q.z() == 0 && q.w() == 1)) out.rotation = {q.x(), q.y(), q.z(), q.w()};
  if (!n.local.scale.isOnes(0)) out.scale = vec(n.local.scale);
  return out;
}

void checkTimes(const std::vector<double>& times, const std::string& who) {
  if (times.empty()) invalid(who + " has no samples");
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || times[k] < 0) invalid(who + ": time " + std::to_string(k) + " is negative or not finite");
    // Strictly increasing after conversion to float, since the file stores floats.
    if (k > 0 && !(static_cast<float>(times[k]) > static_cast<float>(times[k - 1])))
      invalid(who + ": times are not strictly increasing at sample " + std::to_string(k));
  }
}

RowMatrixXd column(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

void addAnimation(tinygltf::Model& model, BufferBuilder& buffers, const Animation& anim, const Skeleton* skeleton, int mesh_node,
                  size_t target_count, size_t index) {
  tinygltf::Animation out;
  out.name = anim.name;
  const std::string who = "animation " + std::to_string(index) + " ('" + anim.name + "')";
  auto add_channel = [&](const std::vector<double>& times, const RowMatrixXd& values, int type, Interpolation interp, int node,
                         const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = buffers.addFloat(column(times), TINYGLTF_TYPE_SCALAR, 0, true);
    sampler.output = buffers.addFloat(values, type, 0, false);
    sampler.interpolation = interp == Interpolation::Step ? "STEP" : "LINEAR";
    out.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(out.samplers.size() - 1);
    channel.target_node = node;
    channel.target_path = path;
    out.channels.push_back(channel);
  };
  for (size_t t = 0; t < anim.joint_tracks.size(); ++t) {
    const JointTrack& track = anim.joint_tracks[t];
    const std::string tw = who + " joint track " + std::to_string(t);
    if (!skeleton || track.joint < 0 || track.joint >= skeleton->jointCount())
      invalid(tw + " refers to joint " + std::to_string(track.joint) + ", which does not exist");
    checkTimes(track.times, tw);
    const bool rotation = track.path == JointTrack::Path::Rotation;
    const Eigen::Index cols = rotation ? 4 : 3;
    if (track.values.rows() != static_cast<Eigen::Index>(track.times.size()) || track.values.cols() != cols)
      invalid(tw + " has values of shape " + std::to_string(track.values.rows()) + "x" + std::to_string(track.values.cols()) +
              ", expected " + std::to_string(track.times.size()) + "x" + std::to_string(cols));
    if (!track.values.allFinite()) invalid(tw + " has non-finite values");
    if (rotation)
      for (Eigen::Index k = 0; k < track.values.rows(); ++k)
        if (std::abs(track.values.row(k).norm() - 1) > 1e-4)
          invalid(tw + ": quaternion " + std::to_string(k) + " is not unit length");
    const char* path = rotation ? "rotation" : track.path == JointTrack::Path::Translation ? "translation" : "scale";
    add_channel(track.times, track.values, rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, track.interpolation,
                skeleton->joints[static_cast<size_t>(track.joint)].node, path);
  }
  if (anim.morph_weights) {
    const MorphWeightTrack& track = *anim.morph_weights;
    const std::string tw = who + " morph weights";
    if (target_count == 0) invalid(tw + " given but the mesh has no morph targets");
    checkTimes(track.times, tw);
    if (track.weights.rows() != static_cast<Eigen::Index>(track.times.size()) ||
        track.weights.cols() != static_cast<Eigen::Index>(target_count))
      invalid(tw + " has shape " + std::to_string(track.weights.rows()) + "x" + std::to_string(track.weights.cols()) +
              ", expected " + std::to_string(track.times.size()) + "x" + std::to_string(target_count));
    if (!track.weights.allFinite()) invalid(tw + " has non-finite values");
    const RowMatrixXd flat = Eigen::Map<const Eigen::VectorXd>(track.weights.data(), track.weights.size());
    add_channel(track.times, flat, TINYGLTF_TYPE_SCALAR, track.interpolation, mesh_node, "weights");
  }
  if (out.channels.empty()) invalid(who + " has no tracks");
  model.animations.push_back(out);
}

// JOINTS_0 (unsigned byte for up to 256 joints, else unsigned short) and WEIGHTS_0 of a skinned mesh.
void addSkinAttributes(BufferBuilder& buffers, const TriangleMesh& mesh, const Skeleton& skeleton, tinygltf::Primitive& prim) {
  const Eigen::Index n = mesh.positions.rows();
  const bool small = skeleton.jointCount() <= 256;
  std::vector<uint8_t> j8;
  std::vector<uint16_t> j16;
  for (Eigen::Index v = 0; v < n; ++v)
    for (int k = 0; k < 4; ++k) {
      // glTF wants unused influences (weight 0) to point at joint 0 with no duplicates among the used ones.
      const int j = mesh.weights(v, k) > 0 ? mesh.joints(v, k) : 0;
      small ? j8.push_back(static_cast<uint8_t>(j)) : j16.push_back(static_cast<uint16_t>(j));
    }
  prim.attributes["JOINTS_0"] = small ? buffers.addInteger(j8, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4,
                                                           static_cast<int>(n), TINYGLTF_TARGET_ARRAY_BUFFER)
                                      : buffers.addInteger(j16, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                                                           static_cast<int>(n), TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["WEIGHTS_0"] =
      buffers.addFloat(storedWeights(mesh.weights), TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
}

// The triangle primitive: POSITION (with bounds), NORMAL, TEXCOORD_0, the skin if any, and the
// indices (unsigned short up to 65,535 vertices, else unsigned int).
tinygltf::Primitive addPrimitive(BufferBuilder& buffers, const TriangleMesh& mesh, const Skeleton* skeleton) {
  const Eigen::Index n = mesh.positions.rows();
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = buffers.addFloat(mesh.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  prim.attributes["NORMAL"] = buffers.addFloat(mesh.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  prim.attributes["TEXCOORD_0"] = buffers.addFloat(mesh.uvs, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  if (mesh.hasSkin()) addSkinAttributes(buffers, mesh, *skeleton, prim);
  const Eigen::Index f = mesh.triangles.rows();
  if (n <= 65535) {
    std::vector<uint16_t> idx(mesh.triangles.data(), mesh.triangles.data() + 3 * f);
    prim.indices = buffers.addInteger(idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, static_cast<int>(3 * f),
                                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  } else {
    std::vector<uint32_t> idx(mesh.triangles.data(), mesh.triangles.data() + 3 * f);
    prim.indices = buffers.addInteger(idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, static_cast<int>(3 * f),
                                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }
  return prim;
}

// One morph target's attributes (POSITION with bounds, NORMAL if given) over n vertices; checked
// first (invalid_argument naming target t). Sparse when asked and it moves under half the vertices.
std::map<std::string, int> addMorphTarget(BufferBuilder& buffers, const MorphTarget& target, size_t t, Eigen::Index n,
                                          bool sparse_targets) {
  const std::string who = "morph target " + std::to_string(t) + " ('" + target.name + "')";
  if (target.positions.rows() != n)
    invalid(who + " has " + std::to_string(target.positions.rows()) + " rows, expected " + std::to_string(n));
  if (target.normals.rows() != 0 && target.normals.rows() != n) invalid(who + " normals have the wrong row count");
  if (!target.positions.allFinite() || !target.normals.allFinite()) invalid(who + " has non-finite values");
  std::map<std::string, int> attributes;
  // A target that moves few vertices (a wrinkle line's) is written sparse: its rows, not N.
  std::vector<std::uint32_t> rows;
  for (Eigen::Index v = 0; v < n; ++v)
    if (!target.positions.row(v).isZero(0) || (target.normals.rows() > 0 && !target.normals.row(v).isZero(0)))
      rows.push_back(static_cast<std::uint32_t>(v));
  if (sparse_targets && 2 * rows.size() < static_cast<size_t>(n)) {
    auto pick = [&](const Displacements& all) {
      RowMatrixXd picked(static_cast<Eigen::Index>(rows.size()), 3);
      for (size_t k = 0; k < rows.size(); ++k) picked.row(static_cast<Eigen::Index>(k)) = all.row(rows[k]);
      return picked;
    };
    int indices = -1;
    attributes["POSITION"] =
        buffers.addSparseFloat(rows, pick(target.positions), static_cast<size_t>(n), TINYGLTF_TYPE_VEC3, true, &indices);
    if (target.normals.rows() > 0)
      attributes["NORMAL"] =
          buffers.addSparseFloat(rows, pick(target.normals), static_cast<size_t>(n), TINYGLTF_TYPE_VEC3, false, &indices);
  } else {
    attributes["POSITION"] = buffers.addFloat(target.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    if (target.normals.rows() > 0)
      attributes["NORMAL"] = buffers.addFloat(target.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  return attributes;
}

// The morph targets onto the primitive, with the mesh's default weights and "targetNames" extras;
// default weights without targets, or of the wrong count, are invalid_argument.
void addMorphTargets(BufferBuilder& buffers, const GltfExtras& extras, Eigen::Index n, bool sparse_targets,
                     tinygltf::Primitive& prim, tinygltf::Mesh& gmesh) {
  const size_t targets = extras.morph_targets.size();
  if (targets == 0) {
    if (!extras.default_morph_weights.empty()) invalid("default_morph_weights given without morph targets");
    return;
  }
  tinygltf::Value::Array names;
  for (size_t t = 0; t < targets; ++t) {
    prim.targets.push_back(addMorphTarget(buffers, extras.morph_targets[t], t, n, sparse_targets));
    names.emplace_back(extras.morph_targets[t].name);
  }
  if (!extras.default_morph_weights.empty() && extras.default_morph_weights.size() != targets)
    invalid("default_morph_weights has " + std::to_string(extras.default_morph_weights.size()) + " entries for " +
            std::to_string(targets) + " targets");
  gmesh.weights = extras.default_morph_weights.empty() ? std::vector<double>(targets, 0.0) : extras.default_morph_weights;
  tinygltf::Value::Object obj;
  obj["targetNames"] = tinygltf::Value(names);
  gmesh.extras = tinygltf::Value(obj);
}

// The scene: the skeleton's nodes (roots in the scene) or one node of its own for the mesh, which
// carries mesh 0 and, when skinned, skin 0 with its inverse bind matrices. Returns the mesh node.
int addSceneAndSkin(tinygltf::Model& model, BufferBuilder& buffers, const TriangleMesh& mesh, const Skeleton* skeleton,
                    const std::string& mesh_name) {
  int mesh_node = -1;
  tinygltf::Scene scene;
  if (skeleton) {
    for (const SceneNode& node : skeleton->nodes) model.nodes.push_back(toNode(node));
    for (size_t i = 0; i < skeleton->nodes.size(); ++i)
      if (skeleton->nodes[i].parent < 0) scene.nodes.push_back(static_cast<int>(i));
    mesh_node = skeleton->mesh_node;
  }
  if (mesh_node < 0) {
    tinygltf::Node node;
    node.name = mesh_name;
    model.nodes.push_back(node);
    mesh_node = static_cast<int>(model.nodes.size() - 1);
    scene.nodes.push_back(mesh_node);
  }
  model.nodes[static_cast<size_t>(mesh_node)].mesh = 0;
  if (mesh.hasSkin()) {
    tinygltf::Skin skin;
    skin.name = skeleton->skin_name;
    skin.skeleton = skeleton->skeleton_root;
    RowMatrixXd ibm(skeleton->jointCount(), 16);
    for (int j = 0; j < skeleton->jointCount(); ++j) {
      skin.joints.push_back(skeleton->joints[static_cast<size_t>(j)].node);
      const Eigen::Matrix4d& m = skeleton->joints[static_cast<size_t>(j)].inverse_bind;
      for (int k = 0; k < 16; ++k) ibm(j, k) = m(k % 4, k / 4);  // column-major
    }
    skin.inverseBindMatrices = buffers.addFloat(ibm, TINYGLTF_TYPE_MAT4, 0, false);
    model.skins.push_back(skin);
    model.nodes[static_cast<size_t>(mesh_node)].skin = 0;
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return mesh_node;
}

// Serialises the model to `path` (.glb, or .gltf with the buffer embedded or in NAME.bin beside
// it), every file staged and renamed into place together.
void saveModel(const std::filesystem::path& path, tinygltf::Model& model, const GltfWriteOptions& options) {
  const bool binary = options.binary.value_or(lowercaseExtension(path) == ".glb");
  tinygltf::TinyGLTF writer;
  const std::string file = path.string();
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, binary ? false : options.pretty_print, binary))
    throw MeshFileError(file, "tinygltf failed to serialise the model");
  AtomicFileSet files;
  const std::filesystem::path staged = files.stage(path);
  if (!binary && !options.embed_buffers) {
    // The buffer goes to NAME.bin beside the file: both files are written, then renamed together.
    std::filesystem::path bin = path;
    bin.replace_extension(".bin");
    const std::string bytes(model.buffers[0].data.begin(), model.buffers[0].data.end());
    writeBytes(files.stage(bin), bytes, bin);
    nlohmann::json doc = nlohmann::json::parse(out.str());
    doc["buffers"][0]["uri"] = bin.filename().string();
    writeBytes(staged, doc.dump(options.pretty_print ? 2 : -1), path);
  } else {
    writeBytes(staged, out.str(), path);
  }
  files.commit();
}

}  // namespace

void writeGltf(const std::filesystem::path& path, const TriangleMesh& mesh, const Skeleton* skeleton, const GltfExtras& extras,
               const GltfWriteOptions& options) {
  validateMesh(mesh, skeleton, "writeGltf");
  if (mesh.hasSkin() && !skeleton) invalid("the mesh is skinned but no skeleton was given");
  if (skeleton) validateSkeleton(*skeleton);

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = options.generator;
  BufferBuilder buffers(model);

  tinygltf::Primitive prim = addPrimitive(buffers, mesh, skeleton);
  tinygltf::Mesh gmesh;
  gmesh.name = options.mesh_name;
  addMorphTargets(buffers, extras, mesh.positions.rows(), options.sparse_targets, prim, gmesh);
  gmesh.primitives.push_back(prim);
  model.meshes.push_back(gmesh);

  const int mesh_node = addSceneAndSkin(model, buffers, mesh, skeleton, options.mesh_name);
  for (size_t a = 0; a < extras.animations.size(); ++a)
    addAnimation(model, buffers, extras.animations[a], skeleton, mesh_node, extras.morph_targets.size(), a);
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) & ~size_t{3}, 0);
  saveModel(path, model, options);
}

}  // namespace furrow::mesh
