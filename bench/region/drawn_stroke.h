#pragma once
// A drawn stroke for the region benchmarks (deterministic, no <random>).
#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace furrow::bench {

// A palm-crease-like arc across the chart, N points, jitter +-jitter/2 UV (deterministic).
inline std::vector<Eigen::Vector2d> jitteredStroke(int n, double jitter_amplitude = 4e-5) {
  std::vector<Eigen::Vector2d> out;
  uint64_t state = 12345;
  auto jitter = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return ((state >> 11) * 0x1.0p-53 - 0.5) * jitter_amplitude;
  };
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / (n - 1);
    out.push_back({0.1 + 0.8 * t + jitter(), 0.5 + 0.2 * std::sin(3.0 * t) + jitter()});
  }
  return out;
}

}  // namespace furrow::bench
