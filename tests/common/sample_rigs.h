#pragma once
// The sample rigs (samples/*.json) loaded through the graph for tests on the real hand, with an
// extra skin node of the merged mesh (to compare the wrinkled output with bare skinning, or to
// apply a frame's wrinkles at rest). The source tree is FURROW_SOURCE_DIR (set by
// tests/CMakeLists.txt), else the working directory. Callers skip without the hand
// (FURROW_REQUIRE_SAMPLE_HAND, furrow_test_support.h).
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace furrow::test_support {

inline std::filesystem::path sampleFile(const std::string& name) {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  return std::filesystem::path(src ? src : ".") / "samples" / name;
}

/// A sample rig "file.json", optionally followed by " node.plug=value" settings (true / false,
/// a number, else a string), e.g. "hand_rig.json remesh.anisotropic=false": the rig as a user
/// would set it in a host, tested without a copy of the rig file.
inline std::unique_ptr<graph::Graph> loadSampleRig(const std::string& spec) {
  std::istringstream words(spec);
  std::string file, setting;
  words >> file;
  auto g = graph::loadRig(sampleFile(file), nodes::builtinRegistry());
  while (words >> setting) {
    const size_t eq = setting.find('=');
    if (eq == std::string::npos) throw std::runtime_error(spec + ": setting '" + setting + "' is not plug=value");
    const std::string plug = setting.substr(0, eq), value = setting.substr(eq + 1);
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (value == "true" || value == "false") g->setValue(plug, value == "true");
    else if (!value.empty() && end && *end == '\0') g->setValue(plug, number);
    else g->setValue(plug, value);
  }
  return g;
}

/// The test-name suffix of a sample rig spec: JointDriver (hand_rig.json), StrainDriver
/// (hand_rig_strain.json), plus Isotropic with remesh.anisotropic=false.
inline std::string sampleRigTestName(const std::string& spec) {
  std::string name = spec.rfind("hand_rig_strain.json", 0) == 0 ? "StrainDriver" : "JointDriver";
  if (spec.find("remesh.anisotropic=false") != std::string::npos) name += "Isotropic";
  return name;
}

/// samples/<rig> (a spec as for loadSampleRig) plus a skin node `skin` of merge.merged posed by the
/// pose node `pose` (the rig's, or a new one at the rest pose if the rig has no node of that name)
/// and, when `deformation` is non-empty, deformed by that plug.
inline std::unique_ptr<graph::Graph> loadWithExtraSkin(const std::string& rig, const std::string& skin, const std::string& pose,
                                                       const std::string& deformation = "") {
  auto g = loadSampleRig(rig);
  const auto names = g->nodeNames();
  // The mesh source by type: the hand rigs call it `hand`, the body rig `body`.
  const auto source =
      std::find_if(names.begin(), names.end(), [&](const std::string& n) { return g->nodeType(n).name() == "meshSource"; });
  if (source == names.end()) throw std::runtime_error(rig + ": no meshSource node");
  const std::string skeleton = *source + ".skeleton";
  if (std::find(names.begin(), names.end(), pose) == names.end()) {
    g->addNode("pose", pose);
    g->connect(skeleton, pose + ".skeleton");
  }
  g->addNode("skin", skin);
  g->connect("merge.merged", skin + ".restMesh");
  g->connect(skeleton, skin + ".skeleton");
  g->connect(pose + ".pose", skin + ".pose");
  if (!deformation.empty()) g->connect(deformation, skin + ".deformation");
  return g;
}

/// The rig plus a `bare` skin node: the rig's merged mesh skinned at the rig's pose without the
/// wrinkle (plug bare.mesh), to compare the wrinkled output (skin.mesh) against.
inline std::unique_ptr<graph::Graph> loadWithBareSkin(const std::string& rig) { return loadWithExtraSkin(rig, "bare", "pose"); }

}  // namespace furrow::test_support
