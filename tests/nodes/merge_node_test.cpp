// The whole bind-time chain in a graph on a skinned finger: lines measured on the mesh, region,
// remesh and merge. The merged mesh is watertight and keeps the base vertices bit for bit.
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/edge_topology.h>
#include <furrow/mesh/procedural_finger.h>
#include <furrow/mesh/weld.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include <gtest/gtest.h>

namespace furrow::nodes {
namespace {

using graph::Json;

int boundaryEdgesAfterWeld(const mesh::TriangleMesh& m) {
  const auto weld = mesh::weldByPosition(m.positions, mesh::defaultWeldTolerance(m.positions));
  return mesh::countEdges(m.triangles, weld.class_id).boundary_edges;
}

TEST(MergeNode, FingerCreaseMergesWatertightThroughTheGraph) {
  const auto finger = mesh::makeProceduralFinger();
  graph::Graph g(builtinRegistry());
  for (auto [type, name] :
       {std::pair{"wrinkleLines", "lines"}, {"voronoiRegion", "region"}, {"remesh", "remesh"}, {"merge", "merge"}}) {
    g.addNode(type, name);
  }
  g.setValue("lines.mesh", graph::ObjectPtr(std::make_shared<MeshObject>(finger.mesh)));
  g.setValue("merge.mesh", graph::ObjectPtr(std::make_shared<MeshObject>(finger.mesh)));
  g.connect("lines.lineSet", "region.lineSet");
  g.connect("region.regions", "remesh.regions");
  g.connect("remesh.regionMeshes", "merge.regionMeshes");
  // A crease across the middle of the finger's side chart (u around, v along; v in [0, 0.5]).
  g.setValue(
      "lines.lines",
      Json::array({{{"name", "crease"}, {"points", {{0.3, 0.25}, {0.5, 0.26}, {0.7, 0.25}}}, {"a0", 0.0008}, {"h0", 0.0003}}}));
  const auto merged = g.getObject<MergedMeshObject>("merge.merged");
  ASSERT_TRUE(merged);
  const auto& m = merged->merged.mesh;
  EXPECT_GT(g.get<graph::Int>("merge.addedVertices"), 0);
  EXPECT_EQ(boundaryEdgesAfterWeld(m), boundaryEdgesAfterWeld(finger.mesh));
  EXPECT_EQ(mesh::countEdges(m.triangles, mesh::weldByPosition(m.positions, mesh::defaultWeldTolerance(m.positions)).class_id)
                .non_manifold_edges,
            0);
  // Base vertices kept by the merge keep their index and data bit for bit.
  int kept = 0;
  for (int v = 0; v < m.vertexCount(); ++v) {
    const auto& o = merged->merged.origin[v];
    if (o.kind != merge::VertexOrigin::Kind::Base) continue;
    ++kept;
    EXPECT_EQ(o.base_vertex, v);
    EXPECT_TRUE((m.positions.row(v).array() == finger.mesh.positions.row(v).array()).all());
    EXPECT_TRUE((m.weights.row(v).array() == finger.mesh.weights.row(v).array()).all());
  }
  EXPECT_GT(kept, finger.mesh.vertexCount() / 2);
  for (int v = 0; v < m.vertexCount(); ++v) EXPECT_NEAR(m.weights.row(v).sum(), 1.0, 1e-12);
  // A pose-side edit does not reach the bind-time chain; a line edit recomputes all of it.
  g.resetStatistics();
  g.setValue("remesh.growth", 0.8);
  g.get<graph::Int>("merge.vertexCount");
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"merge", "remesh"}));
}

}  // namespace
}  // namespace furrow::nodes
