// Width at the meeting points of the real hand (samples/hand_rig.json on the WebXR hand; skipped
// without the hand), measured on the output mesh: palm-proximal (a0 1.0 mm) and its branch (a0
// 0.8 mm) meet at a T-junction, thenar and palm-proximal (both 1.0 mm) at another. The rig's
// rest-pose output (a second skin node posed at rest, fed the deformation) gives each vertex's
// offset from the bare merged mesh along its rest normal; the crease's edge is where it changes
// sign. Where two lines meet with their own widths, the edge jumps from one a0 to the other across
// the boundary between their vertices; with wrinkleDeformer.widthBlend (default 3 a0) the lines
// share the mean width at the meeting point and fade back to their own along them, so the edge
// runs on. Away from the meetings the output is the same bits either way.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"
#include "posed_sections.h"
#include "sample_rigs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace furrow::nodes {
namespace {

// The crease's edge near a meeting point: where the rest output's offset from the bare mesh (along
// the rest normal) changes sign on a mesh edge, its 3-D distance from the nearer of the meeting
// lines (each drawn as the chain of its line vertices on the mesh). Where two lines meet with
// their own widths the edge jumps from a0 of one to a0 of the other across the boundary between
// their vertices; `jump` is the largest width difference between edge points of different lines
// closer than a0 / 2 to each other (about two mesh edges), over the mean a0.
struct EdgeJump {
  double jump = 0;
  int points = 0, pairs = 0;
};

std::vector<EdgeJump> creaseEdgeJumps(graph::Graph& g, mesh::Positions* output = nullptr) {
  const auto lines = g.getObject<LineSetObject>("lines.lineSet");
  const auto merged = g.getObject<MergedMeshObject>("merge.merged");
  const auto posed = g.getObject<PosedMeshObject>("restSkin.mesh");
  const region::LineStations& stations = lines->stations;
  const merge::MergedMesh& m = merged->merged;
  if (output) *output = posed->positions;
  const int n = m.mesh.vertexCount();
  // Each line's chain of line vertices, in arc-length order.
  std::vector<std::vector<std::pair<double, int>>> onLine(lines->set.lines.size());
  for (int v = 0; v < n; ++v) {
    const int l = m.wrinkle.line[static_cast<size_t>(v)];
    if (l >= 0 && m.wrinkle.distance(v) == 0.0) onLine[static_cast<size_t>(l)].push_back({m.wrinkle.arc_length(v), v});
  }
  std::vector<std::vector<Eigen::Vector3d>> chain(onLine.size());
  for (size_t l = 0; l < onLine.size(); ++l) {
    std::sort(onLine[l].begin(), onLine[l].end());
    for (const auto& [s, v] : onLine[l]) chain[l].push_back(m.mesh.positions.row(v).transpose());
  }
  const auto offset = [&](int v) {
    return (posed->positions.row(v) - m.mesh.positions.row(v)).dot(m.wrinkle.rest_normal.row(v));
  };
  std::vector<EdgeJump> out;
  for (const std::vector<int>& meeting : stations.meetings) {
    std::vector<int> meetingLines;
    double a0min = INFINITY, a0sum = 0;
    for (int k : meeting) {
      const int l = stations.line[static_cast<size_t>(k)];
      meetingLines.push_back(l);
      a0min = std::min(a0min, lines->set.lines[static_cast<size_t>(l)].a0);
      a0sum += lines->set.lines[static_cast<size_t>(l)].a0;
    }
    const double a0mean = a0sum / static_cast<double>(meeting.size());
    // The meeting point: the first meeting line's station there, on its chain.
    const int k0 = meeting.front(), l0 = stations.line[static_cast<size_t>(k0)];
    const double s0 = stations.arc[static_cast<size_t>(l0)][static_cast<size_t>(k0 - stations.offset[static_cast<size_t>(l0)])];
    Eigen::Vector3d at = chain[static_cast<size_t>(l0)].front();
    double best = INFINITY;
    for (const auto& [s, v] : onLine[static_cast<size_t>(l0)])
      if (std::abs(s - s0) < best) best = std::abs(s - s0), at = m.mesh.positions.row(v).transpose();
    struct EdgePoint {
      Eigen::Vector3d p;
      int line;
      double width;
    };
    std::vector<EdgePoint> points;
    for (int f = 0; f < m.mesh.triangleCount(); ++f)
      for (int c = 0; c < 3; ++c) {
        const int v = m.mesh.triangles(f, c), w = m.mesh.triangles(f, (c + 1) % 3);
        if (v > w || m.wrinkle.line[static_cast<size_t>(v)] < 0 || m.wrinkle.line[static_cast<size_t>(w)] < 0) continue;
        const double ov = offset(v), ow = offset(w);
        if (!(ov < 0 && ow >= 0) && !(ow < 0 && ov >= 0)) continue;
        const double u = ov / (ov - ow);
        const Eigen::Vector3d z = (1 - u) * m.mesh.positions.row(v).transpose() + u * m.mesh.positions.row(w).transpose();
        if ((z - at).norm() > 2.5 * a0mean) continue;
        EdgePoint e{z, -1, INFINITY};
        for (int l : meetingLines) {
          const double d = test_support::distanceToPolyline(chain[static_cast<size_t>(l)], z);
          if (d < e.width) e.width = d, e.line = l;
        }
        points.push_back(e);
      }
    EdgeJump jump;
    jump.points = static_cast<int>(points.size());
    for (size_t i = 0; i < points.size(); ++i)
      for (size_t j = i + 1; j < points.size(); ++j)
        if (points[i].line != points[j].line && (points[i].p - points[j].p).norm() < 0.5 * a0min) {
          jump.jump = std::max(jump.jump, std::abs(points[i].width - points[j].width) / a0mean);
          ++jump.pairs;
        }
    out.push_back(jump);
  }
  return out;
}

TEST(JunctionWidth, LinesThatMeetShareTheirWidthAtTheMeetingPoint) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = test_support::loadWithExtraSkin("hand_rig.json", "restSkin", "restPose", "deformer.deformation");
  ASSERT_FALSE(g->getObject<LineSetObject>("lines.lineSet")->stations.meetings.empty()) << "the sample has meetings";
  mesh::Positions shared, own;
  const std::vector<EdgeJump> withSharing = creaseEdgeJumps(*g, &shared);
  g->setValue("deformer.widthBlend", 0.0);
  const std::vector<EdgeJump> without = creaseEdgeJumps(*g, &own);
  ASSERT_EQ(withSharing.size(), without.size());
  const auto lines = g->getObject<LineSetObject>("lines.lineSet");
  int differentWidths = 0;
  for (size_t i = 0; i < withSharing.size(); ++i) {
    double lo = INFINITY, hi = 0;
    for (int k : lines->stations.meetings[i]) {
      const double a0 = lines->set.lines[static_cast<size_t>(lines->stations.line[static_cast<size_t>(k)])].a0;
      lo = std::min(lo, a0), hi = std::max(hi, a0);
    }
    std::printf(
        "meeting %zu (a0 %.2f and %.2f mm): %d crease-edge points within 2.5 a0, %d pairs across the lines; the crease "
        "edge jumps by at most %.3f a0 with the width shared, %.3f a0 with each line's own\n",
        i, 1e3 * lo, 1e3 * hi, withSharing[i].points, withSharing[i].pairs, withSharing[i].jump, without[i].jump);
    if (hi == lo) continue;  // the same width: nothing to share
    ++differentWidths;
    EXPECT_GE(withSharing[i].pairs, 4);
    EXPECT_GT(without[i].jump, 0.5 * (hi - lo) / (0.5 * (hi + lo)));  // not vacuous: the widths' difference shows
    EXPECT_LE(withSharing[i].jump, 0.5 * without[i].jump);
  }
  EXPECT_GE(differentWidths, 1) << "palm-proximal (1.0 mm) and its branch (0.8 mm)";
  // A bad widthBlend is refused naming the plug, and the graph works again once it is fixed.
  try {
    g->setValue("deformer.widthBlend", std::nan(""));
    ADD_FAILURE() << "a NaN widthBlend accepted";
  } catch (const std::exception& e) { EXPECT_NE(std::string(e.what()).find("widthBlend"), std::string::npos) << e.what(); }
  for (const double bad : {-1.0, 1e4}) {
    g->setValue("deformer.widthBlend", bad);
    try {
      g->getObject<WrinkleBindingObject>("deformer.binding");
      ADD_FAILURE() << "widthBlend " << bad << " accepted";
    } catch (const graph::ComputeError& e) { EXPECT_NE(std::string(e.what()).find("widthBlend"), std::string::npos) << e.what(); }
  }
  g->setValue("deformer.widthBlend", 0.0);
  EXPECT_EQ(g->getObject<PosedMeshObject>("restSkin.mesh")->positions, own);
  // Local: only vertices near a meeting point move differently with and without sharing.
  int same = 0, differ = 0;
  for (int v = 0; v < shared.rows(); ++v) (shared.row(v) == own.row(v) ? same : differ)++;
  std::printf("%d vertices move the same with and without sharing, %d differ\n", same, differ);
  EXPECT_GT(differ, 0);
  EXPECT_LT(differ, same / 20);
}

}  // namespace
}  // namespace furrow::nodes
