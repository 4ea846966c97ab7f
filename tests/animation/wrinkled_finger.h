#pragma once
// The procedural finger with a ring crease at joints 1 and 2 (lines 0 and 1), for the wrinkle and
// evaluator tests: side vertices within the reach A = k a0 of a joint belong to its line, with
// x0 = |y - y_joint|; a few columns are faded (taper 0.5) so the taper is exercised.

#include "furrow/animation/wrinkle_displacement.h"
#include "furrow/mesh/procedural_finger.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace furrow::animation::test {

struct WrinkledFinger {
  mesh::ProceduralFinger finger;
  WrinkleVertexAttributes attributes;
  std::vector<WrinkleLineShape> lines;
  double joint_y[2] = {0, 0};
};

inline WrinkledFinger makeWrinkledFinger() {
  WrinkledFinger w;
  mesh::FingerOptions options;
  w.finger = mesh::makeProceduralFinger(options);
  const mesh::TriangleMesh& m = w.finger.mesh;
  const int n = m.vertexCount();
  w.lines = {{0.002, 20.0 / 3.0}, {0.0015, 5.0}};
  w.joint_y[0] = options.length / options.bones;
  w.joint_y[1] = 2 * options.length / options.bones;
  w.attributes.line = Eigen::VectorXi::Constant(n, -1);
  w.attributes.rest_distance = Eigen::VectorXd::Zero(n);
  w.attributes.rest_normal = m.normals;
  w.attributes.taper = Eigen::VectorXd::Ones(n);
  for (int v = 0; v < n; ++v) {
    if (std::abs(m.normals(v, 1)) > 1e-9) continue;  // caps
    for (int l = 0; l < 2; ++l) {
      const double x0 = std::abs(m.positions(v, 1) - w.joint_y[l]);
      if (x0 < w.lines[static_cast<size_t>(l)].half_width * w.lines[static_cast<size_t>(l)].reach_ratio) {
        w.attributes.line[v] = l;
        w.attributes.rest_distance[v] = x0;
        if (m.positions(v, 0) < -0.0075) w.attributes.taper[v] = 0.5;  // a fade on the -x side
      }
    }
  }
  return w;
}

// Depth along each ring crease: three depth entries per line (3 l, 3 l + 1, 3 l + 2) at the
// angles -pi, 0 and pi around the finger's axis (y), a vertex interpolating the two around its
// angle. Returns the depth_line for bindWrinkles.
inline std::vector<int> addDepthAlongRings(WrinkledFinger& w) {
  const mesh::TriangleMesh& m = w.finger.mesh;
  const int n = m.vertexCount();
  w.attributes.depth_first = Eigen::VectorXi::Constant(n, -1);
  w.attributes.depth_second = Eigen::VectorXi::Constant(n, -1);
  w.attributes.depth_fraction = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    const int l = w.attributes.line[v];
    if (l < 0) continue;
    const double turn = (std::atan2(m.positions(v, 2), m.positions(v, 0)) + M_PI) / M_PI;  // [0, 2]
    const int k = turn < 1.0 ? 0 : 1;
    w.attributes.depth_first[v] = 3 * l + k;
    w.attributes.depth_second[v] = 3 * l + k + 1;
    w.attributes.depth_fraction[v] = std::min(1.0, turn - k);
  }
  return {0, 0, 0, 1, 1, 1};
}

}  // namespace furrow::animation::test
