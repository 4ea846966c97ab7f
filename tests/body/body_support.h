#pragma once
// The sample body (samples/assets/body.glb: Debian's assimp-testmodels BCN_Epileptic.X converted
// by assimp, see samples/README.md). Tests that need it skip when samples/fetch_sample.sh has not
// fetched it.
#include "furrow_test_support.h"

#include <sys/wait.h>

#include <fstream>
#include <iterator>

namespace furrow::body_test {

inline std::filesystem::path sampleBody() { return ::furrow::test_support::sampleHand("body.glb"); }

/// The three glTF meshes of the body in file order: name and vertex count.
struct BodyPart {
  const char* name;
  int vertices;
};
inline constexpr BodyPart kBodyParts[] = {{"Torso", 1170}, {"Head", 1196}, {"Legs", 648}};

/// Runs tools/validate_gltf.sh on `files`: exit code (0 valid, 1 errors, 77 validator missing) and output.
inline std::pair<int, std::string> validateGltf(const std::vector<std::filesystem::path>& files,
                                                const std::filesystem::path& log) {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  std::string cmd = "FURROW_NO_NPX=${FURROW_NO_NPX:-1} '" +
                    (std::filesystem::path(src ? src : ".") / "tools" / "validate_gltf.sh").string() + "'";
  for (const auto& f : files) cmd += " '" + f.string() + "'";
  cmd += " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
}

}  // namespace furrow::body_test

#define FURROW_REQUIRE_SAMPLE_BODY(var)                                \
  const std::filesystem::path var = ::furrow::body_test::sampleBody(); \
  if (var.empty()) GTEST_SKIP() << "samples/assets/body.glb missing: run samples/fetch_sample.sh"
