// The body rig (samples/body_rig.json on the sample body, whose overlapping UV charts the reader
// moved into UV tiles) written and read back: its merged mesh and a posed frame come back within
// float precision, and reading the written file moves no chart again (its tiles no longer overlap).
#include "furrow_test_support.h"
#include "sample_rigs.h"

#include <furrow/mesh/read_mesh.h>
#include <furrow/mesh/write_mesh.h>
#include <furrow/nodes/objects.h>

#include <gtest/gtest.h>

namespace furrow {
namespace {

using test_support::loadWithBareSkin;

// Largest |difference| over all coordinates, relative to the mesh's bounding-box diagonal.
double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& extent) {
  const double size = (extent.colwise().maxCoeff() - extent.colwise().minCoeff()).norm();
  return (a - b).cwiseAbs().maxCoeff() / size;
}

TEST(BodyRig, MergedMeshAndAPosedFrameReadBackWithinFloatPrecision) {
  if (test_support::sampleHand("body.glb").empty())
    GTEST_SKIP() << "samples/assets/body.glb missing: run samples/fetch_sample.sh";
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

}  // namespace
}  // namespace furrow
