// separateConstraints (issue 11): what it keeps is a clean planar straight-line graph, checked by
// brute force over every pair of kept segments, on hand-made cases and on seeded random rings.
#include "furrow/region/separate_constraints.h"

#include "furrow/region/nearest_site.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace furrow::region {
namespace {

using Eigen::Vector2d;

struct Seg {
  Vector2d a, b;
  size_t polyline;
  size_t index;
};

std::vector<Seg> segmentsOf(const std::vector<ConstraintPolyline>& ps) {
  std::vector<Seg> out;
  for (size_t i = 0; i < ps.size(); ++i) {
    const auto& p = ps[i].points;
    const size_t n = ps[i].closed ? p.size() : p.size() - 1;
    for (size_t k = 0; k < n; ++k) out.push_back({p[k], p[(k + 1) % p.size()], i, k});
  }
  return out;
}

double cross(const Vector2d& u, const Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

bool properlyCross(const Seg& s, const Seg& t) {
  const double o1 = cross(s.b - s.a, t.a - s.a), o2 = cross(s.b - s.a, t.b - s.a);
  const double o3 = cross(t.b - t.a, s.a - t.a), o4 = cross(t.b - t.a, s.b - t.a);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

// Every kept free segment is at least `sep` from every kept segment of another input polyline,
// and no two kept segments of different input polylines cross.
void expectClean(const SeparatedConstraints& out, double sep) {
  const std::vector<Seg> segs = segmentsOf(out.polylines);
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = i + 1; j < segs.size(); ++j) {
      const Seg& s = segs[i];
      const Seg& t = segs[j];
      if (out.source[s.polyline] == out.source[t.polyline]) continue;  // pieces of one input polyline
      EXPECT_FALSE(properlyCross(s, t)) << "polylines " << s.polyline << " and " << t.polyline << " cross";
      if (out.polylines[s.polyline].fixed && out.polylines[t.polyline].fixed) continue;
      const double d = std::min({pointSegmentDistance(s.a, t.a, t.b), pointSegmentDistance(s.b, t.a, t.b),
                                 pointSegmentDistance(t.a, s.a, s.b), pointSegmentDistance(t.b, s.a, s.b)});
      EXPECT_GE(d, sep) << "polylines " << s.polyline << " and " << t.polyline;
    }
}

ConstraintPolyline circle(const Vector2d& c, double r, int n, bool fixed = false) {
  ConstraintPolyline p{{}, true, fixed};
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * std::numbers::pi * k / n;
    p.points.push_back(c + r * Vector2d(std::cos(t), std::sin(t)));
  }
  return p;
}

TEST(SeparateConstraints, SeparateRingsPassThroughUnchanged) {
  const std::vector<ConstraintPolyline> in{circle({0, 0}, 1.0, 64), circle({0, 0}, 0.5, 32), circle({3, 0}, 1.0, 64, true)};
  const SeparatedConstraints out = separateConstraints(in, 0.01);
  ASSERT_EQ(out.polylines.size(), 3u);
  EXPECT_EQ(out.dropped_vertices, 0);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out.polylines[i].points, in[i].points);
    EXPECT_TRUE(out.polylines[i].closed);
  }
}

TEST(SeparateConstraints, ASpikeIsCut) {
  // The fold the generator found: P50 runs past P51 along the same line and comes back.
  ConstraintPolyline ring{{{0, 0}, {1, 0}, {1.0002, 0}, {1.0001, 0.0}, {1, 1}, {0, 1}}, true, false};
  const SeparatedConstraints out = separateConstraints({ring}, 1e-3);
  EXPECT_GT(out.dropped_vertices, 0);
  for (const auto& p : out.polylines) EXPECT_FALSE(p.closed);
  expectClean(out, 1e-3);
}

TEST(SeparateConstraints, ContoursGiveWayToLinesAndToEachOther) {
  // A free ring crossing a fixed line and touching another free ring.
  ConstraintPolyline line{{{-2, 0.5}, {2, 0.5}}, false, true};
  const std::vector<ConstraintPolyline> in{line, circle({0, 0}, 1.0, 128), circle({2.0, 0}, 1.0, 128)};
  const SeparatedConstraints out = separateConstraints(in, 0.02);
  EXPECT_EQ(out.polylines.front().points, line.points) << "fixed polylines are never changed";
  EXPECT_GT(out.dropped_vertices, 0);
  expectClean(out, 0.02);
}

TEST(SeparateConstraints, SeededRandomRingsAreAlwaysCleanedIntoAPlanarGraph) {
  std::mt19937_64 rng(20261216);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53); };
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<ConstraintPolyline> in;
    in.push_back({{{uniform(-1, 1), uniform(-1, 1)}, {uniform(-1, 1), uniform(-1, 1)}}, false, true});
    const int rings = 2 + static_cast<int>(rng() % 4);
    for (int k = 0; k < rings; ++k) {
      ConstraintPolyline p =
          circle({uniform(-0.5, 0.5), uniform(-0.5, 0.5)}, uniform(0.05, 0.8), 8 + static_cast<int>(rng() % 60));
      for (auto& q : p.points) q += Vector2d(uniform(-0.01, 0.01), uniform(-0.01, 0.01));  // jitter: folds, pinches
      p.closed = rng() % 3 != 0;
      in.push_back(std::move(p));
    }
    const double sep = uniform(1e-4, 0.02);
    const SeparatedConstraints out = separateConstraints(in, sep);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectClean(out, sep);
    if (HasFailure()) break;
  }
}

TEST(SeparateConstraints, RefusesABadSeparation) {
  EXPECT_THROW(separateConstraints({}, 0.0), std::invalid_argument);
  EXPECT_THROW(separateConstraints({}, NAN), std::invalid_argument);
}

}  // namespace
}  // namespace furrow::region
