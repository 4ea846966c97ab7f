// Strokes drawn anywhere on the real meshes, through the whole rig: the seeded surface-stroke
// generator (tests/common/surface_stroke_generator.h: single strokes, branches, crossings, close
// parallels, started anywhere on the surface by area) on the sample hand and the sample body,
// mapped to UV as `furrow lines add` maps them, in place of the rig's own lines; then region,
// remesh, merge and a posed frame. A stroke that crosses a UV seam is refused by the mapping
// (issue 14 item 2, not handled yet): it is shortened to its first half until it maps, as a user
// would redraw it short of the seam, and the count is reported. Every set that maps must build
// (or be refused, clearly, as strokes drawn along each other or a region on a fold of the mesh's UV
// map; counted): measured on
// the output mesh, the merge invariants (watertight after welding as the base was, no flipped or
// degenerate UV triangle, the cut tiled, base vertices bit-identical) and a finite posed frame.
// A failing set's lines are written to drawn_strokes_failure_K.json, which DrawnStrokesReplay
// replays with a description of the vertices at fault. For long runs outside CI, FURROW_DRAWN_STROKE_SETS sets the number of sets
// per mesh (default 24) and FURROW_DRAWN_STROKE_SEED shifts the seeds. Skipped without the sample assets.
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
#include <map>
#include <sstream>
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
  int built = 0, shortened = 0, dropped = 0, refused = 0, regionVertices = 0;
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
      // Two strokes drawn along each other (a branch drawn back along its stem) are refused up
      // front, naming both (issue 11 item 3); a region on a place where the mesh's UV map folds
      // over itself (the body has one) is refused naming the fold: clear refusals, counted.
      const std::string message = e.what();
      if (message.find("overlap") != std::string::npos || message.find("UV map folds over itself") != std::string::npos) {
        ++refused;
        std::printf("%s refused: %s\n", label.c_str(), e.what());
      } else {
        ADD_FAILURE() << label << ": " << e.what();
      }
    }
    const char* dump = std::getenv("FURROW_DRAWN_STROKE_DUMP");      // a set's lines on request, to replay
    if (parts() != partsBefore || (dump && std::atoi(dump) == k)) {  // and the lines of a failing set
      std::ofstream(file) << mapped.lines.dump(1);
      std::printf("%s: lines in %s\n", label.c_str(), file.c_str());
    }
  }
  std::printf(
      "%s: %d of %d drawn sets built (%d region vertices in all); %d refused (overlapping strokes, a fold of the UV map); "
      "%d strokes shortened at a seam, %d dropped\n",
      rig.c_str(), built, sets, regionVertices, refused, shortened, dropped);
  EXPECT_GT(built, sets / 2);  // not vacuous: most sets lie away from seams
}

// Replays the lines a failing set wrote (FURROW_DRAWN_STROKE_REPLAY=file.json, rig in
// FURROW_DRAWN_STROKE_RIG, default hand_rig.json) with the same checks, and describes every pair
// of vertices of one triangle closer than the checker's weld: where each came from, UV, x0, fade.
TEST(DrawnStrokesReplay, TheSetInTheFileBuildsAWatertightRig) {
  const char* file = std::getenv("FURROW_DRAWN_STROKE_REPLAY");
  if (!file) GTEST_SKIP() << "set FURROW_DRAWN_STROKE_REPLAY to a drawn_strokes_failure_K.json";
  const char* rig = std::getenv("FURROW_DRAWN_STROKE_RIG");
  auto g = test_support::loadSampleRig(rig ? rig : "hand_rig.json");
  const auto base = g->getObject<MeshObject>(g->nodeNames().front() + ".mesh");
  std::ifstream in(file);
  g->setValue("lines.lines", graph::Json::parse(in));
  const auto merged = g->getObject<MergedMeshObject>("merge.merged");
  merge::test::expectMergeInvariants(base->mesh, merged->merged, g->getObject<LineSetObject>("lines.lineSet")->set);
  const merge::MergedMesh& m = merged->merged;
  const double weld = mesh::defaultWeldTolerance(base->mesh.positions);
  const mesh::UvCharts charts = mesh::computeUvCharts(base->mesh);
  std::vector<char> border(static_cast<size_t>(base->mesh.vertexCount()), 0);
  for (const auto& chart : charts.charts)
    for (const auto& loop : chart.boundary_loops)
      for (int v : loop.vertices) border[static_cast<size_t>(v)] = 1;
  const auto describe = [&](int v) {
    const merge::VertexOrigin& o = m.origin[static_cast<size_t>(v)];
    std::ostringstream s;
    s << v
      << (o.kind == merge::VertexOrigin::Kind::Base
              ? " base " + std::to_string(o.base_vertex)
              : " region group " + std::to_string(o.group) + " vertex " + std::to_string(o.region_vertex));
    if (o.kind == merge::VertexOrigin::Kind::Base && border[static_cast<size_t>(o.base_vertex)]) s << " (chart border)";
    s << " uv " << m.mesh.uvs.row(v) << " x0 " << m.wrinkle.distance(v) << " fade " << m.wrinkle.clip_fade(v);
    return s.str();
  };
  const region::LineSet& set = g->getObject<LineSetObject>("lines.lineSet")->set;
  for (size_t l = 0; l < set.lines.size(); ++l) {
    const auto& pts = set.lines[l].points;
    for (size_t j = 0; j + 1 < pts.size(); ++j)
      if ((pts[j + 1] - pts[j]).norm() < 1e-3 * set.lines[l].a0 / set.lines[l].sigma)
        std::printf("line %zu points %zu-%zu (drawn %d, %d) %.3g UV apart, a0/sigma %.3g\n", l, j, j + 1, set.source_index[l][j],
                    set.source_index[l][j + 1], (pts[j + 1] - pts[j]).norm(), set.lines[l].a0 / set.lines[l].sigma);
  }
  for (const auto& junction : set.junctions)
    std::printf("junction kind %d line %d other %d at %.9g %.9g\n", static_cast<int>(junction.kind), junction.line,
                junction.other_line, junction.point.x(), junction.point.y());
  // Welded edges with more than two triangles.
  const std::vector<int> weldClass = mesh::weldByPosition(m.mesh.positions, weld).class_id;
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (int f = 0; f < m.mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = weldClass[static_cast<size_t>(m.mesh.triangles(f, k))],
                b = weldClass[static_cast<size_t>(m.mesh.triangles(f, (k + 1) % 3))];
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  for (const auto& [edge, faces] : edgeFaces) {
    if (faces.size() <= 2) continue;
    std::printf("welded edge %d-%d has %zu triangles:\n", edge.first, edge.second, faces.size());
    for (int f : faces) {
      const auto& o = m.triangle_origin[static_cast<size_t>(f)];
      std::printf("  triangle %d kind %d index %d:\n", f, static_cast<int>(o.kind), o.index);
      for (int k = 0; k < 3; ++k)
        std::printf("    %s, welded %d, at %s\n", describe(m.mesh.triangles(f, k)).c_str(),
                    weldClass[static_cast<size_t>(m.mesh.triangles(f, k))],
                    (std::ostringstream() << m.mesh.positions.row(m.mesh.triangles(f, k))).str().c_str());
    }
  }
  for (int f = 0; f < m.mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.mesh.triangles(f, k), b = m.mesh.triangles(f, (k + 1) % 3);
      const double d = (m.mesh.positions.row(a) - m.mesh.positions.row(b)).norm();
      if (d < weld)
        std::printf(
            "triangle %d (%s): %s / %s, %.3g apart\n", f,
            m.triangle_origin[static_cast<size_t>(f)].kind == merge::TriangleOrigin::Kind::Band ? "band" : "region or base",
            describe(a).c_str(), describe(b).c_str(), d);
    }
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
