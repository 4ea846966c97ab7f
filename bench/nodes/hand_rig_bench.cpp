// Per-frame pose evaluation of the sample rig through the graph (samples/hand_rig.json: set the
// context frame, pull skin.mesh: pose -> wrinkleDriver -> wrinkleSolver -> wrinkleDeformer ->
// skin) against bare linear blend skinning of the same merged mesh (the kernel alone, skinning
// matrices precomputed, output buffers reused), interleaved in one loop and timed in thread CPU
// time. Counter rig_over_lbs: the goal is <= 1.2. Skips without the sample hand.
#include <furrow/animation/forward_kinematics.h>
#include <furrow/animation/linear_blend_skinning.h>
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "../common/thread_clock.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace furrow;
using bench::threadNanoseconds;

namespace {

void setFrame(graph::Graph& g, int frame) { g.setContext(graph::EvaluationContext::atFrame(frame)); }

void BM_HandRigFrameVersusBareLbs(benchmark::State& state) {
  const std::filesystem::path rig = FURROW_SOURCE_DIR "/samples/hand_rig.json";
  if (!std::filesystem::exists(FURROW_SOURCE_DIR "/samples/assets/left.glb")) {
    state.SkipWithError("samples/assets/left.glb missing: run samples/fetch_sample.sh");
    return;
  }
  auto g = graph::loadRig(rig, nodes::builtinRegistry());
  const auto merged = g->getObject<nodes::MergedMeshObject>("merge.merged");
  const auto skeleton = g->getObject<nodes::SkeletonObject>("hand.skeleton");
  const mesh::TriangleMesh& m = merged->merged.mesh;
  std::vector<animation::JointTransforms> skinning;
  for (int f = 0; f <= 48; ++f) {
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
    f = (f + 1) % 49;
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["vertices"] = m.vertexCount();
  state.counters["lbs_us"] = lbs / frames / 1e3;
  state.counters["rig_us"] = rigTime / frames / 1e3;
  state.counters["rig_over_lbs"] = rigTime / lbs;
}

}  // namespace

BENCHMARK(BM_HandRigFrameVersusBareLbs)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_MAIN();
