// `furrow nodes`: the registered node types with their plugs, as text or JSON.
#include "cli_common.h"
#include "cli_registry.h"

#include <iostream>

namespace furrow::cli {

void addNodesCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("nodes", "List the registered node types and their plugs");
  auto json = std::make_shared<bool>(false);
  auto type = std::make_shared<std::string>();
  cmd->add_flag("--json", *json, "Print the registry as JSON (what hosts build UIs from)");
  cmd->add_option("type", *type, "Only this node type");
  cmd->callback([json, type] {
    graph::Json types = registry().describe()["types"];
    if (!type->empty()) {
      registry().require(*type);  // a clear error listing the known types
      graph::Json only = graph::Json::array();
      for (const auto& t : types)
        if (t["name"] == *type) only.push_back(t);
      types = only;
    }
    if (*json) {
      std::cout << graph::Json{{"types", types}}.dump(2) << "\n";
      return;
    }
    for (const auto& t : types) {
      std::cout << t["name"].get<std::string>() << " (version " << t["version"] << ")\n";
      if (!t["doc"].get<std::string>().empty()) std::cout << "  " << t["doc"].get<std::string>() << "\n";
      for (const auto& p : t["plugs"]) {
        std::cout << "  " << (p["direction"] == "in" ? "in  " : "out ") << p["name"].get<std::string>() << " : "
                  << p["type"].get<std::string>();
        if (p.contains("objectType")) std::cout << " " << p["objectType"].get<std::string>();
        if (p.contains("default")) std::cout << " = " << p["default"].dump();
        if (p.contains("minimum") || p.contains("maximum")) {
          std::cout << " in [" << (p.contains("minimum") ? p["minimum"].dump() : "-inf") << ", "
                    << (p.contains("maximum") ? p["maximum"].dump() : "inf") << "]";
        }
        if (p.contains("choices")) std::cout << " one of " << p["choices"].dump();
        if (!p["doc"].get<std::string>().empty()) std::cout << "  -- " << p["doc"].get<std::string>();
        std::cout << "\n";
      }
    }
  });
}
FURROW_CLI_COMMAND(addNodesCommand)

}  // namespace furrow::cli
