// Not a test: writes samples/poses/fist.json, the left WebXR hand closing to a fist over 48 frames.
//
//   furrow_animation_make_fist samples/assets/left.glb samples/poses/fist.json
//
// The WebXR hand is a flat rig (every joint is a child of the Armature node), so a finger curls by
// rotating the joints distal to a knuckle rigidly about that knuckle (rotateJointsRigidly): first
// the knuckle (MCP), then the middle joint (PIP), then the end joint (DIP), each about the joint's
// own flexion axis. The flexion axis is the joint frame's x axis (WebXR joint frames: -z along the
// bone towards the tip, +y out of the back of the hand), and the sign is the one that moves the
// next joint towards the palm side (-y). Each key stores the rotation and translation of every
// moving joint (absolute local TRS, as glTF channels), so a viewer plays it without a hierarchy.
#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/pose.h"
#include "furrow/animation/pose_file.h"
#include "furrow/mesh/read_mesh.h"

#include <cmath>
#include <iostream>
#include <numbers>

using namespace furrow;

namespace {

struct Chain {
  std::vector<std::string> joints;  // proximal to tip; flexion at every joint but the last
  std::vector<double> angles_deg;   // full-fist flexion per joint (one fewer than joints)
};

Eigen::Vector3d origin(const animation::JointTransforms& g, int j) { return g[static_cast<size_t>(j)].topRightCorner<3, 1>(); }

/// Flexes the chain by fraction `progress` of its full angles.
void flex(animation::Pose& pose, const mesh::Skeleton& s, const Chain& chain, double progress) {
  std::vector<int> ids;
  for (const auto& name : chain.joints) ids.push_back(animation::requireJoint(s, name));
  std::vector<double> angles;
  for (const double degrees : chain.angles_deg) angles.push_back(progress * degrees * std::numbers::pi / 180.0);
  animation::flexJointChain(pose, s, ids, angles);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: furrow_animation_make_fist HAND.glb OUT.json\n";
    return 2;
  }
  const mesh::LoadedMesh hand = mesh::readMesh(argv[1]);
  const mesh::Skeleton& s = *hand.skeleton;
  // Full-fist flexion (degrees) at MCP, PIP, DIP: within the range of a real fist, a little more at
  // the ulnar fingers; the thumb folds less and over the fingers (CMC, MCP, IP).
  std::vector<Chain> chains;
  const char* fingers[] = {"index", "middle", "ring", "pinky"};
  const double mcp[] = {80, 85, 88, 90};
  for (int f = 0; f < 4; ++f) {
    const std::string p = std::string(fingers[f]) + "-finger-";
    chains.push_back({{p + "phalanx-proximal", p + "phalanx-intermediate", p + "phalanx-distal", p + "tip"}, {mcp[f], 100, 65}});
  }
  chains.push_back({{"thumb-metacarpal", "thumb-phalanx-proximal", "thumb-phalanx-distal", "thumb-tip"}, {20, 40, 45}});

  animation::PoseAnimation fist;
  fist.fps = 24;
  const int frames = 48, step = 4;
  for (int frame = 0; frame <= frames; frame += step) {
    const double u = static_cast<double>(frame) / frames;
    const double progress = u * u * (3 - 2 * u);  // ease in and out
    animation::Pose pose = animation::restPose(s);
    for (const Chain& c : chains) flex(pose, s, c, progress);
    // Key every moving joint explicitly (also at frame 0), so every track spans the whole clip.
    animation::Pose key = animation::restPose(s);
    for (const Chain& c : chains)
      for (const auto& name : c.joints) {
        const int j = animation::requireJoint(s, name);
        key.joints[static_cast<size_t>(j)].rotation =
            pose.joints[static_cast<size_t>(j)].rotation.value_or(s.joints[static_cast<size_t>(j)].rest_local.rotation);
        key.joints[static_cast<size_t>(j)].translation =
            pose.joints[static_cast<size_t>(j)].translation.value_or(s.joints[static_cast<size_t>(j)].rest_local.translation);
      }
    fist.keys.push_back({static_cast<double>(frame), key});
  }
  animation::writePoseAnimation(argv[2], fist, s);
  // Report where the finger tips end up relative to the palm.
  const auto g0 = animation::globalJointTransforms(s, fist.keys.front().pose);
  const auto g1 = animation::globalJointTransforms(s, fist.keys.back().pose);
  Eigen::Vector3d palm = Eigen::Vector3d::Zero();
  for (const char* f : fingers) {
    palm += origin(g0, animation::requireJoint(s, std::string(f) + "-finger-metacarpal"));
    palm += origin(g0, animation::requireJoint(s, std::string(f) + "-finger-phalanx-proximal"));
  }
  palm /= 8;
  for (const char* f : {"index-finger-tip", "middle-finger-tip", "ring-finger-tip", "pinky-finger-tip", "thumb-tip"}) {
    const int j = animation::requireJoint(s, f);
    std::cout << f << ": distance to palm centre " << (origin(g0, j) - palm).norm() << " -> " << (origin(g1, j) - palm).norm()
              << ", end offset from palm centre " << (origin(g1, j) - palm).transpose() << "\n";
  }
  return 0;
}
