// samples/poses/body_bend.json on the sample body: elbows and knees bend, brows rise, through the
// skeleton's own hierarchy; the pose formats (local TRS, model space, "rotate") agree.
#include "body_support.h"

#include "furrow/animation/errors.h"
#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/animation/pose_animation.h"
#include "furrow/animation/pose_file.h"
#include "furrow/mesh/read_mesh.h"

#include <nlohmann/json.hpp>

#include <fstream>

using namespace furrow;

namespace {

struct PosedBody {
  mesh::LoadedMesh body;
  animation::PoseAnimation bend;

  PosedBody(const std::filesystem::path& path)
      : body(mesh::readMesh(path)),
        bend(animation::readPoseAnimation(
            std::filesystem::path(std::getenv("FURROW_SOURCE_DIR")) / "samples/poses/body_bend.json", *body.skeleton)) {}
  const mesh::Skeleton& skeleton() const { return *body.skeleton; }
  Eigen::Vector3d origin(const animation::JointTransforms& g, const char* joint) const {
    return g[static_cast<size_t>(skeleton().findJoint(joint))].topRightCorner<3, 1>();
  }
  mesh::Positions skin(const animation::Pose& pose) const {
    mesh::Positions p;
    mesh::Normals n;
    animation::linearBlendSkinning(body.mesh.positions, {}, body.mesh.joints, body.mesh.weights,
                                   animation::skinningMatrices(skeleton(), pose), p, n);
    return p;
  }
  /// Vertices more than half bound to `joint`.
  std::vector<int> boundTo(const char* joint) const {
    const int j = skeleton().findJoint(joint);
    std::vector<int> out;
    for (int v = 0; v < body.mesh.vertexCount(); ++v) {
      double w = 0;
      for (int k = 0; k < 4; ++k) w += body.mesh.joints(v, k) == j ? body.mesh.weights(v, k) : 0;
      if (w > 0.5) out.push_back(v);
    }
    return out;
  }
};

}  // namespace

TEST(BodyPose, ElbowsAndKneesBendAndBrowsRiseThroughTheHierarchy) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  const PosedBody b(path);
  ASSERT_EQ(b.bend.keys.size(), 3u);
  const auto rest = animation::globalJointTransforms(b.skeleton(), animation::restPose(b.skeleton()));
  const auto start = animation::globalJointTransforms(b.skeleton(), animation::samplePoseAnimation(b.bend, 0));
  for (size_t j = 0; j < rest.size(); ++j) EXPECT_TRUE(start[j].isApprox(rest[j], 1e-12)) << b.skeleton().joints[j].name;
  const animation::Pose full = animation::samplePoseAnimation(b.bend, 24);
  const auto bent = animation::globalJointTransforms(b.skeleton(), full);
  for (const char* side : {"Left", "Right"}) {
    const std::string s(side);
    // The elbow stays; the wrist, a child of the forearm, swings 100 degrees forward and up.
    const Eigen::Vector3d elbow = b.origin(rest, ("B_ForeArm_" + s).c_str());
    EXPECT_LT((b.origin(bent, ("B_ForeArm_" + s).c_str()) - elbow).norm(), 1e-12);
    const Eigen::Vector3d before = b.origin(rest, ("B_Hand_" + s).c_str()) - elbow;
    const Eigen::Vector3d after = b.origin(bent, ("B_Hand_" + s).c_str()) - elbow;
    const Eigen::AngleAxisd forward(100 * EIGEN_PI / 180, -Eigen::Vector3d::UnitX());
    EXPECT_LT((after - forward * before).norm(), 1e-12) << side;
    EXPECT_GT(after.z(), 0.2) << side;  // forward
    EXPECT_GT(after.y(), 0.0) << side;  // above the elbow
    // The ankle swings 90 degrees back about the knee; the toe follows it.
    const Eigen::Vector3d knee = b.origin(rest, ("B_Knee_" + s).c_str());
    const Eigen::Vector3d ankle = b.origin(bent, ("B_Ankle_" + s).c_str()) - knee;
    EXPECT_LT(ankle.z(), -0.4) << side;  // behind
    EXPECT_NEAR(ankle.y(), 0.0, 0.05) << side;
    EXPECT_LT(b.origin(bent, ("B_Toe_" + s).c_str()).z(), knee.z() - 0.4) << side;
  }
  // The skin follows: brow vertices rise, the scalp (bound to the neck) stays.
  const mesh::Positions posed = b.skin(full);
  for (const char* brow : {"B_EyeBrow_Left", "B_EyeBrow_Right"}) {
    const auto verts = b.boundTo(brow);
    ASSERT_GE(verts.size(), 3u) << brow;
    for (int v : verts) EXPECT_GT(posed(v, 1) - b.body.mesh.positions(v, 1), 1e-3) << brow << " vertex " << v;
  }
  const auto rest_skin = b.skin(animation::restPose(b.skeleton()));
  for (int v : b.boundTo("B_Neck")) {
    bool neck_only = true;
    for (int k = 0; k < 4; ++k)
      neck_only = neck_only && (b.body.mesh.weights(v, k) == 0 || b.body.mesh.joints(v, k) == b.skeleton().findJoint("B_Neck"));
    if (neck_only) { EXPECT_LT((posed.row(v) - rest_skin.row(v)).norm(), 1e-12) << "vertex " << v; }
  }
}

TEST(BodyPose, LocalModelSpaceAndRotateFormsGiveTheSamePose) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  const PosedBody b(path);
  test_support::TempDir dir;
  const animation::Pose full = animation::samplePoseAnimation(b.bend, 24);
  const auto bent = animation::globalJointTransforms(b.skeleton(), full);
  // The same pose as local TRS (what writePose writes) and as model-space targets of every joint.
  animation::writePose(dir / "local.json", full, b.skeleton());
  nlohmann::json model = {{"format", 1}, {"joints", nlohmann::json::object()}};
  for (int j = 0; j < b.skeleton().jointCount(); ++j) {
    const Eigen::Matrix4d& g = bent[static_cast<size_t>(j)];
    const Eigen::Quaterniond q(Eigen::Matrix3d(
        g.topLeftCorner<3, 3>() * b.skeleton().joints[static_cast<size_t>(j)].rest_local.scale.cwiseInverse().asDiagonal()));
    model["joints"][b.skeleton().joints[static_cast<size_t>(j)].name] = {
        {"space", "model"}, {"rotation", {q.x(), q.y(), q.z(), q.w()}}, {"translation", {g(0, 3), g(1, 3), g(2, 3)}}};
  }
  std::ofstream(dir / "model.json") << model.dump();
  for (const char* file : {"local.json", "model.json"}) {
    const auto g = animation::globalJointTransforms(b.skeleton(), animation::readPose(dir / file, b.skeleton()));
    for (size_t j = 0; j < g.size(); ++j) EXPECT_TRUE(g[j].isApprox(bent[j], 1e-9)) << file << " " << b.skeleton().joints[j].name;
  }
  // "rotate" in the parent frame equals rotateJoint; in model space, the same bend expressed in
  // model axes at rest.
  const int elbow = b.skeleton().findJoint("B_ForeArm_Left");
  animation::Pose by_code = animation::restPose(b.skeleton());
  const Eigen::Vector3d axis_parent(0.3, -0.2, 0.9);
  animation::rotateJoint(by_code, b.skeleton(), elbow, axis_parent, 40 * EIGEN_PI / 180);
  std::ofstream(dir / "rotate.json")
      << nlohmann::json{{"format", 1},
                        {"joints", {{"B_ForeArm_Left", {{"rotate", {{"axis", {0.3, -0.2, 0.9}}, {"degrees", 40}}}}}}}}
             .dump();
  const animation::Pose by_file = animation::readPose(dir / "rotate.json", b.skeleton());
  EXPECT_TRUE(
      by_file.joints[static_cast<size_t>(elbow)].rotation->isApprox(*by_code.joints[static_cast<size_t>(elbow)].rotation, 1e-15));
}

TEST(BodyPose, BadEntriesNameTheKeyJointAndField) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  const mesh::LoadedMesh body = mesh::readMesh(path);
  test_support::TempDir dir;
  const auto attempt = [&](const std::string& joint_entry) {
    std::ofstream(dir / "bad.json") << R"({"format": 1, "keys": [{"frame": 3, "joints": {"B_Knee_Left": )" << joint_entry
                                    << "}}]}";
    return dir / "bad.json";
  };
  EXPECT_THROW_WITH(animation::readPoseAnimation(attempt(R"({"space": "world"})"), *body.skeleton), animation::PoseFileError,
                    "keys[0] (frame 3)", "B_Knee_Left", "space", "\"local\" or \"model\"");
  EXPECT_THROW_WITH(animation::readPoseAnimation(attempt(R"({"rotate": {"axis": [0, 0, 0], "degrees": 5}})"), *body.skeleton),
                    animation::PoseFileError, "B_Knee_Left", "rotate: axis", "zero");
  EXPECT_THROW_WITH(animation::readPoseAnimation(attempt(R"({"rotate": {"axis": [1, 0, 0]}})"), *body.skeleton),
                    animation::PoseFileError, "rotate", "\"degrees\"");
  EXPECT_THROW_WITH(
      animation::readPoseAnimation(attempt(R"({"rotate": {"axis": [1, 0, 0], "degrees": 5, "deg": 1}})"), *body.skeleton),
      animation::PoseFileError, "unknown field 'deg'");
  EXPECT_THROW_WITH(animation::readPoseAnimation(
                        attempt(R"({"rotation": [0, 0, 0, 1], "rotate": {"axis": [1, 0, 0], "degrees": 5}})"), *body.skeleton),
                    animation::PoseFileError, "B_Knee_Left", "not both");
  // A host's overrides (the pose node's 'joints' input) take the space from the node, not per joint.
  EXPECT_THROW_WITH(
      animation::parsePoseJoints(nlohmann::json::parse(R"({"B_Knee_Left": {"space": "model"}})"), *body.skeleton, "node 'pose'"),
      animation::PoseFileError, "node 'pose'", "unknown field 'space'");
}
