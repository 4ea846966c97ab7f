#pragma once
// Exceptions of the graph SDK. Every message names what is at fault: the node, the plug, the
// connection, the file and location. An edit that throws leaves the graph exactly as it was.
#include <stdexcept>
#include <string>
#include <vector>

namespace furrow::graph {

// A refused edit: unknown node or plug, wrong value type, out-of-range value, cycle, ...
struct GraphError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A failed compute, thrown by reads of the failing plug and of everything downstream of it.
// `node` and `plug` name where the failure started, not where it was read.
struct ComputeError : std::runtime_error {
  ComputeError(std::string message, std::string node, std::string plug)
      : std::runtime_error(std::move(message)), node(std::move(node)), plug(std::move(plug)) {}
  std::string node;
  std::string plug;
};

// A rig file that could not be loaded. `problems` lists every problem found, each with its
// location ("rig.json: nodes[2] 'mul': unknown plug 'c' ..."); what() joins them.
struct RigLoadError : std::runtime_error {
  explicit RigLoadError(std::vector<std::string> problems);
  std::vector<std::string> problems;
};

// A file could not be read or written, or its content is invalid. what() names the file and the
// field at fault; path() gives the file alone. (furrow::mesh::MeshFileError is this type.)
class FileError : public std::runtime_error {
 public:
  FileError(std::string path, const std::string& message) : std::runtime_error(path + ": " + message), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A plugin that could not be loaded (missing file, no entry point, incompatible SDK version).
struct PluginError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace furrow::graph
