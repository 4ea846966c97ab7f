// The real WebXR hand (samples/assets/left.glb, fetched by samples/fetch_sample.sh); skipped
// when the sample is absent. The facts asserted here are the ones samples/README.md reports.
#include "furrow/mesh/edge_topology.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"
#include "furrow/mesh/uv_tiles.h"
#include "furrow/mesh/write_mesh.h"
#include "test_support.h"

using namespace furrow::mesh;

TEST(MeshSampleHand, CountsSkeletonAndBindPose) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const LoadedMesh hand = readMesh(path);
  EXPECT_EQ(hand.mesh.vertexCount(), 1360);
  ASSERT_TRUE(hand.skeleton);
  const Skeleton& s = *hand.skeleton;
  EXPECT_EQ(s.jointCount(), 25);
  EXPECT_EQ(s.joints[24].name, "wrist");
  EXPECT_GE(s.findJoint("index-finger-phalanx-proximal"), 0);
  EXPECT_EQ(s.nodes[static_cast<size_t>(s.mesh_node)].name, "l_handMeshNode");
  // Inverse bind matrices invert the rest pose (to float precision).
  const auto global = jointGlobalRestTransforms(s);
  for (int j = 0; j < s.jointCount(); ++j)
    EXPECT_TRUE((s.joints[j].inverse_bind * global[j]).isIdentity(1e-5)) << s.joints[j].name;
  for (int v = 0; v < hand.mesh.vertexCount(); ++v) EXPECT_NEAR(hand.mesh.weights.row(v).sum(), 1.0, 1e-6);
}

TEST(MeshSampleHand, ThreeChartsClosedSurfaceAndSeams) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const LoadedMesh hand = readMesh(path);
  const UvCharts charts = computeUvCharts(hand.mesh);
  ASSERT_EQ(charts.charts.size(), 3u);
  // Welded by position the hand is closed and manifold; every chart boundary is a seam.
  const EdgeTopology welded = countEdges(hand.mesh.triangles, charts.weld.class_id);
  EXPECT_EQ(welded.boundary_edges, 0);
  EXPECT_EQ(welded.non_manifold_edges, 0);
  EXPECT_EQ(welded.inconsistently_oriented_edges, 0);
  EXPECT_EQ(charts.weld.class_count - welded.edge_count + hand.mesh.triangleCount(), 2);  // genus 0
  for (const UvChart& c : charts.charts) {
    EXPECT_EQ(c.flipped_triangles, 0);
    EXPECT_EQ(c.degenerate_triangles, 0);
    ASSERT_EQ(c.boundary_loops.size(), 1u);
    const auto& seam = c.boundary_loops[0].on_seam;
    EXPECT_EQ(std::count(seam.begin(), seam.end(), true), static_cast<long>(seam.size()));
    EXPECT_NEAR(std::abs(c.boundary_loops[0].signed_uv_area), c.uv_area, 1e-9);
  }
  // Palm and back charts face opposite ways along x; the wrist cap is the small one.
  const auto mean_normal = [&](const UvChart& c) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int v : c.vertices) n += hand.mesh.normals.row(v).transpose();
    return n.normalized();
  };
  EXPECT_GT(mean_normal(charts.charts[0]).x(), 0.9);   // palm
  EXPECT_LT(mean_normal(charts.charts[1]).x(), -0.9);  // back
  EXPECT_EQ(charts.charts[2].triangles.size(), 18u);   // wrist cap
}

TEST(MeshSampleHand, RoundTripIsBitExactAndEveryVertexIsLocatable) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  test::TempDir dir;
  const LoadedMesh hand = readMesh(path);
  writeGltf(dir / "hand.glb", hand.mesh, &*hand.skeleton);
  const LoadedMesh again = readMesh(dir / "hand.glb");
  // The input is float already, so nothing changes at all.
  EXPECT_EQ(again.mesh.positions, hand.mesh.positions);
  EXPECT_EQ(again.mesh.normals, hand.mesh.normals);
  EXPECT_EQ(again.mesh.uvs, hand.mesh.uvs);
  EXPECT_EQ(again.mesh.weights, hand.mesh.weights);
  EXPECT_EQ(again.mesh.triangles, hand.mesh.triangles);
  ASSERT_EQ(again.skeleton->nodes.size(), hand.skeleton->nodes.size());
  for (int j = 0; j < hand.skeleton->jointCount(); ++j)
    EXPECT_EQ(again.skeleton->joints[j].inverse_bind, hand.skeleton->joints[j].inverse_bind);
  // Every vertex's UV is found in a triangle of its own chart with the same UV.
  const UvCharts charts = computeUvCharts(hand.mesh);
  const UvLocator locator(hand.mesh.uvs, hand.mesh.triangles, charts.triangle_chart);
  for (int v = 0; v < hand.mesh.vertexCount(); ++v) {
    const auto hit = locator.locate(hand.mesh.uvs.row(v).transpose(), charts.vertex_chart[v]);
    ASSERT_TRUE(hit) << "vertex " << v;
    Eigen::Vector2d q = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) q += hit->barycentric(k) * hand.mesh.uvs.row(hand.mesh.triangles(hit->triangle, k)).transpose();
    EXPECT_LT((q - hand.mesh.uvs.row(v).transpose()).norm(), 1e-12);
  }
}

TEST(MeshSampleHand, UvTilesLeaveBothHandsBitForBit) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  // The hands' three charts do not overlap in UV: separating UV tiles (on by default) must leave
  // every array exactly as the file has it, and say nothing.
  for (const char* name : {"left.glb", "right.glb"}) {
    const std::filesystem::path file = furrow::test_support::sampleHand(name);
    ASSERT_FALSE(file.empty()) << name;
    ReadOptions keep;
    keep.uv_tiles.enabled = false;
    const LoadedMesh kept = readMesh(file, keep), tiled = readMesh(file);
    EXPECT_EQ(tiled.mesh.vertexCount(), kept.mesh.vertexCount()) << name;
    EXPECT_EQ(tiled.mesh.uvs, kept.mesh.uvs) << name;  // exact, not within a tolerance
    EXPECT_EQ(tiled.mesh.triangles, kept.mesh.triangles) << name;
    EXPECT_EQ(tiled.mesh.positions, kept.mesh.positions) << name;
    EXPECT_EQ(tiled.mesh.normals, kept.mesh.normals) << name;
    EXPECT_EQ(tiled.mesh.weights, kept.mesh.weights) << name;
    EXPECT_EQ(tiled.mesh.joints, kept.mesh.joints) << name;
    EXPECT_EQ(tiled.warnings, kept.warnings) << name;
    TriangleMesh m = kept.mesh;
    const UvTileResult r = separateUvTiles(m);
    EXPECT_EQ(r.uv_charts, 3) << name;
    EXPECT_EQ(r.charts, 3) << name;
    EXPECT_EQ(r.moved_charts, 0) << name;
    EXPECT_EQ(r.tiles, 1) << name;
    EXPECT_EQ(r.duplicated_vertices, 0) << name;
  }
}
