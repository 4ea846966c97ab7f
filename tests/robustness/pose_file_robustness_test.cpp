// Pose files: magnitudes that would overflow forward kinematics, numbers out of double range and
// directories are refused naming the file, the joint or the line; a file that failed to write
// leaves nothing behind.
#include <furrow/animation/errors.h>
#include <furrow/animation/pose_file.h>
#include <furrow/mesh/procedural_finger.h>

#include "furrow_test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace furrow::animation {
namespace {

using test_support::TempDir;

std::string errorOfReading(const std::filesystem::path& file, const mesh::Skeleton& skeleton) {
  try {
    readPoseAnimation(file, skeleton);
  } catch (const PoseFileError& e) { return e.what(); }
  return "";
}

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(PoseFileRobustness, AFarTranslationIsRefusedNamingTheJoint) {
  TempDir dir;
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  const std::string joint = finger.skeleton.joints.back().name;
  write(dir / "far.json", R"({"format": 1, "joints": {")" + joint + R"(": {"translation": [1e308, 0, 0]}}})");
  const std::string error = errorOfReading(dir / "far.json", finger.skeleton);
  EXPECT_NE(error.find("far.json: joints: joint '" + joint + "': translation of length 1e+308 exceeds the limit"),
            std::string::npos)
      << error;
  // Within the limit (1e6 times the skeleton's size) a translation is a pose like any other.
  write(dir / "near.json", R"({"format": 1, "joints": {")" + joint + R"(": {"translation": [1000, 0, 0]}}})");
  EXPECT_EQ(errorOfReading(dir / "near.json", finger.skeleton), "");
}

TEST(PoseFileRobustness, ANumberOutOfDoubleRangeGivesItsLine) {
  TempDir dir;
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  write(dir / "overflow.json", "{\"format\": 1,\n \"keys\": [\n {\"frame\": 1e999, \"joints\": {}}]}");
  const std::string error = errorOfReading(dir / "overflow.json", finger.skeleton);
  EXPECT_NE(error.find("overflow.json: line 3: a number is out of range"), std::string::npos) << error;
}

TEST(PoseFileRobustness, ADirectoryIsNamedAsOne) {
  TempDir dir;
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  std::filesystem::create_directories(dir / "pose.json");
  EXPECT_NE(errorOfReading(dir / "pose.json", finger.skeleton).find("pose.json: is a directory"), std::string::npos);
}

TEST(PoseFileRobustness, AFailedWriteLeavesNoFile) {
  TempDir dir;
  const mesh::ProceduralFinger finger = mesh::makeProceduralFinger();
  EXPECT_THROW(writePose(dir / "missing" / "pose.json", restPose(finger.skeleton), finger.skeleton), PoseFileError);
  std::filesystem::create_directories(dir / "folder.json");
  EXPECT_THROW(writePose(dir / "folder.json", restPose(finger.skeleton), finger.skeleton), PoseFileError);
  writePose(dir / "pose.json", restPose(finger.skeleton), finger.skeleton);
  size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) entries += e.path().filename() != "folder.json";
  EXPECT_EQ(entries, 1u);  // pose.json, and no temporary file
  EXPECT_EQ(errorOfReading(dir / "pose.json", finger.skeleton), "");
}

}  // namespace
}  // namespace furrow::animation
