// Merge benchmarks: merge time for the sample hand's line set (and the procedural finger), and
// the vertices the merge adds versus what a uniform subdivision of the whole mesh would need to
// reach the regions' edge length everywhere (counter uniform_over_merge; goal >= 10).
#include "merge_test_support.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <set>

namespace {

using namespace furrow;
using namespace furrow::merge::test;

struct Case {
  mesh::TriangleMesh base;
  std::unique_ptr<Pipeline> pipeline;
};

// Uniform subdivision splitting every edge into k pieces adds E (k - 1) + F (k - 1)(k - 2) / 2
// vertices; k is the ratio of the base's mean edge length to the region triangles' mean edge
// length (both 3-D).
void reportCounters(benchmark::State& state, const Case& c, const merge::MergedMesh& m) {
  std::set<std::pair<int, int>> edges;
  double base_len = 0;
  for (int f = 0; f < c.base.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = c.base.triangles(f, k), b = c.base.triangles(f, (k + 1) % 3);
      if (edges.insert({std::min(a, b), std::max(a, b)}).second)
        base_len += (c.base.positions.row(a) - c.base.positions.row(b)).norm();
    }
  base_len /= static_cast<double>(edges.size());
  double region_len = 0;
  int region_edges = 0;
  for (int f = 0; f < m.mesh.triangleCount(); ++f) {
    if (m.triangle_origin[static_cast<size_t>(f)].kind != merge::TriangleOrigin::Kind::Region) continue;
    for (int k = 0; k < 3; ++k)
      region_len +=
          (m.mesh.positions.row(m.mesh.triangles(f, k)) - m.mesh.positions.row(m.mesh.triangles(f, (k + 1) % 3))).norm();
    region_edges += 3;
  }
  region_len /= region_edges;
  const double k = std::ceil(base_len / region_len);
  const double uniform_added = static_cast<double>(edges.size()) * (k - 1) + c.base.triangleCount() * (k - 1) * (k - 2) / 2;
  state.counters["base_vertices"] = c.base.vertexCount();
  state.counters["merge_added"] = m.stats.added_vertices;
  state.counters["merge_net_added"] = m.mesh.vertexCount() - c.base.vertexCount();
  state.counters["base_edge_mm"] = 1e3 * base_len;
  state.counters["region_edge_mm"] = 1e3 * region_len;
  state.counters["uniform_added"] = uniform_added;
  state.counters["uniform_over_merge"] = uniform_added / m.stats.added_vertices;
}

void runMerge(benchmark::State& state, const Case& c) {
  const std::vector<merge::MergeGroup> groups = c.pipeline->groups();
  merge::MergedMesh m;
  for (auto _ : state) {
    m = merge::mergeRegions(c.base, groups);
    benchmark::DoNotOptimize(m.mesh.positions.data());
  }
  reportCounters(state, c, m);
}

void BM_MergeHandLineSet(benchmark::State& state) {
  static Case c = [] {
    Case x;
    const auto path = sampleHandPath();
    if (!path.empty()) {
      x.base = mesh::readGltf(path).mesh;
      x.pipeline = buildPipeline(x.base, handLines());
    }
    return x;
  }();
  if (!c.pipeline) {
    state.SkipWithError("samples/assets/left.glb missing: run samples/fetch_sample.sh");
    return;
  }
  runMerge(state, c);
}
BENCHMARK(BM_MergeHandLineSet)->Unit(benchmark::kMillisecond);

void BM_MergeFingerCrease(benchmark::State& state) {
  static Case c = [] {
    Case x;
    x.base = finger();
    x.pipeline = buildPipeline(x.base, fingerCrease());
    return x;
  }();
  runMerge(state, c);
}
BENCHMARK(BM_MergeFingerCrease)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
