// The strainDriver node on the sample rig (samples/hand_rig.json on the WebXR hand, closing to the
// fist of samples/poses/fist.json; skipped without the hand): measured beside the rig's
// wrinkleDriver, swapped in for it, and its errors.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace furrow::nodes {
namespace {

std::filesystem::path rigFile() {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  return std::filesystem::path(src ? src : ".") / "samples" / "hand_rig.json";
}

// The rig plus: baseSkin (bare skinning of the base mesh) -> strain (strainDriver); restPose /
// restSkin / restStrain, the same at the identity pose (a pose node without a file).
std::unique_ptr<graph::Graph> loadRigWithStrainDriver() {
  auto g = graph::loadRig(rigFile(), builtinRegistry());
  for (const std::string prefix : {"", "rest"}) {
    const std::string skin = prefix.empty() ? "baseSkin" : "restSkin", strain = prefix.empty() ? "strain" : "restStrain";
    const std::string pose = prefix.empty() ? "pose" : "restPose";
    if (!prefix.empty()) {
      g->addNode("pose", pose);
      g->connect("hand.skeleton", pose + ".skeleton");
    }
    g->addNode("skin", skin);
    g->connect("hand.mesh", skin + ".restMesh");
    g->connect("hand.skeleton", skin + ".skeleton");
    g->connect(pose + ".pose", skin + ".pose");
    g->addNode("strainDriver", strain);
    g->connect("lines.lineSet", strain + ".lineSet");
    g->connect("hand.mesh", strain + ".restMesh");
    g->connect(skin + ".mesh", strain + ".deformedMesh");
  }
  return g;
}

void setFrame(graph::Graph& g, double frame) { g.setContext(graph::EvaluationContext::atFrame(frame)); }

class StrainDriverOnHand : public ::testing::Test {
 protected:
  void SetUp() override {
    FURROW_REQUIRE_SAMPLE_HAND(hand);
    g_ = loadRigWithStrainDriver();
  }
  std::unique_ptr<graph::Graph> g_;
};

TEST_F(StrainDriverOnHand, IdentityPoseGivesOneOnEveryLine) {
  // The base mesh itself as the deformed mesh (a Mesh, not a PosedMesh): the rest, to round-off.
  g_->disconnect("restStrain.deformedMesh");
  g_->connect("hand.mesh", "restStrain.deformedMesh");
  const auto exact = g_->get<std::vector<double>>("restStrain.shrink");
  ASSERT_EQ(exact.size(), g_->get<std::vector<std::string>>("lines.lineNames").size());
  for (double s : exact) EXPECT_NEAR(s, 1.0, 1e-9);
  for (auto side : g_->get<std::vector<graph::Int>>("restStrain.side")) EXPECT_EQ(side, 0);
  // Skinned at the identity pose: the glTF's float32 inverse bind matrices leave the skinned rest
  // ~1e-8 model units off the rest mesh, which is all the strain there is to measure.
  g_->disconnect("restStrain.deformedMesh");
  g_->connect("restSkin.mesh", "restStrain.deformedMesh");
  const auto posed = g_->getObject<PosedMeshObject>("restSkin.mesh");
  const auto& rest = g_->getObject<MeshObject>("hand.mesh")->mesh;
  const double moved = (posed->positions - rest.positions).cwiseAbs().maxCoeff();
  double worst = 0;
  for (double s : g_->get<std::vector<double>>("restStrain.shrink")) worst = std::max(worst, std::abs(s - 1));
  std::printf("identity pose through LBS: vertices moved by up to %.2e model units, |S - 1| <= %.2e\n", moved, worst);
  EXPECT_LT(moved, 1e-7);
  EXPECT_LT(worst, 1e-5);  // strainDriver reports side 0 below 1e-5
  for (auto side : g_->get<std::vector<graph::Int>>("restStrain.side")) EXPECT_EQ(side, 0);
}

TEST_F(StrainDriverOnHand, BothDriversThroughTheFist) {
  const auto names = g_->get<std::vector<std::string>>("lines.lineNames");
  const std::vector<double> frames{0, 12, 24, 36, 48};
  std::vector<std::vector<double>> joint, strain;
  for (double frame : frames) {
    setFrame(*g_, frame);
    joint.push_back(g_->get<std::vector<double>>("driver.shrink"));
    strain.push_back(g_->get<std::vector<double>>("strain.shrink"));
  }
  std::printf("S per line through the sample fist: wrinkleDriver (joint) / strainDriver (measured on the skinned base mesh)\n");
  std::printf("| line | frame 0 | frame 12 | frame 24 | frame 36 | frame 48 |\n|---|---|---|---|---|---|\n");
  for (size_t l = 0; l < names.size(); ++l) {
    std::printf("| %s |", names[l].c_str());
    for (size_t f = 0; f < frames.size(); ++f) std::printf(" %.3f / %.3f |", joint[f][l], strain[f][l]);
    std::printf("\n");
  }
  for (size_t f = 0; f < frames.size(); ++f)
    for (size_t l = 0; l < names.size(); ++l) {
      EXPECT_TRUE(std::isfinite(strain[f][l]) && strain[f][l] > 0) << names[l] << " frame " << frames[f];
    }
  // As the fist closes, the palm-side creases of the fingers are compressed across and the
  // knuckle lines on the back stretched, on the mesh as by the joints.
  for (size_t l = 0; l < names.size(); ++l) {
    const bool knuckle = names[l].rfind("knuckle-", 0) == 0,
               finger = names[l].find("-pip") != std::string::npos || names[l].find("-dip") != std::string::npos;
    if (knuckle) {
      EXPECT_GT(strain.back()[l], 1.0) << names[l];
    } else if (finger) {
      EXPECT_LT(strain.back()[l], 1.0) << names[l];
    }
  }
}

TEST_F(StrainDriverOnHand, SwapsInForTheJointDriver) {
  setFrame(*g_, 48);
  const auto jointShrink = g_->get<std::vector<double>>("driver.shrink");
  const auto jointDepth = g_->get<std::vector<double>>("solver.depth");
  g_->disconnect("solver.shrink");
  g_->connect("strain.shrink", "solver.shrink");
  const auto strainShrink = g_->get<std::vector<double>>("strain.shrink");
  const auto strainDepth = g_->get<std::vector<double>>("solver.depth");
  ASSERT_EQ(strainDepth.size(), jointDepth.size());
  // Same line, same rest profile: more shrink, at least as deep.
  int differing = 0;
  for (size_t l = 0; l < strainDepth.size(); ++l) {
    if (strainShrink[l] < jointShrink[l]) {
      EXPECT_GE(strainDepth[l], jointDepth[l]) << "line " << l;
    } else if (strainShrink[l] > jointShrink[l]) {
      EXPECT_LE(strainDepth[l], jointDepth[l]) << "line " << l;
    }
    differing += strainDepth[l] != jointDepth[l];
  }
  EXPECT_GT(differing, 0);
}

TEST_F(StrainDriverOnHand, BindingIsReusedWhileTheRestDataIsTheSame) {
  setFrame(*g_, 12);
  const auto first = g_->get<graph::ObjectPtr>("strain.binding");
  const auto s12 = g_->get<std::vector<double>>("strain.shrink");
  setFrame(*g_, 24);
  EXPECT_EQ(g_->get<graph::ObjectPtr>("strain.binding"), first);
  EXPECT_NE(g_->get<std::vector<double>>("strain.shrink"), s12);
  g_->setValue("strain.smoothing", 0.5);
  EXPECT_NE(g_->get<graph::ObjectPtr>("strain.binding"), first);
  // Same input, bit-identical output, whatever was evaluated before.
  g_->setValue("strain.smoothing", 1.0);
  setFrame(*g_, 12);
  EXPECT_EQ(g_->get<std::vector<double>>("strain.shrink"), s12);
}

TEST_F(StrainDriverOnHand, AMeshOfAnotherTopologyIsRefusedNamingThePlug) {
  g_->disconnect("strain.deformedMesh");
  g_->connect("skin.mesh", "strain.deformedMesh");  // the merged mesh, posed: not the base topology
  EXPECT_THROW_WITH(g_->get<std::vector<double>>("strain.shrink"), graph::ComputeError, "strain", "deformedMesh",
                    "topology of input 'restMesh'");
  g_->disconnect("strain.deformedMesh");
  g_->connect("lines.lineSet", "strain.deformedMesh");
  EXPECT_THROW_WITH(g_->get<std::vector<double>>("strain.shrink"), graph::ComputeError, "deformedMesh", "expects a mesh");
}

TEST_F(StrainDriverOnHand, ALineSetWithoutABaseMeshIsRefused) {
  g_->disconnect("lines.mesh");
  EXPECT_THROW_WITH(g_->get<std::vector<double>>("strain.shrink"), graph::ComputeError, "strain", "palm-distal",
                    "without a base mesh");
}

// samples/hand_rig_strain.json: the sample rig with strainDriver in place of wrinkleDriver (what
// README shows) gives the depths the swap above gives.
TEST_F(StrainDriverOnHand, TheSampleStrainRigIsTheSwap) {
  auto rig = graph::loadRig(rigFile().parent_path() / "hand_rig_strain.json", builtinRegistry());
  setFrame(*rig, 36);
  setFrame(*g_, 36);
  g_->disconnect("solver.shrink");
  g_->connect("strain.stationShrink", "solver.shrink");  // S along the lines
  EXPECT_EQ(rig->get<std::vector<double>>("driver.shrink"), g_->get<std::vector<double>>("strain.shrink"));
  EXPECT_EQ(rig->get<std::vector<double>>("driver.stationShrink"), g_->get<std::vector<double>>("strain.stationShrink"));
  EXPECT_EQ(rig->get<std::vector<double>>("solver.depth"), g_->get<std::vector<double>>("solver.depth"));
  EXPECT_EQ(rig->get<std::vector<double>>("solver.stationDepth"), g_->get<std::vector<double>>("solver.stationDepth"));
}

}  // namespace
}  // namespace furrow::nodes
