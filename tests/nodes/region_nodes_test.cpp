// WrinkleLines -> VoronoiRegion -> Remesh in a graph: errors name the line, a line edit rebuilds
// only its group, and a base mesh gives each line its UV-to-model scale.
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/procedural_finger.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include <gtest/gtest.h>

namespace furrow::nodes {
namespace {

using graph::Json;

Json line(const std::string& name, std::vector<std::array<double, 2>> points, double a0 = 0.01) {
  Json pts = Json::array();
  for (auto& p : points) pts.push_back({p[0], p[1]});
  return {{"name", name}, {"points", pts}, {"a0", a0}, {"h0", 0.002}};
}

struct RegionRig : ::testing::Test {
  graph::Graph g{builtinRegistry()};
  Json lines = Json::array({line("left", {{0.1, 0.2}, {0.2, 0.3}, {0.3, 0.3}}), line("right", {{0.7, 0.6}, {0.8, 0.7}})});
  void SetUp() override {
    g.addNode("wrinkleLines", "lines");
    g.addNode("voronoiRegion", "region");
    g.addNode("remesh", "remesh");
    g.connect("lines.lineSet", "region.lineSet");
    g.connect("region.regions", "remesh.regions");
    g.setValue("lines.lines", lines);
  }
};

TEST_F(RegionRig, BuildsOneMeshPerGroup) {
  EXPECT_EQ(g.get<graph::Int>("lines.groupCount"), 2);
  EXPECT_TRUE(g.get<bool>("remesh.anisotropic"));  // the default: long along the lines
  const graph::Int anisotropic = g.get<graph::Int>("remesh.vertexCount");
  EXPECT_GT(g.get<graph::Int>("remesh.triangleCount"), 0);
  EXPECT_EQ(g.get<std::vector<graph::Int>>("remesh.rebuiltGroups"), (std::vector<graph::Int>{0, 1}));
  auto meshes = g.getObject<RegionMeshesObject>("remesh.regionMeshes");
  ASSERT_EQ(meshes->meshes.size(), 2u);
  // Isotropic: Delaunay refinement to the angle bound, more than twice the vertices.
  g.setValue("remesh.anisotropic", false);
  EXPECT_GT(g.get<double>("remesh.minAngle"), 20.0);
  EXPECT_GT(g.get<graph::Int>("remesh.vertexCount"), 2 * anisotropic);
}

// Version 2 of `remesh` made anisotropic meshes the default; a version-1 rig that did not set the
// plug loads with the isotropic mesh it was made with, one that did keeps its value, and a
// version-2 rig (or a node added in code) gets the new default. Saving writes version 2.
TEST(RemeshVersions, AVersionOneRigKeepsTheIsotropicMeshItWasMadeWith) {
  const auto rig = [](const std::string& remesh) {
    return R"({"format": 1, "nodes": [{"type": "remesh", "name": "remesh", )" + remesh + "}], \"connections\": []}";
  };
  const auto anisotropic = [&](const std::string& remesh) {
    return graph::loadRigText(rig(remesh), "rig.json", ".", builtinRegistry())->get<bool>("remesh.anisotropic");
  };
  EXPECT_FALSE(anisotropic(R"("typeVersion": 1)"));
  EXPECT_TRUE(anisotropic(R"("typeVersion": 1, "values": {"anisotropic": true})"));
  EXPECT_TRUE(anisotropic(R"("typeVersion": 2)"));
  EXPECT_FALSE(anisotropic(R"("typeVersion": 2, "values": {"anisotropic": false})"));
  const auto old = graph::loadRigText(rig(R"("typeVersion": 1)"), "rig.json", ".", builtinRegistry());
  const graph::Json saved = graph::rigToJson(*old);
  EXPECT_EQ(saved["nodes"][0]["typeVersion"], 2);
  EXPECT_EQ(saved["nodes"][0]["values"]["anisotropic"], false);  // the old rig's mesh, said explicitly now
  graph::Graph g(builtinRegistry());
  g.addNode("remesh", "remesh");
  EXPECT_TRUE(g.get<bool>("remesh.anisotropic"));
}

TEST_F(RegionRig, MovingOneLineRebuildsOnlyItsGroup) {
  g.get<graph::Int>("remesh.triangleCount");
  const auto before = g.getObject<RegionMeshesObject>("remesh.regionMeshes");
  lines[1]["points"][1] = {0.85, 0.72};
  g.setValue("lines.lines", lines);
  g.resetStatistics();
  g.get<graph::Int>("remesh.triangleCount");
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"lines", "region", "remesh"}));
  EXPECT_EQ(g.get<std::vector<graph::Int>>("region.rebuiltGroups"), (std::vector<graph::Int>{1}));
  EXPECT_EQ(g.get<std::vector<graph::Int>>("remesh.rebuiltGroups"), (std::vector<graph::Int>{1}));
  const auto after = g.getObject<RegionMeshesObject>("remesh.regionMeshes");
  EXPECT_EQ(after->meshes[0], before->meshes[0]);  // shared, not rebuilt
  EXPECT_NE(after->meshes[1], before->meshes[1]);
}

TEST_F(RegionRig, RemeshOptionChangeSkipsTheRegion) {
  g.get<graph::Int>("remesh.triangleCount");
  g.resetStatistics();
  g.setValue("remesh.growth", 1.0);
  g.get<graph::Int>("remesh.triangleCount");
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"remesh"}));
}

TEST_F(RegionRig, BadLineIsNamedAndAFixRecovers) {
  Json bad = lines;
  bad[1]["points"][1] = {1.4, 0.7};
  g.setValue("lines.lines", bad);
  try {
    g.get<graph::Int>("remesh.triangleCount");
    FAIL();
  } catch (const graph::ComputeError& e) {
    EXPECT_EQ(e.node, "lines");
    EXPECT_NE(std::string(e.what()).find("right"), std::string::npos) << e.what();
  }
  g.setValue("lines.lines", lines);
  EXPECT_GT(g.get<graph::Int>("remesh.triangleCount"), 0);
}

TEST(RegionNodes, BaseMeshGivesEachLineItsScale) {
  graph::Graph g(builtinRegistry());
  const auto finger = mesh::makeProceduralFinger();
  g.addNode("wrinkleLines", "lines");
  g.setValue("lines.mesh", graph::ObjectPtr(std::make_shared<MeshObject>(finger.mesh)));
  // The finger's side chart: u = angle / 2 pi in [0, 1], v = y / (2 length) in [0, 0.5]
  // (procedural_finger.h), so along u one UV unit is the faceted circumference, along v 2 lengths.
  g.setValue("lines.lines", Json::array({line("crease", {{0.4, 0.25}, {0.6, 0.25}}, 0.001)}));
  const mesh::FingerOptions o;
  const double alongU = o.around * 2 * o.radius * std::sin(M_PI / o.around), alongV = 2 * o.length;
  const auto& sigma = g.get<std::vector<double>>("lines.lineSigma");
  ASSERT_EQ(sigma.size(), 1u);
  EXPECT_NEAR(sigma[0], std::sqrt(alongU * alongV), 1e-9);
  EXPECT_NEAR(g.get<std::vector<double>>("lines.anisotropy")[0], alongV / alongU, 1e-9);
  EXPECT_EQ(g.nodeWarnings("lines").size(), 1u);  // a 3x anisotropic layout is worth a warning
}

}  // namespace
}  // namespace furrow::nodes
