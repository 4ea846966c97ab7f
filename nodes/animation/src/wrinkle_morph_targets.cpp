#include "furrow/animation/wrinkle_morph_targets.h"

#include "furrow/animation/errors.h"

#include <algorithm>
#include <cmath>

namespace furrow::animation {

namespace {

// True when the line's depth entries have the same depth at every frame.
bool uniformAlongLine(const std::vector<int>& entries, const std::vector<Eigen::VectorXd>& depths) {
  for (const Eigen::VectorXd& frame : depths)
    for (int e : entries)
      if (frame[e] != frame[entries.front()]) return false;
  return true;
}

// B_e(v) for entry e of channel c: the vertex's interpolation weight of the entries in c.
double channelWeight(const WrinkleBinding& b, int v, const std::vector<char>& inChannel) {
  const bool first = inChannel[static_cast<size_t>(b.depth_first[v])] != 0;
  const bool second = inChannel[static_cast<size_t>(b.depth_second[v])] != 0;
  if (first && second) return 1.0;
  const double f = b.depth_fraction[v];
  return first ? 1.0 - f : second ? f : 0.0;
}

}  // namespace

std::vector<WrinkleChannel> wrinkleChannels(const WrinkleBinding& b, const std::vector<Eigen::VectorXd>& depths,
                                            const std::vector<std::string>& names) {
  if (!names.empty() && static_cast<int>(names.size()) != b.line_count)
    throw InvalidPoseInput("wrinkle morph targets: " + std::to_string(names.size()) + " names for " +
                           std::to_string(b.line_count) + " lines");
  for (const Eigen::VectorXd& frame : depths) validateWrinkleDepths(b, frame, names);
  std::vector<std::vector<int>> entriesOfLine(static_cast<size_t>(b.line_count));
  for (int e = 0; e < b.depthCount(); ++e) entriesOfLine[static_cast<size_t>(b.depth_line[static_cast<size_t>(e)])].push_back(e);
  std::vector<WrinkleChannel> channels;
  for (int l = 0; l < b.line_count; ++l) {
    const std::string name = names.empty() ? "wrinkle_" + std::to_string(l) : names[static_cast<size_t>(l)];
    const std::vector<int>& entries = entriesOfLine[static_cast<size_t>(l)];
    if (entries.empty()) continue;
    if (entries.size() == 1 || uniformAlongLine(entries, depths)) {
      channels.push_back({name, entries});
      continue;
    }
    for (size_t k = 0; k < entries.size(); ++k) channels.push_back({name + "@" + std::to_string(k), {entries[k]}});
  }
  return channels;
}

std::vector<mesh::MorphTarget> wrinkleMorphTargets(const WrinkleBinding& b, const std::vector<WrinkleChannel>& channels) {
  const Eigen::Index n = b.line.size();
  const bool with_normals = b.normal_delta.rows() == n && n > 0;
  std::vector<mesh::MorphTarget> targets(channels.size());
  std::vector<char> inChannel(static_cast<size_t>(b.depthCount()), 0);
  for (size_t c = 0; c < channels.size(); ++c) {
    mesh::MorphTarget& t = targets[c];
    t.name = channels[c].name;
    t.positions = mesh::Displacements::Zero(n, 3);
    if (with_normals) t.normals = mesh::Displacements::Zero(n, 3);
    for (int e : channels[c].entries) {
      if (e < 0 || e >= b.depthCount())
        throw InvalidPoseInput("wrinkle morph targets: channel '" + t.name + "' has entry " + std::to_string(e) +
                               " outside [0, " + std::to_string(b.depthCount()) + ")");
      inChannel[static_cast<size_t>(e)] = 1;
    }
    for (int v : b.vertices) {
      const double weight = channelWeight(b, v, inChannel);
      if (weight == 0.0) continue;
      t.positions.row(v) = weight == 1.0 ? b.unit_displacement.row(v) : (weight * b.unit_displacement.row(v)).eval();
      if (with_normals) t.normals.row(v) = weight == 1.0 ? b.normal_delta.row(v) : (weight * b.normal_delta.row(v)).eval();
    }
    for (int e : channels[c].entries) inChannel[static_cast<size_t>(e)] = 0;
  }
  return targets;
}

mesh::MorphWeightTrack wrinkleWeightTrack(const WrinkleBinding& b, const std::vector<WrinkleChannel>& channels,
                                          const std::vector<double>& times, const std::vector<Eigen::VectorXd>& depths) {
  if (times.size() != depths.size() || times.empty())
    throw InvalidPoseInput("wrinkle weight track: " + std::to_string(times.size()) + " times and " +
                           std::to_string(depths.size()) + " depth rows (need the same, > 0)");
  mesh::MorphWeightTrack track;
  track.times = times;
  track.weights.resize(static_cast<Eigen::Index>(times.size()), static_cast<Eigen::Index>(channels.size()));
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
      throw InvalidPoseInput("wrinkle weight track: time " + std::to_string(k) + " is not finite and increasing");
    validateWrinkleDepths(b, depths[k]);
    for (size_t c = 0; c < channels.size(); ++c) {
      if (channels[c].entries.empty() || channels[c].entries.front() < 0 || channels[c].entries.front() >= b.depthCount())
        throw InvalidPoseInput("wrinkle weight track: channel '" + channels[c].name + "' has no valid entry");
      track.weights(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = depths[k][channels[c].entries.front()];
    }
  }
  return track;
}

}  // namespace furrow::animation
