// Line sets nobody tuned, through the whole rig: the seeded generator of issue 11
// (tests/region/line_set_generator.h: strokes, crossings, T-junctions, stars, shared-end branches,
// close parallels, near-collinear points, tiny segments, near-coincident ends) drawn on the palm
// of the sample hand in place of its own lines (the generator's unit square mapped into a box of
// the palm's UV chart, widths with it), then region, remesh, merge, the wrinkle binding and the
// fist at frames 24 and 48 and six seeded random hand poses (tests/common/random_hand_poses.h) in
// every wrinkle mode. Measured on the output mesh: every position
// finite, no triangle bare skinning leaves the right way up and unsqueezed is turned over by the
// wrinkle, and at the fist's first frame (the rest pose, up to rounding) posedDistance gives
// skinnedNormal's mesh. Skipped without the hand.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "../region/line_set_generator.h"
#include "furrow_test_support.h"
#include "random_hand_poses.h"
#include "sample_rigs.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace furrow::nodes {
namespace {

// The palm box in the hand's UV (inside the chart the sample's palm lines lie in) and the
// generator's square mapped onto it.
const Eigen::Vector2d kBoxMin(0.64, 0.37);
constexpr double kBoxSize = 0.12;

graph::Json linesJson(const region::test::GeneratedSet& set, double hand_sigma) {
  graph::Json lines = graph::Json::array();
  for (const region::WrinkleLine& l : set.lines) {
    graph::Json points = graph::Json::array();
    for (const Eigen::Vector2d& p : l.points) {
      const Eigen::Vector2d q = kBoxMin + kBoxSize * p;
      points.push_back({q.x(), q.y()});
    }
    // The generator's widths are in its square's UV times its sigma: the same share of the box.
    const double scale = kBoxSize * hand_sigma / l.sigma;
    graph::Json line{{"name", l.name},
                     {"points", points},
                     {"a0", l.a0 * scale},
                     {"h0", l.h0 * scale},
                     {"joint", "ring-finger-phalanx-proximal"},
                     {"parentJoint", "ring-finger-metacarpal"}};
    if (l.reach) line["reach"] = *l.reach * scale;
    if (l.taper > 0) line["taper"] = l.taper * scale;
    lines.push_back(line);
  }
  return lines;
}

struct Turned {
  int unsqueezed = 0, bareFolded = 0;
};

// Region triangles that bare skinning leaves the right way up and above foldRelease of their
// rest area along their normals, turned over by the wrinkle (against their bare face).
Turned turnedOver(const merge::MergedMesh& m, const PosedMeshObject& wrinkled, const PosedMeshObject& bare, double release) {
  Turned out;
  const auto face = [](const mesh::Positions& p, int i, int j, int k) {
    return Eigen::Vector3d(((p.row(j) - p.row(i)).cross(p.row(k) - p.row(i))).transpose());
  };
  for (int f = 0; f < m.mesh.triangleCount(); ++f) {
    if (m.triangle_origin[static_cast<size_t>(f)].kind != merge::TriangleOrigin::Kind::Region) continue;
    const int i = m.mesh.triangles(f, 0), j = m.mesh.triangles(f, 1), k = m.mesh.triangles(f, 2);
    const Eigen::Vector3d normals = (bare.normals.row(i) + bare.normals.row(j) + bare.normals.row(k)).transpose();
    const Eigen::Vector3d bareFace = face(bare.positions, i, j, k);
    if (bareFace.dot(normals) < 0) {
      ++out.bareFolded;
      continue;
    }
    const bool squeezed = bareFace.dot(normals) < release * face(m.mesh.positions, i, j, k).norm() * normals.norm();
    if (!squeezed && face(wrinkled.positions, i, j, k).dot(bareFace) < 0) ++out.unsqueezed;
  }
  return out;
}

TEST(GeneratedLinesOnTheHand, EveryModeBindsPosesAndTurnsNoTriangleOver) {
  constexpr int kSets = 40;
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = test_support::loadWithBareSkin("hand_rig.json");
  const double handSigma = g->getObject<LineSetObject>("lines.lineSet")->set.lines.front().sigma;
  const double release = g->get<double>("skin.foldRelease");
  region::test::LineSetGenerator generator(2026122501);
  // The fist's frames 0, 24, 48, then each random pose (a single-pose file: any frame).
  const test_support::TempDir dir;
  const std::string fist = g->get<std::string>("pose.file");
  std::vector<std::pair<std::string, int>> poses{{fist, 0}, {fist, 24}, {fist, 48}};
  for (const auto& file :
       test_support::writeRandomHandPoses(g->getObject<SkeletonObject>("hand.skeleton")->skeleton, 2026122502, 6, dir.path()))
    poses.emplace_back(file.string(), 0);
  int built = 0, wrinkleVertices = 0, bareFolded = 0;
  for (int k = 0; k < kSets; ++k) {
    const region::test::GeneratedSet set = generator.next();
    const std::string label = std::string(region::test::kindName(set.kind)) + " set " + std::to_string(k);
    g->setValue("lines.lines", linesJson(set, handSigma));
    g->setContext(graph::EvaluationContext::atFrame(0));
    std::shared_ptr<const MergedMeshObject> merged;
    try {
      merged = g->getObject<MergedMeshObject>("merge.merged");
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": " << e.what();
      continue;
    }
    ++built;
    wrinkleVertices += static_cast<int>(g->getObject<WrinkleBindingObject>("deformer.binding")->binding.vertices.size());
    for (const auto& [file, frame] : poses) {
      g->setValue("pose.file", file);
      g->setContext(graph::EvaluationContext::atFrame(frame));
      const bool rest = file == fist && frame == 0;
      std::shared_ptr<const PosedMeshObject> alongNormal;
      for (const std::string mode : {"restSpace", "skinnedNormal", "posedDistance"}) {
        g->setValue("deformer.mode", mode);
        const auto wrinkled = g->getObject<PosedMeshObject>("skin.mesh");
        const auto bare = g->getObject<PosedMeshObject>("bare.mesh");
        const std::string at =
            label + " " + mode + " " + std::filesystem::path(file).filename().string() + " frame " + std::to_string(frame);
        EXPECT_TRUE(wrinkled->positions.allFinite()) << at;
        const Turned t = turnedOver(merged->merged, *wrinkled, *bare, release);
        EXPECT_EQ(t.unsqueezed, 0) << at;
        EXPECT_EQ(g->get<graph::Int>("skin.foldGuardUnresolved"), 0) << at;
        bareFolded += t.bareFolded;
        if (mode == "skinnedNormal") alongNormal = wrinkled;
        if (mode == "posedDistance" && rest)
          EXPECT_LT((wrinkled->positions - alongNormal->positions).rowwise().norm().maxCoeff(), 1e-12) << at;
      }
    }
    g->setValue("deformer.mode", std::string("restSpace"));
    g->setValue("pose.file", fist);
  }
  std::printf(
      "%d of %d generated line sets built on the palm (%d wrinkle vertices in all); region triangles folded by "
      "bare skinning over the poses and modes: %d\n",
      built, kSets, wrinkleVertices, bareFolded);
  EXPECT_EQ(built, kSets);
  EXPECT_GT(wrinkleVertices, 1000);  // not vacuous: the sets made regions
}

}  // namespace
}  // namespace furrow::nodes
