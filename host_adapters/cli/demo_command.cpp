// `furrow demo`: evaluates the bundled sample rig (the WebXR hand with palm, finger and knuckle
// wrinkles) and writes what it computed: the region picture and data, the merged mesh, and the
// hand closing to a fist as an animated glTF with each line's depth per frame.
#include "cli_common.h"
#include "cli_inputs.h"
#include "cli_registry.h"
#include "frame_loop.h"

#include <furrow/mesh/atomic_file.h>
#include <furrow/mesh/write_mesh.h>
#include <furrow/nodes/animation_export.h>
#include <furrow/nodes/objects.h>
#include <furrow/region/region_io.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

namespace furrow::cli {
namespace {

namespace fs = std::filesystem;

std::string defaultRig() {
  if (const char* env = std::getenv("FURROW_SAMPLE_RIG")) return env;
  return (fs::path(FURROW_SOURCE_DIR) / "samples" / "hand_rig.json").string();
}

// Every output is staged beside its target and all are renamed into place at the end: a demo
// that fails part way leaves the previous outputs (or none), never a mix.
void writeText(mesh::AtomicFileSet& files, const fs::path& file, const std::string& text) {
  files.write(file, [&](const fs::path& staged) { mesh::writeBytes(staged, text, staged); });
}

using Clock = std::chrono::steady_clock;

// The output files' names, from the rig's and the pose file's names, so demos of two rigs can
// share a folder: hand_rig.json + fist.json -> hand_merged.glb, hand_fist.glb; body_rig.json +
// body_bend.json -> body_merged.glb, body_bend.glb; hand_rig_strain.json -> hand_strain_*.glb.
struct DemoFileNames {
  std::string merged, posed;
};

DemoFileNames demoFileNames(const std::string& rigFile, const std::string& poseFile) {
  std::string rig = fs::path(rigFile).stem().string();
  if (const size_t at = rig.find("_rig"); at != std::string::npos && at > 0 && (at + 4 == rig.size() || rig[at + 4] == '_'))
    rig.erase(at, 4);
  std::string pose = fs::path(poseFile).stem().string();
  if (pose.rfind(rig + "_", 0) == 0 && pose.size() > rig.size() + 1) pose.erase(0, rig.size() + 1);
  if (pose.empty()) pose = "posed";
  return {rig + "_merged.glb", rig + "_" + pose + ".glb"};
}

// The nodes the demo reads, found by type (the sample names them hand, remesh, merge, pose, skin).
struct DemoNodes {
  std::string meshSource, remesh, merge, pose, skin;
};

// The skin node whose posed mesh the demo writes (finalSkinNodes; UsageError naming the rig).
std::string onlyFinalSkinNode(const graph::Graph& graph, const std::string& rigFile) {
  const std::vector<std::string> skins = finalSkinNodes(graph);
  if (skins.size() == 1) return skins.front();
  if (skins.empty()) return onlyNodeOfType(graph, "skin", rigFile);  // its error: no node of that type
  throw UsageError(rigFile + ": the rig has " + std::to_string(skins.size()) +
                   " nodes of type 'skin' whose mesh no node reads (" + joinedNames(skins) +
                   "); which one is the output is ambiguous");
}

// Each node the demo reads: the rig's only one of its type, and its output skin (UsageError naming
// the rig and type).
DemoNodes findDemoNodes(const graph::Graph& graph, const std::string& rigFile) {
  return {onlyNodeOfType(graph, "meshSource", rigFile), onlyNodeOfType(graph, "remesh", rigFile),
          onlyNodeOfType(graph, "merge", rigFile), onlyNodeOfType(graph, "pose", rigFile), onlyFinalSkinNode(graph, rigFile)};
}

// What the rest pose evaluated to: the rig's objects, the time per node, every node's warnings.
void printEvaluation(const graph::Graph& graph, const nodes::MeshObject& base, const nodes::RegionMeshesObject& meshes,
                     const nodes::MergedMeshObject& merged, double seconds) {
  std::cout << "  base mesh: " << base.summary() << "\n  " << meshes.regions->lines->summary() << "\n  "
            << meshes.regions->summary() << "\n  " << meshes.summary() << "\n  " << merged.summary() << "\n  evaluated in "
            << std::fixed << std::setprecision(3) << seconds << " s:";
  for (const auto& node : graph.nodeNames()) {
    std::cout << " " << node << " " << std::setprecision(3) << graph.statistics(node).seconds << " s;";
  }
  std::cout << "\n";
  for (const auto& node : graph.nodeNames()) {
    for (const auto& w : graph.nodeWarnings(node)) std::cout << "  warning: " << node << ": " << w << "\n";
  }
}

// Stages region.svg (over the base mesh's UV layout), the merged mesh and region.json.
void stageRestOutputs(mesh::AtomicFileSet& files, const fs::path& outDir, const std::string& mergedFile,
                      const nodes::MeshObject& base, const nodes::RegionMeshesObject& meshes,
                      const nodes::MergedMeshObject& merged, const nodes::SkeletonObject* skeleton) {
  const auto& lines = meshes.regions->lines->set;
  std::vector<region::Region> regions;
  std::vector<region::RegionMesh> regionMeshes;
  for (size_t g = 0; g < meshes.meshes.size(); ++g) {
    regions.push_back(*meshes.regions->groups[g].region);
    regionMeshes.push_back(*meshes.meshes[g]);
  }
  const region::UvLayout layout = uvLayoutOf(base.mesh);
  {
    std::ostringstream svg;
    region::writeRegionSvg(svg, lines, regions, regionMeshes, &layout);
    writeText(files, outDir / "region.svg", svg.str());
  }
  files.write(outDir / mergedFile, [&](const fs::path& staged) {
    mesh::writeGltf(staged, merged.merged.mesh, skeleton ? &skeleton->skeleton : nullptr);
  });
  writeText(files, outDir / "region.json", region::regionResultJson(lines, regions, regionMeshes).dump(1) + "\n");
}

// The pose animation: frames of the rig's pose file, evaluated through pose -> driver -> solver
// -> deformer -> skin; the range is checked (UsageError) before any work, the timing printed.
std::vector<PosedMeshPtr> poseFrames(graph::Graph& graph, const DemoNodes& n) {
  const std::string plug = n.skin + ".mesh";
  // The range is checked as doubles, before any conversion to int (a pose file may say 1e300).
  const double firstFrame = std::floor(graph.get<double>(n.pose + ".firstFrame"));
  const double lastFrame = std::ceil(graph.get<double>(n.pose + ".lastFrame"));
  if (!(lastFrame - firstFrame + 1 <= static_cast<double>(kMaxFramesPerCommand)) || std::abs(firstFrame) > 1e9)
    throw UsageError("the pose file's frames " + std::to_string(firstFrame) + " .. " + std::to_string(lastFrame) +
                     " are out of range or more than one command evaluates (" + std::to_string(kMaxFramesPerCommand) +
                     " frames)");
  const int first = static_cast<int>(firstFrame), last = static_cast<int>(lastFrame);
  std::cout << "  posing frames " << first << ".." << last << " (" << graph.get<std::string>(n.pose + ".file") << "):\n";
  std::vector<PosedMeshPtr> frames;
  const auto poseStart = Clock::now();
  forEachFrame(graph, plug, {first, last, graph.context().fps, true}, [&](int, const PosedMeshPtr& f) { frames.push_back(f); });
  const double poseSeconds = std::chrono::duration<double>(Clock::now() - poseStart).count();
  std::cout << "  " << frames.size() << " frames in " << std::setprecision(3) << poseSeconds << " s (" << std::setprecision(2)
            << 1000 * poseSeconds / static_cast<double>(frames.size()) << " ms per frame)\n";
  return frames;
}

// depths.json: per line its depth stations' arc lengths, then per frame per line the depth at each.
graph::Json depthsJson(double fps, const region::LineStations& stations, const std::vector<PosedMeshPtr>& frames) {
  const auto& names = frames.front()->deformation->binding->lineNames;
  const auto& binding = frames.front()->deformation->binding->binding;
  graph::Json depths = {{"fps", fps}, {"lines", names}, {"stationArc", stations.arc}, {"frames", graph::Json::array()}};
  for (const auto& f : frames) {
    graph::Json row = graph::Json::array();
    for (size_t l = 0; l < names.size(); ++l) {
      graph::Json along = graph::Json::array();
      for (int e = 0; e < binding.depthCount(); ++e)
        if (binding.depth_line[static_cast<size_t>(e)] == static_cast<int>(l)) along.push_back(f->shownDepths()[e]);
      row.push_back(std::move(along));
    }
    depths["frames"].push_back({{"frame", f->pose->frame}, {"depth", row}});
  }
  return depths;
}

// The deepest point of each line (its depth varies along it with a strain driver and near
// junctions), in mm, at five frames from the first to the last.
void printDepthTable(const std::vector<PosedMeshPtr>& frames) {
  const auto& names = frames.front()->deformation->binding->lineNames;
  const auto& binding = frames.front()->deformation->binding->binding;
  auto deepest = [&](const PosedMeshPtr& f, size_t l) {
    return animation::deepestPerLine(binding, f->shownDepths())[static_cast<Eigen::Index>(l)];
  };
  std::cout << "  line depth h (mm, deepest along the line, as the mesh shows it) at frames";
  const std::vector<size_t> shown{0, frames.size() / 4, frames.size() / 2, 3 * frames.size() / 4, frames.size() - 1};
  for (size_t k : shown) std::cout << std::setw(8) << static_cast<int>(frames[k]->pose->frame);
  std::cout << std::fixed << "\n";
  for (size_t l = 0; l < names.size(); ++l) {
    std::cout << "    " << std::left << std::setw(22) << names[l] << std::right;
    for (size_t k : shown) std::cout << std::setw(8) << std::setprecision(3) << 1000 * deepest(frames[k], l);
    std::cout << "\n";
  }
}

void runDemo(const std::string& rigFile, const fs::path& outDir) {
  requireInputFile(rigFile, "--rig");
  mesh::AtomicFileSet files;
  std::cout << "furrow demo: rig " << rigFile << "\n";
  auto graph = loadRigOrReport(rigFile);
  const DemoNodes n = findDemoNodes(*graph, rigFile);
  const auto start = Clock::now();
  const auto merged = graph->getObject<nodes::MergedMeshObject>(n.merge + ".merged");
  const auto meshes = graph->getObject<nodes::RegionMeshesObject>(n.remesh + ".regionMeshes");
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const auto base = graph->getObject<nodes::MeshObject>(n.meshSource + ".mesh");
  printEvaluation(*graph, *base, *meshes, *merged, seconds);
  const auto skeleton = graph->getObject<nodes::SkeletonObject>(n.meshSource + ".skeleton");
  const DemoFileNames names = demoFileNames(rigFile, graph->get<std::string>(n.pose + ".file"));
  fs::create_directories(outDir);  // only once the rig has evaluated: a refused rig leaves nothing
  stageRestOutputs(files, outDir, names.merged, *base, *meshes, *merged, skeleton.get());

  const std::vector<PosedMeshPtr> frames = poseFrames(*graph, n);
  writeText(files, outDir / "depths.json",
            depthsJson(graph->context().fps, meshes->regions->lines->stations, frames).dump(1) + "\n");
  files.write(outDir / names.posed,
              [&](const fs::path& staged) { nodes::writeAnimatedGltf(staged, frames, {graph->context().fps}); });
  files.commit();
  printDepthTable(frames);
  std::cout << "  wrote:\n";
  for (const auto& f : files.targets()) std::cout << "    " << f.string() << " (" << fs::file_size(f) << " bytes)\n";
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
