// `furrow demo`: evaluates the bundled sample rig (the WebXR hand with palm and finger creases)
// and writes what it computed: the region picture and data, and each line's depth over a bend.
#include "cli_common.h"
#include "cli_registry.h"

#include <furrow/mesh/write_mesh.h>
#include <furrow/nodes/objects.h>
#include <furrow/profile/solve_profile.h>
#include <furrow/region/region_io.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>

namespace furrow::cli {
namespace {

namespace fs = std::filesystem;

std::string defaultRig() {
  if (const char* env = std::getenv("FURROW_SAMPLE_RIG")) return env;
  return (fs::path(FURROW_SOURCE_DIR) / "samples" / "hand_rig.json").string();
}

void writeText(const fs::path& file, const std::string& text, std::vector<fs::path>& written) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  written.push_back(file);
}

void runDemo(const std::string& rigFile, const fs::path& outDir) {
  using Clock = std::chrono::steady_clock;
  if (!fs::exists(rigFile)) throw UsageError(rigFile + ": no such rig file");
  fs::create_directories(outDir);
  std::vector<fs::path> written;
  std::cout << "furrow demo: rig " << rigFile << "\n";
  auto graph = loadRigOrReport(rigFile);
  const auto start = Clock::now();
  const auto merged = graph->getObject<nodes::MergedMeshObject>("merge.merged");
  const auto meshes = graph->getObject<nodes::RegionMeshesObject>("remesh.regionMeshes");
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const auto base = graph->getObject<nodes::MeshObject>("hand.mesh");
  const auto& lines = meshes->regions->lines->set;
  std::cout << "  base mesh: " << base->summary() << "\n  " << meshes->regions->lines->summary() << "\n  "
            << meshes->regions->summary() << "\n  " << meshes->summary() << "\n  " << merged->summary()
            << "\n  evaluated in " << std::fixed
            << std::setprecision(3) << seconds << " s:";
  for (const auto& node : graph->nodeNames()) {
    std::cout << " " << node << " " << std::setprecision(3) << graph->statistics(node).seconds << " s;";
  }
  std::cout << "\n";
  for (const auto& node : graph->nodeNames()) {
    for (const auto& w : graph->nodeWarnings(node)) std::cout << "  warning: " << node << ": " << w << "\n";
  }

  std::vector<region::Region> regions;
  std::vector<region::RegionMesh> regionMeshes;
  for (size_t g = 0; g < meshes->meshes.size(); ++g) {
    regions.push_back(*meshes->regions->groups[g].region);
    regionMeshes.push_back(*meshes->meshes[g]);
  }
  const region::UvLayout layout = uvLayoutOf(base->mesh);
  {
    std::ofstream svg(outDir / "region.svg");
    region::writeRegionSvg(svg, lines, regions, regionMeshes, &layout);
    if (!svg) throw std::runtime_error((outDir / "region.svg").string() + ": cannot write");
    written.push_back(outDir / "region.svg");
  }
  const auto skeleton = graph->getObject<nodes::SkeletonObject>("hand.skeleton");
  mesh::writeGltf(outDir / "hand_merged.glb", merged->merged.mesh, skeleton ? &skeleton->skeleton : nullptr);
  written.push_back(outDir / "hand_merged.glb");
  writeText(outDir / "region.json", region::regionResultJson(lines, regions, regionMeshes).dump(1) + "\n", written);

  // Depth over a bend of each line's joint (paper Eq. 7 read as S = (pi - theta) / pi on the
  // flexion side), with the gain and depth limit a hand rig wants (paper-notes section 8).
  profile::ProfileSolveOptions options;
  options.gain = 0.25;
  graph::Json table = graph::Json::array();
  std::cout << "  crease depth h (mm) at a bend of 0 / 30 / 60 / 90 degrees (exact, gain 0.25, limit 3 h0):\n";
  for (const auto& line : lines.lines) {
    options.depth_limit = profile::DepthLimit{3 * line.h0, 0.5};
    graph::Json row = {{"line", line.name}, {"joint", line.joint}, {"a0", line.a0}, {"h0", line.h0}, {"h", graph::Json::array()}};
    std::cout << "    " << std::left << std::setw(22) << line.name << std::right;
    for (double degrees : {0.0, 30.0, 60.0, 90.0}) {
      const double theta = degrees * std::numbers::pi / 180.0;
      const auto s = profile::solveProfile(line.a0, line.h0, (std::numbers::pi - theta) / std::numbers::pi, options);
      row["h"].push_back(s.depth);
      std::cout << std::setw(8) << std::setprecision(3) << 1000 * s.depth;
    }
    std::cout << "\n";
    table.push_back(row);
  }
  writeText(outDir / "profiles.json", table.dump(1) + "\n", written);
  std::cout << "  wrote:\n";
  for (const auto& f : written) std::cout << "    " << f.string() << " (" << fs::file_size(f) << " bytes)\n";
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "Evaluate the bundled sample rig (the WebXR hand) and write its outputs");
  auto rig = std::make_shared<std::string>(defaultRig());
  auto out = std::make_shared<std::string>("out/demo");
  cmd->add_option("--rig", *rig, "Rig file")->capture_default_str();
  cmd->add_option("--out", *out, "Output folder")->capture_default_str();
  cmd->callback([rig, out] { runDemo(*rig, *out); });
}
FURROW_CLI_COMMAND(addDemoCommand)

}  // namespace furrow::cli
