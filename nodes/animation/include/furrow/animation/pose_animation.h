#pragma once
// Keyframed pose animations: sampling at any time, and conversion to / sampling of the glTF
// animation form the mesh writer takes (furrow::mesh::Animation).

#include "furrow/animation/pose.h"
#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/write_mesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace furrow::animation {

/// One key: the joint components it sets (a sparse Pose: unset components are not keyed here).
struct PoseKey {
  double frame = 0.0;  ///< in frames (need not be an integer)
  Pose pose;           ///< jointCount() entries
};

/// A keyframed animation. Each joint component (rotation, translation) is its own track made of
/// the keys that set it, like a glTF channel; a component no key sets stays at rest.
struct PoseAnimation {
  double fps = 24.0;          ///< frames per second, > 0
  std::vector<PoseKey> keys;  ///< at least one, frames strictly increasing
  double firstFrame() const { return keys.empty() ? 0.0 : keys.front().frame; }
  double lastFrame() const { return keys.empty() ? 0.0 : keys.back().frame; }
};

/// Checks fps, key order and every key's pose (validatePose). Throws InvalidPoseInput naming the
/// key (index and frame) and joint.
void validatePoseAnimation(const PoseAnimation& animation, const mesh::Skeleton& skeleton, double tolerance = 1e-6);

/// Samples every track at `frame`: between its two neighbouring keys f0 <= frame <= f1, rotations
/// are slerped (shortest path) and translations lerped with u = (frame - f0) / (f1 - f0); at a key
/// the key's value exactly. CLAMPED AT THE ENDS: before a track's first key it holds that key's
/// value, after its last key the last value (no extrapolation, no looping).
/// Output: `pose` resized to jointCount() and overwritten (no allocation once sized).
/// Errors: InvalidPoseInput for a non-finite frame or keys whose poses have the wrong size.
/// Complexity O(joints * keys).
void samplePoseAnimation(const PoseAnimation& animation, double frame, Pose& pose);
Pose samplePoseAnimation(const PoseAnimation& animation, double frame);

/// Same at a time in seconds: frame = seconds * fps.
Pose samplePoseAnimationAtTime(const PoseAnimation& animation, double seconds);

/// The glTF form: one Rotation / Translation JointTrack per keyed joint component (in joint
/// order, rotation before translation), times = frame / fps, Linear interpolation (glTF's linear
/// rotation interpolation is the same shortest-path slerp, and glTF clamps at the ends too).
mesh::Animation toGltfAnimation(const PoseAnimation& animation, const std::string& name = "pose");

/// Samples a glTF-form animation (e.g. one built by toGltfAnimation, or any mesh::Animation) at
/// `seconds`, clamped at each track's ends; Linear = slerp / lerp, Step = the value of the last
/// key <= t. Tracks of joints that no track touches are left at rest; morph weights are ignored
/// (sampleMorphWeights). Animations come from code (toGltfAnimation), a host, or a file
/// (mesh::readGltf's LoadedMesh::animations; the pose node plays them).
/// Errors: InvalidPoseInput for a joint index out of range, a Scale track (a Pose has no scale),
/// times not strictly increasing, values of the wrong shape, non-unit rotations. O(tracks * keys).
Pose sampleGltfAnimation(const mesh::Animation& animation, const mesh::Skeleton& skeleton, double seconds);

/// Morph-target weights of a MorphWeightTrack at `seconds` (clamped, Linear or Step).
/// Errors: InvalidPoseInput for an empty track or times not strictly increasing.
Eigen::VectorXd sampleMorphWeights(const mesh::MorphWeightTrack& track, double seconds);

}  // namespace furrow::animation
