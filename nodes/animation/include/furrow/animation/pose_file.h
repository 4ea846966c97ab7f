#pragma once
// Pose JSON files (format 1; described in nodes/animation/README.md).
//
//   single pose: {"format": 1, "joints": {"<joint>": {"rotation": [x, y, z, w], "translation": [x, y, z]}}}
//   animation:   {"format": 1, "fps": 24, "keys": [{"frame": 0, "joints": {...}}, ...]}
//
// Per joint, all optional:
//   "space": "local" (default) or "model";
//   "rotation": [x, y, z, w] (a quaternion, glTF order) and "translation": [x, y, z] (model
//     units): local, they replace the joint node's local rest value (glTF channel semantics);
//     model, they are the joint's model-space rotation / origin (setModelSpaceJoints, pose.h),
//     converted to local values against the same key's pose of its ancestors;
//   "rotate": {"axis": [x, y, z], "degrees": d} instead of "rotation": a bend from the rest
//     rotation (rotateJoint, pose.h) about an axis in the joint's parent frame (local) or in model
//     space at the rest pose (model); stored as a local rotation, so the joint follows its parents.
// Keys are interpolated in local values. Joint names must match the skeleton exactly.

#include "furrow/animation/pose.h"
#include "furrow/animation/pose_animation.h"
#include "furrow/mesh/skeleton.h"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <string>

namespace furrow::animation {

struct PoseFileOptions {
  /// A rotation is accepted if | |q| - 1 | <= unit_tolerance and then normalised (so quaternions
  /// typed with 4 decimals load); a larger deviation is an error. Rotations within 1e-15 of unit
  /// length are kept bit for bit (so what writePose wrote reads back exactly).
  double unit_tolerance = 1e-3;
};

/// Reads either form. A single-pose file becomes a one-key animation at frame 0 (fps 24), so a
/// caller that takes "a pose or an animation" needs one entry point.
/// Errors (PoseFileError; what() = "<file>: <where>: <what>", naming the key and joint): missing
/// or unreadable file; malformed JSON (with the parser's byte position); not an object; "format"
/// missing or not 1; both or neither of "joints" / "keys"; unknown fields; "fps" not a finite
/// number > 0; "keys" empty or not an array; a key's "frame" missing, not finite, or not strictly
/// increasing; an unknown joint; "space" not "local" / "model"; both "rotation" and "rotate";
/// a "rotate" without "axis" and "degrees", with a zero axis or unknown fields; a rotation that is
/// not 4 finite numbers (NaN is written null in JSON) or not of unit length; a translation that is not 3 finite numbers or is
/// longer than 1e6 times the skeleton's size (its longest joint rest translation, at least 1); a number out of double range
/// (1e400, with its line); a directory; a file over 256 MiB. Complexity O(file size + keys * joints).
PoseAnimation readPoseAnimation(const std::filesystem::path& path, const mesh::Skeleton& skeleton,
                                const PoseFileOptions& options = {});

/// Reads a single-pose file (the animation form is an error here: use readPoseAnimation).
/// The "joints" object of a pose file, given as JSON (e.g. a host's overrides on a graph plug):
/// {"<joint>": {"rotation": [x, y, z, w], "translation": [x, y, z]}} (no "space" or "rotate": the
/// caller decides the space, as the pose node's input 'space' does). Returns a pose with only
/// the listed components set. Errors: PoseFileError(source, ...) as readPoseAnimation's.
Pose parsePoseJoints(const nlohmann::json& joints, const mesh::Skeleton& skeleton, const std::string& source,
                     const PoseFileOptions& options = {});

Pose readPose(const std::filesystem::path& path, const mesh::Skeleton& skeleton, const PoseFileOptions& options = {});

/// Writers: joints in skeleton order, only the set components, numbers in the shortest form that
/// reads back to the same double (the round trip is exact). Deterministic.
/// Errors: InvalidPoseInput for an invalid pose / animation (validatePose(Animation)); PoseFileError
/// if the file cannot be written (written atomically: furrow/mesh/atomic_file.h).
void writePose(const std::filesystem::path& path, const Pose& pose, const mesh::Skeleton& skeleton);
void writePoseAnimation(const std::filesystem::path& path, const PoseAnimation& animation, const mesh::Skeleton& skeleton);

}  // namespace furrow::animation
