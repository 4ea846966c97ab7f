// Fold-overs on the real hand (samples/hand_rig.json and hand_rig_strain.json on the WebXR hand
// closing to the fist; skipped without the hand), measured on the output mesh. Bare skinning
// folds a region triangle when its posed face points against the mean of its corners' skinned
// normals (the sample fist's LBS does so to ~10,000 of them near the knuckles); the wrinkle turns
// a triangle over when its wrinkled face points against its bare face. With the skin node's fold
// guard on, no triangle that bare skinning leaves the right way up is turned over by the
// wrinkle, at any frame, in both wrinkle modes; with it off, thousands are.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"
#include "sample_rigs.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace furrow::nodes {
namespace {

struct FlipCounts {
  int bareFolded = 0;       // region triangles bare skinning turns against its own normals
  int wrinkledFolded = 0;   // the same count on the wrinkled mesh
  int turnedByWrinkle = 0;  // right way up in bare skinning, turned over by the wrinkle
};

Eigen::Vector3d face(const PosedMeshObject& p, int i, int j, int k) {
  return ((p.positions.row(j) - p.positions.row(i)).cross(p.positions.row(k) - p.positions.row(i))).transpose();
}

// Over the region triangles of the merged mesh.
FlipCounts countFlips(const merge::MergedMesh& m, const PosedMeshObject& wrinkled, const PosedMeshObject& bare) {
  FlipCounts counts;
  for (int f = 0; f < m.mesh.triangleCount(); ++f) {
    if (m.triangle_origin[static_cast<size_t>(f)].kind != merge::TriangleOrigin::Kind::Region) continue;
    const int i = m.mesh.triangles(f, 0), j = m.mesh.triangles(f, 1), k = m.mesh.triangles(f, 2);
    const Eigen::Vector3d normals = (bare.normals.row(i) + bare.normals.row(j) + bare.normals.row(k)).transpose();
    const Eigen::Vector3d bareFace = face(bare, i, j, k), wrinkledFace = face(wrinkled, i, j, k);
    const bool bareFolded = bareFace.dot(normals) < 0;
    counts.bareFolded += bareFolded;
    counts.wrinkledFolded += wrinkledFace.dot(normals) < 0;
    counts.turnedByWrinkle += !bareFolded && wrinkledFace.dot(bareFace) < 0;
  }
  return counts;
}

class FoldOver : public ::testing::TestWithParam<std::string> {};

TEST_P(FoldOver, AWrinkleTurnsOverNoTriangleThatBareSkinningLeavesTheRightWayUp) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = test_support::loadWithBareSkin(GetParam());
  const auto merged = g->getObject<MergedMeshObject>("merge.merged");
  for (const bool guard : {true, false}) {
    g->setValue("skin.foldGuard", guard);
    for (const std::string mode : {"restSpace", "skinnedNormal"}) {
      g->setValue("deformer.mode", mode);
      FlipCounts total, last;
      int capped = 0;
      for (int frame = 0; frame <= 48; frame += 4) {
        g->setContext(graph::EvaluationContext::atFrame(frame));
        last =
            countFlips(merged->merged, *g->getObject<PosedMeshObject>("skin.mesh"), *g->getObject<PosedMeshObject>("bare.mesh"));
        capped = std::max<int>(capped, static_cast<int>(g->get<graph::Int>("skin.foldGuardCapped")));
        total.bareFolded += last.bareFolded;
        total.wrinkledFolded += last.wrinkledFolded;
        total.turnedByWrinkle += last.turnedByWrinkle;
        if (guard) EXPECT_EQ(last.turnedByWrinkle, 0) << mode << " frame " << frame;
      }
      std::printf(
          "%s %s, fold guard %s: over frames 0..48 (every 4th) region triangles folded by bare skinning %d, "
          "by the wrinkled mesh %d, turned over by the wrinkle alone %d (frame 48: %d); depth stations capped "
          "at one frame <= %d\n",
          GetParam().c_str(), mode.c_str(), guard ? "on" : "off", total.bareFolded, total.wrinkledFolded, total.turnedByWrinkle,
          last.turnedByWrinkle, capped);
      // Not vacuous: unguarded, the fist's creases turn triangles over.
      if (!guard) EXPECT_GT(total.turnedByWrinkle, 100) << mode;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SampleRigs, FoldOver, ::testing::Values("hand_rig.json", "hand_rig_strain.json"), [](const auto& info) {
  return info.param == "hand_rig.json" ? std::string("JointDriver") : std::string("StrainDriver");
});

}  // namespace
}  // namespace furrow::nodes
