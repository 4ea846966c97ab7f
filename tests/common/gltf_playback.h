#pragma once
// Plays a glTF file the way a viewer does, independently of Furrow's writer: the raw accessors
// read back with tinygltf, channels sampled (LINEAR = slerp / lerp, clamped), the weighted morph
// targets added in bind space, then linear blend skinning. Tests include this header only if they
// link TinyGLTF::TinyGLTF and Furrow::animation.
#include <furrow/animation/forward_kinematics.h>
#include <furrow/animation/linear_blend_skinning.h>
#include <furrow/animation/pose_animation.h>
#include <furrow/mesh/read_mesh.h>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

namespace furrow::test_support {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A float accessor as rows x width doubles (tight or strided buffer views; sparse accessors
/// applied over their base, or over zeros when they have no bufferView).
inline RowMatrix readGltfFloats(const tinygltf::Model& m, int index, int width) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<size_t>(index));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  auto floatAt = [](const unsigned char* p) {
    float f;
    std::memcpy(&f, p, sizeof f);
    return static_cast<double>(f);
  };
  RowMatrix out = RowMatrix::Zero(static_cast<Eigen::Index>(a.count), width);
  if (a.bufferView >= 0) {
    const tinygltf::BufferView& view = m.bufferViews.at(static_cast<size_t>(a.bufferView));
    const unsigned char* base = m.buffers.at(static_cast<size_t>(view.buffer)).data.data() + view.byteOffset + a.byteOffset;
    const size_t stride = view.byteStride ? view.byteStride : sizeof(float) * static_cast<size_t>(width);
    for (size_t r = 0; r < a.count; ++r)
      for (int c = 0; c < width; ++c)
        out(static_cast<Eigen::Index>(r), c) = floatAt(base + r * stride + sizeof(float) * static_cast<size_t>(c));
  }
  if (a.sparse.isSparse) {
    const auto& iv = m.bufferViews.at(static_cast<size_t>(a.sparse.indices.bufferView));
    const auto& vv = m.bufferViews.at(static_cast<size_t>(a.sparse.values.bufferView));
    const unsigned char* indices =
        m.buffers.at(static_cast<size_t>(iv.buffer)).data.data() + iv.byteOffset + a.sparse.indices.byteOffset;
    const unsigned char* values =
        m.buffers.at(static_cast<size_t>(vv.buffer)).data.data() + vv.byteOffset + a.sparse.values.byteOffset;
    for (int k = 0; k < a.sparse.count; ++k) {
      std::uint32_t row = 0;
      switch (a.sparse.indices.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          row = indices[k];
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t r16;
          std::memcpy(&r16, indices + 2 * k, 2);
          row = r16;
          break;
        }
        default:
          std::memcpy(&row, indices + 4 * static_cast<size_t>(k), 4);
      }
      for (int c = 0; c < width; ++c)
        out(static_cast<Eigen::Index>(row), c) = floatAt(values + sizeof(float) * (static_cast<size_t>(k) * width + c));
    }
  }
  return out;
}

/// The first mesh of a .glb with its targets and its first animation, ready to play.
class GltfPlayback {
 public:
  explicit GltfPlayback(const std::filesystem::path& glb) : reread_(mesh::readMesh(glb)) {
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    if (!loader.LoadBinaryFromFile(&model_, &err, &warn, glb.string())) throw std::runtime_error(err);
    const tinygltf::Primitive& prim = model_.meshes.at(0).primitives.at(0);
    positions_ = readGltfFloats(model_, prim.attributes.at("POSITION"), 3);
    for (const auto& t : prim.targets) targets_.push_back(readGltfFloats(model_, t.at("POSITION"), 3));
    const tinygltf::Skin& skin = model_.skins.at(0);
    if (model_.animations.empty()) return;
    for (const auto& channel : model_.animations[0].channels) {
      const tinygltf::AnimationSampler& sampler = model_.animations[0].samplers.at(static_cast<size_t>(channel.sampler));
      EXPECT_EQ(sampler.interpolation, "LINEAR");
      const auto input = readGltfFloats(model_, sampler.input, 1);
      std::vector<double> t(input.data(), input.data() + input.size());
      if (channel.target_path == "weights") {
        const auto flat = readGltfFloats(model_, sampler.output, 1);  // K * targets values, frame-major
        const auto k = static_cast<Eigen::Index>(t.size()), n = static_cast<Eigen::Index>(targets_.size());
        EXPECT_EQ(flat.size(), k * n);
        weights_ = mesh::MorphWeightTrack{t, {}, mesh::Interpolation::Linear};
        weights_->weights = Eigen::Map<const RowMatrix>(flat.data(), k, n);
        continue;
      }
      mesh::JointTrack track;
      track.joint =
          static_cast<int>(std::find(skin.joints.begin(), skin.joints.end(), channel.target_node) - skin.joints.begin());
      track.path = channel.target_path == "rotation" ? mesh::JointTrack::Path::Rotation : mesh::JointTrack::Path::Translation;
      track.times = t;
      track.values = readGltfFloats(model_, sampler.output, channel.target_path == "rotation" ? 4 : 3);
      animation_.joint_tracks.push_back(track);
    }
  }

  size_t targetCount() const { return targets_.size(); }
  bool hasWeights() const { return weights_.has_value(); }
  /// Morph weights at t (zeros without a weights channel).
  Eigen::VectorXd weightsAt(double seconds) const {
    return weights_ ? animation::sampleMorphWeights(*weights_, seconds)
                    : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(targets_.size()));
  }
  /// Skinned positions at t; with_targets = false leaves the morph targets out.
  mesh::Positions play(double seconds, bool with_targets = true) const {
    mesh::Positions morphed = positions_;
    if (with_targets) {
      const Eigen::VectorXd h = weightsAt(seconds);
      for (size_t l = 0; l < targets_.size(); ++l) morphed += h[static_cast<Eigen::Index>(l)] * targets_[l];
    }
    mesh::Positions out;
    mesh::Normals no_normals, n;
    const auto pose = animation::sampleGltfAnimation(animation_, *reread_.skeleton, seconds);
    animation::linearBlendSkinning(morphed, no_normals, reread_.mesh.joints, reread_.mesh.weights,
                                   animation::skinningMatrices(*reread_.skeleton, pose), out, n);
    return out;
  }

 private:
  tinygltf::Model model_;
  mesh::LoadedMesh reread_;  // skeleton and skin as stored
  RowMatrix positions_;
  std::vector<RowMatrix> targets_;
  mesh::Animation animation_;
  std::optional<mesh::MorphWeightTrack> weights_;
};

}  // namespace furrow::test_support
