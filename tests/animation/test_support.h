#pragma once
#include "furrow_test_support.h"
// Shared helpers for the animation tests.

#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/skeleton.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>
#include <vector>

namespace furrow::animation::test {

inline constexpr double kPi = std::numbers::pi;

/// A fresh directory under the system temp dir, named after the running test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("furrow_animation_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(static_cast<long long>(::getpid())));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

inline std::filesystem::path sourceFile(const std::string& relative) {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  return std::filesystem::path(src ? src : ".") / relative;
}

using ::furrow::test_support::sampleHand;

/// A two-joint skeleton: "upper" at the origin, "lower" at (0, 1, 0), both with identity rotation.
inline mesh::Skeleton twoBoneSkeleton() {
  mesh::RestTransform lower;
  lower.translation = Eigen::Vector3d(0, 1, 0);
  return mesh::makeSkeleton({{"upper", -1, {}}, {"lower", 0, lower}});
}

}  // namespace furrow::animation::test
