#pragma once
// Seeded poses of the WebXR hand that the sample fist is not: every finger and the thumb flexed
// at each joint by its own angle, drawn uniformly (from the generator's raw 32-bit outputs, so
// the same seed gives the same poses on every platform) over a range a hand reaches, from a
// little hyperextension to past a fist. Written as single-pose files for a rig's pose node.
#include <furrow/animation/pose.h>
#include <furrow/animation/pose_file.h>

#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace furrow::test_support {

/// Flexion ranges in degrees per chain joint: fingers MCP, PIP, DIP; thumb CMC, MCP, IP.
inline animation::Pose randomHandPose(const mesh::Skeleton& skeleton, std::mt19937& rng) {
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0); };
  const double degree = std::numbers::pi / 180.0;
  animation::Pose pose = animation::restPose(skeleton);
  const auto chain = [&](const std::vector<std::string>& names, const std::vector<std::pair<double, double>>& ranges) {
    std::vector<int> ids;
    for (const auto& name : names) ids.push_back(animation::requireJoint(skeleton, name));
    std::vector<double> angles;
    for (const auto& [lo, hi] : ranges) angles.push_back(uniform(lo, hi) * degree);
    animation::flexJointChain(pose, skeleton, ids, angles);
  };
  for (const char* finger : {"index", "middle", "ring", "pinky"}) {
    const std::string p = std::string(finger) + "-finger-";
    chain({p + "phalanx-proximal", p + "phalanx-intermediate", p + "phalanx-distal", p + "tip"}, {{-20, 95}, {0, 110}, {0, 80}});
  }
  chain({"thumb-metacarpal", "thumb-phalanx-proximal", "thumb-phalanx-distal", "thumb-tip"}, {{-10, 40}, {0, 60}, {0, 70}});
  return pose;
}

/// `count` poses from `seed`, written to dir/pose_<k>.json; returns the paths.
inline std::vector<std::filesystem::path> writeRandomHandPoses(const mesh::Skeleton& skeleton, unsigned seed, int count,
                                                               const std::filesystem::path& dir) {
  std::mt19937 rng(seed);
  std::vector<std::filesystem::path> files;
  for (int k = 0; k < count; ++k) {
    files.push_back(dir / ("pose_" + std::to_string(k) + ".json"));
    animation::writePose(files.back(), randomHandPose(skeleton, rng), skeleton);
  }
  return files;
}

}  // namespace furrow::test_support
