// Benchmarks of the wrinkle profile kernels. Ratios are measured inside one benchmark run (both
// sides timed with the thread CPU clock, interleaved), and reported as counters:
//   ExactVsApprox/*: time per call of the exact solve (Eq. 6) over the approximate one (Eq. 9),
//     over 5 rest ratios h0/a0 and an animation sweep of S (warm = the previous frame's r passed):
//     full_*: solveProfile(a0, h0, S) as the nodes call it (both methods compute C and G);
//     rest_*: solveProfile(RestProfile, S), C precomputed (one line's points share it);
//     kernel_*: the bare depth solves, table lookup + solveDepthRatio (0 steps) vs approximateDepth;
//     bracket_*: the exact solve as it was before the table, C + solveDepthRatio from the bracket
//       (or the previous frame's r), the "before" of full_ratio.
//   NewtonSteps/<frames per cycle>: mean steps from the bracket, warm-started along the sweep
//     S = 0.75 + 0.25 cos(2 pi f / frames), and from the table.
//   DepthRatioTableBuild: building one table (a new reach ratio); DepthRatioTableLookup: one
//     depthRatio(T) call; ArcLengthQuadrature: one Gamma evaluation by r.
#include "furrow/profile/approximate_depth.h"
#include "furrow/profile/arc_length.h"
#include "furrow/profile/depth_ratio_solve.h"
#include "furrow/profile/depth_ratio_table.h"
#include "furrow/profile/depth_ratio_tables.h"
#include "furrow/profile/solve_profile.h"

#include "../common/thread_clock.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <numbers>
#include <optional>
#include <vector>

namespace {

using namespace furrow::profile;
using furrow::bench::threadSeconds;

const double kRestRatios[] = {0.02, 0.1, 0.3, 0.6, 1.5};

std::vector<double> sweep(int frames) {
  std::vector<double> S(frames + 1);
  for (int f = 0; f <= frames; ++f) S[f] = 0.75 + 0.25 * std::cos(2.0 * std::numbers::pi * f / frames);
  return S;
}

// Thread CPU time, not wall time: the ratio stays meaningful on a loaded machine.
template <class F>
double secondsOf(F&& work) {
  const double start = threadSeconds();
  work();
  return threadSeconds() - start;
}

struct Timings {
  double full_exact = 0, full_approx = 0, rest_exact = 0, rest_approx = 0;
  double kernel_exact = 0, kernel_approx = 0, bracket_exact = 0;
};

// One rest ratio over the sweep, every way once.
void timeOneRest(double rest, const std::vector<double>& shrinks, bool warm, Timings& t) {
  ProfileSolveOptions exact_options, approx_options;
  approx_options.method = SolveMethod::approximate;
  t.full_approx += secondsOf([&] {
    for (const double S : shrinks) benchmark::DoNotOptimize(solveProfile(1.0, rest, S, approx_options));
  });
  t.full_exact += secondsOf([&] {
    for (const double S : shrinks) benchmark::DoNotOptimize(solveProfile(1.0, rest, S, exact_options));
  });
  const RestProfile profile(1.0, rest);
  t.rest_approx += secondsOf([&] {
    for (const double S : shrinks) benchmark::DoNotOptimize(solveProfile(profile, S, approx_options));
  });
  t.rest_exact += secondsOf([&] {
    for (const double S : shrinks) benchmark::DoNotOptimize(solveProfile(profile, S, exact_options));
  });
  const double rest_gamma = normalizedArcLength(rest);
  const DepthRatioTable& table = defaultDepthRatioTable();
  t.kernel_approx += secondsOf([&] {
    for (const double S : shrinks) benchmark::DoNotOptimize(approximateDepth(1.0, rest, S));
  });
  t.kernel_exact += secondsOf([&] {
    DepthRatioSolveOptions options;
    for (const double S : shrinks) {
      options.warm_start = table.depthRatio(rest_gamma / S);
      benchmark::DoNotOptimize(solveDepthRatio(rest_gamma / S, kDefaultReachRatio, options));
    }
  });
  t.bracket_exact += secondsOf([&] {
    DepthRatioSolveOptions options;
    for (const double S : shrinks) {
      if (!warm) options.warm_start.reset();
      const DepthRatioSolution s = solveDepthRatio(normalizedArcLength(rest) / S, kDefaultReachRatio, options);
      options.warm_start = s.depth_ratio;
      benchmark::DoNotOptimize(s);
    }
  });
}

void ExactVsApprox(benchmark::State& state) {
  const bool warm = state.range(0) != 0;
  const std::vector<double> shrinks = sweep(120);
  Timings t;
  long solves = 0;
  for (auto _ : state) {
    for (const double rest : kRestRatios) timeOneRest(rest, shrinks, warm, t);
    solves += static_cast<long>(std::size(kRestRatios) * shrinks.size());
  }
  const auto ns = [&](double seconds) { return 1e9 * seconds / solves; };
  state.counters["full_exact_ns"] = ns(t.full_exact);
  state.counters["full_approx_ns"] = ns(t.full_approx);
  state.counters["full_ratio"] = t.full_exact / t.full_approx;
  state.counters["rest_exact_ns"] = ns(t.rest_exact);
  state.counters["rest_approx_ns"] = ns(t.rest_approx);
  state.counters["rest_ratio"] = t.rest_exact / t.rest_approx;
  state.counters["kernel_exact_ns"] = ns(t.kernel_exact);
  state.counters["kernel_approx_ns"] = ns(t.kernel_approx);
  state.counters["kernel_ratio"] = t.kernel_exact / t.kernel_approx;
  state.counters["bracket_exact_ns"] = ns(t.bracket_exact);
  state.counters["bracket_ratio"] = t.bracket_exact / t.full_approx;
}
BENCHMARK(ExactVsApprox)->ArgName("warm")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void NewtonSteps(benchmark::State& state) {
  const std::vector<double> shrinks = sweep(static_cast<int>(state.range(0)));
  const DepthRatioTable& table = defaultDepthRatioTable();
  double cold = 0, warm = 0, tabled = 0, frames = 0, worst_warm = 0;
  for (auto _ : state) {
    cold = warm = tabled = frames = worst_warm = 0;
    for (const double rest : kRestRatios) {
      const double rest_gamma = normalizedArcLength(rest);
      DepthRatioSolveOptions options, from_table;
      for (std::size_t f = 0; f < shrinks.size(); ++f) {
        const double T = rest_gamma / shrinks[f];
        const DepthRatioSolution c = solveDepthRatio(T);
        const DepthRatioSolution w = solveDepthRatio(T, kDefaultReachRatio, options);
        from_table.warm_start = table.depthRatio(T);
        const DepthRatioSolution t = solveDepthRatio(T, kDefaultReachRatio, from_table);
        options.warm_start = w.depth_ratio;
        if (f == 0) continue;  // frame 0 has no previous frame
        cold += c.iterations;
        warm += w.iterations;
        tabled += t.iterations;
        worst_warm = std::max(worst_warm, static_cast<double>(w.iterations));
        ++frames;
      }
    }
  }
  state.counters["mean_steps_cold"] = cold / frames;
  state.counters["mean_steps_warm"] = warm / frames;
  state.counters["max_steps_warm"] = worst_warm;
  state.counters["mean_steps_table"] = tabled / frames;
}
BENCHMARK(NewtonSteps)->ArgName("frames_per_cycle")->Arg(60)->Arg(120)->Arg(240)->Unit(benchmark::kMicrosecond);

// A table for a new reach ratio (the cost of the first solve of a user reach).
void DepthRatioTableBuild(benchmark::State& state) {
  const double k = static_cast<double>(state.range(0)) / 100.0;
  int pieces = 0;
  for (auto _ : state) {
    const DepthRatioTable table(k);
    pieces = table.pieces();
    benchmark::DoNotOptimize(table);
  }
  state.counters["k"] = k;
  state.counters["pieces"] = pieces;
}
BENCHMARK(DepthRatioTableBuild)->ArgName("k_x100")->Arg(250)->Arg(667)->Arg(5000)->Unit(benchmark::kMillisecond);

// One lookup, over T across the pieces (the animation range and beyond).
void DepthRatioTableLookup(benchmark::State& state) {
  const DepthRatioTable& table = defaultDepthRatioTable();
  std::vector<double> targets;
  for (double d = 1e-6; d < 1e8; d *= 1.3) targets.push_back(kDefaultReachRatio + d);
  for (auto _ : state) {
    for (const double T : targets) benchmark::DoNotOptimize(table.depthRatio(T));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(targets.size()));
}
BENCHMARK(DepthRatioTableLookup);

// Cost of one Gamma evaluation and the panels it uses, by depth ratio r.
void ArcLengthQuadrature(benchmark::State& state) {
  const double r = static_cast<double>(state.range(0)) / 100.0;
  int panels = 0;
  for (auto _ : state) {
    const NormalizedArcLength g = normalizedArcLengthWithDerivative(r);
    panels = g.panels;
    benchmark::DoNotOptimize(g);
  }
  state.counters["r"] = r;
  state.counters["panels"] = panels;
  state.counters["nodes"] = 10.0 * panels;
}
BENCHMARK(ArcLengthQuadrature)->ArgName("r_x100")->Arg(10)->Arg(100)->Arg(300)->Arg(1000)->Arg(100000);

}  // namespace
BENCHMARK_MAIN();
