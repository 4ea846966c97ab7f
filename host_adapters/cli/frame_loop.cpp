#include "frame_loop.h"

#include "cli_common.h"
#include "cli_registry.h"

#include <iostream>

namespace furrow::cli {

std::string posedMeshPlug(graph::Graph& g, const std::string& requested) {
  if (!requested.empty()) return requested;
  const std::vector<std::string> skins = finalSkinNodes(g);
  if (skins.empty()) throw UsageError("the rig has 0 nodes of type 'skin'; name the output with --output NODE.PLUG");
  if (skins.size() > 1)
    throw UsageError("the rig has " + std::to_string(skins.size()) + " nodes of type 'skin' whose mesh no node reads (" +
                     joinedNames(skins) + "); name the output with --output NODE.PLUG");
  return skins.front() + ".mesh";
}

namespace {

void drawProgress(int done, int total) {
  const int width = 40, filled = total ? done * width / total : width;
  std::cerr << "\r  [" << std::string(static_cast<size_t>(filled), '#') << std::string(static_cast<size_t>(width - filled), '.')
            << "] " << done << "/" << total << " frames" << std::flush;
  if (done == total) std::cerr << "\n";
}

}  // namespace

void forEachFrame(graph::Graph& g, const std::string& plug, const FrameLoopOptions& o,
                  const std::function<void(int, const PosedMeshPtr&)>& onFrame, std::map<std::string, double>* seconds) {
  const int total = o.last - o.first + 1;
  for (int f = o.first; f <= o.last; ++f) {
    g.setContext(graph::EvaluationContext::atFrame(f, o.fps));
    if (seconds) g.resetStatistics();
    auto mesh = std::dynamic_pointer_cast<const nodes::PosedMeshObject>(g.get<graph::ObjectPtr>(plug));
    if (!mesh) throw UsageError(plug + " is not a posed mesh (a skin node's output)");
    if (seconds)
      for (const auto& node : g.nodeNames()) (*seconds)[node] += g.statistics(node).seconds;
    onFrame(f, mesh);
    if (o.progress && total > 1) drawProgress(f - o.first + 1, total);
  }
}

}  // namespace furrow::cli
