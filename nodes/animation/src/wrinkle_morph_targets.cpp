#include "furrow/animation/wrinkle_morph_targets.h"

#include "furrow/animation/errors.h"

#include <cmath>

namespace furrow::animation {

std::vector<mesh::MorphTarget> wrinkleMorphTargets(const WrinkleBinding& b, const std::vector<std::string>& names) {
  if (!names.empty() && static_cast<int>(names.size()) != b.line_count)
    throw InvalidPoseInput("wrinkle morph targets: " + std::to_string(names.size()) + " names for " +
                           std::to_string(b.line_count) + " lines");
  const Eigen::Index n = b.line.size();
  const bool with_normals = b.normal_delta.rows() == n && n > 0;
  std::vector<mesh::MorphTarget> targets(static_cast<size_t>(b.line_count));
  for (int l = 0; l < b.line_count; ++l) {
    mesh::MorphTarget& t = targets[static_cast<size_t>(l)];
    t.name = names.empty() ? "wrinkle_" + std::to_string(l) : names[static_cast<size_t>(l)];
    t.positions = mesh::Displacements::Zero(n, 3);
    if (with_normals) t.normals = mesh::Displacements::Zero(n, 3);
  }
  for (int v : b.vertices) {
    mesh::MorphTarget& t = targets[static_cast<size_t>(b.line[v])];
    t.positions.row(v) = b.unit_displacement.row(v);
    if (with_normals) t.normals.row(v) = b.normal_delta.row(v);
  }
  return targets;
}

mesh::MorphWeightTrack wrinkleWeightTrack(const WrinkleBinding& b, const std::vector<double>& times,
                                          const std::vector<Eigen::VectorXd>& depths) {
  if (times.size() != depths.size() || times.empty())
    throw InvalidPoseInput("wrinkle weight track: " + std::to_string(times.size()) + " times and " +
                           std::to_string(depths.size()) + " depth rows (need the same, > 0)");
  mesh::MorphWeightTrack track;
  track.times = times;
  track.weights.resize(static_cast<Eigen::Index>(times.size()), b.line_count);
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
      throw InvalidPoseInput("wrinkle weight track: time " + std::to_string(k) + " is not finite and increasing");
    validateWrinkleDepths(b, depths[k]);
    track.weights.row(static_cast<Eigen::Index>(k)) = depths[k].transpose();
  }
  return track;
}

}  // namespace furrow::animation
