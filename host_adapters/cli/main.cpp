// `furrow`: the headless host of the Furrow SDK. Subcommands register themselves (cli_registry.h).
#include "cli_registry.h"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"furrow: animated skin wrinkles from a node graph"};
  app.require_subcommand(1);
  furrow::cli::addRegisteredCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const furrow::cli::UsageError& e) {
    std::cerr << "furrow: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "furrow: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
