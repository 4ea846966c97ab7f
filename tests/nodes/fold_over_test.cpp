// Fold-overs on the real hand (samples/hand_rig.json and hand_rig_strain.json on the WebXR hand
// closing to the fist; skipped without the hand), measured on the output mesh. Bare skinning
// folds a region triangle when its posed face points against the mean of its corners' skinned
// normals (the sample fist's LBS does so to ~10,000 of them near the knuckles); the wrinkle turns
// a triangle over when its wrinkled face points against its bare face. With the skin node's fold
// guard on, no triangle that bare skinning leaves the right way up and unsqueezed (at least
// foldRelease of its rest area along its normals) is turned over by the wrinkle, against its bare
// face or against its normals, at any frame, in both wrinkle modes, and the wrinkled mesh has no
// more folded triangles than bare skinning; with foldRelease 0 no triangle bare skinning leaves
// the right way up is turned at all; with the guard off, thousands are. With foldRelease 0, region by region too, the wrinkled
// mesh has no more triangles against their normals than bare skinning; with the release, the squeezed triangles it lets go leave
// up to a few more in one region (printed). And the depth the guard leaves does not jump between frames.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"
#include "random_hand_poses.h"
#include "sample_rigs.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <map>

namespace furrow::nodes {
namespace {

struct FlipCounts {
  int bareFolded = 0;        // region triangles bare skinning turns against its own normals
  int wrinkledFolded = 0;    // the same count on the wrinkled mesh
  int turnedByWrinkle = 0;   // right way up in bare skinning, turned over by the wrinkle
  int turnedUnsqueezed = 0;  // of those, the ones bare skinning keeps above the release share of their rest area
  int foldedUnsqueezed = 0;  // right way up and unsqueezed in bare skinning, against the normals wrinkled
  std::map<int, std::pair<int, int>> perRegion;  // group -> (bare folded, wrinkled folded)
};

Eigen::Vector3d face(const mesh::Positions& p, int i, int j, int k) {
  return ((p.row(j) - p.row(i)).cross(p.row(k) - p.row(i))).transpose();
}

// Over the region triangles of the merged mesh.
FlipCounts countFlips(const merge::MergedMesh& m, const PosedMeshObject& wrinkled, const PosedMeshObject& bare, double release) {
  FlipCounts counts;
  for (int f = 0; f < m.mesh.triangleCount(); ++f) {
    const merge::TriangleOrigin& origin = m.triangle_origin[static_cast<size_t>(f)];
    if (origin.kind != merge::TriangleOrigin::Kind::Region) continue;
    const int i = m.mesh.triangles(f, 0), j = m.mesh.triangles(f, 1), k = m.mesh.triangles(f, 2);
    const Eigen::Vector3d normals = (bare.normals.row(i) + bare.normals.row(j) + bare.normals.row(k)).transpose();
    const Eigen::Vector3d bareFace = face(bare.positions, i, j, k), wrinkledFace = face(wrinkled.positions, i, j, k);
    const bool bareFolded = bareFace.dot(normals) < 0, wrinkledFolded = wrinkledFace.dot(normals) < 0;
    const bool turned = !bareFolded && wrinkledFace.dot(bareFace) < 0;
    const bool squeezed = bareFace.dot(normals) < release * face(m.mesh.positions, i, j, k).norm() * normals.norm();
    counts.bareFolded += bareFolded;
    counts.wrinkledFolded += wrinkledFolded;
    counts.turnedByWrinkle += turned;
    counts.turnedUnsqueezed += turned && !squeezed;
    counts.foldedUnsqueezed += !bareFolded && wrinkledFolded && !squeezed;
    auto& region = counts.perRegion[origin.index];
    region.first += bareFolded, region.second += wrinkledFolded;
  }
  return counts;
}

class FoldOver : public ::testing::TestWithParam<std::string> {};

TEST_P(FoldOver, AWrinkleTurnsOverNoTriangleThatBareSkinningLeavesTheRightWayUp) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = test_support::loadWithBareSkin(GetParam());
  const auto merged = g->getObject<MergedMeshObject>("merge.merged");
  const double defaultRelease = g->get<double>("skin.foldRelease");
  ASSERT_GT(defaultRelease, 0.0);
  // (guard, foldRelease): the default; held down fully until the fold; no guard.
  for (const auto& [guard, release] : {std::pair{true, defaultRelease}, {true, 0.0}, {false, defaultRelease}}) {
    g->setValue("skin.foldGuard", guard);
    g->setValue("skin.foldRelease", release);
    for (const std::string mode : {"restSpace", "skinnedNormal", "posedDistance"}) {
      g->setValue("deformer.mode", mode);
      FlipCounts total, last;
      int capped = 0, worstExcess = 0;  // most wrinkled-folded triangles beyond bare skinning's in one region
      for (int frame = 0; frame <= 48; frame += 4) {
        g->setContext(graph::EvaluationContext::atFrame(frame));
        last = countFlips(merged->merged, *g->getObject<PosedMeshObject>("skin.mesh"),
                          *g->getObject<PosedMeshObject>("bare.mesh"), release);
        capped = std::max<int>(capped, static_cast<int>(g->get<graph::Int>("skin.foldGuardCapped")));
        EXPECT_EQ(g->get<graph::Int>("skin.foldGuardUnresolved"), 0) << "frame " << frame;
        total.bareFolded += last.bareFolded;
        total.wrinkledFolded += last.wrinkledFolded;
        total.turnedByWrinkle += last.turnedByWrinkle;
        total.turnedUnsqueezed += last.turnedUnsqueezed;
        if (!guard) continue;
        EXPECT_EQ(last.turnedUnsqueezed, 0) << mode << " frame " << frame;
        EXPECT_EQ(last.foldedUnsqueezed, 0) << mode << " frame " << frame;
        if (release == 0) { EXPECT_EQ(last.turnedByWrinkle, 0) << mode << " frame " << frame; }
        for (const auto& [group, folded] : last.perRegion) {
          worstExcess = std::max(worstExcess, folded.second - folded.first);
          // Held down until the fold, no region has more folded triangles than bare skinning.
          if (release == 0) { EXPECT_LE(folded.second, folded.first) << mode << " frame " << frame << " region " << group; }
        }
      }
      std::printf(
          "%s %s, fold guard %s (foldRelease %.2f): over frames 0..48 (every 4th) region triangles folded by bare "
          "skinning %d, by the wrinkled mesh %d, turned over by the wrinkle alone %d (frame 48: %d; unsqueezed %d); "
          "depth stations capped at one frame <= %d; a region's folded triangles beyond bare skinning's <= %d\n",
          GetParam().c_str(), mode.c_str(), guard ? "on" : "off", release, total.bareFolded, total.wrinkledFolded,
          total.turnedByWrinkle, last.turnedByWrinkle, total.turnedUnsqueezed, capped, worstExcess);
      if (guard) { EXPECT_LE(total.wrinkledFolded, total.bareFolded) << mode; }
      // Not vacuous: unguarded, the fist's creases turn triangles over.
      if (!guard) { EXPECT_GT(total.turnedUnsqueezed, 100) << mode; }
    }
  }
}

// Every frame of the fist, the largest change of a depth station's applied depth from one frame
// to the next. Held down fully until its triangles fold (foldRelease 0), a station's depth jumped
// back in the frame the last of them folded (index-pip 0.04 -> 0.57 mm).
double largestDepthStep(graph::Graph& g) {
  double step = 0;
  Eigen::VectorXd previous;
  for (int frame = 0; frame <= 48; ++frame) {
    g.setContext(graph::EvaluationContext::atFrame(frame));
    const Eigen::VectorXd depths = g.getObject<PosedMeshObject>("skin.mesh")->appliedDepths;
    if (previous.size()) step = std::max(step, (depths - previous).cwiseAbs().maxCoeff());
    previous = depths;
  }
  return step;
}

TEST_P(FoldOver, TheGuardedDepthDoesNotJumpBetweenFrames) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = test_support::loadWithBareSkin(GetParam());
  const double released = largestDepthStep(*g);
  g->setValue("skin.foldRelease", 0.0);
  const double heldDown = largestDepthStep(*g);
  g->setValue("skin.foldGuard", false);
  const double unguarded = largestDepthStep(*g);
  std::printf("%s: largest change of a station's depth between frames %.3f mm (foldRelease 0: %.3f mm, no guard: %.3f mm)\n",
              GetParam().c_str(), 1e3 * released, 1e3 * heldDown, 1e3 * unguarded);
  EXPECT_LT(released, 0.5 * heldDown);
  EXPECT_LT(released, 0.2e-3);
}

// The same guarantees on poses the fist is not (tests/common/random_hand_poses.h: every finger
// and the thumb flexed by its own random angle, from hyperextension to past a fist), each wrinkle
// mode, the default release and 0. With foldRelease 0, region by region, no more folded triangles
// than bare skinning. With the default release, squeezed triangles the release lets go may fold
// (by design: the depth does not jump when bare skinning folds them), and in the milder poses
// nothing offsets them: pose 5 has 11 (restSpace), 16 - 20 (skinnedNormal) and 39 - 40
// (posedDistance) more than bare skinning's 155, in one region (printed).
TEST_P(FoldOver, RandomHandPosesTurnNoTriangleOverThatBareSkinningLeavesTheRightWayUp) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = test_support::loadWithBareSkin(GetParam());
  const auto merged = g->getObject<MergedMeshObject>("merge.merged");
  const test_support::TempDir dir;
  const auto poses =
      test_support::writeRandomHandPoses(g->getObject<SkeletonObject>("hand.skeleton")->skeleton, 20261225, 6, dir.path());
  const double defaultRelease = g->get<double>("skin.foldRelease");
  int bareFolded = 0, worstExcess = 0;
  for (const auto& pose : poses) {
    g->setValue("pose.file", pose.string());
    for (const double release : {defaultRelease, 0.0}) {
      g->setValue("skin.foldRelease", release);
      for (const std::string mode : {"restSpace", "skinnedNormal", "posedDistance"}) {
        g->setValue("deformer.mode", mode);
        const FlipCounts c = countFlips(merged->merged, *g->getObject<PosedMeshObject>("skin.mesh"),
                                        *g->getObject<PosedMeshObject>("bare.mesh"), release);
        const std::string at = pose.filename().string() + " " + mode + " foldRelease " + std::to_string(release);
        EXPECT_EQ(c.turnedUnsqueezed, 0) << at;
        EXPECT_EQ(c.foldedUnsqueezed, 0) << at;
        if (release == 0) {
          EXPECT_EQ(c.turnedByWrinkle, 0) << at;
          EXPECT_LE(c.wrinkledFolded, c.bareFolded) << at;
        }
        for (const auto& [group, folded] : c.perRegion) {
          if (release == 0) { EXPECT_LE(folded.second, folded.first) << at << " region " << group; }
          if (release > 0) worstExcess = std::max(worstExcess, folded.second - folded.first);
        }
        bareFolded += c.bareFolded;
      }
    }
  }
  std::printf(
      "%s, %zu random poses x 3 modes x 2 releases: region triangles folded by bare skinning %d in all; a region's "
      "folded triangles beyond bare skinning's <= %d (default release)\n",
      GetParam().c_str(), poses.size(), bareFolded, worstExcess);
  // Not vacuous: the poses bend the hand far enough for bare skinning to fold triangles.
  EXPECT_GT(bareFolded, 1000);
}

TEST(FoldRelease, OutsideZeroToOneIsRefusedNamingThePlugAndAFixRecovers) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = test_support::loadWithBareSkin("hand_rig.json");
  g->setContext(graph::EvaluationContext::atFrame(24));
  for (const double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      g->setValue("skin.foldRelease", bad);
      g->getObject<PosedMeshObject>("skin.mesh");
      ADD_FAILURE() << "foldRelease " << bad << " accepted";
    } catch (const std::exception& e) { EXPECT_NE(std::string(e.what()).find("foldRelease"), std::string::npos) << e.what(); }
  }
  g->setValue("skin.foldRelease", 0.25);
  EXPECT_TRUE(g->getObject<PosedMeshObject>("skin.mesh"));
}

INSTANTIATE_TEST_SUITE_P(SampleRigs, FoldOver,
                         ::testing::Values("hand_rig.json", "hand_rig_strain.json", "hand_rig.json remesh.anisotropic=false"),
                         [](const auto& info) { return test_support::sampleRigTestName(info.param); });

}  // namespace
}  // namespace furrow::nodes
