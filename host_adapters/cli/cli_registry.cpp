#include "cli_registry.h"

#include <map>

namespace furrow::cli {
namespace {
std::map<std::string, CommandAdder>& commands() {
  static std::map<std::string, CommandAdder> registered;
  return registered;
}
}  // namespace

bool registerCommand(const char* name, CommandAdder adder) {
  commands()[name] = adder;
  return true;
}

void addRegisteredCommands(CLI::App& app) {
  for (const auto& [name, adder] : commands()) adder(app);
}

}  // namespace furrow::cli
