// Depth along the lines on the real hand (samples/hand_rig.json and hand_rig_strain.json on the
// WebXR hand closing to the fist; skipped without the hand), measured on the output mesh: where
// lines meet, the crease floor has no step. The rig's displacement of a fist frame is applied at
// the rest pose (a second skin node posed at rest, fed the fist's deformation), so the floor
// depth of a crease-line vertex is its distance from the rest mesh; along the floor through every
// meeting point its slope stays below the blend's (half the lines' depth difference over one
// blend length), where one depth per line made a step across a single edge.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"
#include "sample_rigs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace furrow::nodes {
namespace {

// The rig plus restPose -> restSkin: the merged mesh at the rest pose with the frame's wrinkles.
std::unique_ptr<graph::Graph> loadWithRestSkin(const std::string& rig) {
  return test_support::loadWithExtraSkin(rig, "restSkin", "restPose", "deformer.deformation");
}

struct FloorStep {
  double worstRatio = 0;     // largest floor depth difference across an edge / what the blend allows
  double atMeeting = 0;      // largest difference across an edge from the meeting point's vertex
  double unblendedStep = 0;  // the lines' depth difference at the meeting before the blend
  int edges = 0;
  int lines = 0;
};

class JunctionDepth : public ::testing::TestWithParam<std::string> {};

// The floor steps at every meeting point of the rig at its current frame.
std::vector<FloorStep> floorSteps(graph::Graph* g) {
  std::vector<FloorStep> steps;
  const auto lines = g->getObject<LineSetObject>("lines.lineSet");
  const auto merged = g->getObject<MergedMeshObject>("merge.merged");
  const auto posed = g->getObject<PosedMeshObject>("restSkin.mesh");
  const auto deformation = g->getObject<WrinkleDeformationObject>("deformer.deformation");
  const auto& solver = g->get<std::vector<double>>("solver.stationDepth");
  const region::LineStations& stations = lines->stations;
  const merge::MergedMesh& m = merged->merged;
  const animation::WrinkleBinding& b = deformation->binding->binding;

  // Floor vertices: on a crease line (phi(0) * taper = -1 exactly: x0 = 0, untapered); their
  // depth measured on the mesh.
  std::vector<double> floor(static_cast<size_t>(m.mesh.vertexCount()), -1.0);
  for (int v : b.vertices)
    if (b.weight[v] == -1.0) floor[static_cast<size_t>(v)] = (posed->positions.row(v) - m.mesh.positions.row(v)).norm();

  const double margin = 1.5;  // 3-D distances stand in for arc lengths; the floor is curved
  for (const std::vector<int>& meeting : stations.meetings) {
    // The unblended depths of the meeting lines at the meeting: the stations beside the meeting
    // hold each line's own depth; the solver's `depth` per line is its depth with S per line.
    double lo = INFINITY, hi = -INFINITY, blendLength = INFINITY;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    double ownSlope = 0;  // the lines' own depth slope along them (S varies along a line)
    for (int k : meeting) {
      const int l = stations.line[static_cast<size_t>(k)];
      const int first = stations.offset[static_cast<size_t>(l)], end = stations.offset[static_cast<size_t>(l) + 1];
      const int beside = k > first ? k - 1 : k + 1;
      lo = std::min(lo, solver[static_cast<size_t>(beside)]);
      hi = std::max(hi, solver[static_cast<size_t>(beside)]);
      blendLength = std::min(blendLength, lines->set.lines[static_cast<size_t>(l)].a0);
      const auto& arcs = stations.arc[static_cast<size_t>(l)];
      for (int j = first; j + 1 < end; ++j) {
        if (j == k || j + 1 == k) continue;
        const double gap = arcs[static_cast<size_t>(j + 1 - first)] - arcs[static_cast<size_t>(j - first)];
        ownSlope = std::max(ownSlope, std::abs(solver[static_cast<size_t>(j + 1)] - solver[static_cast<size_t>(j)]) / gap);
      }
    }
    // The meeting point on the mesh: the floor vertex of a meeting line nearest the meeting arc.
    double bestArc = INFINITY;
    for (int v : b.vertices) {
      if (floor[static_cast<size_t>(v)] < 0) continue;
      const int l = m.wrinkle.line[static_cast<size_t>(v)];
      for (int k : meeting)
        if (stations.line[static_cast<size_t>(k)] == l) {
          const double s =
              std::abs(m.wrinkle.arc_length[v] -
                       stations.arc[static_cast<size_t>(l)][static_cast<size_t>(k - stations.offset[static_cast<size_t>(l)])]);
          if (s < bestArc) bestArc = s, at = m.mesh.positions.row(v).transpose();
        }
    }
    FloorStep step;
    step.unblendedStep = hi - lo;
    // At most (n - 1) / n of the depth difference fades over one blend length (n lines meet).
    const double share = static_cast<double>(meeting.size() - 1) / static_cast<double>(meeting.size());
    const double blendSlope = share * (hi - lo) / blendLength;
    // Every floor edge within 3 blend lengths of the meeting point, along a line or across from
    // one line to the other: the depth difference across it is what the blend lets through
    // between its ends' distances rho from the meeting point (the depths fade linearly in arc
    // length, so two floor vertices rho_v and rho_w from it differ by at most the blend slope
    // times rho_v + rho_w), plus the lines' own slope along the edge. With one depth per line
    // the edges at the meeting point carry the whole difference whatever their length.
    for (int f = 0; f < m.mesh.triangleCount(); ++f)
      for (int c = 0; c < 3; ++c) {
        const int v = m.mesh.triangles(f, c), w = m.mesh.triangles(f, (c + 1) % 3);
        if (floor[static_cast<size_t>(v)] < 0 || floor[static_cast<size_t>(w)] < 0) continue;
        const double rhoV = (m.mesh.positions.row(v).transpose() - at).norm();
        const double rhoW = (m.mesh.positions.row(w).transpose() - at).norm();
        if (std::min(rhoV, rhoW) > 3 * blendLength) continue;
        const double length = (m.mesh.positions.row(v) - m.mesh.positions.row(w)).norm();
        const double difference = std::abs(floor[static_cast<size_t>(v)] - floor[static_cast<size_t>(w)]);
        const double allowed = margin * (blendSlope * (rhoV + rhoW) + ownSlope * length) + 1e-9;
        step.worstRatio = std::max(step.worstRatio, difference / allowed);
        if (std::min(rhoV, rhoW) < 1e-12) step.atMeeting = std::max(step.atMeeting, difference);
        ++step.edges;
      }
    step.lines = static_cast<int>(meeting.size());
    steps.push_back(step);
  }
  return steps;
}

TEST_P(JunctionDepth, CreaseFloorHasNoStepWhereLinesMeet) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = loadWithRestSkin(GetParam());
  g->setContext(graph::EvaluationContext::atFrame(48));
  const region::LineStations& stations = g->getObject<LineSetObject>("lines.lineSet")->stations;
  const auto& solver = g->get<std::vector<double>>("solver.stationDepth");
  ASSERT_FALSE(stations.meetings.empty()) << "the sample has a bifurcation";
  // Meeting stations share one depth.
  for (const std::vector<int>& meeting : stations.meetings)
    for (int k : meeting) EXPECT_EQ(solver[static_cast<size_t>(k)], solver[static_cast<size_t>(meeting.front())]);
  for (const FloorStep& step : floorSteps(g.get())) {
    std::printf(
        "%s: meeting of %d lines: depth difference %.4f mm before the blend; on the mesh the floor "
        "steps by at most %.4f mm across an edge at the meeting point, %.2f of the blend's bound over %d "
        "floor edges\n",
        GetParam().c_str(), step.lines, 1e3 * step.unblendedStep, 1e3 * step.atMeeting, step.worstRatio, step.edges);
    EXPECT_GT(step.edges, 3);
    EXPECT_LE(step.worstRatio, 1.0);
    EXPECT_LT(step.atMeeting, 0.25 * step.unblendedStep);
  }
  // Not vacuous: with one depth per line (solver.depth, no blend) the floor steps by the lines'
  // whole difference at the meeting point (with the strain driver a line's one depth is from its
  // mean S, so that difference is not the stations' beside the meeting).
  g->disconnect("deformer.depth");
  g->connect("solver.depth", "deformer.depth");
  const auto& perLine = g->get<std::vector<double>>("solver.depth");
  const std::vector<FloorStep> unblended = floorSteps(g.get());
  double worstRatio = 0;
  for (size_t i = 0; i < unblended.size(); ++i) {
    const FloorStep& step = unblended[i];
    double lo = INFINITY, hi = -INFINITY;
    for (int k : stations.meetings[i]) {
      const double h = perLine[static_cast<size_t>(stations.line[static_cast<size_t>(k)])];
      lo = std::min(lo, h), hi = std::max(hi, h);
    }
    std::printf(
        "%s with one depth per line (%.4f mm apart): the floor steps by %.4f mm at the meeting point, %.2f of the bound\n",
        GetParam().c_str(), 1e3 * (hi - lo), 1e3 * step.atMeeting, step.worstRatio);
    EXPECT_GT(step.atMeeting, 0.5 * (hi - lo));
    worstRatio = std::max(worstRatio, step.worstRatio);
  }
  EXPECT_GT(worstRatio, 1.0);
}

INSTANTIATE_TEST_SUITE_P(SampleRigs, JunctionDepth,
                         ::testing::Values("hand_rig.json", "hand_rig_strain.json", "hand_rig.json remesh.anisotropic=false"),
                         [](const auto& info) { return test_support::sampleRigTestName(info.param); });

}  // namespace
}  // namespace furrow::nodes
