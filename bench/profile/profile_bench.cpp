// Benchmarks of the wrinkle profile kernels. Ratios are measured inside one benchmark run (both
// sides timed with the thread CPU clock, interleaved), and reported as counters:
//   ExactVsApprox/*: time of the exact solve (Eq. 6) per wrinkle over the approximate (Eq. 9).
//     full_*: solveProfile as the ProfileSolver node calls it (both methods also compute C and G).
//     kernel_*: the bare depth solves, solveDepthRatio(T) vs approximateDepth (no C, no G).
//   NewtonSteps/<frames per cycle>: mean steps cold and warm-started along an animation sweep
//     S = 0.75 + 0.25 cos(2 pi f / frames), for several rest ratios h0/a0.
#include "furrow/profile/approximate_depth.h"
#include "furrow/profile/arc_length.h"
#include "furrow/profile/depth_ratio_solve.h"
#include "furrow/profile/solve_profile.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <numbers>
#include <optional>
#include <vector>

namespace {

using namespace furrow::profile;

const double kRestRatios[] = {0.02, 0.1, 0.3, 0.6, 1.5};

std::vector<double> sweep(int frames) {
  std::vector<double> S(frames + 1);
  for (int f = 0; f <= frames; ++f) S[f] = 0.75 + 0.25 * std::cos(2.0 * std::numbers::pi * f / frames);
  return S;
}

// Thread CPU time, not wall time: the ratio stays meaningful on a loaded machine.
double threadSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

template <class F>
double secondsOf(F&& work) {
  const double start = threadSeconds();
  work();
  return threadSeconds() - start;
}

// One wrinkle per rest ratio, animated over a 120-frame cycle; warm = each frame warm-started.
void ExactVsApprox(benchmark::State& state) {
  const bool warm = state.range(0) != 0;
  const std::vector<double> shrinks = sweep(120);
  double full_exact = 0, full_approx = 0, kernel_exact = 0, kernel_approx = 0;
  long solves = 0;
  ProfileSolveOptions exact_options, approx_options;
  approx_options.method = SolveMethod::approximate;
  for (auto _ : state) {
    for (const double rest : kRestRatios) {
      full_approx += secondsOf([&] {
        for (const double S : shrinks) benchmark::DoNotOptimize(solveProfile(1.0, rest, S, approx_options));
      });
      full_exact += secondsOf([&] {
        std::optional<double> previous;
        for (const double S : shrinks) {
          exact_options.warm_start_depth_ratio = warm ? previous : std::nullopt;
          const ProfileSolution s = solveProfile(1.0, rest, S, exact_options);
          previous = s.depth_ratio;
          benchmark::DoNotOptimize(s);
        }
      });
      const double rest_gamma = normalizedArcLength(rest);
      kernel_approx += secondsOf([&] {
        for (const double S : shrinks) benchmark::DoNotOptimize(approximateDepth(1.0, rest, S));
      });
      kernel_exact += secondsOf([&] {
        DepthRatioSolveOptions options;
        for (const double S : shrinks) {
          if (!warm) options.warm_start.reset();
          const DepthRatioSolution s = solveDepthRatio(rest_gamma / S, kDefaultReachRatio, options);
          options.warm_start = s.depth_ratio;
          benchmark::DoNotOptimize(s);
        }
      });
      solves += static_cast<long>(shrinks.size());
    }
  }
  state.counters["full_exact_ns"] = 1e9 * full_exact / solves;
  state.counters["full_approx_ns"] = 1e9 * full_approx / solves;
  state.counters["full_ratio"] = full_exact / full_approx;
  state.counters["kernel_exact_ns"] = 1e9 * kernel_exact / solves;
  state.counters["kernel_approx_ns"] = 1e9 * kernel_approx / solves;
  state.counters["kernel_ratio"] = kernel_exact / kernel_approx;
}
BENCHMARK(ExactVsApprox)->ArgName("warm")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void NewtonSteps(benchmark::State& state) {
  const std::vector<double> shrinks = sweep(static_cast<int>(state.range(0)));
  double cold = 0, warm = 0, frames = 0, worst_warm = 0;
  for (auto _ : state) {
    cold = warm = frames = worst_warm = 0;
    for (const double rest : kRestRatios) {
      const double rest_gamma = normalizedArcLength(rest);
      DepthRatioSolveOptions options;
      for (std::size_t f = 0; f < shrinks.size(); ++f) {
        const double T = rest_gamma / shrinks[f];
        const DepthRatioSolution c = solveDepthRatio(T);
        const DepthRatioSolution w = solveDepthRatio(T, kDefaultReachRatio, options);
        options.warm_start = w.depth_ratio;
        if (f == 0) continue;  // frame 0 has no previous frame
        cold += c.iterations;
        warm += w.iterations;
        worst_warm = std::max(worst_warm, static_cast<double>(w.iterations));
        ++frames;
      }
    }
  }
  state.counters["mean_steps_cold"] = cold / frames;
  state.counters["mean_steps_warm"] = warm / frames;
  state.counters["max_steps_warm"] = worst_warm;
}
BENCHMARK(NewtonSteps)->ArgName("frames_per_cycle")->Arg(60)->Arg(120)->Arg(240)->Unit(benchmark::kMicrosecond);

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
