#pragma once
// Internal to furrow_mesh: bounds-checked reading of glTF accessors (tinygltf model) into
// double arrays, with errors that name the file and the accessor.

#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/types.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <string>

namespace furrow::mesh::detail {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline const char* componentName(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return "unknown component type";
  }
}

class GltfContext {
 public:
  GltfContext(const tinygltf::Model& model, std::string path) : model_(model), path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what) const { throw MeshFileError(path_, what); }
  const tinygltf::Model& model() const { return model_; }
  const std::string& path() const { return path_; }

  /// Reads accessor `index` as a count x components array of doubles; integer components are
  /// exact, normalised ones mapped to [0,1] / [-1,1]. `allowed` lists the accepted component types.
  RowMatrixXd read(int index, const std::string& what, int expected_type, std::initializer_list<int> allowed,
                   bool allow_normalized_only = false) const {
    if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
      fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[index];
    const std::string who = what + " (accessor " + std::to_string(index) + ")";
    if (a.type != expected_type) fail(who + " has the wrong type");
    if (std::find(allowed.begin(), allowed.end(), a.componentType) == allowed.end())
      fail(who + " has unsupported component type " + componentName(a.componentType));
    if (allow_normalized_only && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
      fail(who + " uses " + componentName(a.componentType) + " without normalized: true");
    if (a.sparse.isSparse) fail(who + " is sparse; sparse accessors are not supported");
    const int comps = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    if (a.count == 0) return RowMatrixXd::Zero(0, comps);
    if (a.bufferView < 0) {  // glTF: an accessor without bufferView reads as zeros
      if (a.count > kMaxZeroAccessorElements)
        fail(who + " has " + std::to_string(a.count) + " elements and no bufferView; the limit is " +
             std::to_string(kMaxZeroAccessorElements));
      return RowMatrixXd::Zero(static_cast<Eigen::Index>(a.count), comps);
    }
    if (a.bufferView >= static_cast<int>(model_.bufferViews.size())) fail(who + " refers to a missing bufferView");
    const tinygltf::BufferView& view = model_.bufferViews[a.bufferView];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size()))
      fail(who + ": bufferView " + std::to_string(a.bufferView) + " refers to a missing buffer");
    const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
      fail(who + ": bufferView " + std::to_string(a.bufferView) + " runs past the end of buffer " + std::to_string(view.buffer) +
           " (file truncated or corrupt?)");
    const size_t stride = view.byteStride ? view.byteStride : static_cast<size_t>(comps * csize);
    const size_t element = static_cast<size_t>(comps * csize);
    if (stride < element) fail(who + " has a byteStride smaller than its element");
    const size_t available = a.byteOffset <= view.byteLength ? view.byteLength - a.byteOffset : 0;
    if (a.byteOffset > view.byteLength || element > available || (a.count - 1) > (available - element) / stride)
      fail(who + " reads past the end of its bufferView (file truncated or corrupt?)");
    // Only now, with count * stride known to fit the bufferView, is the output allocated.
    RowMatrixXd out(static_cast<Eigen::Index>(a.count), comps);
    const unsigned char* base = data.data() + view.byteOffset + a.byteOffset;
    for (size_t e = 0; e < a.count; ++e)
      for (int c = 0; c < comps; ++c)
        out(static_cast<Eigen::Index>(e), c) = component(base + e * stride + static_cast<size_t>(c * csize), a);
    return out;
  }

 private:
  static double component(const unsigned char* p, const tinygltf::Accessor& a) {
    auto load = [p](auto v) {
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return load(float{});
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        double v = load(uint8_t{});
        return a.normalized ? v / 255.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        double v = load(uint16_t{});
        return a.normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return load(uint32_t{});
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        double v = load(int8_t{});
        return a.normalized ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        double v = load(int16_t{});
        return a.normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      default:
        return 0;
    }
  }

  const tinygltf::Model& model_;
  std::string path_;
};

}  // namespace furrow::mesh::detail
