// Loads the sample plugin into the installed SDK and evaluates its node once.
#include <furrow/graph/furrow_graph.h>

#include <iostream>

int main(int argc, char** argv) {
  using namespace furrow::graph;
  if (argc != 2) {
    std::cerr << "usage: load_sample_plugin PLUGIN.so\n";
    return 2;
  }
  try {
    Registry registry;
    const LoadedPlugin plugin = loadPlugin(argv[1], registry);
    Graph graph(registry);
    graph.addNode("smoothstep", "step");
    graph.setValue("step.x", 0.5);
    const double out = graph.get<double>("step.out");
    std::cout << plugin.name << " " << plugin.version << ": smoothstep(0.5) = " << out << "\n";
    return out == 0.5 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
