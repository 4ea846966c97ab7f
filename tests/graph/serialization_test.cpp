// Rig files: round trip, migration, and every bad-file error with its location.
#include "test_nodes.h"

#include <gtest/gtest.h>

#include <fstream>

namespace furrow::graph {
namespace {
using testing::testRegistry;

std::vector<std::string> problemsOf(const std::string& text) {
  try {
    loadRigText(text, "rig.json", "/rigs", testRegistry());
  } catch (const RigLoadError& e) { return e.problems; }
  return {};
}

bool anyContains(const std::vector<std::string>& problems, const std::string& needle) {
  for (const auto& p : problems)
    if (p.find(needle) != std::string::npos) return true;
  return false;
}

TEST(Serialization, SaveLoadSaveGivesIdenticalText) {
  Graph g(testRegistry());
  g.addNode("add", "a");
  g.addNode("multiply", "m");
  g.addNode("makeSamples", "s");
  g.setValue("a.a", 0.1);
  g.setValue("a.b", 1e-300);
  g.setValue("m.factor", -3.25);
  g.setValue("s.weights", std::vector<Vec3>{{1, 2, 3}, {0.3, 0.7, 1.0 / 3.0}});
  g.setValue("s.orientation", Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())));
  g.setValue("s.record", Json{{"lines", Json::array({{{"name", "distal"}}})}});
  g.setValue("s.file", std::string("hand.glb"));
  g.connect("a.sum", "m.x");
  const std::string first = saveRigText(g);
  auto loaded = loadRigText(first, "rig.json", "/rigs", testRegistry());
  EXPECT_EQ(saveRigText(*loaded), first);
  EXPECT_EQ(loaded->get<double>("m.product"), (0.1 + 1e-300) * -3.25);
  EXPECT_EQ(loaded->get<std::string>("s.resolved"), "/rigs/hand.glb");
  // Defaults are not written.
  EXPECT_EQ(first.find("\"count\""), std::string::npos);
}

TEST(Serialization, FileRoundTripResolvesPathsNextToTheRig) {
  const auto dir = std::filesystem::temp_directory_path() / "furrow_serialization_test";
  std::filesystem::create_directories(dir);
  Graph g(testRegistry());
  g.addNode("makeSamples", "s");
  g.setValue("s.file", std::string("meshes/hand.glb"));
  saveRig(g, dir / "rig.json");
  auto loaded = loadRig(dir / "rig.json", testRegistry());
  EXPECT_EQ(loaded->get<std::string>("s.resolved"), (dir / "meshes/hand.glb").string());
  std::filesystem::remove_all(dir);
}

// saveRig is all-or-nothing: a failed save names the file and leaves the old rig and no
// temporary file behind; a successful one replaces the whole file.
TEST(Serialization, SaveRigIsAtomic) {
  const auto dir = std::filesystem::temp_directory_path() / "furrow_serialization_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Graph g(testRegistry());
  g.addNode("makeSamples", "s");
  const auto rig = dir / "rig.json";
  {
    std::ofstream old(rig);
    old << std::string(100000, 'x');  // a longer old file: nothing of it may survive
  }
  saveRig(g, rig);
  std::ifstream in(rig);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, saveRigText(g));
  try {
    saveRig(g, dir / "missing" / "rig.json");
    ADD_FAILURE() << "saving into a missing folder must fail";
  } catch (const GraphError& e) { EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what(); }
  EXPECT_THROW(saveRig(g, dir), GraphError);  // a folder is not a rig file
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "only rig.json: no temporary file left";
  std::filesystem::remove_all(dir);
}

TEST(Serialization, OlderTypeVersionIsMigrated) {
  const auto g = loadRigText(
      R"({"format": 1, "nodes": [{"type": "scale", "typeVersion": 1, "name": "s", "values": {"x": 2, "gain": 4}}],
          "connections": []})",
      "rig.json", "/", testRegistry());
  EXPECT_EQ(g->get<double>("s.out"), 8.0);
  EXPECT_NE(saveRigText(*g).find("\"typeVersion\": 2"), std::string::npos);
}

TEST(Serialization, EveryBadFileErrorHasItsLocation) {
  EXPECT_TRUE(anyContains(problemsOf("{\"format\": 1,\n \"nodes\": [}"), "rig.json: 2:"));
  EXPECT_TRUE(anyContains(problemsOf("{\"format\": 1,\n \"nodes\": [}"), "malformed JSON"));
  EXPECT_TRUE(anyContains(problemsOf(R"({"format": 7, "nodes": []})"), "\"format\" must be 1, found 7"));
  EXPECT_TRUE(anyContains(problemsOf(R"([1, 2])"), "must be a JSON object"));
  EXPECT_TRUE(anyContains(problemsOf(R"({"format": 1, "extra": 1})"), "unknown top-level key \"extra\""));
  const auto problems = problemsOf(R"({"format": 1, "nodes": [
      {"type": "nope", "name": "n0"},
      {"type": "add", "name": "a", "values": {"c": 1}},
      {"type": "add", "name": "a"},
      {"type": "multiply", "name": "m", "values": {"factor": "big", "x": 1e9}},
      {"type": "multiply", "name": "m2", "values": {"factor": 1000}},
      {"type": "scale", "name": "s", "typeVersion": 3},
      {"type": "add", "name": "o", "values": {"sum": 1}},
      {"name": "untyped"}
    ], "connections": [
      {"from": "a.sum", "to": "m.x"},
      {"from": "m.product", "to": "a.a"},
      {"from": "a.sum", "to": "ghost.x"},
      {"from": "a.sum"}
    ]})");
  EXPECT_TRUE(anyContains(problems, "rig.json: nodes[0] 'n0': unknown node type 'nope'")) << ::testing::PrintToString(problems);
  EXPECT_TRUE(anyContains(problems, "nodes[1] 'a': unknown plug 'c' on node type 'add'"));
  EXPECT_TRUE(anyContains(problems, "nodes[2] 'a': a node named 'a' already exists"));
  EXPECT_TRUE(anyContains(problems, "nodes[3] 'm': plug 'factor': expected a number, found string"));
  EXPECT_TRUE(
      anyContains(problems, "nodes[4] 'm2': plug 'factor': node 'm2' plug 'factor': value 1000 is above the maximum 100"));
  EXPECT_TRUE(anyContains(problems, "nodes[5] 's': saved by version 3 of node type 'scale', this SDK has version 2"));
  EXPECT_TRUE(anyContains(problems, "nodes[6] 'o': plug 'sum' is an output"));
  EXPECT_TRUE(anyContains(problems, "nodes[7]: needs a \"type\" string") ||
              anyContains(problems, "nodes[7] 'untyped': needs a \"type\" string"));
  EXPECT_TRUE(anyContains(problems, "connections[1]: connecting 'm.product' to 'a.a' would close a cycle"));
  EXPECT_TRUE(anyContains(problems, "connections[2]: no node named 'ghost'"));
  EXPECT_TRUE(anyContains(problems, "connections[3]: must be {\"from\""));
  EXPECT_EQ(problems.size(), 11u) << ::testing::PrintToString(problems);
}

TEST(Serialization, MissingFileIsAClearError) {
  try {
    loadRig("/nonexistent/rig.json", testRegistry());
    FAIL();
  } catch (const RigLoadError& e) { EXPECT_EQ(std::string(e.what()), "/nonexistent/rig.json: cannot open the rig file"); }
}

TEST(Serialization, ValuesOfEveryTypeRoundTripThroughJson) {
  const std::vector<Value> values = {true,
                                     Int(-7),
                                     0.1,
                                     std::string("x"),
                                     Vec2(1, 2),
                                     Vec3(1, 2, 3),
                                     Vec4(1, 2, 3, 4),
                                     Quat(0.5, 0.5, 0.5, 0.5),
                                     Mat4(Mat4::Identity() * 2.5),
                                     std::vector<Int>{1, 2},
                                     std::vector<double>{0.5, 1e-9},
                                     std::vector<std::string>{"a", "b"},
                                     std::vector<Vec2>{Vec2(1, 2)},
                                     std::vector<Vec3>{Vec3(1, 2, 3)},
                                     std::vector<Quat>{Quat(1, 0, 0, 0)},
                                     std::vector<Mat4>{Mat4::Identity()},
                                     Json{{"k", 1}}};
  for (const Value& v : values) {
    const auto type = static_cast<ValueType>(v.index() - 1);
    EXPECT_TRUE(valuesEqual(valueFromJson(valueToJson(v), type), v)) << valueTypeName(type);
    EXPECT_EQ(valueTypeFromName(valueTypeName(type)), type);
  }
  EXPECT_THROW(valueToJson(ObjectPtr()), GraphError);
  EXPECT_THROW(valueFromJson(Json::array({1, 2}), ValueType::Vec3), GraphError);
  EXPECT_THROW(valueFromJson(1.5, ValueType::Int), GraphError);
}

}  // namespace
}  // namespace furrow::graph
