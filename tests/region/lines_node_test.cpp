// The wrinkleLines node: one validation up front. What it accepts on a base mesh goes through
// region, remesh and merge; what merge would refuse (a point just outside the UV chart) it
// refuses itself, naming the line and the point. Cleaning is reported per line.
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/procedural_finger.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include <gtest/gtest.h>

#include <cmath>

namespace furrow::nodes {
namespace {

using graph::Json;

struct FingerChain : ::testing::Test {
  mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  graph::Graph g{builtinRegistry()};
  void SetUp() override {
    for (auto [type, name] :
         {std::pair{"wrinkleLines", "lines"}, {"voronoiRegion", "region"}, {"remesh", "remesh"}, {"merge", "merge"}})
      g.addNode(type, name);
    const auto mesh = graph::ObjectPtr(std::make_shared<MeshObject>(finger.mesh));
    g.setValue("lines.mesh", mesh);
    g.setValue("merge.mesh", mesh);
    g.connect("lines.lineSet", "region.lineSet");
    g.connect("region.regions", "remesh.regions");
    g.connect("remesh.regionMeshes", "merge.regionMeshes");
  }
  // A crease on the finger's side chart (u around in [0, 1], v along in [0, 0.5]) ending at v_end.
  static Json crease(double v_end) {
    return Json::array(
        {{{"name", "crease"}, {"points", {{0.3, 0.25}, {0.4, 0.4}, {0.45, v_end}}}, {"a0", 0.0008}, {"h0", 0.0003}}});
  }
  std::string errorOf(const std::string& plug) {
    try {
      g.get<graph::Int>(plug);
    } catch (const graph::ComputeError& e) { return e.node + ": " + e.what(); }
    return "";
  }
};

TEST_F(FingerChain, EndJustInsideTheChartMerges) {
  g.setValue("lines.lines", crease(0.4999));
  EXPECT_EQ(errorOf("merge.addedVertices"), "");
  EXPECT_GT(g.get<graph::Int>("merge.addedVertices"), 0);
}

TEST_F(FingerChain, EndJustOutsideTheChartIsRefusedByWrinkleLines) {
  g.setValue("lines.lines", crease(0.5003));
  const std::string error = errorOf("merge.addedVertices");
  EXPECT_EQ(error.rfind("lines: ", 0), 0u) << error;  // the lines node, not merge
  EXPECT_NE(error.find("'crease'"), std::string::npos) << error;
  EXPECT_NE(error.find("point 2"), std::string::npos) << error;
  EXPECT_NE(error.find("outside every UV chart"), std::string::npos) << error;
  // The fix recovers the graph.
  g.setValue("lines.lines", crease(0.4999));
  EXPECT_GT(g.get<graph::Int>("merge.addedVertices"), 0);
}

TEST_F(FingerChain, CleaningIsReportedPerLine) {
  Json pts = Json::array();
  for (int k = 0; k <= 400; ++k) {
    const double t = k / 400.0;
    pts.push_back({0.3 + 0.4 * t + 2e-6 * std::sin(41.0 * k), 0.25 + 0.01 * std::sin(3 * t) + 2e-6 * std::cos(29.0 * k)});
  }
  g.setValue("lines.lines",
             Json::array({{{"name", "drawn"}, {"points", pts}, {"a0", 0.0008}, {"h0", 0.0003}},
                          {{"name", "two"}, {"points", {{0.3, 0.1}, {0.7, 0.1}}}, {"a0", 0.0008}, {"h0", 0.0003}}}));
  const auto dropped = g.get<std::vector<graph::Int>>("lines.droppedPoints");
  const auto deviation = g.get<std::vector<double>>("lines.lineDeviation");
  ASSERT_EQ(dropped.size(), 2u);
  ASSERT_EQ(deviation.size(), 2u);
  EXPECT_GT(dropped[0], 350);
  EXPECT_EQ(dropped[1], 0);
  EXPECT_GT(deviation[0], 0.0);
  EXPECT_LE(deviation[0], 0.0008 / 20);
  EXPECT_EQ(deviation[1], 0.0);
  // A finer tolerance keeps more points.
  g.setValue("lines.simplifyTolerance", 0.005);
  EXPECT_LT(g.get<std::vector<graph::Int>>("lines.droppedPoints")[0], dropped[0]);
  EXPECT_GT(g.get<graph::Int>("merge.addedVertices"), 0);
}

TEST_F(FingerChain, AbsurdMagnitudesAreRefusedNamingLineAndField) {
  for (auto [field, value] :
       {std::pair{"a0", 1e308}, {"reach", 1e308}, {"gain", 1e308}, {"h0", 1e308}, {"sigma", 1e-300}, {"sigma", 1e300}}) {
    Json lines = crease(0.45);
    lines[0][field] = value;
    g.setValue("lines.lines", lines);
    const std::string error = errorOf("lines.groupCount");
    EXPECT_EQ(error.rfind("lines: ", 0), 0u) << field << ": " << error;
    EXPECT_NE(error.find("\"crease\""), std::string::npos) << error;
    EXPECT_NE(error.find(field), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace furrow::nodes
