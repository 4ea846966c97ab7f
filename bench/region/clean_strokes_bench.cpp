// Stroke cleaning: a jittered drawn stroke of N points (as a drawing tool exports it), cleaned
// by the kernel alone and through validateLines (snapping, cleaning, noding, groups). The time
// per point should stay flat from 1,000 to 100,000 points (O(n log n) expected).
#include "furrow/region/clean_strokes.h"
#include "furrow/region/wrinkle_lines.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace furrow::region;
using Eigen::Vector2d;

// A palm-crease-like arc across the chart, N points, jitter +-2e-5 UV (deterministic).
std::vector<Vector2d> jitteredStroke(int n) {
  std::vector<Vector2d> out;
  uint64_t state = 12345;
  auto jitter = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return ((state >> 11) * 0x1.0p-53 - 0.5) * 4e-5;
  };
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / (n - 1);
    out.push_back({0.1 + 0.8 * t + jitter(), 0.5 + 0.2 * std::sin(3.0 * t) + jitter()});
  }
  return out;
}

void BM_CleanStroke(benchmark::State& state) {
  const auto stroke = jitteredStroke(static_cast<int>(state.range(0)));
  size_t kept = 0;
  for (auto _ : state) {
    const CleanedStroke c = cleanStroke(stroke, 0.0004 / 20 / 0.36);  // a0 = 0.0004, sigma = 0.36
    kept = c.points.size();
    benchmark::DoNotOptimize(c.points.data());
  }
  state.counters["kept"] = static_cast<double>(kept);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CleanStroke)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ValidateDrawnStroke(benchmark::State& state) {
  WrinkleLine line;
  line.name = "drawn";
  line.points = jitteredStroke(static_cast<int>(state.range(0)));
  line.a0 = 0.0004;
  line.h0 = 0.0001;
  line.sigma = 0.36;
  for (auto _ : state) {
    const LineSet s = validateLines({line});
    benchmark::DoNotOptimize(s.lines.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ValidateDrawnStroke)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
