// UV locator queries against a brute-force scan measured in the same run (the ratio is the
// counter to read), chart / weld computation on the procedural finger and the sample hand, and
// building a surface projector (what mapping a drawn stroke costs first) on a finger of ~98k
// triangles, the size of the merged sample hand.
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/surface_strokes.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>

using namespace furrow::mesh;

namespace {

// 0: the procedural finger (6k triangles); 1: the sample hand if present (else 0); 2: a finger
// of 98k triangles.
TriangleMesh benchMesh(int which) {
  if (which == 2) {
    FingerOptions o;
    o.around = 256;
    o.along = 192;
    return makeProceduralFinger(o).mesh;
  }
  if (which == 1) {
    const char* src = std::getenv("FURROW_SOURCE_DIR");
    const auto path = std::filesystem::path(src ? src : ".") / "samples/assets/left.glb";
    if (std::filesystem::exists(path)) return readMesh(path).mesh;
  }
  FingerOptions o;
  o.around = 48;
  o.along = 64;
  return makeProceduralFinger(o).mesh;
}

std::vector<Eigen::Vector2d> queries(int count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> c(0.0, 1.0);
  std::vector<Eigen::Vector2d> q(static_cast<size_t>(count));
  for (auto& p : q) p = {c(rng), c(rng)};
  return q;
}

int bruteLocate(const TriangleMesh& m, const Eigen::Vector2d& p) {
  for (int f = 0; f < m.triangleCount(); ++f) {
    const Eigen::Vector2d a = m.uvs.row(m.triangles(f, 0)), b = m.uvs.row(m.triangles(f, 1)), c = m.uvs.row(m.triangles(f, 2));
    const Eigen::Vector2d v0 = b - a, v1 = c - a, v2 = p - a;
    const double det = v0.x() * v1.y() - v0.y() * v1.x();
    if (det == 0) continue;
    const double l1 = (v2.x() * v1.y() - v2.y() * v1.x()) / det, l2 = (v0.x() * v2.y() - v0.y() * v2.x()) / det;
    if (l1 >= 0 && l2 >= 0 && l1 + l2 <= 1) return f;
  }
  return -1;
}

// Arg 0: finger with 48 x 64 quads (6,240 triangles); arg 1: the sample hand (finger if absent).
void BM_LocateGridVsBrute(benchmark::State& state) {
  const TriangleMesh mesh = benchMesh(static_cast<int>(state.range(0)));
  const UvLocator locator(mesh.uvs, mesh.triangles);
  const auto q = queries(2000);
  // Baseline: brute force over the same points, timed once in this run.
  const auto t0 = std::chrono::steady_clock::now();
  int brute_hits = 0;
  for (const auto& p : q) brute_hits += bruteLocate(mesh, p) >= 0;
  const double brute_ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / q.size();
  // One iteration = the whole batch, timed with the same clock as the baseline.
  int hits = 0;
  double grid_seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    for (const auto& p : q) hits += locator.locate(p).has_value();
    benchmark::DoNotOptimize(hits);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(seconds);
    grid_seconds += seconds;
  }
  const double grid_ns = grid_seconds * 1e9 / (static_cast<double>(state.iterations()) * q.size());
  state.counters["triangles"] = mesh.triangleCount();
  state.counters["grid_ns_per_query"] = grid_ns;
  state.counters["brute_ns_per_query"] = brute_ns;
  state.counters["speedup_vs_brute"] = brute_ns / grid_ns;
  state.counters["same_hit_count"] = hits / static_cast<int>(state.iterations()) == brute_hits;
}
BENCHMARK(BM_LocateGridVsBrute)->Arg(0)->Arg(1)->UseManualTime();

void BM_BuildLocator(benchmark::State& state) {
  const TriangleMesh mesh = benchMesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(UvLocator(mesh.uvs, mesh.triangles));
  state.counters["triangles"] = mesh.triangleCount();
}
BENCHMARK(BM_BuildLocator)->Arg(0)->Arg(1);

void BM_UvCharts(benchmark::State& state) {
  const TriangleMesh mesh = benchMesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(computeUvCharts(mesh));
  state.counters["triangles"] = mesh.triangleCount();
}
BENCHMARK(BM_UvCharts)->Arg(0)->Arg(1)->Arg(2);

// The projector's build (charts, then CGAL's AABB tree with its distance-query kd-tree) and,
// in the same run, the charts alone: `charts_share` is the part of the build the charts take.
void BM_SurfaceProjectorBuild(benchmark::State& state) {
  const TriangleMesh mesh = benchMesh(2);
  using Clock = std::chrono::steady_clock;
  double projector = 0, charts = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    benchmark::DoNotOptimize(SurfaceProjector(mesh));
    auto t1 = Clock::now();
    projector += std::chrono::duration<double>(t1 - t0).count();
    t0 = Clock::now();
    benchmark::DoNotOptimize(computeUvCharts(mesh));
    t1 = Clock::now();
    charts += std::chrono::duration<double>(t1 - t0).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["triangles"] = mesh.triangleCount();
  state.counters["projector_ms"] = 1e3 * projector / n;
  state.counters["charts_ms"] = 1e3 * charts / n;
  state.counters["charts_share"] = charts / projector;
}
BENCHMARK(BM_SurfaceProjectorBuild)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
