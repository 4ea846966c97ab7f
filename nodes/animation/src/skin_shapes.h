#pragma once
// Shape checks shared by the skinning kernels. Internal header.

#include "furrow/animation/errors.h"
#include "furrow/mesh/types.h"

#include <string>

namespace furrow::animation::detail {

inline void requireSkinShapes(const char* who, const mesh::Positions& p, const mesh::Normals& n, const mesh::JointIndices& j,
                              const mesh::JointWeights& w) {
  const auto rows = p.rows();
  auto bad = [&](const char* what, Eigen::Index got) {
    throw InvalidPoseInput(std::string(who) + ": " + what + " has " + std::to_string(got) + " rows, positions " +
                           std::to_string(rows));
  };
  if (n.rows() != 0 && n.rows() != rows) bad("normals", n.rows());
  if (j.rows() != rows) bad("joints", j.rows());
  if (w.rows() != rows) bad("weights", w.rows());
}

}  // namespace furrow::animation::detail
