#pragma once
// Helpers every test suite shares: the sample hand, and checking an exception's message.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace furrow::test_support {

/// The sample hand (samples/assets/<file>), or an empty path if samples/fetch_sample.sh has not
/// been run. The tests run with FURROW_SOURCE_DIR set to the source tree.
inline std::filesystem::path sampleHand(const char* file = "left.glb") {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  const std::filesystem::path p = std::filesystem::path(src ? src : ".") / "samples" / "assets" / file;
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

/// A fresh directory under the system temp dir, named after the running test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("furrow_" + std::string(info->test_suite_name()) + "_" + info->name() +
                                                      "_" + std::to_string(static_cast<long long>(::getpid())));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace furrow::test_support

#define FURROW_REQUIRE_SAMPLE_HAND(var)                                   \
  const std::filesystem::path var = ::furrow::test_support::sampleHand(); \
  if (var.empty()) GTEST_SKIP() << "samples/assets/left.glb missing: run samples/fetch_sample.sh"

/// Expects `statement` to throw E whose what() contains every fragment.
#define EXPECT_THROW_WITH(statement, E, ...)                                    \
  do {                                                                          \
    try {                                                                       \
      statement;                                                                \
      ADD_FAILURE() << "expected " #E " from " #statement;                      \
    } catch (const E& e) {                                                      \
      for (const std::string& fragment : std::vector<std::string>{__VA_ARGS__}) \
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)      \
            << "message '" << e.what() << "' lacks '" << fragment << "'";       \
    }                                                                           \
  } while (0)
