// The fold guard kernel (furrow/animation/fold_guard.h) on a flat sheet with a crease along x:
// a displacement straight out of the sheet turns nothing over and is left alone; one that leans
// the crease walls over each other is capped until no triangle is turned over, only at the
// depth entries of the turned triangles; so is one that turns a face against its corners'
// skinned normals; a triangle bare skinning itself folds is left alone, and one it squeezes
// towards a fold holds the depth down less and less, so the limit does not jump where it folds.
#include "furrow/animation/fold_guard.h"
#include "furrow/animation/errors.h"

#include "test_support.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace furrow;
using namespace furrow::animation;

namespace {

// A (n+1) x (n+1) grid over [-1, 1]^2 in z = 0; every vertex within 0.5 of y = 0 is a wrinkle
// vertex of line 0 with weight phi-like 1 - 2|y| and its depth interpolated from entry 0 at
// x = -1 to entry 1 at x = 1.
struct Sheet {
  mesh::Positions bare;
  mesh::Triangles triangles;
  WrinkleBinding binding;
};

Sheet makeSheet(int n) {
  Sheet s;
  const int side = n + 1, count = side * side;
  s.bare.resize(count, 3);
  s.binding.line_count = 1;
  s.binding.line = Eigen::VectorXi::Constant(count, -1);
  s.binding.weight = Eigen::VectorXd::Zero(count);
  s.binding.depth_line = {0, 0};
  s.binding.depth_first = Eigen::VectorXi::Constant(count, -1);
  s.binding.depth_second = Eigen::VectorXi::Constant(count, -1);
  s.binding.depth_fraction = Eigen::VectorXd::Zero(count);
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) {
      const int v = r * side + c;
      const double x = -1 + 2.0 * c / n, y = -1 + 2.0 * r / n;
      s.bare.row(v) << x, y, 0;
      if (std::abs(y) > 0.5) continue;
      s.binding.line[v] = 0;
      s.binding.weight[v] = 1 - 2 * std::abs(y);
      s.binding.depth_first[v] = 0;
      s.binding.depth_second[v] = 1;
      s.binding.depth_fraction[v] = (x + 1) / 2;
      s.binding.vertices.push_back(v);
    }
  s.triangles.resize(2 * n * n, 3);
  for (int r = 0, f = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const int v = r * side + c;
      s.triangles.row(f++) << v, v + 1, v + side + 1;
      s.triangles.row(f++) << v, v + side + 1, v + side;
    }
  return s;
}

// Per guard vertex: bare position, unit displacement w * direction(y), normal +z.
struct Frame {
  std::vector<double> bare, unit, normals;
};

Frame frameOf(const Sheet& s, const FoldGuard& guard, double lean) {
  Frame f;
  for (int v : guard.vertices()) {
    const Eigen::Vector3d p = s.bare.row(v).transpose();
    // The wall on either side leans towards the line by `lean` per unit of depth.
    const Eigen::Vector3d d = s.binding.weight[v] * Eigen::Vector3d(0, p.y() > 0 ? -lean : lean, -1);
    for (int c = 0; c < 3; ++c) {
      f.bare.push_back(p[c]);
      f.unit.push_back(d[c]);
      f.normals.push_back(c == 2 ? 1.0 : 0.0);
    }
  }
  return f;
}

int turnedOver(const Sheet& s, const FoldGuard& guard, const Frame& f, const Eigen::VectorXd& depths) {
  std::vector<int> slot(static_cast<size_t>(s.bare.rows()), -1);
  for (size_t k = 0; k < guard.vertices().size(); ++k) slot[static_cast<size_t>(guard.vertices()[k])] = static_cast<int>(k);
  int turned = 0;
  for (int t = 0; t < s.triangles.rows(); ++t) {
    Eigen::Vector3d p[3], q[3];
    bool guarded = true;
    for (int c = 0; c < 3; ++c) {
      const int v = s.triangles(t, c), k = slot[static_cast<size_t>(v)];
      guarded &= k >= 0;
      p[c] = s.bare.row(v).transpose();
      q[c] = p[c];
      if (k >= 0 && s.binding.line[v] >= 0)
        q[c] += vertexDepth(s.binding, depths.data(), v) * Eigen::Map<const Eigen::Vector3d>(f.unit.data() + 3 * k);
    }
    if (!guarded) continue;
    if ((q[1] - q[0]).cross(q[2] - q[0]).dot((p[1] - p[0]).cross(p[2] - p[0])) < 0) ++turned;
  }
  return turned;
}

// A 20 x 20 sheet, its guard and a frame whose walls lean by `lean`.
struct Guarded {
  explicit Guarded(double lean)
      : sheet(makeSheet(20)), guard(sheet.binding, sheet.bare, sheet.triangles), frame(frameOf(sheet, guard, lean)) {}
  FoldGuardResult cap(Eigen::VectorXd& depths) const {
    return guard.cap(frame.bare.data(), frame.unit.data(), frame.normals.data(), depths);
  }
  Sheet sheet;
  FoldGuard guard;
  Frame frame;
};

}  // namespace

TEST(FoldGuard, ADisplacementOutOfTheSheetIsLeftAlone) {
  const Guarded g(0.0);
  Eigen::VectorXd depths(2);
  depths << 0.3, 0.7;
  const Eigen::VectorXd before = depths;
  EXPECT_EQ(g.cap(depths).capped_entries, 0);
  EXPECT_EQ(depths, before);
}

TEST(FoldGuard, LeaningWallsAreCappedUntilNothingIsTurnedOver) {
  const Guarded g(3.0);
  const Sheet& s = g.sheet;
  const FoldGuard& guard = g.guard;
  const Frame& f = g.frame;
  // The walls lean 3 per unit depth: the vertices on the line and their neighbours 0.1 away
  // (weight 0.8) cross when 3 h + 2.4 h > 0.1, h > 0.0185.
  Eigen::VectorXd depths(2);
  depths << 0.01, 0.5;
  ASSERT_EQ(turnedOver(s, guard, f, Eigen::Vector2d(0.0, 0.0)), 0);
  const int unguarded = turnedOver(s, guard, f, depths);
  EXPECT_GT(unguarded, 10);
  const FoldGuardResult r = g.cap(depths);
  EXPECT_EQ(r.unresolved_triangles, 0);
  EXPECT_EQ(turnedOver(s, guard, f, depths), 0);
  EXPECT_GT(r.capped_entries, 0);
  EXPECT_LE(depths.maxCoeff(), 0.1 / 5.4 + 1e-12);
  // Tight: a quarter deeper and triangles turn over again.
  EXPECT_GT(turnedOver(s, guard, f, 1.25 * depths), 0);
  std::printf("leaning walls: %d triangles turned over unguarded; depths capped to %.4f, %.4f\n", unguarded, depths[0],
              depths[1]);
}

// The sheet flat, its skinned normals leaning 60 degrees towards +y (bare skinning has turned the
// surface under the crease without turning any face over). A displacement straight down (no
// lean) makes the y > 0 wall's faces tilt towards -y by atan(2 h): past 30 degrees they are
// against the normals while still within 90 degrees of their bare faces. The guard caps the depth
// there, h <= tan(30 degrees) / 2, and not much lower.
TEST(FoldGuard, AFaceIsNotTurnedAgainstItsCornersNormalsEither) {
  Guarded g(0.0);
  const Eigen::Vector3d normal(0, std::sin(M_PI / 3), std::cos(M_PI / 3));
  for (size_t k = 0; k < g.frame.normals.size(); k += 3)
    for (int c = 0; c < 3; ++c) g.frame.normals[k + static_cast<size_t>(c)] = normal[c];
  const auto againstNormals = [&](const Eigen::VectorXd& depths) {
    int against = 0;
    for (int t = 0; t < g.sheet.triangles.rows(); ++t) {
      Eigen::Vector3d q[3];
      for (int c = 0; c < 3; ++c) {
        const int v = g.sheet.triangles(t, c);
        q[c] = g.sheet.bare.row(v).transpose();
        if (g.sheet.binding.line[v] >= 0) q[c].z() -= vertexDepth(g.sheet.binding, depths.data(), v) * g.sheet.binding.weight[v];
      }
      against += (q[1] - q[0]).cross(q[2] - q[0]).dot(normal) < 0;
    }
    return against;
  };
  Eigen::VectorXd depths = Eigen::Vector2d(0.5, 0.5);
  EXPECT_GT(againstNormals(depths), 10);
  EXPECT_EQ(turnedOver(g.sheet, g.guard, g.frame, depths), 0);  // none against its bare face
  const FoldGuardResult r = g.cap(depths);
  EXPECT_EQ(r.unresolved_triangles, 0);
  EXPECT_GT(r.capped_entries, 0);
  EXPECT_EQ(againstNormals(depths), 0);
  const double bound = std::tan(M_PI / 6) / 2;
  EXPECT_LE(depths.maxCoeff(), bound);
  EXPECT_GT(depths.minCoeff(), 0.99 * bound);
  EXPECT_GT(againstNormals(1.02 * depths), 0);
}

TEST(FoldGuard, ATriangleFoldedByBareSkinningIsLeftAlone) {
  Sheet s = makeSheet(4);
  const FoldGuard guard(s.binding, s.bare, s.triangles);
  Frame f = frameOf(s, guard, 3.0);
  // Every normal points down: bare skinning "folds" every triangle, the guard leaves them.
  for (size_t k = 2; k < f.normals.size(); k += 3) f.normals[k] = -1.0;
  Eigen::VectorXd depths(2);
  depths << 0.5, 0.5;
  const FoldGuardResult r = guard.cap(f.bare.data(), f.unit.data(), f.normals.data(), depths);
  EXPECT_EQ(r.capped_entries, 0);
  EXPECT_EQ(depths[1], 0.5);
}

// Bare skinning folds the wall of the crease during a "bend": the row of vertices at y = 0.5 (no
// wrinkle weight) moves down across the line (y = 0, pushed up by the leaning wall), so the
// triangles between the two collapse at t = 0.5 and fold over after it. The capped depth at each
// step of the bend; with release_area_ratio 0 (held down fully until the fold) it drops to 0 at
// the collapse and jumps back to the full depth once the triangles have folded.
std::vector<double> cappedDepthOverAFold(const FoldGuardOptions& options) {
  const Sheet s = makeSheet(4);
  const FoldGuard guard(s.binding, s.bare, s.triangles, options);
  std::vector<double> capped;
  for (int step = 0; step <= 400; ++step) {
    Frame f = frameOf(s, guard, 3.0);
    for (size_t k = 0; k < guard.vertices().size(); ++k)
      if (s.bare(guard.vertices()[k], 1) == 0.5) f.bare[3 * k + 1] = 0.5 - step / 400.0;
    Eigen::VectorXd depths(2);
    depths << 0.05, 0.05;
    guard.cap(f.bare.data(), f.unit.data(), f.normals.data(), depths);
    capped.push_back(depths.maxCoeff());
  }
  return capped;
}

double largestStep(const std::vector<double>& v) {
  double step = 0;
  for (size_t i = 1; i < v.size(); ++i) step = std::max(step, std::abs(v[i] - v[i - 1]));
  return step;
}

TEST(FoldGuard, TheLimitDoesNotJumpWhereBareSkinningFoldsATriangle) {
  const std::vector<double> released = cappedDepthOverAFold({});
  FoldGuardOptions held;
  held.release_area_ratio = 0;
  const std::vector<double> jumping = cappedDepthOverAFold(held);
  EXPECT_EQ(released.front(), 0.05);  // the gap 0.5 leaves room for the wall's 3 h = 0.15
  EXPECT_EQ(released.back(), 0.05);   // folded: left alone
  EXPECT_LT(*std::min_element(released.begin(), released.end()), 0.8 * 0.05);  // capped on the way
  EXPECT_LT(largestStep(released), 0.05 / 20);
  EXPECT_LT(*std::min_element(jumping.begin(), jumping.end()), 1e-3);
  EXPECT_GT(largestStep(jumping), 0.9 * 0.05);
  std::printf("capped depth over a fold: largest step per 1/400 of the bend %.5f (held down until the fold: %.5f)\n",
              largestStep(released), largestStep(jumping));
}

TEST(FoldGuard, RefusesRestPositionsOfAnotherMeshAndABadReleaseRatio) {
  const Sheet s = makeSheet(4);
  EXPECT_THROW(FoldGuard(s.binding, mesh::Positions(s.bare.topRows(3)), s.triangles), InvalidPoseInput);
  for (const double bad : {-0.5, 1.5, std::nan("")}) {
    FoldGuardOptions options;
    options.release_area_ratio = bad;
    EXPECT_THROW(FoldGuard(s.binding, s.bare, s.triangles, options), InvalidPoseInput) << bad;
  }
  for (const auto& [passes, uniform_after] : {std::pair{-1, 8}, std::pair{16, -1}}) {
    FoldGuardOptions options;
    options.passes = passes, options.uniform_after = uniform_after;
    EXPECT_THROW(FoldGuard(s.binding, s.bare, s.triangles, options), InvalidPoseInput) << passes << " " << uniform_after;
  }
}

// Scaling a triangle's entries alike keeps it within its own limit: with every pass uniform the
// leaning walls still end with nothing turned over, and capped no lower than the limit of the
// deepest-reaching triangle allows (the two lines' entries are linked here: both are scaled by it).
TEST(FoldGuard, UniformPassesSettleAtOnce) {
  const Guarded plain(3.0);
  Eigen::VectorXd plainDepths(2), uniformDepths(2);
  plainDepths << 0.01, 0.5;
  uniformDepths = plainDepths;
  ASSERT_EQ(plain.cap(plainDepths).unresolved_triangles, 0);
  FoldGuardOptions options;
  options.uniform_after = 0;
  const FoldGuard uniform(plain.sheet.binding, plain.sheet.bare, plain.sheet.triangles, options);
  const FoldGuardResult r =
      uniform.cap(plain.frame.bare.data(), plain.frame.unit.data(), plain.frame.normals.data(), uniformDepths);
  EXPECT_EQ(r.unresolved_triangles, 0);
  EXPECT_LE(r.passes, 2);
  EXPECT_EQ(turnedOver(plain.sheet, uniform, plain.frame, uniformDepths), 0);
  EXPECT_LE(uniformDepths.maxCoeff(), plainDepths.maxCoeff() + 1e-12);
  EXPECT_GT(uniformDepths.maxCoeff(), 0.5 * plainDepths.maxCoeff());
  std::printf("uniform passes: depths %.4f, %.4f after %d passes (plain: %.4f, %.4f)\n", uniformDepths[0], uniformDepths[1],
              r.passes, plainDepths[0], plainDepths[1]);
}
