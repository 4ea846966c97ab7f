// Stroke cleaning: the kernel on its own, and validateLines on 1,000 seeded sets of drawn strokes
// (jitter, collinear runs, near-duplicates, tiny segments, near-coincident ends), each checked
// against the drawn input by brute force.
#include "furrow/region/clean_strokes.h"
#include "furrow/region/nearest_site.h"
#include "furrow/region/wrinkle_lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace furrow::region {
namespace {

using Eigen::Vector2d;
using Polyline = std::vector<Vector2d>;

// Distance from p to the polyline (brute force over every segment).
double distanceToPolyline(const Vector2d& p, const Polyline& line) {
  double best = INFINITY;
  for (size_t k = 0; k + 1 < line.size(); ++k) best = std::min(best, pointSegmentDistance(p, line[k], line[k + 1]));
  return best;
}

// Symmetric Hausdorff distance, brute force: every point of `a` against `b`, and points sampled
// densely along every segment of `b` against `a` (and the other way round).
double hausdorff(const Polyline& a, const Polyline& b) {
  double worst = 0.0;
  for (const auto* pair : {&a, &b}) {
    const Polyline& from = *pair;
    const Polyline& to = pair == &a ? b : a;
    for (size_t k = 0; k + 1 < from.size(); ++k)
      for (int s = 0; s <= 4; ++s) worst = std::max(worst, distanceToPolyline(from[k] + (from[k + 1] - from[k]) * (s / 4.0), to));
  }
  return worst;
}

// Small portable generator (splitmix64): the same sets on every platform.
struct Rng {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform(double lo = 0.0, double hi = 1.0) { return lo + (hi - lo) * (next() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1)); }
};

// A drawn stroke from `start` heading `angle`, at least `min_length` long: a gently bending path
// (<= 25 degrees per control step, only towards `bend_sign` if not 0) sampled every `step`, with jitter, exact collinear runs,
// near-duplicate points and tiny segments mixed in.
Polyline drawStroke(Rng& rng, Vector2d start, double angle, double step, double jitter, double min_length, int bend_sign = 0) {
  Polyline out{start};
  Vector2d p = start;
  const int controls = rng.integer(1, 4);
  const int min_samples = static_cast<int>(std::ceil(min_length / (step * controls)));
  for (int c = 0; c < controls; ++c) {
    angle += bend_sign == 0 ? rng.uniform(-0.44, 0.44) : bend_sign * rng.uniform(0.0, 0.44);
    const Vector2d dir(std::cos(angle), std::sin(angle));
    const int samples = min_samples + rng.integer(0, 3);
    const bool collinear_run = rng.uniform() < 0.3;
    for (int s = 1; s <= samples; ++s) {
      const Vector2d on_path = p + dir * (step * s);
      Vector2d q = collinear_run ? on_path : Vector2d(on_path + Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1)) * jitter);
      out.push_back(q);
      const double r = rng.uniform();
      if (r < 0.05) out.push_back(q);                                              // exact duplicate
      else if (r < 0.10) out.push_back(q + Vector2d(1e-13, -1e-13));               // near-duplicate
      else if (r < 0.15) out.push_back(q + Vector2d(1e-7 * rng.uniform(), 1e-7));  // tiny segment
    }
    p += dir * (step * samples);
  }
  return out;
}

// One to three lines: a stroke, maybe a second one starting within the snap tolerance of its
// end (leaving at 60-160 degrees from its last direction, bending away), maybe a third far away.
std::vector<WrinkleLine> drawSet(uint64_t seed) {
  Rng rng{seed};
  std::vector<WrinkleLine> lines;
  auto make = [&](const std::string& name, Polyline pts, double a_uv, double sigma) {
    WrinkleLine l;
    l.name = name;
    l.points = std::move(pts);
    l.sigma = sigma;
    l.a0 = a_uv * sigma;
    l.h0 = 0.3 * l.a0;
    lines.push_back(std::move(l));
  };
  // Half-widths 0.004-0.02 UV; strokes 6-8 half-widths long (< 0.2 UV), sampled every 0.3-3
  // tolerances, with jitter up to one tolerance (a0 / 20): a stroke as a drawing tool exports it.
  const double sigma = rng.uniform(0.2, 5.0), a_uv = rng.uniform(0.004, 0.02), tol = a_uv / 20;
  const double step = tol * rng.uniform(0.3, 3.0), jitter = tol * rng.uniform(0.0, 1.0), length = a_uv * rng.uniform(6, 8);
  const double angle = rng.uniform(0, 2 * M_PI);
  Polyline first = drawStroke(rng, Vector2d(0.5, 0.5) + Vector2d(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)), angle, step,
                              jitter, length);
  const Vector2d end = first.back();
  Vector2d before = first.front();  // a point one half-width back along the stroke: its end direction
  for (size_t k = first.size(); k-- > 0;)
    if ((first[k] - end).norm() > a_uv) {
      before = first[k];
      break;
    }
  const double end_angle = std::atan2(end.y() - before.y(), end.x() - before.x());
  make("stroke", first, a_uv, sigma);
  if (rng.uniform() < 0.6) {
    const Vector2d near_end = end + Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1)) * 0.5e-4;
    const int side = rng.uniform() < 0.5 ? 1 : -1;  // it leaves to one side and bends away from the stroke
    const double turn = side * rng.uniform(M_PI / 3, M_PI * 0.9);
    const double a_branch = rng.uniform(0.004, 0.02);
    make("branch",
         drawStroke(rng, near_end, end_angle + M_PI + turn, a_branch / 20 * rng.uniform(0.3, 3.0),
                    a_branch / 20 * rng.uniform(0.0, 1.0), a_branch * rng.uniform(6, 8), side),
         a_branch, sigma);
  }
  if (rng.uniform() < 0.3) {  // a short stroke in a corner no other stroke reaches
    Polyline far = drawStroke(rng, Vector2d(0.02, 0.98), -0.8, 1e-4, 2e-5, 0.03);
    bool clear = true;
    for (const auto& l : lines)
      for (const Vector2d& p : l.points) clear &= (p - Vector2d(0.02, 0.98)).norm() > 0.1;
    if (clear) make("far", std::move(far), 0.005, sigma);
  }
  return lines;
}

TEST(CleanStroke, KeepsEndsAndFixedPointsAndDropsCollinearAndDuplicates) {
  Polyline drawn;
  for (int k = 0; k <= 100; ++k) drawn.push_back({0.01 * k, 0.0});
  drawn.insert(drawn.begin() + 50, drawn[50]);  // a duplicate
  std::vector<char> fixed(drawn.size(), 0);
  fixed[30] = 1;
  const CleanedStroke c = cleanStroke(drawn, 1e-3, fixed);
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.kept, (std::vector<int>{0, 30, static_cast<int>(drawn.size()) - 1}));
  EXPECT_EQ(c.dropped, static_cast<int>(drawn.size()) - 3);
  EXPECT_LE(c.max_deviation, 1e-15);
}

TEST(CleanStroke, KeepsCornersBeyondTheTolerance) {
  const Polyline drawn{{0, 0}, {0.5, 0.0004}, {1, 0}, {1, 1}};
  const CleanedStroke c = cleanStroke(drawn, 1e-3);
  EXPECT_EQ(c.kept, (std::vector<int>{0, 2, 3}));
  EXPECT_NEAR(c.max_deviation, 0.0004, 1e-15);
  EXPECT_EQ(cleanStroke(drawn, 1e-4).kept, (std::vector<int>{0, 1, 2, 3}));  // 0.0004 > tolerance / 2
}

TEST(CleanStroke, MergesTinySegments) {
  // A corner drawn with a second point 1e-4 beyond it: the tiny segment goes.
  const Polyline drawn{{0, 0}, {1, 0}, {1.0001, 0.00005}, {1, 1}};
  const CleanedStroke c = cleanStroke(drawn, 1e-3);
  ASSERT_EQ(c.points.size(), 3u);
  for (size_t k = 1; k < c.points.size(); ++k) EXPECT_GE((c.points[k] - c.points[k - 1]).norm(), 1e-3);
  EXPECT_LE(c.max_deviation, 1e-3);
}

// Two fixed copies of one point with a tiny spike between them (a stroke that comes back through
// its own point, noded: the point twice in the line): the spike's tip goes and so does the second
// copy, so no cleaned segment has zero length (found by furrow_region_stress, set 66651 of seed 1).
TEST(CleanStroke, MergesTwoFixedCopiesOfOnePointLeftSideBySide) {
  const Vector2d p(0.7312875633156316, 0.5772349208569981);
  const Polyline drawn{{0.70, 0.62}, p, {0.7312876293770069, 0.5772348249202672}, p, {0.74, 0.56}};
  const std::vector<char> fixed{0, 1, 0, 1, 0};
  const CleanedStroke c = cleanStroke(drawn, 1e-4, fixed);
  EXPECT_EQ(c.kept, (std::vector<int>{0, 1, 4}));
  for (size_t k = 1; k < c.points.size(); ++k) EXPECT_GT((c.points[k] - c.points[k - 1]).norm(), 1e-12);
  // At the end of the line the line's last point stands for both.
  const Polyline at_end{{0.70, 0.62}, p, {0.7312876293770069, 0.5772348249202672}, p};
  EXPECT_EQ(cleanStroke(at_end, 1e-4, {0, 1, 0, 1}).kept, (std::vector<int>{0, 3}));
}

// Does any pair of non-adjacent segments cross (brute force)?
bool selfCrosses(const Polyline& l) {
  auto orient = [](const Vector2d& a, const Vector2d& b, const Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  for (size_t i = 0; i + 1 < l.size(); ++i)
    for (size_t j = i + 2; j + 1 < l.size(); ++j) {
      const double o1 = orient(l[i], l[i + 1], l[j]), o2 = orient(l[i], l[i + 1], l[j + 1]);
      const double o3 = orient(l[j], l[j + 1], l[i]), o4 = orient(l[j], l[j + 1], l[i + 1]);
      if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    }
  return false;
}

TEST(CleanStroke, CutsASmallLoop) {
  // A straight stroke with a pigtail of 0.8 tolerances drawn at x = 0.5 (jitter crossing itself).
  const double tol = 1e-3;
  Polyline drawn;
  for (int k = 0; k <= 10; ++k) drawn.push_back({0.05 * k, 0.0});
  const Polyline loop{{0.5, 0.0}, {0.5008, 0.0006}, {0.4996, 0.0008}, {0.4994, -0.0003}, {0.5010, -0.0002}};
  drawn.insert(drawn.begin() + 11, loop.begin() + 1, loop.end());
  for (int k = 11; k <= 20; ++k) drawn.push_back({0.05 * k, 0.0});
  ASSERT_TRUE(selfCrosses(drawn));
  const CleanedStroke c = cleanStroke(drawn, tol);
  EXPECT_FALSE(selfCrosses(c.points));
  EXPECT_LE(c.max_deviation, tol);
  for (const Vector2d& p : drawn) EXPECT_LE(distanceToPolyline(p, c.points), tol);
  // A loop larger than the tolerance is the drawing: kept.
  Polyline big = drawn;
  for (size_t k = 11; k < 15; ++k) big[k] = Vector2d(0.5, 0.0) + (big[k] - Vector2d(0.5, 0.0)) * 10.0;
  EXPECT_TRUE(selfCrosses(cleanStroke(big, tol).points));
}

TEST(CleanStroke, DegenerateInputsGiveAResult) {
  EXPECT_EQ(cleanStroke({{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}}, 1e-3).points.size(), 2u);  // keeps both ends
  EXPECT_EQ(cleanStroke({{0.5, 0.5}, {0.6, 0.5}}, 0.0).points.size(), 2u);
  EXPECT_THROW(cleanStroke({{0, 0}, {1, 0}}, -1.0), std::invalid_argument);
  EXPECT_THROW(cleanStroke({{0, 0}, {1, 0}}, NAN), std::invalid_argument);
  EXPECT_THROW(cleanStroke({{0, 0}, {1, 0}}, 1e-3, {1}), std::invalid_argument);
}

TEST(CleanStroke, HundredThousandJitteredPoints) {
  Rng rng{7};
  Polyline drawn;
  for (int k = 0; k < 100000; ++k)
    drawn.push_back({1e-5 * k + rng.uniform(-2e-5, 2e-5), 0.3 * std::sin(1e-5 * k * 3) + rng.uniform(-2e-5, 2e-5)});
  const double tol = 1e-4;
  const CleanedStroke c = cleanStroke(drawn, tol);
  EXPECT_LT(c.points.size(), 2000u);
  EXPECT_LE(c.max_deviation, tol);
  EXPECT_EQ(c.points.front(), drawn.front());
  EXPECT_EQ(c.points.back(), drawn.back());
  for (size_t k = 0; k < drawn.size(); k += 97) EXPECT_LE(distanceToPolyline(drawn[k], c.points), tol) << k;
}

// Is line point k a junction or end (kept fixed by validateLines)?
bool isFixed(const LineSet& s, int line, size_t k) {
  const auto& pts = s.lines[static_cast<size_t>(line)].points;
  if (k == 0 || k + 1 == pts.size() || s.source_index[static_cast<size_t>(line)][k] < 0) return true;
  for (size_t other = 0; other < s.lines.size(); ++other)
    if (static_cast<int>(other) != line)
      for (const Vector2d& q : s.lines[other].points)
        if (q == pts[k]) return true;
  // A point the line itself meets again, not next to this occurrence (a self-touch).
  for (size_t j = 0; j < pts.size(); ++j)
    if (pts[j] == pts[k] && (j + 1 < k || j > k + 1)) return true;
  return false;
}

// A segment [k, k + 1] shorter than the tolerance is allowed when both ends are fixed, or when
// dropping a free end would leave a drawn point of its range farther than `tol` from the new
// segment (brute force over the drawn points between the neighbours' source indices).
bool tinySegmentIsForced(const LineSet& s, int line, size_t k, const Polyline& drawn, double tol) {
  const auto& pts = s.lines[static_cast<size_t>(line)].points;
  const auto& src = s.source_index[static_cast<size_t>(line)];
  for (size_t v : {k, k + 1}) {
    if (isFixed(s, line, v)) continue;
    const int from = src[v - 1], to = src[v + 1];
    if (from < 0 || to < 0) continue;  // a neighbour inserted at a junction: its range is not drawn
    double worst = 0.0;
    for (int d = from; d <= to; ++d)
      worst = std::max(worst, pointSegmentDistance(drawn[static_cast<size_t>(d)], pts[v - 1], pts[v + 1]));
    if (worst <= tol) return false;
  }
  return true;
}

TEST(CleanStroke, ThousandDrawnSetsStayWithinToleranceOfTheDrawnStrokes) {
  const LineValidationOptions options;
  int sets = 0, lines_checked = 0, forced_tiny = 0;
  long dropped = 0;
  for (uint64_t seed = 1; seed <= 1000; ++seed) {
    const std::vector<WrinkleLine> drawn = drawSet(seed);
    LineSet s;
    ASSERT_NO_THROW(s = validateLines(drawn, options)) << "seed " << seed;
    ++sets;
    ASSERT_EQ(s.lines.size(), drawn.size());
    ASSERT_EQ(s.max_deviation.size(), drawn.size());
    ASSERT_EQ(s.dropped_points.size(), drawn.size());
    for (int i = 0; i < static_cast<int>(drawn.size()); ++i) {
      const Polyline& in = drawn[static_cast<size_t>(i)].points;
      const Polyline& out = s.lines[static_cast<size_t>(i)].points;
      const double sigma = drawn[static_cast<size_t>(i)].sigma,
                   tol = options.simplify_tolerance * drawn[static_cast<size_t>(i)].a0 / sigma;
      const std::string at = "seed " + std::to_string(seed) + " line " + std::to_string(i);
      // Ends kept (moved at most by snapping).
      ASSERT_EQ(s.source_index[static_cast<size_t>(i)].front(), 0) << at;
      ASSERT_EQ(s.source_index[static_cast<size_t>(i)].back(), static_cast<int>(in.size()) - 1) << at;
      const double moved = std::max((out.front() - in.front()).norm(), (out.back() - in.back()).norm());
      EXPECT_LE(moved, options.snap_tolerance) << at;
      for (size_t k = 1; k < out.size(); ++k) EXPECT_GT((out[k] - out[k - 1]).norm(), 1e-12) << at << " point " << k;
      EXPECT_LE(hausdorff(in, out), tol + moved + 1e-12) << at;
      EXPECT_LE(s.max_deviation[static_cast<size_t>(i)], tol * sigma * (1 + 1e-12)) << at;
      for (size_t k = 0; k + 1 < out.size(); ++k)
        if ((out[k + 1] - out[k]).norm() < tol) {
          EXPECT_TRUE(tinySegmentIsForced(s, i, k, in, tol)) << at << " segment " << k << " is " << (out[k + 1] - out[k]).norm();
          ++forced_tiny;
        }
      dropped += s.dropped_points[static_cast<size_t>(i)];
      ++lines_checked;
    }
  }
  EXPECT_EQ(sets, 1000);
  EXPECT_GT(dropped, 100L * lines_checked);  // the strokes are really simplified
  RecordProperty("lines", lines_checked);
  RecordProperty("forced_tiny_segments", forced_tiny);
  RecordProperty("dropped_points", static_cast<int>(dropped));
}

TEST(CleanStroke, ValidationIsDeterministic) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const LineSet a = validateLines(drawSet(seed)), b = validateLines(drawSet(seed));
    for (size_t i = 0; i < a.lines.size(); ++i) {
      EXPECT_EQ(a.lines[i].points, b.lines[i].points);
      EXPECT_EQ(a.max_deviation[i], b.max_deviation[i]);
    }
  }
}

}  // namespace
}  // namespace furrow::region
