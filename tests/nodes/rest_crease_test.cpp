// The sample rig's creases at rest as the output mesh shows them (issue 12, items 2 and 4):
// samples/hand_rig.json on the WebXR hand (skipped without it), evaluated through the graph at
// frame 0. Plane sections through the evaluated mesh follow h phi(x/a0) within 1 % of h between
// vertices; across every region-boundary edge the dihedral is the base mesh's own plus <= 1 deg.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "crease_measures.h"
#include "furrow_test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>

namespace furrow::nodes {
namespace {

std::filesystem::path rigFile() {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  return std::filesystem::path(src ? src : ".") / "samples" / "hand_rig.json";
}

// The sample rig as authored (isotropic region meshes) or with remesh.anisotropic on, plus a `bare`
// skin node, at rest; one graph per mode, kept for the tests.
graph::Graph& restRig(bool anisotropic) {
  // Never destroyed: the graphs must not outlive the node registry at exit (reachable, so no leak).
  static auto* graphs = new std::map<bool, std::unique_ptr<graph::Graph>>;
  std::unique_ptr<graph::Graph>& slot = (*graphs)[anisotropic];
  if (slot) return *slot;
  slot = graph::loadRig(rigFile(), builtinRegistry());
  slot->addNode("skin", "bare");  // the same skinning without the wrinkle
  slot->connect("merge.merged", "bare.restMesh");
  slot->connect("hand.skeleton", "bare.skeleton");
  slot->connect("pose.pose", "bare.pose");
  slot->setContext(graph::EvaluationContext::atFrame(0));
  slot->setValue("deformer.mode", std::string("restSpace"));
  slot->setValue("remesh.anisotropic", anisotropic);
  return *slot;
}

class RestCrease : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { FURROW_REQUIRE_SAMPLE_HAND(hand); }
  static graph::Graph& g() { return restRig(GetParam()); }
  static const char* mode() { return GetParam() ? "anisotropic" : "isotropic"; }
  static std::shared_ptr<const PosedMeshObject> posed(const std::string& plug) {
    return std::dynamic_pointer_cast<const PosedMeshObject>(g().get<graph::ObjectPtr>(plug));
  }
};

TEST_P(RestCrease, SectionsThroughTheEvaluatedHandFollowTheProfileWithinOnePercentOfH) {
  const auto merged = g().getObject<MergedMeshObject>("merge.merged");
  const auto binding = g().getObject<WrinkleBindingObject>("deformer.binding");
  const auto regions = g().getObject<RegionsObject>("region.regions");
  const auto lines = g().getObject<LineSetObject>("lines.lineSet");
  const auto wrinkled = posed("skin.mesh"), bare = posed("bare.mesh");
  test_support::CreaseSurface c;
  c.merged = &merged->merged, c.flat = &bare->positions, c.displaced = &wrinkled->positions, c.normals = &bare->normals;
  c.weight = &binding->binding.weight, c.lines = &lines->set;
  for (const auto& group : regions->groups) c.group_region.push_back(group.region.get());
  c.depth = g().get<std::vector<double>>("solver.depth");
  const test_support::SectionDeviation dev = test_support::crossSectionDeviation(c, 0.5);
  std::printf(
      "sample rig at rest, %s region meshes: %d sections, %ld samples, worst deviation %.3f %% of h (line %s, x = %.3f a0)\n",
      mode(), dev.sections, dev.samples, 100 * dev.worst,
      dev.worst_line >= 0 ? lines->set.lines[static_cast<size_t>(dev.worst_line)].name.c_str() : "-", dev.worst_x_over_a);
  EXPECT_GE(dev.sections, 10 * static_cast<int>(lines->set.lines.size()));
  // Measured 0.77 % (0.73 % with x0 = UV * sigma, the metric the region placed its levels in;
  // 1.28 % with x0 on the skin but the vertices left at their UV places, where the levels lie r
  // times their value: skin_placement.h moves them onto their levels on the skin).
  EXPECT_LE(dev.worst, 0.01);
}

TEST_P(RestCrease, EveryRegionBoundaryEdgeOfTheEvaluatedHandBendsNoMoreThanTheBaseMesh) {
  const auto merged = g().getObject<MergedMeshObject>("merge.merged");
  const auto base = g().getObject<MeshObject>("hand.mesh");
  const auto wrinkled = posed("skin.mesh");
  // The same topology on the base surface: the merge with the flat lift (the lift changes no index).
  g().setValue("merge.lift", std::string("flat"));
  const mesh::Positions on_base = g().getObject<MergedMeshObject>("merge.merged")->merged.mesh.positions;
  g().setValue("merge.lift", std::string("pn"));
  ASSERT_EQ(on_base.rows(), wrinkled->positions.rows());
  const test_support::BoundaryDihedrals b =
      test_support::regionBoundaryDihedrals(base->mesh, merged->merged, wrinkled->positions, on_base);
  std::printf(
      "sample rig at rest, %s region meshes: %d region-boundary edges, worst dihedral excess %.3f deg (%.3f vs %.3f on the "
      "base), %.3f deg over the base facets; %d cut edges, worst excess %.3f deg\n",
      mode(), b.edges, b.worst_excess_deg, b.worst_dihedral_deg, b.worst_reference_deg, b.worst_footprint_excess_deg, b.cut_edges,
      b.cut_worst_excess_deg);
  EXPECT_GT(b.edges, 1000);
  EXPECT_LE(b.worst_excess_deg, 1.0);
  EXPECT_LE(b.cut_worst_excess_deg, 1.0);
  // No flipped or degenerate triangle: each faces the way its written vertex normals do.
  int flipped = 0, degenerate = 0;
  const mesh::Triangles& t = merged->merged.mesh.triangles;
  for (int f = 0; f < static_cast<int>(t.rows()); ++f) {
    const Eigen::Vector3d p = wrinkled->positions.row(t(f, 0)), q = wrinkled->positions.row(t(f, 1)),
                          r = wrinkled->positions.row(t(f, 2));
    const Eigen::Vector3d face = (q - p).cross(r - p);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) n += wrinkled->normals.row(t(f, k)).transpose();
    degenerate += !(face.norm() > 0);
    flipped += face.dot(n) <= 0;
  }
  EXPECT_EQ(degenerate, 0);
  EXPECT_EQ(flipped, 0);
}

// Anisotropic region meshes (remesh.anisotropic): long edges along the lines, the level gaps
// across them, the foot's rings and the rings around line ends at the level gaps' scale; the same
// sections and boundary at under 45 % of the isotropic mesh's added vertices (measured 40 %:
// 20,313 vs 50,766; 51 % before the rings were simplified).
TEST(RestCreaseMesh, AnisotropicRegionMeshesAddFewerVerticesPerA0OfLine) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  const auto lines = restRig(true).getObject<LineSetObject>("lines.lineSet");
  double length_over_a0 = 0;  // each line's length as its depth stations measure it, in its a0
  for (size_t l = 0; l < lines->set.lines.size(); ++l) length_over_a0 += lines->stations.arc[l].back() / lines->set.lines[l].a0;
  const auto added = [](graph::Graph& graph) { return static_cast<double>(graph.get<graph::Int>("remesh.vertexCount")); };
  const double iso = added(restRig(false)), aniso = added(restRig(true));
  std::printf("sample rig, %.0f a0 of lines: region vertices %.0f isotropic (%.1f per a0), %.0f anisotropic (%.1f per a0)\n",
              length_over_a0, iso, iso / length_over_a0, aniso, aniso / length_over_a0);
  EXPECT_LT(aniso, 0.45 * iso);
}

INSTANTIATE_TEST_SUITE_P(RegionMeshes, RestCrease, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Anisotropic" : "Isotropic"; });

}  // namespace
}  // namespace furrow::nodes
