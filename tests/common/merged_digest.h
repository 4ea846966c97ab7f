#pragma once
// A digest of every field of a MergedMesh (FNV-1a over the bytes of each array, in a fixed
// order): what "bit-identical" means for merge results.
#include "furrow/merge/merged_mesh.h"

#include <cstdint>
#include <vector>

namespace furrow::merge::test {

class Digest {
 public:
  void bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  template <class M>
  void matrix(const M& m) {
    const long rows = m.rows(), cols = m.cols();
    bytes(&rows, sizeof rows), bytes(&cols, sizeof cols);
    bytes(m.data(), sizeof(typename M::Scalar) * static_cast<size_t>(m.size()));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    const size_t n = v.size();
    bytes(&n, sizeof n);
    if (n) bytes(v.data(), sizeof(T) * n);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 1469598103934665603ull;
};

inline std::uint64_t digestOf(const MergedMesh& m) {
  Digest d;
  d.matrix(m.mesh.positions), d.matrix(m.mesh.normals), d.matrix(m.mesh.uvs), d.matrix(m.mesh.triangles);
  d.matrix(m.mesh.joints), d.matrix(m.mesh.weights);
  const WrinkleAttributes& w = m.wrinkle;
  d.vector(w.line), d.vector(w.segment), d.vector(w.t), d.vector(w.endpoint);
  d.matrix(w.distance), d.matrix(w.arc_length), d.matrix(w.rest_normal), d.matrix(w.clip_fade);
  for (const VertexOrigin& o : m.origin) {
    const int fields[] = {static_cast<int>(o.kind), o.base_vertex, o.group, o.region_vertex};
    d.bytes(fields, sizeof fields);
  }
  for (const TriangleOrigin& o : m.triangle_origin) {
    const int fields[] = {static_cast<int>(o.kind), o.index};
    d.bytes(fields, sizeof fields);
  }
  for (const auto& lv : m.line_vertices) d.vector(lv);
  d.vector(m.group_chart), d.vector(m.removed_triangles), d.vector(m.stats.group_clipped);
  const MergeStats& s = m.stats;
  const int stats[] = {
      s.removed_base_vertices,    s.removed_base_triangles,        s.added_vertices, s.band_triangles, s.region_triangles,
      s.clipped_region_triangles, s.base_indices_preserved ? 1 : 0};
  d.bytes(stats, sizeof stats);
  return d.value();
}

}  // namespace furrow::merge::test
