// The whole bind-time chain in a graph on a skinned finger: lines measured on the mesh, region,
// remesh and merge. The merged mesh is watertight and keeps the base vertices bit for bit; lengths
// along a line are its lengths on the skin, however the UV layout stretches.
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/edge_topology.h>
#include <furrow/mesh/procedural_finger.h>
#include <furrow/mesh/weld.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace furrow::nodes {
namespace {

using graph::Json;

int boundaryEdgesAfterWeld(const mesh::TriangleMesh& m) {
  const auto weld = mesh::weldByPosition(m.positions, mesh::defaultWeldTolerance(m.positions));
  return mesh::countEdges(m.triangles, weld.class_id).boundary_edges;
}

// The bind-time chain (lines -> region -> remesh -> merge) on `base`.
void addBindTimeChain(graph::Graph& g, const mesh::TriangleMesh& base) {
  for (auto [type, name] :
       {std::pair{"wrinkleLines", "lines"}, {"voronoiRegion", "region"}, {"remesh", "remesh"}, {"merge", "merge"}})
    g.addNode(type, name);
  g.setValue("lines.mesh", graph::ObjectPtr(std::make_shared<MeshObject>(base)));
  g.setValue("merge.mesh", graph::ObjectPtr(std::make_shared<MeshObject>(base)));
  g.connect("lines.lineSet", "region.lineSet");
  g.connect("region.regions", "remesh.regions");
  g.connect("remesh.regionMeshes", "merge.regionMeshes");
}

TEST(MergeNode, FingerCreaseMergesWatertightThroughTheGraph) {
  const auto finger = mesh::makeProceduralFinger();
  graph::Graph g(builtinRegistry());
  addBindTimeChain(g, finger.mesh);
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

// The finger's side chart is 3x anisotropic (one UV unit is the circumference, 50 mm, around and
// 160 mm along), so a line along the finger is 1.79x longer on the skin than its UV length times
// the isotropic scale sigma. Its free ends taper the crease over `taper` = 8 mm of skin: on the
// line, the deformer's weight per unit depth (-phi(0) taper = taper) against smoothstep(d / 8 mm),
// d the 3-D distance of the vertex from the nearer end along the finger's axis.
TEST(MergeNode, FreeEndTaperIsMeasuredOnTheSkinAlongTheLine) {
  const auto finger = mesh::makeProceduralFinger();
  graph::Graph g(builtinRegistry());
  addBindTimeChain(g, finger.mesh);
  g.addNode("wrinkleDeformer", "deformer");
  g.connect("merge.merged", "deformer.merged");
  const double taper = 0.008, y0 = 0.15 * 0.16, y1 = 0.35 * 0.16;  // v = y / (2 length)
  g.setValue(
      "lines.lines",
      Json::array(
          {{{"name", "along"}, {"points", {{0.5, 0.15}, {0.5, 0.35}}}, {"a0", 0.0008}, {"h0", 0.0003}, {"taper", taper}}}));
  const auto binding = g.getObject<WrinkleBindingObject>("deformer.binding");
  const auto merged = g.getObject<MergedMeshObject>("merge.merged");
  ASSERT_TRUE(binding && merged);
  const auto& m = merged->merged;
  int onLine = 0;
  double worst = 0;
  for (int v = 0; v < m.mesh.vertexCount(); ++v) {
    if (m.wrinkle.line[static_cast<size_t>(v)] != 0 || m.wrinkle.distance[v] != 0.0) continue;
    const double y = m.mesh.positions(v, 1), d = std::max(0.0, std::min(y - y0, y1 - y));
    const double t = std::min(1.0, d / taper), expected = t * t * (3 - 2 * t);
    worst = std::max(worst, std::abs(-binding->binding.weight[v] - expected));
    ++onLine;
  }
  EXPECT_GT(onLine, 20);
  EXPECT_LT(worst, 0.01) << "taper off by " << worst << " of the depth over " << onLine << " line vertices";
  std::printf("free-end taper on a line along the finger: %d line vertices, worst %.4f of the depth\n", onLine, worst);
}

}  // namespace
}  // namespace furrow::nodes
