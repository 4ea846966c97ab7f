// The sample rig end to end (samples/hand_rig.json on the WebXR hand; skipped without it): the
// hand's own skeleton closes it to a fist (samples/poses/fist.json) through pose -> wrinkleDriver
// -> wrinkleSolver -> wrinkleDeformer -> skin, and the glTF export replays what the graph computed.
#include <furrow/animation/forward_kinematics.h>
#include <furrow/animation/pose_file.h>
#include <furrow/animation/wrinkle_morph_targets.h>
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/edge_topology.h>
#include <furrow/mesh/weld.h>
#include <furrow/nodes/animation_export.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>
#include <furrow/region/line_stations.h>

#include "furrow_test_support.h"
#include "gltf_playback.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include <fstream>
#include <iterator>

namespace furrow::nodes {
namespace {

using graph::Json;

std::filesystem::path rigFile() {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  return std::filesystem::path(src ? src : ".") / "samples" / "hand_rig.json";
}

// The rig plus a second skin node without the deformation: bare skinning of the same mesh.
std::unique_ptr<graph::Graph> loadHandRig() {
  auto g = graph::loadRig(rigFile(), builtinRegistry());
  g->addNode("skin", "bare");
  g->connect("merge.merged", "bare.restMesh");
  g->connect("hand.skeleton", "bare.skeleton");
  g->connect("pose.pose", "bare.pose");
  return g;
}

void setFrame(graph::Graph& g, double frame) { g.setContext(graph::EvaluationContext::atFrame(frame)); }

double meshSize(const mesh::TriangleMesh& m) {
  return (m.positions.colwise().maxCoeff() - m.positions.colwise().minCoeff()).norm();
}

bool isKnuckle(const std::string& line) { return line.rfind("knuckle-", 0) == 0; }

class HandRig : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test_support::sampleHand().empty()) graph_ = loadHandRig().release();
  }
  static void TearDownTestSuite() {
    delete graph_;
    graph_ = nullptr;
  }
  void SetUp() override {
    FURROW_REQUIRE_SAMPLE_HAND(hand);
    setFrame(*graph_, 0);
    graph_->setValue("deformer.mode", std::string("restSpace"));
  }
  static graph::Graph& g() { return *graph_; }
  static std::shared_ptr<const PosedMeshObject> posed(const std::string& plug = "skin.mesh") {
    return std::dynamic_pointer_cast<const PosedMeshObject>(g().get<graph::ObjectPtr>(plug));
  }
  static graph::Graph* graph_;
};
graph::Graph* HandRig::graph_ = nullptr;

TEST_F(HandRig, RestAndFistStayWatertight) {
  const auto merged = g().getObject<MergedMeshObject>("merge.merged");
  const mesh::TriangleMesh& rest = merged->merged.mesh;
  const auto weld = mesh::weldByPosition(rest.positions, mesh::defaultWeldTolerance(rest.positions));
  ASSERT_EQ(mesh::countEdges(rest.triangles, weld.class_id).boundary_edges, 0);
  for (double frame : {0.0, 24.0, 48.0}) {
    setFrame(g(), frame);
    const auto p = posed();
    ASSERT_TRUE(p);
    ASSERT_EQ(p->positions.rows(), rest.vertexCount());
    EXPECT_TRUE(p->positions.allFinite());
    // Watertight when posed: the vertices a seam splits (one 3-D point at rest) stay one point.
    std::vector<int> first(static_cast<size_t>(rest.vertexCount()), -1);
    double worst = 0;
    for (int v = 0; v < rest.vertexCount(); ++v) {
      int& f = first[static_cast<size_t>(weld.class_id[v])];
      if (f < 0) f = v;
      worst = std::max(worst, (p->positions.row(v) - p->positions.row(f)).norm());
    }
    EXPECT_LT(worst, 1e-12) << "frame " << frame;
    const auto posedWeld = mesh::weldByPosition(p->positions, mesh::defaultWeldTolerance(p->positions));
    EXPECT_EQ(mesh::countEdges(rest.triangles, posedWeld.class_id).boundary_edges, 0) << "frame " << frame;
  }
}

TEST_F(HandRig, PalmCreasesDeepenAndKnuckleWrinklesFlattenAsTheHandCloses) {
  const auto lines = g().getObject<LineSetObject>("lines.lineSet");
  const auto& names = g().get<std::vector<std::string>>("lines.lineNames");
  ASSERT_EQ(names.size(), lines->set.lines.size());
  std::vector<double> previous;
  for (double frame = 0; frame <= 48; frame += 4) {
    setFrame(g(), frame);
    const auto depth = g().get<std::vector<double>>("solver.depth");
    ASSERT_EQ(depth.size(), names.size());
    for (size_t l = 0; l < depth.size(); ++l) {
      const double h0 = lines->set.lines[l].h0;
      // Frame 0 of fist.json keys the rest transforms recomputed (to ~1e-12), so S = 1 - O(1e-9).
      if (frame == 0) { EXPECT_NEAR(depth[l], h0, 1e-6 * h0) << names[l] << ": the rest pose gives h0"; }
      const bool knuckle = isKnuckle(names[l]);
      if (!previous.empty() && knuckle) { EXPECT_LE(depth[l], previous[l] + 1e-15) << names[l] << " at frame " << frame; }
      if (!previous.empty() && !knuckle) { EXPECT_GE(depth[l], previous[l] - 1e-15) << names[l] << " at frame " << frame; }
      if (frame == 48 && knuckle) { EXPECT_LT(depth[l], 0.05 * h0) << names[l] << " flattens in the fist"; }
      if (frame == 48 && !knuckle) {
        EXPECT_GT(depth[l], 1.5 * h0) << names[l] << " deepens in the fist";
        EXPECT_LE(depth[l], lines->set.lines[l].depthLimit) << names[l];
      }
    }
    previous = depth;
  }
}

// At rest a vertex on a crease line (x0 = 0, no taper) sits exactly h0 below the flat merged
// surface: its line's h0, or near a meeting point the depth the lines share there (the mean of
// their h0 at the meeting station, fading back to each line's own over the blend stations).
TEST_F(HandRig, AtRestACreaseVertexSitsH0BelowTheSurfaceAlongItsNormal) {
  const auto wrinkled = posed(), bare = posed("bare.mesh");
  const auto binding = g().getObject<WrinkleBindingObject>("deformer.binding");
  const auto lines = g().getObject<LineSetObject>("lines.lineSet");
  const auto& b = binding->binding;
  std::vector<double> h0PerLine;
  for (const auto& line : lines->set.lines) h0PerLine.push_back(line.h0);
  std::vector<double> restDepth = region::stationsFromLines(lines->stations, h0PerLine);
  region::blendAtMeetings(lines->stations, restDepth);
  std::vector<int> onLine(static_cast<size_t>(b.line_count), 0);
  int nearMeetings = 0;
  for (int v : b.vertices) {
    if (b.weight[v] != -1.0) continue;  // phi(0) * taper = -1 exactly: on the line, away from free ends
    const double h0 = animation::vertexDepth(b, restDepth.data(), v);
    nearMeetings += h0 != h0PerLine[static_cast<size_t>(b.line[v])];
    const Eigen::Vector3d offset = (wrinkled->positions.row(v) - bare->positions.row(v)).transpose();
    const Eigen::Vector3d n0 = b.rest_normal.row(v).transpose();
    EXPECT_LT((offset + h0 * n0).norm(), 1e-6 * h0) << "vertex " << v;  // rest pose skinning is the identity to 4e-7
    ++onLine[static_cast<size_t>(b.line[v])];
  }
  for (int l = 0; l < b.line_count; ++l) EXPECT_GT(onLine[static_cast<size_t>(l)], 0) << binding->lineNames[l];
  EXPECT_GT(nearMeetings, 0) << "the sample's two meetings join lines of different h0";
}

TEST_F(HandRig, PosedOffsetIsTheSkinnedRestSpaceOffsetOrTheDepthAlongTheSkinnedNormal) {
  setFrame(g(), 48);
  const auto skeleton = g().getObject<SkeletonObject>("hand.skeleton");
  const auto pose = g().getObject<PoseObject>("pose.pose");
  const auto binding = g().getObject<WrinkleBindingObject>("deformer.binding");
  const auto& b = binding->binding;
  const auto rest = g().getObject<MergedMeshObject>("merge.merged");
  const auto K = animation::skinningMatrices(skeleton->skeleton, pose->pose);
  const auto wrinkled = posed(), bare = posed("bare.mesh");
  // The depth of each vertex: its line's station depths as the skin node applied them (after the
  // fold guard), interpolated at its foot point.
  Eigen::VectorXd depths = wrinkled->appliedDepths;
  const auto depthAt = [&](int v) { return animation::vertexDepth(b, depths.data(), v); };
  double worstRest = 0, worstNormal = 0, shortest = 1;
  for (int v : b.vertices) {
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 4; ++i)
      M += rest->merged.mesh.weights(v, i) * K[static_cast<size_t>(rest->merged.mesh.joints(v, i))].topLeftCorner<3, 3>();
    const Eigen::Vector3d restOffset = depthAt(v) * b.unit_displacement.row(v).transpose();
    const Eigen::Vector3d offset = (wrinkled->positions.row(v) - bare->positions.row(v)).transpose();
    worstRest = std::max(worstRest, (offset - M * restOffset).norm());
    if (restOffset.norm() > 1e-5) shortest = std::min(shortest, offset.norm() / restOffset.norm());
  }
  EXPECT_LT(worstRest, 1e-12);
  EXPECT_LT(shortest, 0.999) << "LBS shortens some blended offsets (the reason for the second mode)";
  g().setValue("deformer.mode", std::string("skinnedNormal"));
  const auto alongNormal = posed();
  depths = alongNormal->appliedDepths;
  for (int v : b.vertices) {
    const double hw = depthAt(v) * b.weight[v];
    const Eigen::Vector3d ns = bare->normals.row(v).transpose().normalized();
    const Eigen::Vector3d offset = (alongNormal->positions.row(v) - bare->positions.row(v)).transpose();
    worstNormal = std::max(worstNormal, (offset - hw * ns).norm());
  }
  EXPECT_LT(worstNormal, 1e-12);
}

TEST_F(HandRig, APoseChangeRecomputesOnlyThePoseSide) {
  posed();
  g().resetStatistics();
  setFrame(g(), 12);
  posed();
  const std::vector<std::string> poseSide{"deformer", "driver", "pose", "skin", "solver"};
  EXPECT_EQ(g().computedNodes(), poseSide);
  g().resetStatistics();
  g().setValue("pose.joints", Json{{"thumb-phalanx-distal", {{"rotation", {0.0, 0.0, 0.2588190451, 0.9659258263}}}}});
  posed();
  EXPECT_EQ(g().computedNodes(), poseSide);
  g().setValue("pose.joints", Json::object());
}

TEST_F(HandRig, ExportedGltfReplaysTheEvaluationAtEveryFrame) {
  std::vector<std::shared_ptr<const PosedMeshObject>> frames;
  for (int f = 0; f <= 48; ++f) {
    setFrame(g(), f);
    frames.push_back(posed());
  }
  test_support::TempDir dir;
  writeAnimatedGltf(dir / "fist.glb", frames);
  writeAnimatedGltf(dir / "again.glb", frames);
  auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(dir / "fist.glb"), bytes(dir / "again.glb"));
  const test_support::GltfPlayback viewer(dir / "fist.glb");
  // One target per line whose depth is uniform along it at every frame, one per depth station of
  // the others (here the two lines of the bifurcation, blended at their meeting point).
  std::vector<Eigen::VectorXd> depths;
  for (const auto& f : frames) depths.push_back(f->appliedDepths);
  const auto& binding = frames.front()->deformation->binding->binding;
  const size_t channels = animation::wrinkleChannels(binding, depths).size();
  EXPECT_EQ(viewer.targetCount(), channels);
  EXPECT_GT(channels, static_cast<size_t>(binding.line_count));
  EXPECT_LT(channels, static_cast<size_t>(binding.depthCount()));
  const double size = meshSize(*frames.front()->restMesh);
  double worst = 0, withoutTargets = 0;
  for (int f = 0; f <= 48; ++f) {
    const double t = f / 24.0;
    worst = std::max(worst, (viewer.play(t) - frames[static_cast<size_t>(f)]->positions).rowwise().norm().maxCoeff());
    withoutTargets =
        std::max(withoutTargets, (viewer.play(t, false) - frames[static_cast<size_t>(f)]->positions).rowwise().norm().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5 * size);
  EXPECT_GT(withoutTargets, 1e-4);  // not vacuous: the targets carry the creases (~0.4-1 mm)

  // The pose node plays a glTF file's skin animation too: the exported one gives the same hand.
  g().setValue("pose.file", (dir / "fist.glb").string());
  EXPECT_EQ(g().get<double>("pose.lastFrame"), 48.0);
  double worstPose = 0;
  for (int f = 0; f <= 48; f += 8) {
    setFrame(g(), f);
    worstPose = std::max(worstPose, (posed()->positions - frames[static_cast<size_t>(f)]->positions).rowwise().norm().maxCoeff());
  }
  EXPECT_LT(worstPose, 1e-5 * size);  // float keys in the file
  g().setValue("pose.file", std::string("poses/fist.json"));
}

// The export of a rig in skinnedNormal or posedDistance mode plays as restSpace does (glTF has no
// other order): what a viewer shows differs from what the rig evaluates by the numbers printed
// here (README, "Wrinkle modes"): per mode, the largest vertex distance over the fist's frames
// and where it is, against the deepest applied depth.
TEST_F(HandRig, AViewerPlaysTheOtherModesExportAsRestSpaceAndTheDifferenceIsMeasured) {
  const test_support::TempDir dir;
  for (const std::string mode : {"skinnedNormal", "posedDistance"}) {
    g().setValue("deformer.mode", mode);
    std::vector<std::shared_ptr<const PosedMeshObject>> frames;
    for (int f = 0; f <= 48; ++f) {
      setFrame(g(), f);
      frames.push_back(posed());
    }
    writeAnimatedGltf(dir / (mode + ".glb"), frames);
    const test_support::GltfPlayback viewer(dir / (mode + ".glb"));
    double worst = 0, deepest = 0, median48 = 0;
    int worstFrame = 0;
    for (int f = 0; f <= 48; ++f) {
      const Eigen::VectorXd gap = (viewer.play(f / 24.0) - frames[static_cast<size_t>(f)]->positions).rowwise().norm();
      if (gap.maxCoeff() > worst) worst = gap.maxCoeff(), worstFrame = f;
      deepest = std::max(deepest, frames[static_cast<size_t>(f)]->appliedDepths.maxCoeff());
      if (f == 48) {
        std::vector<double> moved;  // the wrinkle vertices' gaps at the last frame
        for (int v : frames.front()->deformation->binding->binding.vertices) moved.push_back(gap[v]);
        std::nth_element(moved.begin(), moved.begin() + static_cast<long>(moved.size() / 2), moved.end());
        median48 = moved[moved.size() / 2];
      }
    }
    std::printf(
        "%s: a viewer playing the export is off by up to %.3f mm (frame %d; the deepest applied depth %.3f mm), "
        "median over the wrinkle vertices at frame 48 %.4f mm\n",
        mode.c_str(), 1e3 * worst, worstFrame, 1e3 * deepest, 1e3 * median48);
    EXPECT_GT(worst, 1e-5);           // it does not reproduce the mode
    EXPECT_LT(worst, 1.5 * deepest);  // but it is the same crease, offset within about a depth
  }
  g().setValue("deformer.mode", std::string("restSpace"));
}

// posedDistance measures the skin's posed distances and compression: under a rigid motion of the
// whole hand (every joint rotated about one axis) they are the rest ones, so it gives
// skinnedNormal's mesh, with either skinning; at the fist it does not.
TEST_F(HandRig, UnderARigidMotionPosedDistanceIsSkinnedNormal) {
  const test_support::TempDir dir;
  const mesh::Skeleton& skeleton = g().getObject<SkeletonObject>("hand.skeleton")->skeleton;
  animation::Pose rigid = animation::restPose(skeleton);
  std::vector<int> all(skeleton.joints.size());
  std::iota(all.begin(), all.end(), 0);
  animation::rotateJointsRigidly(rigid, skeleton, all, Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(1, 2, 3), 0.9);
  animation::writePose(dir / "rigid.json", rigid, skeleton);
  g().setValue("pose.file", (dir / "rigid.json").string());
  const auto meshOf = [&](const std::string& mode) {
    g().setValue("deformer.mode", mode);
    return posed()->positions;
  };
  for (const std::string method : {"lbs", "dqs"}) {
    g().setValue("skin.method", method);
    const mesh::Positions along = meshOf("skinnedNormal"), posedDistance = meshOf("posedDistance");
    EXPECT_LT((along - posedDistance).rowwise().norm().maxCoeff(), 1e-12) << method;
    EXPECT_GT((along - meshOf("restSpace")).rowwise().norm().maxCoeff(), 0) << method;  // a mode that differs, differs
  }
  g().setValue("skin.method", std::string("lbs"));
  g().setValue("pose.file", std::string("poses/fist.json"));
  setFrame(g(), 48);
  EXPECT_GT((meshOf("skinnedNormal") - meshOf("posedDistance")).rowwise().norm().maxCoeff(), 1e-4);
}

TEST_F(HandRig, TheSameRigAndPoseGiveBitIdenticalMeshes) {
  setFrame(g(), 30);
  const auto a = posed();
  auto other = loadHandRig();
  setFrame(*other, 30);
  const auto b = std::dynamic_pointer_cast<const PosedMeshObject>(other->get<graph::ObjectPtr>("skin.mesh"));
  ASSERT_EQ(a->positions.rows(), b->positions.rows());
  EXPECT_TRUE((a->positions.array() == b->positions.array()).all());
  EXPECT_TRUE((a->normals.array() == b->normals.array()).all());
}

// The posedDistance samples (half the bind's cost) are bound once a graph asks for the mode, kept
// for the other modes, and give what a graph that started in posedDistance gives, bit for bit.
TEST_F(HandRig, ThePosedDistanceBindingIsMadeWhenTheModeIsFirstAskedFor) {
  auto fresh = loadHandRig();
  setFrame(*fresh, 36);
  fresh->setValue("deformer.mode", std::string("restSpace"));
  const auto restBinding = fresh->getObject<WrinkleBindingObject>("deformer.binding");
  EXPECT_FALSE(restBinding->posedDistanceBound);
  EXPECT_TRUE(restBinding->binding.posed_distance.empty());
  fresh->setValue("deformer.mode", std::string("posedDistance"));
  const auto posedBinding = fresh->getObject<WrinkleBindingObject>("deformer.binding");
  EXPECT_TRUE(posedBinding->posedDistanceBound);
  EXPECT_GT(posedBinding->binding.posed_distance.vertexCount(), 0);
  const mesh::Positions late = fresh->getObject<PosedMeshObject>("skin.mesh")->positions;
  fresh->setValue("deformer.mode", std::string("skinnedNormal"));
  EXPECT_EQ(fresh->getObject<WrinkleBindingObject>("deformer.binding"), posedBinding) << "kept for the other modes";
  auto fromTheStart = loadHandRig();
  setFrame(*fromTheStart, 36);
  fromTheStart->setValue("deformer.mode", std::string("posedDistance"));
  const mesh::Positions early = fromTheStart->getObject<PosedMeshObject>("skin.mesh")->positions;
  ASSERT_EQ(late.rows(), early.rows());
  EXPECT_TRUE((late.array() == early.array()).all());
}

TEST_F(HandRig, BadPosesAndDriversGiveErrorsNamingTheCulpritAndTheGraphRecovers) {
  g().setValue("pose.joints", Json{{"index-finger-tip", {{"rotation", {0.0, 0.0, 0.5, 0.5}}}}});
  EXPECT_THROW_WITH(posed(), graph::ComputeError, "index-finger-tip", "unit");
  g().setValue("pose.joints", Json{{"no-such-joint", {{"rotation", {0.0, 0.0, 0.0, 1.0}}}}});
  EXPECT_THROW_WITH(posed(), graph::ComputeError, "no-such-joint");
  g().setValue("pose.joints", Json::object());
  g().setValue("pose.file", std::string("poses/missing.json"));
  EXPECT_THROW_WITH(posed(), graph::ComputeError, "missing.json");
  g().setValue("pose.file", std::string("poses/fist.json"));
  EXPECT_TRUE(posed());
  EXPECT_EQ(g().nodeError("pose"), "");
}

TEST(HandRigLines, ALineEditRebuildsOnlyItsGroupAndAFlatRigNeedsParentJoints) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = loadHandRig();
  setFrame(*g, 24);
  g->get<graph::ObjectPtr>("skin.mesh");
  Json lines = std::get<Json>(g->authoredValue("lines.lines"));
  const auto set = g->getObject<LineSetObject>("lines.lineSet");
  size_t edited = 0;
  while (edited < set->set.lines.size() && set->set.lines[edited].name != "thumb-ip") ++edited;
  ASSERT_LT(edited, set->set.lines.size());
  lines[edited]["points"][1][1] = lines[edited]["points"][1].get<std::vector<double>>()[1] + 0.002;
  g->resetStatistics();
  g->setValue("lines.lines", lines);
  g->get<graph::ObjectPtr>("skin.mesh");
  const auto computed = g->computedNodes();
  for (const char* n : {"lines", "region", "remesh", "merge", "driver", "solver", "deformer", "skin"})
    EXPECT_NE(std::find(computed.begin(), computed.end(), n), computed.end()) << n;
  for (const char* n : {"hand", "pose"}) EXPECT_EQ(std::find(computed.begin(), computed.end(), n), computed.end()) << n;
  const int group = set->set.group_of_line[edited];
  EXPECT_EQ(g->get<std::vector<graph::Int>>("region.rebuiltGroups"), std::vector<graph::Int>{group});
  EXPECT_EQ(g->get<std::vector<graph::Int>>("remesh.rebuiltGroups"), std::vector<graph::Int>{group});

  lines[edited].erase("parentJoint");
  g->setValue("lines.lines", lines);
  EXPECT_THROW_WITH(g->get<graph::ObjectPtr>("skin.mesh"), graph::ComputeError, "thumb-ip", "parentJoint");
}

}  // namespace
}  // namespace furrow::nodes
