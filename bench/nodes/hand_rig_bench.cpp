// Per-frame pose evaluation of a sample rig through the graph (set the context frame, pull
// skin.mesh: pose -> driver -> solver -> deformer -> skin, the fold guard included) against bare
// linear blend skinning of the same merged mesh (the kernel alone, skinning matrices precomputed,
// output buffers reused), interleaved in one loop and timed in thread CPU time. Two rigs:
// samples/hand_rig.json (the fist, frames 0-48) and samples/body_rig.json (body_bend, frames 0-24).
// Counter rig_over_lbs (the hand's goal was <= 1.2 before the fold guard). Skips without the asset.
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

void BM_RigFrameVersusBareLbs(benchmark::State& state, const char* rigFile, const char* asset, int lastFrame) {
  const std::filesystem::path rig = std::filesystem::path(FURROW_SOURCE_DIR "/samples") / rigFile;
  if (!std::filesystem::exists(std::filesystem::path(FURROW_SOURCE_DIR "/samples/assets") / asset)) {
    state.SkipWithError((std::string("samples/assets/") + asset + " missing: run samples/fetch_sample.sh").c_str());
    return;
  }
  auto g = graph::loadRig(rig, nodes::builtinRegistry());
  const auto merged = g->getObject<nodes::MergedMeshObject>("merge.merged");
  const auto skeleton = g->getObject<nodes::SkeletonObject>(meshSourceOf(*g) + ".skeleton");
  const mesh::TriangleMesh& m = merged->merged.mesh;
  std::vector<animation::JointTransforms> skinning;
  for (int f = 0; f <= lastFrame; ++f) {
    setFrame(*g, f);
    skinning.push_back(animation::skinningMatrices(skeleton->skeleton, g->getObject<nodes::PoseObject>("pose.pose")->pose));
  }
  mesh::Positions p;
  mesh::Normals n;
  double lbs = 0, rigTime = 0;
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
    lbs += t1 - t0;
    rigTime += t2 - t1;
    f = (f + 1) % (lastFrame + 1);
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["vertices"] = m.vertexCount();
  state.counters["lbs_us"] = lbs / frames / 1e3;
  state.counters["rig_us"] = rigTime / frames / 1e3;
  state.counters["rig_over_lbs"] = rigTime / lbs;
}

}  // namespace

BENCHMARK_CAPTURE(BM_RigFrameVersusBareLbs, hand, "hand_rig.json", "left.glb", 48)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_RigFrameVersusBareLbs, body, "body_rig.json", "body.glb", 24)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_MAIN();
