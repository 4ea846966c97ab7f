#pragma once
// Error types of furrow::animation.
//
// InvalidPoseInput: a value a kernel cannot use (unknown joint, non-unit or NaN quaternion, array
// shapes that disagree, a joint index outside the skeleton). The message names the thing at fault
// (joint name and index, vertex index, parameter and value). Nothing is clamped silently.
// PoseFileError: a pose file that cannot be read or written, or whose content is invalid; what()
// starts with the file name and names the key and joint at fault; path() gives the file alone.
#include <stdexcept>
#include <string>

namespace furrow::animation {

struct InvalidPoseInput : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class PoseFileError : public std::runtime_error {
 public:
  PoseFileError(std::string path, const std::string& message)
      : std::runtime_error(path + ": " + message), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace furrow::animation
