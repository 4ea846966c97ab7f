// When a region built from one line set is valid for another (region::sameRegionInputs): the
// voronoiRegion node keeps the group's region, and merge accepts it beside the current set, when
// only fields read downstream from the current set change (h0, taper, joint, parentJoint, gain,
// depthLimit); the merged mesh is then the one a fresh graph builds. Any field the region reads
// (name, points, a0, reach, sigma) rebuilds the group.
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/procedural_finger.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>
#include <furrow/region/wrinkle_lines.h>

#include <gtest/gtest.h>

#include <functional>

namespace furrow::nodes {
namespace {

using graph::Json;

region::WrinkleLine someLine() {
  region::WrinkleLine l;
  l.name = "crease";
  l.points = {{0.3, 0.25}, {0.4, 0.4}};
  l.a0 = 0.001;
  l.h0 = 0.0003;
  return l;
}

TEST(SameRegionInputs, ComparesWhatARegionReadsAndNothingElse) {
  const region::WrinkleLine base = someLine();
  EXPECT_TRUE(region::sameRegionInputs(base, base));
  const std::vector<std::pair<const char*, std::function<void(region::WrinkleLine&)>>> read{
      {"name", [](auto& l) { l.name = "other"; }},
      {"points", [](auto& l) { l.points[1].x() += 1e-12; }},
      {"point count",
       [](auto& l) {
         l.points.push_back({0.5, 0.4});
       }},
      {"a0", [](auto& l) { l.a0 *= 1.5; }},
      {"reach", [](auto& l) { l.reach = 0.01; }},
      {"sigma", [](auto& l) { l.sigma = 2.0; }}};
  for (const auto& [field, edit] : read) {
    region::WrinkleLine l = base;
    edit(l);
    EXPECT_FALSE(region::sameRegionInputs(l, base)) << field;
    EXPECT_FALSE(region::sameRegionInputs(base, l)) << field;
  }
  const std::vector<std::pair<const char*, std::function<void(region::WrinkleLine&)>>> notRead{
      {"h0", [](auto& l) { l.h0 = 0.0005; }},     {"taper", [](auto& l) { l.taper = 0.002; }},
      {"joint", [](auto& l) { l.joint = "j1"; }}, {"parentJoint", [](auto& l) { l.parentJoint = "j0"; }},
      {"gain", [](auto& l) { l.gain = 2.0; }},    {"depthLimit", [](auto& l) { l.depthLimit = 0.0002; }}};
  for (const auto& [field, edit] : notRead) {
    region::WrinkleLine l = base;
    edit(l);
    EXPECT_TRUE(region::sameRegionInputs(l, base)) << field;
  }
}

// wrinkleLines -> voronoiRegion -> remesh -> merge on the procedural finger, two groups.
struct ReuseChain {
  mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  graph::Graph g{builtinRegistry()};
  ReuseChain() {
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
  std::shared_ptr<const MergedMeshObject> merged() { return g.getObject<MergedMeshObject>("merge.merged"); }
};

Json twoLines() {
  return Json::array({{{"name", "near"}, {"points", {{0.3, 0.25}, {0.4, 0.4}}}, {"a0", 0.0008}, {"h0", 0.0003}},
                      {{"name", "far"}, {"points", {{0.7, 0.1}, {0.8, 0.2}}}, {"a0", 0.0008}, {"h0", 0.0003}}});
}

void expectSameMerge(const merge::MergedMesh& a, const merge::MergedMesh& b) {
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.mesh.uvs, b.mesh.uvs);
  EXPECT_EQ(a.wrinkle.line, b.wrinkle.line);
  EXPECT_EQ(a.wrinkle.distance, b.wrinkle.distance);
  EXPECT_EQ(a.wrinkle.arc_length, b.wrinkle.arc_length);
  EXPECT_EQ(a.wrinkle.clip_fade, b.wrinkle.clip_fade);
}

TEST(RegionReuse, AnEditOfAFieldTheRegionDoesNotReadKeepsItAndMergesAsAFreshGraph) {
  const std::vector<std::pair<const char*, Json>> edits{{"h0", 0.0005},        {"taper", 0.001}, {"joint", "j1"},
                                                        {"parentJoint", "j0"}, {"gain", 2.0},    {"depthLimit", 0.0002}};
  for (const auto& [field, value] : edits) {
    ReuseChain chain;
    chain.g.setValue("lines.lines", twoLines());
    ASSERT_EQ(chain.g.get<graph::Int>("region.groupCount"), 2) << field;
    const auto before = chain.g.getObject<RegionsObject>("region.regions");
    Json edited = twoLines();
    edited[1][field] = value;
    chain.g.setValue("lines.lines", edited);
    EXPECT_EQ(chain.g.get<std::vector<graph::Int>>("region.rebuiltGroups"), std::vector<graph::Int>{}) << field;
    const auto after = chain.g.getObject<RegionsObject>("region.regions");
    EXPECT_EQ(after->groups[1].region, before->groups[1].region) << field;  // shared, not rebuilt
    ReuseChain fresh;
    fresh.g.setValue("lines.lines", edited);
    SCOPED_TRACE(field);
    expectSameMerge(chain.merged()->merged, fresh.merged()->merged);
  }
}

TEST(RegionReuse, AnEditOfAFieldTheRegionReadsRebuildsItsGroup) {
  const std::vector<std::pair<const char*, Json>> edits{
      {"name", "renamed"}, {"a0", 0.001}, {"reach", 0.01}, {"sigma", 1.5}, {"points", {{0.7, 0.1}, {0.8, 0.21}}}};
  for (const auto& [field, value] : edits) {
    ReuseChain chain;
    chain.g.setValue("lines.lines", twoLines());
    chain.g.get<graph::Int>("region.groupCount");
    Json edited = twoLines();
    edited[1][field] = value;
    chain.g.setValue("lines.lines", edited);
    EXPECT_EQ(chain.g.get<std::vector<graph::Int>>("region.rebuiltGroups"), std::vector<graph::Int>{1}) << field;
  }
}

}  // namespace
}  // namespace furrow::nodes
