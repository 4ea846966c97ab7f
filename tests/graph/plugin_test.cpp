// Plugin loading: explicit path, search path, and refusal of a wrong SDK version.
#include "test_nodes.h"

#include <gtest/gtest.h>

namespace furrow::graph {
namespace {

TEST(Plugins, SamplePluginRegistersAWorkingNodeType) {
  Registry registry;
  const LoadedPlugin plugin = loadPlugin(FURROW_SAMPLE_PLUGIN, registry);
  EXPECT_EQ(plugin.name, "furrowSamplePlugin");
  EXPECT_EQ(plugin.nodeTypes, (std::vector<std::string>{"smoothstep"}));
  Graph g(registry);
  g.addNode("smoothstep", "s");
  g.setValue("s.x", 0.25);
  EXPECT_DOUBLE_EQ(g.get<double>("s.out"), 0.25 * 0.25 * (3 - 0.5));
  EXPECT_NE(registry.require("smoothstep").doc().find("Hermite"), std::string::npos);
}

TEST(Plugins, SearchPathLoadsEveryPluginAndReportsFailures) {
  Registry registry;
  std::vector<std::string> errors;
  const std::string folders = std::filesystem::path(FURROW_SAMPLE_PLUGIN).parent_path().string() + ":/nonexistent/furrow/plugins";
  const auto loaded = loadPluginsFromSearchPath(registry, errors, folders);
  ASSERT_EQ(loaded.size(), 1u);
  EXPECT_NE(registry.find("smoothstep"), nullptr);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("/nonexistent/furrow/plugins"), std::string::npos);
}

TEST(Plugins, IncompatibleSdkVersionIsRefused) {
  Registry registry;
  try {
    loadPlugin(FURROW_OLD_SDK_PLUGIN, registry);
    FAIL();
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("built for Furrow SDK 99.0, this is SDK 0."), std::string::npos) << e.what();
  }
  EXPECT_TRUE(registry.typeNames().empty());
}

TEST(Plugins, MissingFileAndNonPluginAreClearErrors) {
  Registry registry;
  EXPECT_THROW(loadPlugin("/nonexistent/plugin.so", registry), PluginError);
  try {
    loadPlugin(FURROW_NOT_A_PLUGIN, registry);
    FAIL();
  } catch (const PluginError& e) { EXPECT_NE(std::string(e.what()).find("not a Furrow plugin"), std::string::npos) << e.what(); }
}

}  // namespace
}  // namespace furrow::graph
