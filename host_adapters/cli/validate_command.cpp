// `furrow validate RIG.json`: loads the rig and evaluates what it produces, reporting every
// problem at once (load problems, then compute errors, then warnings). Exit code 1 if any error.
//
// What is evaluated: outputsToEvaluate (cli_common.h).
#include "cli_common.h"
#include "cli_registry.h"

#include <iostream>
#include <set>

namespace furrow::cli {

void addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a rig: load it and evaluate every output");
  auto file = std::make_shared<std::string>();
  cmd->add_option("rig", *file, "Rig file (JSON)")->required();
  cmd->callback([file] {
    std::unique_ptr<graph::Graph> g;
    try {
      g = graph::loadRig(*file, registry());
    } catch (const graph::RigLoadError& e) {
      for (const auto& p : e.problems) std::cout << "error: " << p << "\n";
      throw std::runtime_error(*file + ": " + std::to_string(e.problems.size()) + " problem(s)");
    }
    std::set<std::string> errors;  // an upstream failure is reported once, by its origin
    size_t warnings = 0;
    for (const auto& output : outputsToEvaluate(*g)) {
      try {
        g->value(output);
      } catch (const graph::ComputeError& e) {
        if (errors.insert(e.what()).second) std::cout << "error: " << *file << ": " << e.what() << "\n";
      }
    }
    for (const auto& node : g->nodeNames()) {
      for (const auto& w : g->nodeWarnings(node)) {
        std::cout << "warning: " << *file << ": node '" << node << "': " << w << "\n";
        ++warnings;
      }
    }
    if (!errors.empty()) { throw std::runtime_error(*file + ": " + std::to_string(errors.size()) + " error(s)"); }
    std::cout << *file << ": OK (" << g->nodeNames().size() << " nodes, " << g->connections().size() << " connections, "
              << warnings << " warning(s))\n";
  });
}
FURROW_CLI_COMMAND(addValidateCommand)

}  // namespace furrow::cli
