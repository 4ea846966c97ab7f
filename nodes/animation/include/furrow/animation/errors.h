#pragma once
// Error types of furrow::animation.
//
// InvalidPoseInput: a value a kernel cannot use (unknown joint, non-unit or NaN quaternion, array
// shapes that disagree, a joint index outside the skeleton). The message names the thing at fault
// (joint name and index, vertex index, parameter and value). Nothing is clamped silently.
// PoseFileError: a pose file that cannot be read or written, or whose content is invalid; what()
// starts with the file name and names the key and joint at fault; path() gives the file alone.
#include <furrow/graph/errors.h>

#include <stdexcept>

namespace furrow::animation {

struct InvalidPoseInput : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The SDK's one file error type (graph/errors.h), as mesh::MeshFileError: a catch of either
// catches both.
using PoseFileError = graph::FileError;

}  // namespace furrow::animation
