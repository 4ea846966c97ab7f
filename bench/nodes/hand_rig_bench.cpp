// Per-frame pose evaluation of a sample rig through the graph (set the context frame, pull
// skin.mesh: pose -> driver -> solver -> deformer -> skin, the fold guard included) against bare
// linear blend skinning of the same merged mesh (the kernel alone, skinning matrices precomputed,
// output buffers reused), interleaved in one loop and timed in thread CPU time. Two rigs:
// samples/hand_rig.json (the fist, frames 0-48) and samples/body_rig.json (body_bend, frames 0-24).
// Counter rig_over_lbs (the hand's goal was <= 1.2 before the fold guard), and rig_over_base_lbs
// against bare LBS of the ORIGINAL mesh (the base mesh the regions were merged into). Each wrinkle
// mode of the hand (the rig's restSpace, skinnedNormal, posedDistance; its anisotropic region
// meshes), the hand with isotropic region meshes (remesh.anisotropic = false) in restSpace and
// posedDistance, the body in restSpace and posedDistance. Skips without the asset.
//
// BM_SampleRigBind: the bind of the sample hand rig (lines -> voronoiRegion -> remesh -> merge, the
// mesh already read) from a freshly loaded graph, with merge.distance = skin (the default, region
// vertices placed on the skin) and = uv (the model before it), interleaved; counters bind_s,
// bind_uv_s and skin_over_uv (the regions issue asked for the bind within 1.5x of its 0.25 s).
#include <furrow/animation/forward_kinematics.h>
#include <furrow/animation/linear_blend_skinning.h>
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "../common/thread_clock.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

using namespace furrow;
using bench::threadNanoseconds;

namespace {

void setFrame(graph::Graph& g, int frame) { g.setContext(graph::EvaluationContext::atFrame(frame)); }

std::string meshSourceOf(const graph::Graph& g) {
  for (const auto& name : g.nodeNames())
    if (g.nodeType(name).name() == "meshSource") return name;
  return "";
}

void BM_RigFrameVersusBareLbs(benchmark::State& state, const char* rigFile, const char* asset, int lastFrame, const char* mode,
                              bool isotropic) {
  const std::filesystem::path rig = std::filesystem::path(FURROW_SOURCE_DIR "/samples") / rigFile;
  if (!std::filesystem::exists(std::filesystem::path(FURROW_SOURCE_DIR "/samples/assets") / asset)) {
    state.SkipWithError((std::string("samples/assets/") + asset + " missing: run samples/fetch_sample.sh").c_str());
    return;
  }
  auto g = graph::loadRig(rig, nodes::builtinRegistry());
  g->setValue("deformer.mode", std::string(mode));
  if (isotropic) g->setValue("remesh.anisotropic", false);
  const auto merged = g->getObject<nodes::MergedMeshObject>("merge.merged");
  const auto skeleton = g->getObject<nodes::SkeletonObject>(meshSourceOf(*g) + ".skeleton");
  const mesh::TriangleMesh& m = merged->merged.mesh;
  const auto base = g->getObject<nodes::MeshObject>(meshSourceOf(*g) + ".mesh");
  std::vector<animation::JointTransforms> skinning;
  for (int f = 0; f <= lastFrame; ++f) {
    setFrame(*g, f);
    skinning.push_back(animation::skinningMatrices(skeleton->skeleton, g->getObject<nodes::PoseObject>("pose.pose")->pose));
  }
  mesh::Positions p, pb;
  mesh::Normals n, nb;
  double lbs = 0, rigTime = 0, baseLbs = 0;
  int f = 0;
  for (auto _ : state) {
    const double t0 = threadNanoseconds();
    animation::linearBlendSkinning(m.positions, m.normals, m.joints, m.weights, skinning[static_cast<size_t>(f)], p, n);
    benchmark::DoNotOptimize(p.data());
    const double t1 = threadNanoseconds();
    setFrame(*g, f);
    const auto posed = g->get<graph::ObjectPtr>("skin.mesh");
    benchmark::DoNotOptimize(posed.get());
    const double t2 = threadNanoseconds();
    const mesh::TriangleMesh& b = base->mesh;
    animation::linearBlendSkinning(b.positions, b.normals, b.joints, b.weights, skinning[static_cast<size_t>(f)], pb, nb);
    benchmark::DoNotOptimize(pb.data());
    const double t3 = threadNanoseconds();
    lbs += t1 - t0;
    rigTime += t2 - t1;
    baseLbs += t3 - t2;
    f = (f + 1) % (lastFrame + 1);
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["vertices"] = m.vertexCount();
  state.counters["lbs_us"] = lbs / frames / 1e3;
  state.counters["rig_us"] = rigTime / frames / 1e3;
  state.counters["rig_over_lbs"] = rigTime / lbs;
  state.counters["rig_over_base_lbs"] = rigTime / baseLbs;
}

// Seconds (thread CPU) to bind a freshly loaded sample hand rig with merge.distance = `distance`.
double bindSeconds(const std::filesystem::path& rig, const char* distance) {
  auto g = graph::loadRig(rig, nodes::builtinRegistry());
  g->setValue("merge.distance", std::string(distance));
  benchmark::DoNotOptimize(g->getObject<nodes::MeshObject>(meshSourceOf(*g) + ".mesh").get());  // the read is not the bind
  const double t0 = threadNanoseconds();
  benchmark::DoNotOptimize(g->getObject<nodes::MergedMeshObject>("merge.merged").get());
  return (threadNanoseconds() - t0) / 1e9;
}

void BM_SampleRigBind(benchmark::State& state) {
  if (!std::filesystem::exists(FURROW_SOURCE_DIR "/samples/assets/left.glb")) {
    state.SkipWithError("samples/assets/left.glb missing: run samples/fetch_sample.sh");
    return;
  }
  const std::filesystem::path rig = FURROW_SOURCE_DIR "/samples/hand_rig.json";
  double skin = 0, uv = 0;
  for (auto _ : state) {
    skin += bindSeconds(rig, "skin");
    uv += bindSeconds(rig, "uv");
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["bind_s"] = skin / n;
  state.counters["bind_uv_s"] = uv / n;
  state.counters["skin_over_uv"] = skin / uv;
}

}  // namespace

BENCHMARK(BM_SampleRigBind)->Unit(benchmark::kMillisecond)->Iterations(5);
// Each rig and wrinkle mode (name, rig, asset, last frame, mode), registered with the same settings.
struct RigFrameCase {
  const char *name, *rig, *asset;
  int lastFrame;
  const char* mode;
  bool isotropic = false;  // remesh.anisotropic = false (the hand rigs mesh anisotropically)
};
const bool kRigFramesRegistered = [] {
  for (const RigFrameCase& c : {RigFrameCase{"hand", "hand_rig.json", "left.glb", 48, "restSpace"},
                                {"hand_skinnedNormal", "hand_rig.json", "left.glb", 48, "skinnedNormal"},
                                {"hand_posedDistance", "hand_rig.json", "left.glb", 48, "posedDistance"},
                                {"body", "body_rig.json", "body.glb", 24, "restSpace"},
                                {"body_posedDistance", "body_rig.json", "body.glb", 24, "posedDistance"},
                                {"hand_isotropic", "hand_rig.json", "left.glb", 48, "restSpace", true},
                                {"hand_posedDistance_isotropic", "hand_rig.json", "left.glb", 48, "posedDistance", true}})
    benchmark::RegisterBenchmark((std::string("BM_RigFrameVersusBareLbs/") + c.name).c_str(), BM_RigFrameVersusBareLbs, c.rig,
                                 c.asset, c.lastFrame, c.mode, c.isotropic)
        ->Unit(benchmark::kMicrosecond)
        ->MinTime(2.0);
  return true;
}();
BENCHMARK_MAIN();
