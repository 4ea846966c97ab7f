// `furrow eval RIG.json [--pose POSE.json | --frames A:B] --out FILE`: evaluates the rig's posed,
// wrinkled mesh headlessly and writes it. A frame range goes to one animated glTF (skeleton
// animation + one morph target per line with weights h(t)) or to one OBJ / static glTF per frame
// with a %04d pattern in the name.
#include "cli_common.h"
#include "cli_inputs.h"
#include "cli_registry.h"
#include "frame_loop.h"

#include <furrow/mesh/atomic_file.h>

#include <furrow/nodes/animation_export.h>
#include <furrow/nodes/objects.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>

namespace furrow::cli {
namespace {

namespace fs = std::filesystem;

struct EvalOptions {
  std::string rig, pose, out, output, mode, skinning;
  std::optional<std::string> frames;  // given (possibly empty: refused) or not (frame 0)
  std::optional<double> fps;          // unset: the rig's
  bool stats = false, quiet = false;
};

void setOnNodesOfType(graph::Graph& g, const std::string& type, const std::string& plug, const std::string& value) {
  const std::vector<std::string> nodes = nodesOfType(g, type);
  for (const auto& node : nodes) g.setValue(node + "." + plug, value);
  if (nodes.empty()) throw UsageError("the rig has no node of type '" + type + "' to set '" + plug + "' on");
}

// The file of one frame: the pattern's one %d / %0Nd replaced by the frame number (formatted by
// hand: the pattern is user input and never reaches printf).
std::string framePath(const std::string& pattern, int frame) {
  const auto percent = pattern.find('%');
  if (percent == std::string::npos) return pattern;
  size_t end = percent + 1;
  const bool zeros = end < pattern.size() && pattern[end] == '0';
  size_t width = 0;
  while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end])))
    width = width * 10 + static_cast<size_t>(pattern[end++] - '0');
  if (end >= pattern.size() || pattern[end] != 'd' || width > 16 || pattern.find('%', end) != std::string::npos)
    throw UsageError("--out " + pattern + ": the frame pattern must be one %d or %0Nd (e.g. hand_%04d.obj)");
  std::string number = std::to_string(frame);
  if (number.size() < width) number.insert(number[0] == '-' ? 1 : 0, width - number.size(), zeros ? '0' : ' ');
  return pattern.substr(0, percent) + number + pattern.substr(end + 1);
}

// What an animated glTF needs of a frame: its pose and line depths (writeAnimatedGltf reads the
// rest mesh, pose and deformation only). Keeping this instead of the frame keeps 100,000 frames
// in memory without their posed positions and normals.
PosedMeshPtr slimFrame(const PosedMeshPtr& frame) {
  auto slim = std::make_shared<nodes::PosedMeshObject>();
  slim->rest = frame->rest;
  slim->restMesh = frame->restMesh;
  slim->pose = frame->pose;
  slim->deformation = frame->deformation;
  slim->appliedDepths = frame->appliedDepths;
  return slim;
}

// `file` can be written once its missing folders are created: the nearest existing folder above
// it is a folder, and the file itself (if its folder exists) passes mesh::checkWritableTarget.
void checkOutputFile(const fs::path& file) {
  fs::path folder = file.parent_path();
  while (!folder.empty() && !fs::exists(folder)) folder = folder.parent_path();
  if (!folder.empty() && !fs::is_directory(folder))
    throw mesh::MeshFileError(file.string(), "cannot write: " + folder.string() + " is not a folder");
  if (!file.has_parent_path() || fs::is_directory(file.parent_path())) mesh::checkWritableTarget(file);
}

// Every check that needs no evaluation, so a bad command line fails before any work.
struct EvalPlan {
  FrameRange frames;
  bool animated = false, pattern = false;
};

EvalPlan planEval(const EvalOptions& o) {
  requireInputFile(o.rig, "rig");
  const std::string ext = mesh::lowercaseExtension(o.out);
  if (ext != ".glb" && ext != ".gltf" && ext != ".obj")
    throw UsageError("--out " + o.out + ": the extension must be .glb, .gltf or .obj");
  EvalPlan plan;
  if (o.frames) plan.frames = parseFrameRange(*o.frames);
  plan.pattern = o.out.find('%') != std::string::npos;
  plan.animated = plan.frames.count() > 1 && ext != ".obj" && !plan.pattern;
  if (plan.frames.count() > 1 && !plan.animated && !plan.pattern)
    throw UsageError("--out " + o.out + ": one OBJ per frame needs a frame pattern such as hand_%04d.obj");
  // A bad pattern, or a file that cannot be written (a directory, a device, under a file), fails
  // before any work. A missing folder is not an error: it is created.
  for (int f = plan.frames.first; f <= (plan.pattern ? plan.frames.last : plan.frames.first); ++f)
    checkOutputFile(plan.pattern ? fs::path(framePath(o.out, f)) : fs::path(o.out));
  if (!o.pose.empty()) requireInputFile(o.pose, "--pose");
  if (o.fps && !(*o.fps >= kMinFps && *o.fps <= kMaxFps))
    throw UsageError("--fps " + std::to_string(*o.fps) + ": must be in [" + std::to_string(kMinFps) + ", " +
                     std::to_string(kMaxFps) + "]");
  if (plan.animated && plan.frames.last >= kMaxAnimatedFrame)
    throw UsageError("--frames " + *o.frames + ": an animated glTF keys frames below " + std::to_string(kMaxAnimatedFrame) +
                     " (float key times); write OBJ frames or renumber the range");
  return plan;
}

// Writes `target` through `files` (staged, renamed at commit), its folder created if missing.
void writeStaged(mesh::AtomicFileSet& files, const fs::path& target, const std::function<void(const fs::path&)>& writer) {
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  files.write(target, writer);
}

void runEval(const EvalOptions& o) {
  using Clock = std::chrono::steady_clock;
  const EvalPlan plan = planEval(o);
  const int first = plan.frames.first, last = plan.frames.last, count = plan.frames.count();
  const bool animated = plan.animated;

  auto graph = loadRigOrReport(o.rig);
  const std::string plug = posedMeshPlug(*graph, o.output);
  if (!o.pose.empty()) setOnNodesOfType(*graph, "pose", "file", fs::absolute(o.pose).string());
  if (!o.mode.empty()) setOnNodesOfType(*graph, "wrinkleDeformer", "mode", o.mode);
  if (!o.skinning.empty()) setOnNodesOfType(*graph, "skin", "method", o.skinning);

  // Every file is written to a temporary beside its target and renamed only when all frames are
  // written: a failure at any frame leaves none of them (and no half-written file).
  mesh::AtomicFileSet files;
  FrameLoopOptions loop{first, last, o.fps.value_or(graph->context().fps), !o.quiet};
  std::vector<PosedMeshPtr> frames;     // an animated file needs them all (slim: no positions)
  std::vector<Eigen::VectorXd> depths;  // --stats needs only each line's deepest point (a frame would pin its arrays)
  std::vector<std::string> lineNames;
  std::map<std::string, double> seconds;
  const auto start = Clock::now();
  forEachFrame(
      *graph, plug, loop,
      [&](int f, const PosedMeshPtr& frame) {
        if (o.stats && frame->deformation) {
          if (lineNames.empty()) lineNames = frame->deformation->binding->lineNames;
          depths.push_back(animation::deepestPerLine(frame->deformation->binding->binding, frame->shownDepths()));
        }
        if (animated) {
          frames.push_back(slimFrame(frame));
          return;
        }
        const fs::path file = framePath(o.out, f);
        writeStaged(files, file, [&](const fs::path& staged) { nodes::writePosedMesh(staged, *frame); });
        if (count == 1 && !o.quiet) std::cout << "wrote " << file.string() << " (" << frame->positions.rows() << " vertices)\n";
      },
      &seconds);
  const double evalSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (animated) {
    const auto& d = frames.front()->deformation;
    if (d && d->mode != animation::WrinkleMode::RestSpace)
      std::cerr << "warning: the glTF plays the restSpace wrinkle mode; this rig evaluates "
                << animation::wrinkleModeName(d->mode) << "\n";
    size_t targets = 0;
    writeStaged(files, o.out, [&](const fs::path& staged) { targets = nodes::writeAnimatedGltf(staged, frames, {loop.fps}); });
    files.commit();
    if (!o.quiet)
      std::cout << "wrote " << o.out << " (" << frames.front()->restMesh->vertexCount() << " vertices, " << count << " frames at "
                << loop.fps << " fps, " << targets << " morph targets)\n";
  } else {
    files.commit();
    if (count > 1 && !o.quiet) std::cout << "wrote " << count << " files " << o.out << "\n";
  }
  for (const auto& node : graph->nodeNames())
    for (const auto& w : graph->nodeWarnings(node)) std::cerr << "warning: node '" << node << "': " << w << "\n";
  if (!depths.empty()) {
    std::cout << "line depth h (mm, deepest along the line): frame " << first << " -> frame " << last
              << " (min .. max over the frames)\n";
    for (size_t l = 0; l < lineNames.size(); ++l) {
      const auto at = static_cast<Eigen::Index>(l);
      double lo = depths.front()[at], hi = lo;
      for (const auto& d : depths) {
        lo = std::min(lo, d[at]);
        hi = std::max(hi, d[at]);
      }
      std::cout << "  " << std::left << std::setw(22) << lineNames[l] << std::right << std::fixed << std::setprecision(3)
                << std::setw(8) << 1000 * depths.front()[at] << " ->" << std::setw(7) << 1000 * depths.back()[at] << "  ("
                << 1000 * lo << " .. " << 1000 * hi << ")\n";
    }
  }
  if (o.stats) {
    std::cout << "evaluated " << count << " frame(s) in " << std::fixed << std::setprecision(3) << evalSeconds
              << " s; compute time per node (all frames):\n";
    for (const auto& node : graph->nodeNames())
      std::cout << "  " << std::left << std::setw(12) << node << std::right << std::setw(10) << std::setprecision(3)
                << 1000 * seconds[node] << " ms" << std::setw(10) << std::setprecision(3) << 1000 * seconds[node] / count
                << " ms/frame\n";
  }
}

}  // namespace

void addEvalCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate a rig's posed, wrinkled mesh and write it (glTF or OBJ)");
  auto o = std::make_shared<EvalOptions>();
  cmd->add_option("rig", o->rig, "Rig file (JSON)")->required();
  cmd->add_option("--pose", o->pose, "Pose JSON (single pose or animation) replacing the rig's pose file");
  cmd->add_option("--frames", o->frames,
                  "Frame range A:B (inclusive, frames >= 0, at most " + std::to_string(kMaxFramesPerCommand) +
                      " frames) or one frame; default 0");
  cmd->add_option("--out", o->out, "Output .glb/.gltf (a range: one animated file) or .obj (a range: pattern with %04d)")
      ->required();
  cmd->add_option("--output", o->output, "Plug to evaluate (default: the skin node's mesh)");
  cmd->add_option("--mode", o->mode, "Wrinkle mode on every wrinkleDeformer")
      ->check(CLI::IsMember(animation::wrinkleModeNames()));
  cmd->add_option("--skinning", o->skinning, "Skinning method on every skin node")->check(CLI::IsMember({"lbs", "dqs"}));
  cmd->add_option("--fps", o->fps, "Frames per second of the context (default: the rig's, 24)")->check(decimalNumber());
  cmd->add_flag("--stats", o->stats, "Print compute time per node");
  cmd->add_flag("--quiet", o->quiet, "No progress or summary output");
  cmd->callback([o] { runEval(*o); });
}
FURROW_CLI_COMMAND(addEvalCommand)

}  // namespace furrow::cli
