// The meshSource node's separateUvTiles plug (furrow/mesh/uv_tiles.h): on by default, the reader
// moves UV charts that overlap other charts into UV tiles; false keeps the file's UVs.
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/uv_overlap.h>
#include <furrow/mesh/write_mesh.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace furrow::nodes {
namespace {

// Two unit quads apart in 3-D (x in [0, 1] and [2, 3]) laid on the same UV square.
mesh::TriangleMesh twoQuadsOnOneUvSquare() {
  mesh::TriangleMesh m;
  m.positions.resize(8, 3);
  m.uvs.resize(8, 2);
  m.normals.resize(8, 3);
  for (int q = 0; q < 2; ++q)
    for (int k = 0; k < 4; ++k) {
      const double u = k == 1 || k == 2 ? 1 : 0, v = k >= 2 ? 1 : 0;
      m.positions.row(4 * q + k) << u + 2 * q, v, 0;
      m.uvs.row(4 * q + k) << u, v;
      m.normals.row(4 * q + k) << 0, 0, 1;
    }
  m.triangles.resize(4, 3);
  m.triangles << 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7;
  return m;
}

TEST(MeshSourceNode, SeparateUvTilesPlugMovesOverlappingChartsOrKeepsTheFileUvs) {
  const test_support::TempDir dir;
  mesh::writeObj(dir / "quads.obj", twoQuadsOnOneUvSquare(), "Quads");
  graph::Graph g(builtinRegistry());
  g.addNode("meshSource", "src");
  g.setValue("src.file", (dir / "quads.obj").string());
  const auto tiled = g.getObject<MeshObject>("src.mesh");
  ASSERT_TRUE(tiled);
  EXPECT_EQ(mesh::measureUvOverlap(tiled->mesh.uvs, tiled->mesh.triangles).overlapped_cells, 0);
  EXPECT_EQ(tiled->mesh.uvs.col(0).maxCoeff(), 2.0);  // the second quad moved to u in [1, 2]
  const auto warnings = g.nodeWarnings("src");
  EXPECT_EQ(std::count_if(warnings.begin(), warnings.end(),
                          [](const std::string& w) { return w.find("1 of its 2 UV charts overlapped") != std::string::npos; }),
            1);
  g.setValue("src.separateUvTiles", false);
  const auto kept = g.getObject<MeshObject>("src.mesh");
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->mesh.uvs.col(0).maxCoeff(), 1.0);
  EXPECT_GT(mesh::measureUvOverlap(kept->mesh.uvs, kept->mesh.triangles).fraction(), 0.99);
  EXPECT_TRUE(g.nodeWarnings("src").empty());
}

}  // namespace
}  // namespace furrow::nodes
