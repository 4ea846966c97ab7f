// Depth along a line (docs/method.md#depth-along-the-line): a binding with depth stations on the
// procedural finger's ring creases. A line driven uniformly gives the same bits as one depth per
// line; the depth varies linearly between stations on the mesh; bad station data is refused
// naming the vertex. (The export of stations: gltf_export_test.cpp.)
#include "furrow/animation/errors.h"
#include "furrow/animation/frame_evaluator.h"
#include "furrow/animation/wrinkle_morph_targets.h"
#include "test_support.h"
#include "wrinkled_finger.h"

using namespace furrow;
using namespace furrow::animation;

namespace {

Pose bend(const mesh::Skeleton& s, double t) {
  Pose pose = restPose(s);
  rotateJoint(pose, s, 1, Eigen::Vector3d::UnitX(), 1.4 * t);
  rotateJoint(pose, s, 2, Eigen::Vector3d::UnitX(), 1.0 * t);
  return pose;
}

}  // namespace

TEST(DepthAlongLine, UniformStationsGiveTheSameBitsAsOneDepthPerLine) {
  auto w = test::makeWrinkledFinger();
  WrinkleBinding perLine = bindWrinkles(w.attributes, w.lines);
  const std::vector<int> depthLine = test::addDepthAlongRings(w);
  WrinkleBinding along = bindWrinkles(w.attributes, w.lines, depthLine);
  computeWrinkleNormalDeltas(perLine, w.finger.mesh.positions, w.finger.mesh.triangles);
  computeWrinkleNormalDeltas(along, w.finger.mesh.positions, w.finger.mesh.triangles);
  ASSERT_EQ(along.depthCount(), 6);
  Eigen::VectorXd lineDepths(2), stations(6);
  lineDepths << 0.0011, 0.0007;
  stations << 0.0011, 0.0011, 0.0011, 0.0007, 0.0007, 0.0007;
  FrameEvaluator a(w.finger.mesh, w.finger.skeleton, perLine), b(w.finger.mesh, w.finger.skeleton, along);
  mesh::Positions pa, pb;
  mesh::Normals na, nb;
  a.evaluate(bend(w.finger.skeleton, 0.6), lineDepths, pa, na);
  b.evaluate(bend(w.finger.skeleton, 0.6), stations, pb, nb);
  EXPECT_EQ(pa, pb);
  EXPECT_EQ(na, nb);
  // Channels: a uniformly driven line is one target, as with a depth per line.
  const auto channels = wrinkleChannels(along, {stations, 2 * stations}, {"ring_a", "ring_b"});
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channels[0].name, "ring_a");
  EXPECT_EQ(channels[0].entries, (std::vector<int>{0, 1, 2}));
  const auto targets = wrinkleMorphTargets(along, channels);
  const auto reference = wrinkleMorphTargets(perLine, wrinkleChannels(perLine, {lineDepths}));
  for (size_t c = 0; c < 2; ++c) EXPECT_EQ(targets[c].positions, reference[c].positions) << c;
}

TEST(DepthAlongLine, DepthVariesLinearlyBetweenStationsOnTheMesh) {
  auto w = test::makeWrinkledFinger();
  const std::vector<int> depthLine = test::addDepthAlongRings(w);
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines, depthLine);
  Eigen::VectorXd d(6);
  d << 0.001, 0.0, 0.001, 0.0004, 0.0004, 0.0004;  // line 0: deep at -pi and pi, flat at angle 0
  mesh::Positions p = w.finger.mesh.positions;
  displaceRestSpace(b, d, p);
  const mesh::TriangleMesh& m = w.finger.mesh;
  int checked = 0;
  for (int v : b.vertices) {
    if (w.attributes.line[v] != 0 || w.attributes.rest_distance[v] > 1e-12 || w.attributes.taper[v] != 1.0) continue;
    // On the crease line (x0 = 0, phi = 1) the displacement's length is the depth there, which
    // falls linearly with the angle from the -x side (pi) to the +x side (0).
    const double angle = std::abs(std::atan2(m.positions(v, 2), m.positions(v, 0)));
    const double expected = 0.001 * angle / M_PI;
    EXPECT_NEAR((p.row(v) - m.positions.row(v)).norm(), expected, 1e-12) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 8);
}

TEST(DepthAlongLine, BadStationDataIsRefusedNamingTheVertex) {
  auto w = test::makeWrinkledFinger();
  const std::vector<int> depthLine = test::addDepthAlongRings(w);
  const int v = [&] {
    for (int k = 0; k < w.attributes.line.size(); ++k)
      if (w.attributes.line[k] == 0) return k;
    return -1;
  }();
  ASSERT_GE(v, 0);
  auto bad = w.attributes;
  bad.depth_second[v] = 4;  // an entry of line 1
  EXPECT_THROW_WITH(bindWrinkles(bad, w.lines, depthLine), InvalidPoseInput, "vertex " + std::to_string(v), "not of its line");
  bad = w.attributes;
  bad.depth_fraction[v] = 1.5;
  EXPECT_THROW_WITH(bindWrinkles(bad, w.lines, depthLine), InvalidPoseInput, "vertex " + std::to_string(v), "fraction");
  EXPECT_THROW_WITH(bindWrinkles(w.attributes, w.lines), InvalidPoseInput, "depth_line");
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines, depthLine);
  mesh::Positions p = w.finger.mesh.positions;
  EXPECT_THROW_WITH(displaceRestSpace(b, Eigen::VectorXd::Zero(2), p), InvalidPoseInput, "2 values for 6 depth stations");
  Eigen::VectorXd d = Eigen::VectorXd::Zero(6);
  d[4] = -1;
  EXPECT_THROW_WITH(displaceRestSpace(b, d, p), InvalidPoseInput, "line 1", "entry 4");
}
