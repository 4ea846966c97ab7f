// Strokes drawn anywhere on the real meshes, through the whole rig: the seeded surface-stroke
// generator (tests/common/surface_stroke_generator.h: single strokes, branches, crossings, close
// parallels, started anywhere on the surface by area) on the sample hand and the sample body,
// mapped to UV as `furrow lines add` maps them, in place of the rig's own lines; then region,
// remesh, merge and a posed frame. A stroke that crosses a UV seam is refused by the mapping
// (issue 14 item 2, not handled yet): it is shortened to its first half until it maps, as a user
// would redraw it short of the seam, and the count is reported. Every set that maps must build:
// measured on the output mesh, the merge invariants (watertight after welding as the base was, no
// flipped or degenerate UV triangle, the cut tiled, base vertices bit-identical) and a finite
// posed frame. For long runs outside CI, FURROW_DRAWN_STROKE_SETS sets the number of sets per mesh
// (default 24) and FURROW_DRAWN_STROKE_SEED shifts the seeds. Skipped without the sample assets.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "../merge/merge_checks.h"
#include "furrow_test_support.h"
#include "sample_rigs.h"
#include "surface_stroke_generator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace furrow::nodes {
namespace {

int setsPerMesh() {
  const char* env = std::getenv("FURROW_DRAWN_STROKE_SETS");
  return env ? std::max(1, std::atoi(env)) : 24;
}

// The test's seed, or FURROW_DRAWN_STROKE_SEED plus it (other strokes for long runs).
unsigned seedFor(unsigned seed) {
  const char* env = std::getenv("FURROW_DRAWN_STROKE_SEED");
  return env ? seed + static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : seed;
}

struct Mapped {
  graph::Json lines = graph::Json::array();
  int shortened = 0, dropped = 0;
};

// Each stroke mapped to UV; one the mapping refuses (a seam) is cut to its first half until it
// maps or is down to two points (then dropped).
Mapped mapSet(const mesh::SurfaceProjector& projector, const test_support::DrawnStrokeSet& set, const graph::Json& driver) {
  Mapped out;
  for (size_t s = 0; s < set.strokes.size(); ++s) {
    mesh::SurfaceStroke stroke = set.strokes[s];
    std::optional<mesh::StrokeOnSurface> mapped;
    while (!mapped && stroke.points.size() >= 2) {
      try {
        mapped = projector.map(stroke, static_cast<int>(s));
      } catch (const mesh::StrokeError&) {
        if (stroke.points.size() == 2) break;
        stroke.points.resize((stroke.points.size() + 1) / 2);
        ++out.shortened;
      }
    }
    if (!mapped) {
      ++out.dropped;
      continue;
    }
    graph::Json points = graph::Json::array();
    for (const Eigen::Vector2d& p : mapped->uvPoints()) points.push_back({p.x(), p.y()});
    graph::Json line = driver;
    line["name"] = stroke.name;
    line["points"] = points;
    line["a0"] = set.a0[s];
    line["h0"] = set.h0[s];
    out.lines.push_back(line);
  }
  return out;
}

void drawAnywhere(const std::string& rig, unsigned seed) {
  auto g = test_support::loadSampleRig(rig);
  const std::string meshPlug = g->nodeNames().front() + ".mesh";
  const auto base = g->getObject<MeshObject>(meshPlug);
  const mesh::SurfaceProjector projector(base->mesh);
  test_support::SurfaceStrokeGenerator generator(base->mesh, projector, seedFor(seed));
  // Every line driven as the rig's first line is (the region and merge do not read the driver).
  graph::Json driver = g->get<graph::Json>("lines.lines").at(0);
  for (const char* key : {"name", "points", "a0", "h0", "reach", "taper"}) driver.erase(key);
  const int sets = setsPerMesh();
  int built = 0, shortened = 0, dropped = 0, regionVertices = 0;
  for (int k = 0; k < sets; ++k) {
    const test_support::DrawnStrokeSet set = generator.next();
    const Mapped mapped = mapSet(projector, set, driver);
    shortened += mapped.shortened, dropped += mapped.dropped;
    if (mapped.lines.empty()) continue;
    const std::string label = rig + " " + set.kind + " set " + std::to_string(k);
    SCOPED_TRACE(label);
    g->setValue("lines.lines", mapped.lines);
    g->setContext(graph::EvaluationContext::atFrame(0));
    const std::string file = "drawn_strokes_failure_" + std::to_string(k) + ".json";
    const auto parts = [] { return ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count(); };
    const int partsBefore = parts();
    try {
      const auto merged = g->getObject<MergedMeshObject>("merge.merged");
      const auto lines = g->getObject<LineSetObject>("lines.lineSet");
      merge::test::expectMergeInvariants(base->mesh, merged->merged, lines->set);
      regionVertices += merged->merged.stats.added_vertices;
      g->setContext(graph::EvaluationContext::atFrame(24));
      EXPECT_TRUE(g->getObject<PosedMeshObject>("skin.mesh")->positions.allFinite());
      ++built;
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": " << e.what();
    }
    if (parts() != partsBefore) {  // the lines of a failing set, to replay it in `furrow region` or a rig
      std::ofstream(file) << mapped.lines.dump(1);
      std::printf("%s: lines in %s\n", label.c_str(), file.c_str());
    }
  }
  std::printf("%s: %d of %d drawn sets built (%d region vertices in all); %d strokes shortened at a seam, %d dropped\n",
              rig.c_str(), built, sets, regionVertices, shortened, dropped);
  EXPECT_GT(built, sets / 2);  // not vacuous: most sets lie away from seams
}

TEST(DrawnStrokesOnTheHand, EverySetThatMapsBuildsAWatertightRigAndPoses) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  drawAnywhere("hand_rig.json", 2026122601);
}

TEST(DrawnStrokesOnTheBody, EverySetThatMapsBuildsAWatertightRigAndPoses) {
  if (test_support::sampleHand("body.glb").empty()) GTEST_SKIP() << "samples/assets/body.glb missing";
  drawAnywhere("body_rig.json", 2026122602);
}

}  // namespace
}  // namespace furrow::nodes
