#pragma once
#include "furrow_test_support.h"
// Shared helpers for the animation tests.

#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/skeleton.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace furrow::animation::test {

inline constexpr double kPi = std::numbers::pi;

using ::furrow::test_support::TempDir;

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
