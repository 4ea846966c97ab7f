#pragma once
// Shared helpers for the mesh tests: a per-test temporary directory and file utilities.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>
#include <string>
#include <vector>

namespace furrow::mesh::test {

/// A fresh directory under the system temp dir, named after the running test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("furrow_mesh_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(static_cast<long long>(::getpid())));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::vector<unsigned char> readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& p, const std::vector<unsigned char>& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The sample hand, or an empty path if samples/fetch_sample.sh has not been run.
inline std::filesystem::path sampleHand(const char* file = "left.glb") {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  const std::filesystem::path p = std::filesystem::path(src ? src : ".") / "samples" / "assets" / file;
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

#define FURROW_REQUIRE_SAMPLE_HAND(var)                                                            \
  const std::filesystem::path var = ::furrow::mesh::test::sampleHand();                           \
  if (var.empty()) GTEST_SKIP() << "samples/assets/left.glb missing: run samples/fetch_sample.sh"

/// Expects `statement` to throw E whose what() contains every fragment.
#define EXPECT_THROW_WITH(statement, E, ...)                                                       \
  do {                                                                                             \
    try {                                                                                          \
      statement;                                                                                   \
      ADD_FAILURE() << "expected " #E " from " #statement;                                         \
    } catch (const E& e) {                                                                         \
      for (const std::string& fragment : std::vector<std::string>{__VA_ARGS__})                    \
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)                         \
            << "message '" << e.what() << "' lacks '" << fragment << "'";                         \
    }                                                                                              \
  } while (0)

}  // namespace furrow::mesh::test
