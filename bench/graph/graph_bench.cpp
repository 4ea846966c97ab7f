// Graph overhead: a clean pull, dirty propagation through a 1,000-node chain, and a full chain
// recompute against calling the same function directly (reported as the counter "ratio").
#include "test_nodes.h"

#include <benchmark/benchmark.h>

#include <chrono>

namespace {
using namespace furrow::graph;
using testing::testRegistry;

std::unique_ptr<Graph> makeChain(int length) {
  auto g = std::make_unique<Graph>(testRegistry());
  g->addNode("add", "n0");
  for (int i = 1; i < length; ++i) {
    const std::string name = "n" + std::to_string(i);
    g->addNode("add", name);
    g->connect("n" + std::to_string(i - 1) + ".sum", name + ".a");
    g->setValue(name + ".b", 1.0);
  }
  return g;
}

void BM_PullCleanOutput(benchmark::State& state) {
  auto g = makeChain(1000);
  g->get<double>("n999.sum");
  for (auto _ : state) benchmark::DoNotOptimize(g->get<double>("n999.sum"));
}
BENCHMARK(BM_PullCleanOutput);

void BM_DirtyPropagation(benchmark::State& state) {
  const int length = static_cast<int>(state.range(0));
  auto g = makeChain(length);
  double x = 0;
  for (auto _ : state) g->setValue("n0.a", x += 1.0);
  state.counters["plugs_per_s"] = benchmark::Counter(double(length) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DirtyPropagation)->Arg(1000);

// The same work without a graph: the baseline of the ratio.
__attribute__((noinline)) double addDirect(double a, double b) { return a + b; }

void BM_ChainRecomputeVersusDirect(benchmark::State& state) {
  const int length = static_cast<int>(state.range(0));
  auto g = makeChain(length);
  const std::string tail = "n" + std::to_string(length - 1) + ".sum";
  using Clock = std::chrono::steady_clock;
  double graphSeconds = 0, directSeconds = 0, x = 0;
  for (auto _ : state) {
    x += 1.0;
    auto t0 = Clock::now();
    g->setValue("n0.a", x);
    benchmark::DoNotOptimize(g->get<double>(tail));
    auto t1 = Clock::now();
    double v = addDirect(x, 0.0);
    for (int i = 1; i < length; ++i) v = addDirect(v, 1.0);
    benchmark::DoNotOptimize(v);
    auto t2 = Clock::now();
    graphSeconds += std::chrono::duration<double>(t1 - t0).count();
    directSeconds += std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["graph_ns_per_node"] = 1e9 * graphSeconds / (double(length) * state.iterations());
  state.counters["direct_ns_per_node"] = 1e9 * directSeconds / (double(length) * state.iterations());
  state.counters["ratio"] = graphSeconds / directSeconds;
}
BENCHMARK(BM_ChainRecomputeVersusDirect)->Arg(1000);

}  // namespace

BENCHMARK_MAIN();
