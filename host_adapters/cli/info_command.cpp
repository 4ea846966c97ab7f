// `furrow info RIG.json`: the rig's nodes, their authored inputs and connections, and a summary
// of every object output (meshes, line sets and their groups, ...), as text or JSON.
// With --evaluate, the object outputs among outputsToEvaluate (cli_common.h) are evaluated; one
// that fails is shown as "error: ..." and the command exits with code 1 when ANY evaluated output
// is in error (after printing everything).
#include "cli_common.h"
#include "cli_registry.h"

#include <iostream>
#include <set>

namespace furrow::cli {
namespace {
void printText(const std::string& file, const graph::Json& nodes, const graph::Json& connections);
}  // namespace

void addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Describe a rig: nodes, plugs, connections, objects");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto evaluate = std::make_shared<bool>(false);
  cmd->add_option("rig", *file, "Rig file (JSON)")->required();
  cmd->add_flag("--json", *json, "Print as JSON");
  cmd->add_flag("--evaluate", *evaluate, "Also evaluate object outputs and summarise them");
  cmd->callback([file, json, evaluate] {
    auto g = loadRigOrReport(*file);
    size_t failed = 0;
    const auto evaluated = outputsToEvaluate(*g);
    const std::set<std::string> pulled(evaluated.begin(), evaluated.end());
    graph::Json nodes = graph::Json::array();
    for (const auto& name : g->nodeNames()) {
      const auto& type = g->nodeType(name);
      graph::Json inputs = graph::Json::object(), outputs = graph::Json::object();
      for (const auto& plug : type.plugs()) {
        const std::string address = name + "." + plug.name;
        if (plug.direction == graph::Direction::In) {
          if (auto source = g->sourceOf(address)) {
            inputs[plug.name] = "<- " + *source;
          } else if (plug.type != graph::ValueType::Object) {
            inputs[plug.name] = graph::valueToJson(g->authoredValue(address));
          }
          continue;
        }
        std::string text = std::string(graph::valueTypeName(plug.type));
        if (!plug.objectType.empty()) text += " " + plug.objectType;
        if (*evaluate && plug.type == graph::ValueType::Object && !pulled.count(address)) {
          text += " (not evaluated: nothing reads it)";
        } else if (*evaluate && plug.type == graph::ValueType::Object) {
          try {
            const auto object = g->get<graph::ObjectPtr>(address);
            text = object ? object->summary() : "empty";
          } catch (const graph::ComputeError& e) {
            text = std::string("error: ") + e.what();
            ++failed;
          }
        }
        outputs[plug.name] = text;
      }
      nodes.push_back(
          {{"name", name}, {"type", type.name()}, {"typeVersion", type.version()}, {"inputs", inputs}, {"outputs", outputs}});
    }
    graph::Json connections = graph::Json::array();
    for (const auto& c : g->connections()) connections.push_back(c.source + " -> " + c.destination);
    if (*json) {
      std::cout << graph::Json{{"rig", *file}, {"nodes", nodes}, {"connections", connections}}.dump(2) << "\n";
    } else {
      printText(*file, nodes, connections);
    }
    if (failed > 0) throw std::runtime_error(*file + ": " + std::to_string(failed) + " evaluated output(s) in error");
  });
}

namespace {
void printText(const std::string& file, const graph::Json& nodes, const graph::Json& connections) {
  std::cout << file << ": " << nodes.size() << " nodes, " << connections.size() << " connections\n";
  for (const auto& n : nodes) {
    std::cout << "\n"
              << n["name"].get<std::string>() << " (" << n["type"].get<std::string>() << " v" << n["typeVersion"] << ")\n";
    for (const auto& [k, v] : n["inputs"].items()) {
      const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
      std::cout << "  in  " << k << " = " << (text.size() > 100 ? text.substr(0, 97) + "..." : text) << "\n";
    }
    for (const auto& [k, v] : n["outputs"].items()) std::cout << "  out " << k << " : " << v.get<std::string>() << "\n";
  }
  if (!connections.empty()) std::cout << "\nconnections:\n";
  for (const auto& c : connections) std::cout << "  " << c.get<std::string>() << "\n";
}
}  // namespace

FURROW_CLI_COMMAND(addInfoCommand)

}  // namespace furrow::cli
