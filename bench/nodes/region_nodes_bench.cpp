// Incremental region rebuild through the graph: after moving one line of N separate groups,
// wrinkleLines -> voronoiRegion -> remesh recomputes only that group. The counter
// "ratio_to_full" is the incremental time over a full build measured in the same run
// (goal: <= 1.5 / N).
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>

#include <benchmark/benchmark.h>

#include <chrono>

namespace {
using namespace furrow;
using graph::Json;

Json linesForGroups(int groups, double shift) {
  Json lines = Json::array();
  for (int g = 0; g < groups; ++g) {
    const double u = 0.1 + 0.8 * (g % 4) / 3.0, v = 0.15 + 0.7 * (g / 4) / 1.0;
    const double du = g == 0 ? shift : 0.0;
    lines.push_back({{"name", "line" + std::to_string(g)},
                     {"points", {{u - 0.05 + du, v}, {u + du, v + 0.02}, {u + 0.05 + du, v}}},
                     {"a0", 0.004},
                     {"h0", 0.001}});
  }
  return lines;
}

std::unique_ptr<graph::Graph> makeRig(int groups) {
  auto g = std::make_unique<graph::Graph>(nodes::builtinRegistry());
  g->addNode("wrinkleLines", "lines");
  g->addNode("voronoiRegion", "region");
  g->addNode("remesh", "remesh");
  g->connect("lines.lineSet", "region.lineSet");
  g->connect("region.regions", "remesh.regions");
  g->setValue("lines.lines", linesForGroups(groups, 0.0));
  return g;
}

void BM_MoveOneLineVersusFullBuild(benchmark::State& state) {
  const int groups = static_cast<int>(state.range(0));
  using Clock = std::chrono::steady_clock;
  double full = 0, incremental = 0;
  int step = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    auto rig = makeRig(groups);
    benchmark::DoNotOptimize(rig->get<graph::Int>("remesh.triangleCount"));
    auto t1 = Clock::now();
    rig->setValue("lines.lines", linesForGroups(groups, 0.002 * (++step % 5 + 1)));
    benchmark::DoNotOptimize(rig->get<graph::Int>("remesh.triangleCount"));
    auto t2 = Clock::now();
    if (rig->get<std::vector<graph::Int>>("remesh.rebuiltGroups").size() != 1) state.SkipWithError("rebuilt more than one group");
    full += std::chrono::duration<double>(t1 - t0).count();
    incremental += std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["full_ms"] = 1e3 * full / state.iterations();
  state.counters["incremental_ms"] = 1e3 * incremental / state.iterations();
  state.counters["ratio_to_full"] = incremental / full;
  state.counters["goal_ratio"] = 1.5 / groups;
}
BENCHMARK(BM_MoveOneLineVersusFullBuild)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
