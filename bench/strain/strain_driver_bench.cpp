// One frame of the sample rig (the fist of samples/poses/fist.json) four ways, interleaved in one
// loop and timed in thread CPU time: samples/hand_rig.json with its wrinkleDriver (joint: one S
// per line, depth per station after the junction blend), samples/hand_rig_strain.json (strain: a
// second skin node skins the base mesh, strainDriver measures S along the lines, wrinkleSolver
// solves every depth station), the joint rig with the skin node's fold guard off, and bare
// skinning of the merged mesh (a skin node without deformation). Each way is its own graph, so no
// way reuses another's pose or skinning.
// Counters: *_us per frame, strain_over_joint, joint_over_bare, strain_over_bare,
// guard_over_unguarded (joint with / without the fold guard), and strain_driver_us: the strain
// way's pose + base-mesh skinning + strainDriver alone.
// Skips without the sample hand.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>

#include "../common/thread_clock.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace furrow;
using bench::threadNanoseconds;

namespace {

void setFrame(graph::Graph& g, int frame) { g.setContext(graph::EvaluationContext::atFrame(frame)); }

std::unique_ptr<graph::Graph> jointRig() {
  return graph::loadRig(FURROW_SOURCE_DIR "/samples/hand_rig.json", nodes::builtinRegistry());
}

std::unique_ptr<graph::Graph> strainRig() {
  return graph::loadRig(FURROW_SOURCE_DIR "/samples/hand_rig_strain.json", nodes::builtinRegistry());
}

std::unique_ptr<graph::Graph> unguardedRig() {
  auto g = jointRig();
  g->setValue("skin.foldGuard", false);
  return g;
}

std::unique_ptr<graph::Graph> bareRig() {
  auto g = jointRig();
  g->disconnect("skin.deformation");
  return g;
}

template <class Pull>
double timed(graph::Graph& g, int frame, Pull pull) {
  const double t0 = threadNanoseconds();
  setFrame(g, frame);
  pull(g);
  return threadNanoseconds() - t0;
}

void pullMesh(graph::Graph& g) { benchmark::DoNotOptimize(g.get<graph::ObjectPtr>("skin.mesh").get()); }

void BM_StrainDriverFrameVersusJointDriverVersusBareSkinning(benchmark::State& state) {
  if (!std::filesystem::exists(FURROW_SOURCE_DIR "/samples/assets/left.glb")) {
    state.SkipWithError("samples/assets/left.glb missing: run samples/fetch_sample.sh");
    return;
  }
  auto joint = jointRig(), strain = strainRig(), bare = bareRig(), unguarded = unguardedRig();
  for (auto* g : {joint.get(), strain.get(), bare.get(), unguarded.get()}) pullMesh(*g);  // regions, merge, bindings
  double jointTime = 0, strainTime = 0, bareTime = 0, driverTime = 0, unguardedTime = 0;
  int f = 0;
  for (auto _ : state) {
    jointTime += timed(*joint, f, pullMesh);
    strainTime += timed(*strain, f, [&](graph::Graph& g) {
      const double t0 = threadNanoseconds();
      benchmark::DoNotOptimize(g.get<std::vector<double>>("driver.stationShrink").data());
      driverTime += threadNanoseconds() - t0;
      pullMesh(g);
    });
    bareTime += timed(*bare, f, pullMesh);
    unguardedTime += timed(*unguarded, f, pullMesh);
    f = (f + 1) % 49;
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["joint_us"] = jointTime / frames / 1e3;
  state.counters["strain_us"] = strainTime / frames / 1e3;
  state.counters["bare_us"] = bareTime / frames / 1e3;
  state.counters["strain_driver_us"] = driverTime / frames / 1e3;
  state.counters["strain_over_joint"] = strainTime / jointTime;
  state.counters["joint_over_bare"] = jointTime / bareTime;
  state.counters["strain_over_bare"] = strainTime / bareTime;
  state.counters["guard_over_unguarded"] = jointTime / unguardedTime;
}

}  // namespace

BENCHMARK(BM_StrainDriverFrameVersusJointDriverVersusBareSkinning)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_MAIN();
