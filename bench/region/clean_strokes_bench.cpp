// Stroke cleaning: a jittered drawn stroke of N points (as a drawing tool exports it), cleaned
// by the kernel alone and through validateLines (snapping, cleaning, noding, groups). The time
// per point should stay flat from 1,000 to 100,000 points (O(n log n) expected).
#include "drawn_stroke.h"
#include "furrow/region/clean_strokes.h"
#include "furrow/region/wrinkle_lines.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace furrow::region;
using Eigen::Vector2d;

void BM_CleanStroke(benchmark::State& state) {
  const auto stroke = furrow::bench::jitteredStroke(static_cast<int>(state.range(0)));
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
  line.points = furrow::bench::jitteredStroke(static_cast<int>(state.range(0)));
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
