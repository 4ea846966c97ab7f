// Pose JSON files: round trips, every error, and sampling (slerp between keys, clamped ends).
#include "furrow/animation/pose_file.h"
#include "furrow/animation/errors.h"
#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/pose_animation.h"
#include "test_support.h"

#include <cmath>

using namespace furrow;
using namespace furrow::animation;
using test::kPi;

namespace {

const mesh::Skeleton& skeleton() {
  static const mesh::Skeleton s = mesh::makeProceduralFinger().skeleton;  // finger_0 .. finger_2
  return s;
}

Eigen::Quaterniond axisAngle(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

PoseAnimation threeKeys() {
  PoseAnimation a;
  a.fps = 30;
  for (int k = 0; k < 3; ++k) {
    PoseKey key{10.0 * k, restPose(skeleton())};
    key.pose.joints[1].rotation = axisAngle(0.5 * k, Eigen::Vector3d(1, 0.3, 0));
    if (k != 1) key.pose.joints[2].translation = Eigen::Vector3d(0.1 * k, 1.0 / 3.0, -0.2);
    a.keys.push_back(key);
  }
  return a;
}

std::string errorOf(const std::string& json) {
  test::TempDir dir;
  test::writeText(dir / "pose.json", json);
  try {
    readPoseAnimation(dir / "pose.json", skeleton());
  } catch (const PoseFileError& e) {
    EXPECT_NE(std::string(e.what()).find("pose.json"), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for " << json;
  return {};
}

}  // namespace

TEST(PoseFile, SinglePoseRoundTripIsExact) {
  test::TempDir dir;
  Pose pose = restPose(skeleton());
  pose.joints[0].rotation = axisAngle(0.1234567890123, Eigen::Vector3d(1, 2, 3));
  pose.joints[2].translation = Eigen::Vector3d(0.1, -1.0 / 3.0, 1e-9);
  writePose(dir / "p.json", pose, skeleton());
  const Pose back = readPose(dir / "p.json", skeleton());
  ASSERT_EQ(back.joints.size(), 3u);
  ASSERT_TRUE(back.joints[0].rotation);
  EXPECT_EQ(back.joints[0].rotation->coeffs(), pose.joints[0].rotation->coeffs());
  EXPECT_FALSE(back.joints[0].translation);
  EXPECT_FALSE(back.joints[1].rotation || back.joints[1].translation);
  EXPECT_EQ(*back.joints[2].translation, *pose.joints[2].translation);
  // readPoseAnimation takes a single pose too, as one key at frame 0.
  const PoseAnimation a = readPoseAnimation(dir / "p.json", skeleton());
  ASSERT_EQ(a.keys.size(), 1u);
  EXPECT_EQ(a.keys[0].frame, 0.0);
}

TEST(PoseFile, AnimationRoundTripIsExactAndDeterministic) {
  test::TempDir dir;
  const PoseAnimation a = threeKeys();
  writePoseAnimation(dir / "a.json", a, skeleton());
  const PoseAnimation b = readPoseAnimation(dir / "a.json", skeleton());
  EXPECT_EQ(b.fps, 30.0);
  ASSERT_EQ(b.keys.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(b.keys[k].frame, a.keys[k].frame);
    EXPECT_EQ(b.keys[k].pose.joints[1].rotation->coeffs(), a.keys[k].pose.joints[1].rotation->coeffs());
    EXPECT_EQ(b.keys[k].pose.joints[2].translation.has_value(), k != 1);
    if (k != 1) { EXPECT_EQ(*b.keys[k].pose.joints[2].translation, *a.keys[k].pose.joints[2].translation); }
  }
  writePoseAnimation(dir / "b.json", b, skeleton());
  std::ifstream f1(dir / "a.json"), f2(dir / "b.json");
  const std::string s1((std::istreambuf_iterator<char>(f1)), {}), s2((std::istreambuf_iterator<char>(f2)), {});
  EXPECT_EQ(s1, s2);
  EXPECT_THROW_WITH(readPose(dir / "a.json", skeleton()), PoseFileError, "is an animation");
}

TEST(PoseFile, EveryErrorNamesTheFileKeyAndJoint) {
  EXPECT_THROW_WITH(readPoseAnimation("/nonexistent/pose.json", skeleton()), PoseFileError, "/nonexistent/pose.json",
                    "cannot open");
  EXPECT_NE(errorOf("{\"format\": 1, \"joints\": {").find("malformed JSON"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("JSON object"), std::string::npos);
  EXPECT_NE(errorOf("{\"joints\": {}}").find("missing field \"format\""), std::string::npos);
  EXPECT_NE(errorOf("{\"format\": 2, \"joints\": {}}").find("unsupported format 2"), std::string::npos);
  EXPECT_NE(errorOf("{\"format\": 1}").find("needs \"joints\""), std::string::npos);
  EXPECT_NE(errorOf("{\"format\": 1, \"joints\": {}, \"keys\": []}").find("both"), std::string::npos);
  EXPECT_NE(errorOf("{\"format\": 1, \"joints\": {}, \"extra\": 1}").find("unknown field 'extra'"), std::string::npos);
  const std::string unknown = errorOf(R"({"format": 1, "fps": 24, "keys": [{"frame": 0, "joints": {}},
      {"frame": 12, "joints": {"finger_9": {"rotation": [0, 0, 0, 1]}}}]})");
  for (const char* part : {"keys[1]", "frame 12", "unknown joint 'finger_9'"})
    EXPECT_NE(unknown.find(part), std::string::npos) << unknown;
  const std::string non_unit =
      errorOf(R"({"format": 1, "keys": [{"frame": 3, "joints": {"finger_1": {"rotation": [0, 0, 0, 2]}}}]})");
  for (const char* part : {"keys[0]", "joint 'finger_1'", "rotation", "unit", "|q| = 2"})
    EXPECT_NE(non_unit.find(part), std::string::npos) << non_unit;
  const std::string nan = errorOf(R"({"format": 1, "joints": {"finger_2": {"rotation": [0, null, 0, 1]}}})");
  for (const char* part : {"joint 'finger_2'", "rotation[1]", "number"}) EXPECT_NE(nan.find(part), std::string::npos) << nan;
  const std::string inf = errorOf(R"({"format": 1, "joints": {"finger_2": {"translation": [0, 1e999, 0]}}})");
  EXPECT_NE(inf.find("number overflow"), std::string::npos) << inf;  // out of double range
  const std::string short_t = errorOf(R"({"format": 1, "joints": {"finger_0": {"translation": [0, 1]}}})");
  for (const char* part : {"joint 'finger_0'", "translation", "3 numbers"})
    EXPECT_NE(short_t.find(part), std::string::npos) << short_t;
  EXPECT_NE(errorOf(R"({"format": 1, "joints": {"finger_0": {"rotaton": [0, 0, 0, 1]}}})").find("unknown field 'rotaton'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"format": 1, "joints": {"finger_0": 5}})").find("joint 'finger_0'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"format": 1, "fps": 0, "keys": [{"frame": 0, "joints": {}}]})").find("fps"), std::string::npos);
  EXPECT_NE(errorOf(R"({"format": 1, "keys": []})").find("non-empty"), std::string::npos);
  EXPECT_NE(errorOf(R"({"format": 1, "keys": [{"joints": {}}]})").find("missing field \"frame\""), std::string::npos);
  EXPECT_NE(errorOf(R"({"format": 1, "keys": [{"frame": 0}]})").find("missing field \"joints\""), std::string::npos);
  const std::string order = errorOf(R"({"format": 1, "keys": [{"frame": 5, "joints": {}}, {"frame": 5, "joints": {}}]})");
  for (const char* part : {"keys[1]", "strictly increasing"}) EXPECT_NE(order.find(part), std::string::npos) << order;
}

TEST(PoseFile, QuaternionsTypedWithFewDigitsLoadNormalised) {
  test::TempDir dir;
  test::writeText(dir / "p.json", R"({"format": 1, "joints": {"finger_1": {"rotation": [0.7071, 0, 0, 0.7071]}}})");
  const Pose p = readPose(dir / "p.json", skeleton());
  EXPECT_NEAR(p.joints[1].rotation->norm(), 1.0, 1e-15);
  PoseFileOptions strict;
  strict.unit_tolerance = 1e-6;
  EXPECT_THROW_WITH(readPose(dir / "p.json", skeleton(), strict), PoseFileError, "unit");
}

TEST(PoseAnimation, SamplingSlerpsBetweenKeysAndClampsAtTheEnds) {
  const PoseAnimation a = threeKeys();
  const Eigen::Vector3d axis(1, 0.3, 0);
  for (int k = 0; k < 3; ++k) {  // at a key: the key's value exactly
    const Pose p = samplePoseAnimation(a, 10.0 * k);
    EXPECT_EQ(p.joints[1].rotation->coeffs(), a.keys[static_cast<size_t>(k)].pose.joints[1].rotation->coeffs());
  }
  // Between keys: the rotation angle grows linearly (slerp), about the same axis.
  for (double f : {2.5, 5.0, 13.0, 19.0}) {
    const Pose p = samplePoseAnimation(a, f);
    EXPECT_LT(p.joints[1].rotation->angularDistance(axisAngle(0.05 * f, axis)), 1e-12) << f;
    EXPECT_NEAR(p.joints[1].rotation->norm(), 1.0, 1e-15);
  }
  // Clamped: before the first and after the last key.
  EXPECT_EQ(samplePoseAnimation(a, -7).joints[1].rotation->coeffs(), a.keys[0].pose.joints[1].rotation->coeffs());
  EXPECT_EQ(samplePoseAnimation(a, 99).joints[1].rotation->coeffs(), a.keys[2].pose.joints[1].rotation->coeffs());
  // Joint 2's translation is keyed at frames 0 and 20 only: lerp across the key that lacks it.
  EXPECT_LT((*samplePoseAnimation(a, 5).joints[2].translation - Eigen::Vector3d(0.05, 1.0 / 3.0, -0.2)).norm(), 1e-15);
  EXPECT_FALSE(samplePoseAnimation(a, 5).joints[0].rotation);  // never keyed: rest
  // Time in seconds: frame = t * fps.
  EXPECT_LT(samplePoseAnimationAtTime(a, 0.5).joints[1].rotation->angularDistance(axisAngle(0.75, axis)), 1e-12);
  EXPECT_THROW(samplePoseAnimation(a, NAN), InvalidPoseInput);
}

TEST(PoseAnimation, SlerpTakesTheShortPathAcrossTheQuaternionSign) {
  PoseAnimation a;
  a.keys.push_back({0, restPose(skeleton())});
  a.keys.push_back({1, restPose(skeleton())});
  a.keys[0].pose.joints[0].rotation = axisAngle(0.2, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond far = axisAngle(0.6, Eigen::Vector3d::UnitZ());
  a.keys[1].pose.joints[0].rotation = Eigen::Quaterniond(-far.w(), -far.x(), -far.y(), -far.z());  // same rotation
  EXPECT_LT(samplePoseAnimation(a, 0.5).joints[0].rotation->angularDistance(axisAngle(0.4, Eigen::Vector3d::UnitZ())), 1e-12);
}

TEST(PoseAnimation, GltfFormSamplesLikeThePoseAnimation) {
  const PoseAnimation a = threeKeys();
  const mesh::Animation gltf = toGltfAnimation(a, "bend");
  ASSERT_EQ(gltf.joint_tracks.size(), 2u);  // joint 1 rotation, joint 2 translation
  EXPECT_EQ(gltf.joint_tracks[0].times, (std::vector<double>{0.0, 10.0 / 30, 20.0 / 30}));
  EXPECT_EQ(gltf.joint_tracks[1].times.size(), 2u);
  for (double t : {-1.0, 0.0, 0.1, 0.3333, 0.5, 0.6666, 2.0}) {
    const Pose p = sampleGltfAnimation(gltf, skeleton(), t), q = samplePoseAnimationAtTime(a, t);
    EXPECT_LT(p.joints[1].rotation->angularDistance(*q.joints[1].rotation), 1e-12) << t;
    EXPECT_LT((*p.joints[2].translation - *q.joints[2].translation).norm(), 1e-15) << t;
  }
  mesh::Animation bad = gltf;
  bad.joint_tracks[0].path = mesh::JointTrack::Path::Scale;
  EXPECT_THROW_WITH(sampleGltfAnimation(bad, skeleton(), 0), InvalidPoseInput, "scale", "finger_1");
  bad = gltf;
  bad.joint_tracks[1].joint = 7;
  EXPECT_THROW_WITH(sampleGltfAnimation(bad, skeleton(), 0), InvalidPoseInput, "track 1", "joint index 7");
  bad = gltf;
  bad.joint_tracks[0].interpolation = mesh::Interpolation::Step;
  EXPECT_EQ(sampleGltfAnimation(bad, skeleton(), 0.5).joints[1].rotation->coeffs(), a.keys[1].pose.joints[1].rotation->coeffs());
}

TEST(PoseAnimation, ValidationNamesKeyAndJoint) {
  PoseAnimation a = threeKeys();
  a.keys[2].pose.joints[1].rotation = Eigen::Quaterniond(NAN, 0, 0, 0);
  EXPECT_THROW_WITH(validatePoseAnimation(a, skeleton()), InvalidPoseInput, "key 2", "finger_1", "unit quaternion");
  a = threeKeys();
  a.keys[1].frame = 0;
  EXPECT_THROW_WITH(validatePoseAnimation(a, skeleton()), InvalidPoseInput, "key 1", "increasing");
  test::TempDir dir;
  EXPECT_THROW(writePoseAnimation(dir / "x.json", a, skeleton()), InvalidPoseInput);
  EXPECT_THROW_WITH(requireJoint(skeleton(), "thumb", "rig"), InvalidPoseInput, "rig: unknown joint 'thumb'");
}
