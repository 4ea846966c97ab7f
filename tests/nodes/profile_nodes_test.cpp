// ProfileSolver and JointAngleDriver in a graph: they map plugs onto the kernels, warm-start
// along an animation, report errors by entry, and a pose change recomputes only them.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/profile/solve_profile.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace furrow::nodes {
namespace {

using graph::Mat4;
using graph::Vec3;

Mat4 translation(const Vec3& t) {
  Mat4 m = Mat4::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

Mat4 rotationAbout(const Vec3& centre, const Vec3& axis, double angle) {
  Eigen::Affine3d a = Eigen::Translation3d(centre) * Eigen::AngleAxisd(angle, axis.normalized()) * Eigen::Translation3d(-centre);
  return a.matrix();
}

// parent at the origin, joint at (1, 1, 1) / sqrt(3), bone along that diagonal; the joint bends
// about an axis perpendicular to the bone that is aligned with no coordinate axis.
struct DriverRig : ::testing::Test {
  graph::Graph g{builtinRegistry()};
  const Vec3 boneAxis = Vec3(1, 1, 1).normalized();
  const Vec3 jointCentre = boneAxis;
  const Vec3 bendAxis = boneAxis.cross(Vec3(0, 0, 1)).normalized();
  const Vec3 swingTowards = bendAxis.cross(boneAxis);  // rotating about bendAxis moves the bone this way

  void SetUp() override {
    g.addNode("jointAngleDriver", "driver");
    g.addNode("profileSolver", "solver");
    g.addNode("profileSolver", "otherLine");
    g.connect("driver.shrink", "solver.shrink");
    g.setValue("driver.jointRest", translation(jointCentre));
    g.setValue("driver.jointCurrent", translation(jointCentre));
    g.setValue("driver.points", std::vector<Vec3>{jointCentre + 0.1 * swingTowards, jointCentre - 0.1 * swingTowards});
    g.setValue("solver.a0", 0.002);
    g.setValue("solver.h0", 0.0004);
    g.setValue("solver.gain", 0.2);
  }
  void bend(double angle) {
    g.setValue("driver.jointCurrent", Mat4(rotationAbout(jointCentre, bendAxis, angle) * translation(jointCentre)));
  }
};

TEST_F(DriverRig, RestPoseGivesTheRestProfile) {
  const auto& h = g.get<std::vector<double>>("solver.h");
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0], 0.0004);  // S = 1 is the rest profile exactly, not to the solver tolerance
  EXPECT_EQ(h[1], 0.0004);
  EXPECT_EQ(g.get<double>("driver.angle"), 0.0);
}

TEST_F(DriverRig, BendDeepensTheInnerSideAndFlattensTheOuter) {
  const double theta = 0.6;
  bend(theta);
  const auto& s = g.get<std::vector<double>>("driver.shrink");
  EXPECT_NEAR(g.get<double>("driver.angle"), theta, 1e-12);
  EXPECT_NEAR(s[0], (std::numbers::pi - theta) / std::numbers::pi, 1e-12);
  EXPECT_NEAR(s[1], (std::numbers::pi + theta) / std::numbers::pi, 1e-12);
  EXPECT_EQ(g.get<std::vector<graph::Int>>("driver.side"), (std::vector<graph::Int>{1, -1}));
  const auto& h = g.get<std::vector<double>>("solver.h");
  EXPECT_GT(h[0], 0.0004);
  EXPECT_LT(h[1], 0.0004);
  // Exactly what the kernel gives for the same S.
  profile::ProfileSolveOptions options;
  options.gain = 0.2;
  EXPECT_NEAR(h[0], profile::solveProfile(0.002, 0.0004, s[0], options).depth, 1e-15);
}

TEST_F(DriverRig, PoseChangeRecomputesOnlyDriverAndSolver) {
  g.get<std::vector<double>>("solver.h");
  g.get<std::vector<double>>("otherLine.h");
  g.resetStatistics();
  bend(0.3);
  g.get<std::vector<double>>("solver.h");
  g.get<std::vector<double>>("otherLine.h");
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"driver", "solver"}));
  EXPECT_EQ(g.statistics("solver").computes, 1u);
}

TEST_F(DriverRig, AnimationWarmStartsNewtonAndKeepsTheSkinLength) {
  g.setValue("solver.gain", 0.3);
  int frames = 0, warmSteps = 0;
  for (double theta = 0.05; theta < 1.2; theta += 0.05, ++frames) {
    bend(theta);
    const auto& iterations = g.get<std::vector<graph::Int>>("solver.iterations");
    if (frames > 0) warmSteps += static_cast<int>(iterations[0]);
    const auto& stretched = g.get<std::vector<graph::Int>>("solver.stretched");
    EXPECT_EQ(stretched[0], 0);
    const auto& A = g.get<std::vector<double>>("solver.A");
    const auto& a = g.get<std::vector<double>>("solver.a");
    const auto& h = g.get<std::vector<double>>("solver.h");
    // The skin length is kept: the posed profile's arc length equals the rest one.
    const double G = profile::solveProfile(a[0] / g.get<std::vector<double>>("solver.effectiveShrink")[0], 0.0004,
                                           g.get<std::vector<double>>("driver.shrink")[0], {.gain = 0.3})
                         .arc_length;
    EXPECT_NEAR(G, g.get<double>("solver.restArcLength"), 1e-12 * G);
    EXPECT_NEAR(A[0], a[0] * 20.0 / 3.0, 1e-15);
    EXPECT_GT(h[0], 0.0004);
  }
  // Halley from the previous frame: about 2 steps (bench/profile measures 2.05-2.18).
  EXPECT_LE(double(warmSteps) / (frames - 1), 2.2);
}

TEST_F(DriverRig, BadShrinkEntryFailsTheSolverAndAFixClearsIt) {
  g.disconnect("solver.shrink");
  g.setValue("solver.shrink", std::vector<double>{0.9, 0.0, 0.8});
  g.setValue("solver.gain", 1.0);
  try {
    g.get<std::vector<double>>("solver.h");
    FAIL();
  } catch (const graph::ComputeError& e) {
    EXPECT_EQ(e.node, "solver");
    EXPECT_NE(std::string(e.what()).find("entry 1"), std::string::npos) << e.what();
  }
  g.setValue("solver.shrink", std::vector<double>{0.9, 0.95, 0.8});
  EXPECT_EQ(g.get<std::vector<double>>("solver.h").size(), 3u);
  EXPECT_EQ(g.nodeError("solver"), "");
}

TEST_F(DriverRig, NonRigidTransformIsAnError) {
  Mat4 sheared = translation(jointCentre);
  sheared(3, 0) = 0.5;
  g.setValue("driver.jointCurrent", sheared);
  EXPECT_THROW(g.get<std::vector<double>>("solver.h"), graph::ComputeError);
  EXPECT_NE(g.nodeError("driver").find("jointCurrent"), std::string::npos) << g.nodeError("driver");
}

TEST_F(DriverRig, DepthLimitWarnsAndHolds) {
  g.setValue("solver.gain", 1.0);
  g.setValue("solver.depthLimit", 0.001);
  bend(1.0);
  const auto& h = g.get<std::vector<double>>("solver.h");
  EXPECT_LT(h[0], 0.001);
  EXPECT_EQ(g.get<std::vector<graph::Int>>("solver.depthLimited")[0], 1);
  ASSERT_EQ(g.nodeWarnings("solver").size(), 1u);
  EXPECT_NE(g.nodeWarnings("solver")[0].find("depth limit active"), std::string::npos);
}

TEST_F(DriverRig, RigRoundTrips) {
  bend(0.4);
  const std::string text = graph::saveRigText(g);
  auto loaded = graph::loadRigText(text, "rig.json", "/", builtinRegistry());
  EXPECT_EQ(graph::saveRigText(*loaded), text);
  EXPECT_EQ(loaded->get<std::vector<double>>("solver.h"), g.get<std::vector<double>>("solver.h"));
}

}  // namespace
}  // namespace furrow::nodes
