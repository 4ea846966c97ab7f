// Region + remesh cost against the number of segments, and rebuilding one group out of N.
#include "drawn_stroke.h"
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"
#include "furrow/region/wrinkle_lines.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace furrow::region;
using Eigen::Vector2d;

// Wavy rows of `per_row` segments (each 5 a long), rows far enough apart to be separate groups.
std::vector<WrinkleLine> rows(int segments, int per_row, double a = 0.002) {
  std::vector<WrinkleLine> out;
  const double seg = 5.0 * a, gap = 2.0 * (20.0 / 3.0) * a + 4.0 * a;
  for (int r = 0; segments > 0; ++r) {
    const int n = std::min(per_row, segments);
    segments -= n;
    WrinkleLine l;
    l.name = "row" + std::to_string(r);
    l.a0 = a;
    l.h0 = a / 2;
    const double y = 0.05 + gap * r;
    for (int k = 0; k <= n; ++k) l.points.push_back({0.05 + seg * k, y + 0.3 * seg * std::sin(0.7 * k)});
    out.push_back(std::move(l));
  }
  return out;
}

void BM_RegionAndRemesh(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const LineSet set = validateLines(rows(n, 80));
  long triangles = 0;
  for (auto _ : state) {
    triangles = 0;
    for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
      const Region r = buildRegion(set, g);
      triangles += remeshRegion(r).triangles.rows();
    }
    benchmark::DoNotOptimize(triangles);
  }
  state.SetComplexityN(n);
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_RegionAndRemesh)->RangeMultiplier(2)->Range(16, 512)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

// Region + remesh of one long line (one group): the Voronoi diagram and mesher alone.
void BM_OneLineRegionAndRemesh(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  WrinkleLine l;
  l.name = "spiral";
  l.a0 = 0.001;
  l.h0 = 0.0004;
  for (int k = 0; k <= n; ++k) {
    const double t = 0.05 * k;
    l.points.push_back({0.5 + 0.4 * std::cos(t) * (0.2 + 0.8 * k / n), 0.5 + 0.4 * std::sin(t) * (0.2 + 0.8 * k / n)});
  }
  const LineSet set = validateLines({l});
  for (auto _ : state) {
    const Region r = buildRegion(set, 0);
    benchmark::DoNotOptimize(remeshRegion(r).triangles.rows());
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_OneLineRegionAndRemesh)
    ->RangeMultiplier(2)
    ->Range(64, 1024)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

// After moving one line, only its group is rebuilt: cost relative to a full build of N groups.
void BM_RebuildOneOfNGroups(benchmark::State& state) {
  const int groups = static_cast<int>(state.range(0));
  std::vector<WrinkleLine> lines = rows(40 * groups, 40);
  double full = 0.0, one = 0.0;
  for (auto _ : state) {
    using clock = std::chrono::steady_clock;
    auto t0 = clock::now();
    {
      const LineSet set = validateLines(lines);
      for (int g = 0; g < static_cast<int>(set.groups.size()); ++g)
        benchmark::DoNotOptimize(remeshRegion(buildRegion(set, g)).triangles.rows());
    }
    auto t1 = clock::now();
    lines[groups / 2].points[3].y() += 1e-4;  // move one line
    {
      const LineSet set = validateLines(lines);
      const int g = set.group_of_line[groups / 2];
      benchmark::DoNotOptimize(remeshRegion(buildRegion(set, g)).triangles.rows());
    }
    auto t2 = clock::now();
    full += std::chrono::duration<double>(t1 - t0).count();
    one += std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["groups"] = groups;
  state.counters["rebuild_over_full"] = one / full;
  state.counters["goal_1.5/N"] = 1.5 / groups;
}
BENCHMARK(BM_RebuildOneOfNGroups)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace

// A drawn stroke of N jittered points through the whole region stage (validateLines with stroke
// cleaning, region, remesh) against the same curve drawn with 20 clean points, in one run:
// `drawn_over_clean` is the cost a drawing tool's raw export adds (issue 11: under 1 s for 1,000
// and for 100,000 points).
double regionStageSeconds(const WrinkleLine& line, long* vertices) {
  const auto start = std::chrono::steady_clock::now();
  const LineSet set = validateLines({line});
  *vertices = 0;
  for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) *vertices += remeshRegion(buildRegion(set, g)).uv.rows();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_DrawnStrokeRegionStage(benchmark::State& state) {
  WrinkleLine drawn;
  drawn.name = "drawn";
  drawn.a0 = 0.0004;
  drawn.h0 = 0.0001;
  drawn.sigma = 0.36;
  WrinkleLine clean = drawn;
  drawn.points = furrow::bench::jitteredStroke(static_cast<int>(state.range(0)));
  clean.points = furrow::bench::jitteredStroke(20, 0.0);
  double drawn_s = 0.0, clean_s = 0.0;
  long drawn_v = 0, clean_v = 0;
  for (auto _ : state) {
    try {
      drawn_s += regionStageSeconds(drawn, &drawn_v);
      clean_s += regionStageSeconds(clean, &clean_v);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["drawn_s"] = drawn_s / n;
  state.counters["clean_s"] = clean_s / n;
  state.counters["drawn_over_clean"] = drawn_s / clean_s;
  state.counters["vertices"] = static_cast<double>(drawn_v);
}
BENCHMARK(BM_DrawnStrokeRegionStage)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
