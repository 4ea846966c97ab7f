#include "cli_common.h"

#include "cli_registry.h"

#include <furrow/nodes/builtin.h>

#include <iostream>
#include <set>

namespace furrow::cli {

graph::Registry& registry() {
  static graph::Registry& shared = []() -> graph::Registry& {
    graph::Registry& r = nodes::builtinRegistry();
    std::vector<std::string> errors;
    graph::loadPluginsFromSearchPath(r, errors);
    for (const auto& e : errors) std::cerr << "furrow: warning: " << e << "\n";
    return r;
  }();
  return shared;
}

std::unique_ptr<graph::Graph> loadRigOrReport(const std::string& file) {
  try {
    return graph::loadRig(file, registry());
  } catch (const graph::RigLoadError& e) {
    for (const auto& p : e.problems) std::cerr << p << "\n";
    throw std::runtime_error(std::to_string(e.problems.size()) + " problem(s) in " + file);
  }
}

std::vector<std::string> outputsToEvaluate(const graph::Graph& g) {
  std::set<std::string> read;
  for (const auto& c : g.connections()) read.insert(c.source);
  std::vector<std::string> out;
  for (const auto& node : g.nodeNames()) {
    std::vector<std::string> outputs;
    bool anyRead = false;
    for (const auto& plug : g.nodeType(node).plugs()) {
      if (plug.direction != graph::Direction::Out) continue;
      outputs.push_back(node + "." + plug.name);
      anyRead = anyRead || read.count(outputs.back());
    }
    for (const auto& o : outputs)
      if (!anyRead || read.count(o)) out.push_back(o);
  }
  return out;
}

std::vector<std::string> nodesOfType(const graph::Graph& g, const std::string& type) {
  std::vector<std::string> found;
  for (const auto& name : g.nodeNames())
    if (g.nodeType(name).name() == type) found.push_back(name);
  return found;
}

std::string onlyNodeOfType(const graph::Graph& g, const std::string& type, const std::string& rigFile) {
  const std::vector<std::string> found = nodesOfType(g, type);
  if (found.empty()) throw UsageError(rigFile + ": the rig has no node of type '" + type + "'");
  if (found.size() > 1)
    throw UsageError(rigFile + ": the rig has " + std::to_string(found.size()) + " nodes of type '" + type + "' (" +
                     joinedNames(found) + "); which one is meant is ambiguous");
  return found.front();
}

std::vector<std::string> finalSkinNodes(const graph::Graph& g) {
  const std::vector<std::string> skins = nodesOfType(g, "skin");
  if (skins.size() <= 1) return skins;
  std::set<std::string> read;
  for (const auto& c : g.connections()) read.insert(c.source);
  std::vector<std::string> final;
  for (const auto& skin : skins)
    if (!read.count(skin + ".mesh")) final.push_back(skin);
  return final.empty() ? skins : final;
}

std::string joinedNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

region::UvLayout uvLayoutOf(const mesh::TriangleMesh& mesh) {
  region::UvLayout layout;
  for (int v = 0; v < mesh.vertexCount(); ++v) layout.uv.emplace_back(mesh.uvs.row(v).transpose());
  for (int f = 0; f < mesh.triangleCount(); ++f) layout.triangles.emplace_back(mesh.triangles.row(f).transpose());
  return layout;
}

}  // namespace furrow::cli
