// The posedDistance mode's weights (posed_distance.h) on a flat sheet with one straight line along
// y at x = 0 (a0 = 1, k = 20/3), bound by hand; the sheet is then moved by maps whose compression
// across the line is known, and the weights are checked against the profile at the MAPPED
// distance, h phi(X / (S a0)), S read off the map (not off the kernel's chords).
#include "furrow/animation/posed_distance.h"
#include "furrow/animation/errors.h"
#include "furrow/animation/frame_evaluator.h"
#include "furrow/profile/shape_function.h"
#include "test_support.h"
#include "wrinkled_finger.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>

namespace furrow::animation {
namespace {

constexpr double kReachRatio = 20.0 / 3.0, kLength = 6.0, kStep = 1.0 / 8.0;

struct Sheet {
  mesh::Positions rest;
  PosedDistanceBinding binding;
  std::vector<Eigen::Vector2d> grid;  // per binding vertex: its rest (x, y)
};

SurfacePoint at(int vertex) { return {{vertex, vertex, vertex}, {1.0, 0.0, 0.0}}; }

// Grid vertices every kStep over x in about [-A - 1, A + 1], y in [0, kLength]; samples every a0 / 2
// along the line, anchors the grid vertices a0 either side.
Sheet makeSheet() {
  Sheet s;
  const double reach = kReachRatio;
  const int half = static_cast<int>(std::ceil((reach + 1) / kStep)), nx = 2 * half;  // x = 0 is a grid column
  const int ny = static_cast<int>(std::round(kLength / kStep));
  const auto index = [&](int i, int j) { return j * (nx + 1) + i; };
  s.rest.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) s.rest.row(index(i, j)) << (i - half) * kStep, j * kStep, 0.0;
  const int centre = nx / 2, perSample = 4, across = 8;  // a0 / 2 and a0 in grid steps
  PosedDistanceBinding& b = s.binding;
  const int samples = ny / perSample + 1;
  for (int k = 0; k < samples; ++k) {
    b.foot.push_back(at(index(centre, k * perSample)));
    b.tangent_from.push_back(std::max(k - 1, 0));
    b.tangent_to.push_back(std::min(k + 1, samples - 1));
    for (int side = 0; side < 2; ++side) {
      b.anchor[side].push_back(at(index(centre + (side ? -across : across), k * perSample)));
      b.has_anchor[side].push_back(1);
      b.anchor_rest_chord[side].push_back(0.0);
    }
  }
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = s.rest(index(i, j), 0), y = s.rest(index(i, j), 1);
      if (std::abs(x) >= reach) continue;
      const int k = std::min(j / perSample, samples - 2);
      b.vertex.push_back(index(i, j));
      b.sample_first.push_back(k);
      b.sample_second.push_back(k + 1);
      b.fraction.push_back(std::min(1.0, (j - k * perSample) / double(perSample)));
      b.to_point.push_back(0);
      b.rest_distance.push_back(std::abs(x));
      b.half_width.push_back(1.0);
      b.reach_ratio.push_back(kReachRatio);
      b.taper.push_back(1.0);
      b.rest_weight.push_back(profile::normalizedShape(std::abs(x), kReachRatio));
      s.grid.emplace_back(x, y);
    }
  bindRestChords(b, s.rest.data());
  validatePosedDistanceBinding(b, static_cast<int>(s.rest.rows()));
  return s;
}

mesh::Positions mapped(const mesh::Positions& rest, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map) {
  mesh::Positions out(rest.rows(), 3);
  for (Eigen::Index v = 0; v < rest.rows(); ++v) out.row(v) = map(rest.row(v).transpose()).transpose();
  return out;
}

std::vector<double> weightsOn(const Sheet& s, const mesh::Positions& posed) {
  std::vector<double> w(s.binding.vertex.size());
  PosedDistanceWorkspace work;
  posedDistanceWeights(s.binding, posed.data(), work, w.data());
  return w;
}

TEST(PosedDistance, AtRestAndUnderARigidMotionTheWeightsAreTheBindTimeOnes) {
  const Sheet s = makeSheet();
  const Eigen::Affine3d rigid =
      Eigen::Translation3d(0.3, -2.0, 5.0) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  for (const bool moved : {false, true}) {
    const std::vector<double> w =
        weightsOn(s, moved ? mapped(s.rest, [&](const Eigen::Vector3d& p) { return rigid * p; }) : s.rest);
    for (size_t i = 0; i < w.size(); ++i)
      ASSERT_NEAR(w[i], s.binding.rest_weight[i], 1e-12) << "moved " << moved << " at x " << s.grid[i].x();
  }
}

// Compressed by S across the line and stretched along it: the profile scales with the skin, so
// the weights stay (a tension map would deepen the line for the stretch along it).
TEST(PosedDistance, AUniformCompressionAcrossAndAStretchAlongKeepTheWeights) {
  const Sheet s = makeSheet();
  for (const double S : {0.6, 0.85, 1.2}) {
    const std::vector<double> w =
        weightsOn(s, mapped(s.rest, [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(S * p.x(), 1.4 * p.y(), 0.0); }));
    for (size_t i = 0; i < w.size(); ++i)
      ASSERT_NEAR(w[i], s.binding.rest_weight[i], 1e-12) << "S " << S << " x " << s.grid[i].x();
  }
}

// One side compressed to 0.55, the other stretched to 1.25 and the stretch growing away from the
// line (X = g(x)), skin sliding along the line by a shear: inside the fade start the weight is
// phi(|g(x)| / (S a0)), S = (g(a0) - g(-a0)) / 2 a0, the mapped section; the bind-time weights are
// far from it.
TEST(PosedDistance, AnUnevenCompressionGivesTheProfileAtThePosedDistance) {
  const Sheet s = makeSheet();
  const auto g = [](double x) { return x < 0 ? 0.55 * x : 1.25 * x + 0.04 * x * x; };
  const double S = (g(1.0) - g(-1.0)) / 2.0;
  const std::vector<double> w =
      weightsOn(s, mapped(s.rest, [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(g(p.x()), p.y() + 0.3 * p.x(), 0.0); }));
  double farFromBind = 0;
  int inside = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    const double x = s.grid[i].x();
    farFromBind = std::max(farFromBind, std::abs(w[i] - s.binding.rest_weight[i]));
    if (std::abs(x) > s.binding.fade_start * kReachRatio) continue;
    ++inside;
    ASSERT_NEAR(w[i], profile::normalizedShape(std::abs(g(x)) / S, kReachRatio), 1e-12) << "x " << x;
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(farFromBind, 0.2);
}

// Beyond the fade start the weight blends into the bind-time one and reaches it at the reach, so
// the wrinkle stays continuous where the region meets unwrinkled skin whatever the posed reach.
TEST(PosedDistance, TheWeightFadesIntoTheBindTimeOneAtTheReach) {
  const Sheet s = makeSheet();
  const std::vector<double> w = weightsOn(
      s, mapped(s.rest, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.x() < 0 ? 0.5 * p.x() : p.x(), p.y(), 0); }));
  double largestStep = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    const double x = std::abs(s.grid[i].x());
    if (x > kReachRatio - 1.5 * kStep) EXPECT_NEAR(w[i], s.binding.rest_weight[i], 1e-3) << "x " << s.grid[i].x();
    if (i > 0 && s.grid[i - 1].y() == s.grid[i].y()) largestStep = std::max(largestStep, std::abs(w[i] - w[i - 1]));
  }
  // Neighbours one step (a0 / 8) apart never differ by more than the compressed profile's slope allows.
  EXPECT_LT(largestStep, 0.35);
}

TEST(PosedDistance, ABadBindingIsRefusedNamingTheSampleOrVertex) {
  const Sheet s = makeSheet();
  const int n = static_cast<int>(s.rest.rows());
  PosedDistanceBinding b = s.binding;
  b.foot[3].corner[1] = n;
  EXPECT_THROW_WITH(validatePosedDistanceBinding(b, n), InvalidPoseInput, "sample 3", "outside");
  b = s.binding;
  b.fraction[5] = 1.5;
  EXPECT_THROW_WITH(validatePosedDistanceBinding(b, n), InvalidPoseInput, "vertex " + std::to_string(b.vertex[5]), "fraction");
  b = s.binding;
  b.fade_start = 1.0;
  EXPECT_THROW_WITH(validatePosedDistanceBinding(b, n), InvalidPoseInput, "fade_start");
  b = s.binding;
  b.reach_ratio.pop_back();
  EXPECT_THROW_WITH(validatePosedDistanceBinding(b, n), InvalidPoseInput, "one entry per wrinkle vertex");
}

TEST(PosedDistance, TheEvaluatorRefusesTheModeWithoutTheBindingsData) {
  const auto w = test::makeWrinkledFinger();
  FrameEvaluatorOptions options;
  options.wrinkle_mode = WrinkleMode::PosedDistance;
  EXPECT_THROW_WITH(FrameEvaluator(w.finger.mesh, w.finger.skeleton, bindWrinkles(w.attributes, w.lines), options),
                    InvalidPoseInput, "posedDistance", "posed-distance data");
}

}  // namespace
}  // namespace furrow::animation
