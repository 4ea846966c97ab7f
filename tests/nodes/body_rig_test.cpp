// The body rig (samples/body_rig.json on the sample body, whose overlapping UV charts the reader
// moved into UV tiles) written and read back: its merged mesh and a posed frame come back within
// float precision, and reading the written file moves no chart again (its tiles no longer overlap).
#include "../body/body_support.h"
#include "furrow_test_support.h"
#include "sample_rigs.h"

#include <furrow/mesh/edge_topology.h>
#include <furrow/mesh/read_mesh.h>
#include <furrow/mesh/weld.h>
#include <furrow/mesh/write_mesh.h>
#include <furrow/nodes/objects.h>

#include <gtest/gtest.h>

namespace furrow {
namespace {

using test_support::loadWithBareSkin;

// The sample body rig with these line records (JSON) in place of its own lines.
std::unique_ptr<graph::Graph> bodyRigWithLines(const char* records) {
  auto g = test_support::loadSampleRig("body_rig.json");
  g->setValue("lines.lines", graph::Json::parse(records));
  return g;
}

// Largest |difference| over all coordinates, relative to the mesh's bounding-box diagonal.
double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& extent) {
  const double size = (extent.colwise().maxCoeff() - extent.colwise().minCoeff()).norm();
  return (a - b).cwiseAbs().maxCoeff() / size;
}

TEST(BodyRig, MergedMeshAndAPosedFrameReadBackWithinFloatPrecision) {
  FURROW_REQUIRE_SAMPLE_BODY(body);
  test_support::TempDir dir;
  auto g = loadWithBareSkin("body_rig.json");
  const auto merged = g->getObject<nodes::MergedMeshObject>("merge.merged");
  const mesh::TriangleMesh& m = merged->merged.mesh;
  const auto skeleton = g->getObject<nodes::SkeletonObject>("body.skeleton");
  mesh::writeGltf(dir / "merged.glb", m, &skeleton->skeleton);
  const mesh::LoadedMesh again = mesh::readMesh(dir / "merged.glb");
  ASSERT_EQ(again.mesh.vertexCount(), m.vertexCount());
  EXPECT_EQ(again.mesh.triangles, m.triangles);
  EXPECT_LE(relativeDifference(again.mesh.positions, m.positions, m.positions), 1e-6);
  EXPECT_LE((again.mesh.uvs - m.uvs).cwiseAbs().maxCoeff(), 1e-6);  // the tiles stay where they are
  for (const auto& w : again.warnings) EXPECT_EQ(w.find("tile"), std::string::npos) << w;

  g->setContext(graph::EvaluationContext::atFrame(24));  // elbows 100, knees 90, brows 20 degrees
  const auto posed = g->getObject<nodes::PosedMeshObject>("skin.mesh");
  mesh::TriangleMesh frame = m;
  frame.positions = posed->positions, frame.normals = posed->normals;
  mesh::writeGltf(dir / "frame24.glb", frame, &skeleton->skeleton);
  const mesh::LoadedMesh posedAgain = mesh::readMesh(dir / "frame24.glb");
  EXPECT_LE(relativeDifference(posedAgain.mesh.positions, posed->positions, posed->positions), 1e-5);
  // The wrinkle is in the file: the posed frame differs from the bare skinned one.
  const auto bare = g->getObject<nodes::PosedMeshObject>("bare.mesh");
  EXPECT_GT((posed->positions - bare->positions).rowwise().norm().maxCoeff(), 1e-3);  // mm-deep creases, metres
}

// A line drawn where the body's UV map folds over itself (two triangles of one chart cover the same
// UV points; found by tests/nodes/drawn_strokes_rig_test.cpp) cannot be merged in UV: the merge
// says so, naming the triangles, chart and a UV point they both cover, and the graph stays usable.
TEST(BodyRig, ALineOnAFoldOfTheUvMapIsRefusedNamingTheFold) {
  FURROW_REQUIRE_SAMPLE_BODY(body);
  auto g = test_support::loadSampleRig("body_rig.json");
  const graph::Json own = std::get<graph::Json>(g->authoredValue("lines.lines"));
  g->setValue(
      "lines.lines",
      graph::Json::parse(
          R"([{"a0": 0.009199066798894888, "depthLimit": 0.005, "gain": 0.25, "h0": 0.0014605634772228214, "joint": "B_ForeArm_Left", "name": "s0", "points": [[2.036057840697504, 0.5290731967806664], [2.03774357023533, 0.55300378459502], [2.0402239337815837, 0.5667904529248935], [2.043814105938132, 0.5871061958216727], [2.0455480203933636, 0.5963201210925606], [2.0469114007777884, 0.60584815753758], [2.0474110653180726, 0.6160063472815542]]}])"));
  try {
    g->getObject<nodes::MergedMeshObject>("merge.merged");
    ADD_FAILURE() << "the line on the fold was merged";
  } catch (const std::exception& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("node 'merge'"), std::string::npos) << message;
    EXPECT_NE(message.find("UV map folds over itself"), std::string::npos) << message;
    EXPECT_NE(message.find("triangles 2378 and 2670 of UV chart 4"), std::string::npos) << message;
  }
  g->setValue("lines.lines", own);
  EXPECT_GT(g->getObject<nodes::MergedMeshObject>("merge.merged")->merged.mesh.vertexCount(), 0);
}

// Two lines whose region reaches the end of a seam inside one chart (the body's UV map opens one
// chart along a seam that ends inside it; found by tests/nodes/drawn_strokes_rig_test.cpp): the
// merge keeps the base triangles round the seam's end whole, so the welded mesh has no doubled
// triangle there (one non-manifold edge before) and stays as open as the body.
TEST(BodyRig, ARegionAtTheEndOfASeamInsideOneChartLeavesTheMeshManifold) {
  FURROW_REQUIRE_SAMPLE_BODY(body);
  auto g = bodyRigWithLines(
      R"([{"a0": 0.007719588353753298, "depthLimit": 0.005, "gain": 0.25, "h0": 0.0025500263001095804, "joint": "B_ForeArm_Left", "name": "s0", "points": [[1.0972304554286716, 0.8869929218293908], [1.1182879352344448, 0.8860448386549458], [1.136020129781672, 0.8818355560143171], [1.146282422475575, 0.8786438396197445], [1.1647468239861578, 0.8652008664304628], [1.1796221439324, 0.8487300529344427], [1.1806230741325492, 0.8448402847283737], [1.175961274358932, 0.8400856987197701], [1.166059285392771, 0.828673194479073]]}, {"a0": 0.008985029311984949, "depthLimit": 0.005, "gain": 0.25, "h0": 0.003902611775954226, "joint": "B_ForeArm_Left", "name": "s1", "points": [[1.164746823986158, 0.8652008664304628], [1.161805192412359, 0.8750141683286885]]}])");
  const auto merged = g->getObject<nodes::MergedMeshObject>("merge.merged");
  const auto base = g->getObject<nodes::MeshObject>("body.mesh");
  const double weld = mesh::defaultWeldTolerance(base->mesh.positions);
  const auto topology = [&](const mesh::TriangleMesh& m) {
    return mesh::countEdges(m.triangles, mesh::weldByPosition(m.positions, weld).class_id);
  };
  const mesh::EdgeTopology before = topology(base->mesh), after = topology(merged->merged.mesh);
  EXPECT_GT(merged->merged.stats.added_vertices, 100);
  EXPECT_EQ(after.non_manifold_edges, before.non_manifold_edges);
  EXPECT_EQ(after.boundary_edges, before.boundary_edges);
  EXPECT_EQ(after.degenerate_triangles, 0);
}

// A short line drawn right beside a seam (found by tests/nodes/drawn_strokes_rig_test.cpp): its
// whole region lies within the clip margin of the chart's border. The merge keeps the rest of the
// mesh as it is, says so in a warning naming the line, and the rig poses.
TEST(BodyRig, ALineWhoseWholeRegionIsClippedAtASeamMakesNoWrinkleAndSaysSo) {
  FURROW_REQUIRE_SAMPLE_BODY(body);
  auto g = bodyRigWithLines(
      R"([{"a0": 0.008350070988459465, "depthLimit": 0.005, "gain": 0.25, "h0": 0.0031461910684035628, "joint": "B_ForeArm_Left", "name": "s0", "points": [[4.058806028152233, 0.2318119553908478], [4.058282259285185, 0.23201418967014276], [4.0576696432265305, 0.23195402130650272], [4.057119811004191, 0.23220083389950705], [4.056825361957138, 0.23211612762554634], [4.056184274937281, 0.23142954850801814], [4.055774902513241, 0.23108653797483464]]}])");
  const auto merged = g->getObject<nodes::MergedMeshObject>("merge.merged");
  const auto base = g->getObject<nodes::MeshObject>("body.mesh");
  EXPECT_EQ(merged->merged.stats.added_vertices, 0);
  EXPECT_EQ(merged->merged.mesh.vertexCount(), base->mesh.vertexCount());
  ASSERT_EQ(merged->merged.stats.group_clipped_away, std::vector<char>{1});
  const std::vector<std::string> warnings = g->nodeWarnings("merge");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'s0'"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("clipped away"), std::string::npos) << warnings[0];
  g->setContext(graph::EvaluationContext::atFrame(24));
  EXPECT_TRUE(g->getObject<nodes::PosedMeshObject>("skin.mesh")->positions.allFinite());
}

}  // namespace
}  // namespace furrow
