#pragma once
// Evaluating a rig's posed mesh over a frame range: what `furrow eval` and `furrow demo` share.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/objects.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace furrow::cli {

using PosedMeshPtr = std::shared_ptr<const nodes::PosedMeshObject>;

// The plug to read: `requested` if not empty, else the mesh output of the rig's only node of type
// "skin" (UsageError if there are none or several).
std::string posedMeshPlug(graph::Graph& graph, const std::string& requested);

struct FrameLoopOptions {
  int first = 0, last = 0;  // inclusive
  double fps = 24.0;        // the context's time = frame / fps
  bool progress = false;    // a progress bar on stderr
};

// Sets the context to each frame in turn, pulls `plug` and hands the posed mesh to `onFrame`.
// Adds each node's compute time to `seconds` (by node name) if given.
void forEachFrame(graph::Graph& graph, const std::string& plug, const FrameLoopOptions& options,
                  const std::function<void(int frame, const PosedMeshPtr& mesh)>& onFrame,
                  std::map<std::string, double>* seconds = nullptr);

}  // namespace furrow::cli
