// The rig loader refuses what would wrap or overflow, naming the file, node and plug; after a
// refused load, a refused edit or a failing compute, the registry and the graph keep working.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace furrow::graph {
namespace {

using test_support::TempDir;

// A node type with an integer plug, for the integer-range checks (no builtin has one).
struct Counter final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("count", Int(0));
    t.input("counts", std::vector<Int>{});
    t.output("twice", ValueType::Int);
    t.affects({"count", "counts"}, {"twice"});
  }
  void compute(ComputeContext& c) const override { c.set("twice", Int(2 * c.get<Int>("count"))); }
};

Registry& counterRegistry() {
  static Registry r = [] {
    Registry registry;
    registry.add<Counter>("counter", 3);
    return registry;
  }();
  return r;
}

// The problems of a refused load, joined; "" if the load succeeded.
std::string loadProblems(const std::string& text, const Registry& registry) {
  try {
    loadRigText(text, "rig.json", ".", registry);
  } catch (const RigLoadError& e) {
    std::string all;
    for (const auto& p : e.problems) all += p + "\n";
    return all;
  }
  return "";
}

std::string counterRig(const std::string& node) { return R"({"format": 1, "nodes": [)" + node + R"(], "connections": []})"; }

TEST(RigLoader, TypeVersionThatWouldWrapToOneIsRefused) {
  const std::string problems =
      loadProblems(counterRig(R"({"type": "counter", "name": "c", "typeVersion": 4294967297})"), counterRegistry());
  EXPECT_NE(problems.find("rig.json: nodes[0] 'c': \"typeVersion\" 4294967297 is out of range"), std::string::npos) << problems;
  EXPECT_NE(loadProblems(counterRig(R"({"type": "counter", "name": "c", "typeVersion": -4294967295})"), counterRegistry())
                .find("out of range"),
            std::string::npos);
  // A version that fits is still loaded as before.
  EXPECT_EQ(loadProblems(counterRig(R"({"type": "counter", "name": "c", "typeVersion": 3})"), counterRegistry()), "");
}

TEST(RigLoader, IntegersBeyondTheirPlugTypeNameNodeAndPlug) {
  const std::string scalar = loadProblems(
      counterRig(R"({"type": "counter", "name": "c", "values": {"count": 18446744073709551615}})"), counterRegistry());
  EXPECT_NE(scalar.find("nodes[0] 'c': plug 'count': 18446744073709551615 does not fit a 64-bit integer"), std::string::npos)
      << scalar;
  const std::string array = loadProblems(
      counterRig(R"({"type": "counter", "name": "c", "values": {"counts": [1, 9223372036854775808]}})"), counterRegistry());
  EXPECT_NE(array.find("plug 'counts': 9223372036854775808 does not fit"), std::string::npos) << array;
  const std::string fraction =
      loadProblems(counterRig(R"({"type": "counter", "name": "c", "values": {"count": 1.5}})"), counterRegistry());
  EXPECT_NE(fraction.find("plug 'count'"), std::string::npos) << fraction;
}

TEST(RigLoader, NumbersOutOfDoubleRangeNameTheNodeAndPlugPath) {
  const std::string lines = R"({"format": 1, "nodes": [{"type": "remesh", "name": "r"},
      {"type": "wrinkleLines", "name": "lines", "values": {"lines": [{"name": "a", "points": [[0, 0], [1, 1]],
       "a0": 1e400, "h0": 0.1}]}}], "connections": []})";
  const std::string problems = loadProblems(lines, nodes::builtinRegistry());
  EXPECT_NE(problems.find("rig.json: nodes[1] 'lines': values.lines[0] 'a': a0: number out of range"), std::string::npos)
      << problems;
  // Named objects (the node, the line) are named; before a node's name is read, its index says where.
  const std::string early = loadProblems(R"({"format": 1, "nodes": [{"type": "remesh", "values": {"growth": -1e400},
      "name": "r"}]})",
                                         nodes::builtinRegistry());
  EXPECT_NE(early.find("rig.json: nodes[0].values.growth: number out of range"), std::string::npos) << early;
  const std::string top = loadProblems(R"({"format": 1e999})", nodes::builtinRegistry());
  EXPECT_NE(top.find("rig.json: format: number out of range"), std::string::npos) << top;
}

TEST(RigLoader, ADirectoryIsNamedAsOne) {
  TempDir dir;
  std::filesystem::create_directories(dir / "rig.json");
  try {
    loadRig(dir / "rig.json", nodes::builtinRegistry());
    FAIL() << "a directory loaded as a rig";
  } catch (const RigLoadError& e) {
    ASSERT_EQ(e.problems.size(), 1u);
    EXPECT_NE(e.problems[0].find("rig.json: is a directory"), std::string::npos) << e.problems[0];
  }
}

TEST(RigLoader, TheRegistryKeepsLoadingAfterARefusedRig) {
  EXPECT_NE(loadProblems(R"({"format": 1, "nodes": [{"type": "remesh", "name": "r", "values": {"growth": 1e400}}]})",
                         nodes::builtinRegistry()),
            "");
  auto g = loadRigText(R"({"format": 1, "nodes": [{"type": "remesh", "name": "r", "values": {"growth": 2}}],
                           "connections": []})",
                       "good.json", ".", nodes::builtinRegistry());
  EXPECT_EQ(g->get<double>("r.growth"), 2.0);
}

// A small rig on an OBJ grid: mesh -> lines -> region -> remesh.
std::string writeGridRig(const TempDir& dir) {
  std::ofstream obj(dir / "grid.obj");
  const int n = 5;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) obj << "v " << 0.1 * i / (n - 1) << " " << 0.1 * j / (n - 1) << " 0\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) obj << "vt " << double(i) / (n - 1) << " " << double(j) / (n - 1) << "\n";
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i + 1, b = a + 1, c = a + n + 1, d = a + n;
      obj << "f " << a << "/" << a << " " << b << "/" << b << " " << c << "/" << c << "\n";
      obj << "f " << a << "/" << a << " " << c << "/" << c << " " << d << "/" << d << "\n";
    }
  return R"({"format": 1, "nodes": [
    {"type": "meshSource", "name": "hand", "values": {"file": "grid.obj"}},
    {"type": "wrinkleLines", "name": "lines", "values": {"lines": [
      {"name": "crease", "points": [[0.3, 0.5], [0.7, 0.5]], "a0": 0.002, "h0": 0.0002}]}},
    {"type": "voronoiRegion", "name": "region"}, {"type": "remesh", "name": "remesh"}],
   "connections": [{"from": "hand.mesh", "to": "lines.mesh"}, {"from": "lines.lineSet", "to": "region.lineSet"},
                   {"from": "region.regions", "to": "remesh.regions"}]})";
}

TEST(GraphAfterBadInput, ARefusedEditChangesNothingAndTheGraphKeepsEvaluating) {
  TempDir dir;
  auto g = loadRigText(writeGridRig(dir), "grid_rig.json", dir.path(), nodes::builtinRegistry());
  const Int before = g->get<Int>("remesh.vertexCount");
  EXPECT_THROW(g->setValue("remesh.growth", -1.0), GraphError);
  EXPECT_THROW(g->setValue("remesh.growth", std::string("fast")), GraphError);
  EXPECT_EQ(g->get<double>("remesh.growth"), 0.5);
  EXPECT_FALSE(g->isDirty("remesh.vertexCount"));  // a refused edit dirties nothing
  EXPECT_EQ(g->get<Int>("remesh.vertexCount"), before);
}

TEST(GraphAfterBadInput, AFailingMeshReadIsAnErrorUntilTheFileIsFixed) {
  TempDir dir;
  auto g = loadRigText(writeGridRig(dir), "grid_rig.json", dir.path(), nodes::builtinRegistry());
  const Int good = g->get<Int>("remesh.vertexCount");
  std::filesystem::create_directories(dir / "folder.obj");
  g->setValue("hand.file", std::string("folder.obj"));
  try {
    g->get<Int>("remesh.vertexCount");
    FAIL() << "a directory read as a mesh";
  } catch (const ComputeError& e) {
    EXPECT_NE(std::string(e.what()).find("folder.obj: is a directory"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("node 'hand'"), std::string::npos) << e.what();
  }
  g->setValue("hand.file", std::string("grid.obj"));  // the fix clears the error downstream
  EXPECT_EQ(g->get<Int>("remesh.vertexCount"), good);
  EXPECT_EQ(g->nodeError("hand"), "");
}

}  // namespace
}  // namespace furrow::graph
