// WrinkleLines: validation errors, JSON schema, snapping, junctions and groups.
#include "furrow/region/nearest_site.h"
#include "furrow/region/read_lines.h"
#include "furrow/region/wrinkle_lines.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>

namespace furrow::region {
namespace {

using Eigen::Vector2d;
using test::line;

// Expects validateLines to throw a LineError whose message contains every fragment.
void expectLineError(std::vector<WrinkleLine> lines, const std::vector<std::string>& fragments,
                     const LineValidationOptions& o = {}) {
  try {
    validateLines(std::move(lines), o);
    FAIL() << "no error; expected " << fragments[0];
  } catch (const LineError& e) {
    for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

std::vector<WrinkleLine> okPlus(WrinkleLine bad) { return {line("ok", {{0.1, 0.1}, {0.2, 0.1}}), std::move(bad)}; }

TEST(WrinkleLines, FewerThanTwoPoints) {
  expectLineError(okPlus(line("lonely", {{0.5, 0.5}})), {"\"lonely\"", "#1", "at least 2 points"});
}

TEST(WrinkleLines, DuplicatePointsAreCleanedNotRefused) {
  const LineSet s = validateLines(okPlus(line("dup", {{0.5, 0.5}, {0.6, 0.5}, {0.6, 0.5}, {0.7, 0.52}})));
  const auto& pts = s.lines[1].points;
  for (size_t k = 1; k < pts.size(); ++k) EXPECT_GT((pts[k] - pts[k - 1]).norm(), 1e-12);
  EXPECT_EQ(pts.back(), Vector2d(0.7, 0.52));
  EXPECT_EQ(s.dropped_points[1], 1);
  expectLineError(okPlus(line("dot", {{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}})), {"\"dot\"", "#1", "zero length"});
}

TEST(WrinkleLines, DrawnStrokeIsSimplifiedWithinTolerance) {
  // 301 points along a gentle arc with 1e-5 jitter; a0 = 0.02 model, sigma 2: tolerance
  // a0 / 20 = 1e-3 model = 5e-4 UV.
  std::vector<Vector2d> pts;
  for (int k = 0; k <= 300; ++k) {
    const double t = k / 300.0;
    pts.push_back({0.2 + 0.5 * t + 1e-5 * std::sin(37.0 * k), 0.5 + 0.05 * std::sin(3.0 * t) + 1e-5 * std::cos(53.0 * k)});
  }
  const LineSet s = validateLines({line("arc", pts, 0.02, 2.0)});
  EXPECT_LT(s.lines[0].points.size(), 30u);
  EXPECT_EQ(s.dropped_points[0], static_cast<int>(pts.size() - s.lines[0].points.size()));
  EXPECT_GT(s.max_deviation[0], 0.0);
  EXPECT_LE(s.max_deviation[0], 0.02 / 20);
  for (const Vector2d& p : pts) {
    double d = INFINITY;
    for (size_t k = 0; k + 1 < s.lines[0].points.size(); ++k)
      d = std::min(d, pointSegmentDistance(p, s.lines[0].points[k], s.lines[0].points[k + 1]));
    EXPECT_LE(d, 5e-4);
  }
  // A finer tolerance keeps more points; 0 keeps every non-collinear one.
  LineValidationOptions fine;
  fine.simplify_tolerance = 0.005;
  EXPECT_GT(validateLines({line("arc", pts, 0.02, 2.0)}, fine).lines[0].points.size(), s.lines[0].points.size());
  fine.simplify_tolerance = 0.0;
  EXPECT_EQ(validateLines({line("arc", pts, 0.02, 2.0)}, fine).lines[0].points.size(), pts.size());
}

TEST(WrinkleLines, JunctionsSurviveCleaning) {
  // A densely drawn bar; a leg ends on one of its drawn points, another leg near its interior:
  // both stay junctions (vertices of the bar) after the bar is cleaned to a few points.
  std::vector<Vector2d> bar;
  for (int k = 0; k <= 200; ++k) bar.push_back({0.2 + 0.003 * k, 0.5});
  const LineSet s =
      validateLines({line("bar", bar), line("leg", {{0.5, 0.3}, bar[100]}), line("leg2", {{0.65, 0.3}, {0.6505, 0.49996}})});
  const auto& cleaned = s.lines[0].points;
  EXPECT_LE(cleaned.size(), 4u);
  EXPECT_NE(std::find(cleaned.begin(), cleaned.end(), s.lines[1].points.back()), cleaned.end());
  EXPECT_NE(std::find(cleaned.begin(), cleaned.end(), s.lines[2].points.back()), cleaned.end());
}

TEST(WrinkleLines, NonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectLineError(okPlus(line("n", {{0.5, 0.5}, {nan, 0.5}})), {"\"n\"", "point 1", "not finite"});
  WrinkleLine l = line("inf", {{0.5, 0.5}, {0.6, 0.5}});
  l.a0 = std::numeric_limits<double>::infinity();
  expectLineError(okPlus(l), {"\"inf\"", "a0", "not finite"});
}

TEST(WrinkleLines, OutsideChart) {
  expectLineError(okPlus(line("out", {{0.5, 0.5}, {1.2, 0.5}})), {"\"out\"", "point 1", "outside the UV chart"});
  LineValidationOptions rect;
  rect.chart.min = {0.0, 0.0};
  rect.chart.max = {0.5, 1.0};
  expectLineError({line("r", {{0.1, 0.5}, {0.6, 0.5}})}, {"\"r\"", "point 1", "outside"}, rect);
  LineValidationOptions tri;
  tri.chart.polygon = {{0, 0}, {1, 0}, {0, 1}};
  expectLineError({line("t", {{0.1, 0.1}, {0.3, 0.3}, {0.6, 0.6}})}, {"\"t\"", "point 2", "outside"}, tri);
  EXPECT_NO_THROW(validateLines({line("t", {{0.1, 0.1}, {0.3, 0.3}, {0.5, 0.5}})}, tri));  // on the boundary
}

TEST(WrinkleLines, ParameterRanges) {
  WrinkleLine l = line("p", {{0.5, 0.5}, {0.6, 0.5}});
  l.a0 = 0.0;
  expectLineError(okPlus(l), {"\"p\"", "a0", "> 0"});
  l = line("p", {{0.5, 0.5}, {0.6, 0.5}});
  l.h0 = -1e-3;
  expectLineError(okPlus(l), {"\"p\"", "h0", ">= 0"});
  l = line("p", {{0.5, 0.5}, {0.6, 0.5}});
  l.reach = 2.0 * l.a0;
  expectLineError(okPlus(l), {"\"p\"", "reach", "> 2 a0"});
  l = line("p", {{0.5, 0.5}, {0.6, 0.5}});
  l.taper = -1.0;
  expectLineError(okPlus(l), {"\"p\"", "taper"});
  l = line("p", {{0.5, 0.5}, {0.6, 0.5}});
  l.sigma = 0.0;
  expectLineError(okPlus(l), {"\"p\"", "sigma"});
  expectLineError(okPlus(line("ok", {{0.5, 0.5}, {0.6, 0.5}})), {"\"ok\"", "duplicate name"});
  expectLineError(okPlus(line("", {{0.5, 0.5}, {0.6, 0.5}})), {"#1", "empty name"});
}

TEST(WrinkleLines, AnEndJitteringBackNeverAttachesToItsOwnLine) {
  // The last drawn point comes back to 3e-5 from the stroke's own last segment: jitter, not a
  // T-junction of the line with itself (which collapsed the line before).
  const LineSet s = validateLines({line("hook", {{0.2, 0.5}, {0.4, 0.5}, {0.45, 0.5}, {0.4400, 0.50003}})});
  EXPECT_TRUE(s.junctions.empty());
  EXPECT_EQ(s.lines[0].points.front(), Vector2d(0.2, 0.5));
  EXPECT_EQ(s.lines[0].points.back(), Vector2d(0.44, 0.50003));
}

TEST(WrinkleLines, EndsOfThreeLinesNearOnePointBecomeOneJunction) {
  // Three strokes whose ends lie within 1e-4 of each other (a remesh crash before): one point.
  const LineSet s = validateLines({line("a", {{0.3, 0.5}, {0.5, 0.5}}), line("b", {{0.50006, 0.50003}, {0.6, 0.6}}),
                                   line("c", {{0.49997, 0.50005}, {0.5, 0.3}})});
  EXPECT_EQ(s.lines[1].points.front(), s.lines[0].points.back());
  EXPECT_EQ(s.lines[2].points.front(), s.lines[0].points.back());
  EXPECT_EQ(s.groups.size(), 1u);
}

TEST(WrinkleLines, RandomInputsGiveALineSetOrALineError) {
  // Not drawable on purpose: random points (duplicates, loops, overlaps, crossings) and random
  // magnitudes. Whatever happens is a LineSet or a LineError, never another exception or a crash.
  uint64_t state = 99;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return (state >> 11) * 0x1.0p-53;
  };
  const double magnitudes[] = {0.0, 1e-300, 1e-9, 1e-3, 0.01, 0.1, 3.0, 1e308, -1.0};
  int accepted = 0, refused = 0;
  for (int set = 0; set < 2000; ++set) {
    std::vector<WrinkleLine> lines;
    const int count = 1 + static_cast<int>(next() * 4);
    for (int i = 0; i < count; ++i) {
      std::vector<Vector2d> pts;
      const int n = 1 + static_cast<int>(next() * 8);
      for (int k = 0; k < n; ++k) {
        const double r = next();
        if (r < 0.2 && !pts.empty()) pts.push_back(pts.back());                 // duplicate
        else if (r < 0.3 && !pts.empty()) pts.push_back(pts.front());           // loop
        else if (r < 0.4 && !lines.empty()) pts.push_back(lines[0].points[0]);  // shared
        else pts.push_back({0.3 + 0.4 * next(), 0.3 + 0.4 * next()});
      }
      WrinkleLine l =
          line("l" + std::to_string(i), pts, next() < 0.8 ? 0.002 + 0.02 * next() : magnitudes[static_cast<int>(next() * 9)]);
      if (next() < 0.1) l.sigma = magnitudes[static_cast<int>(next() * 9)];
      if (next() < 0.1) l.gain = magnitudes[static_cast<int>(next() * 9)];
      if (next() < 0.1) l.reach = magnitudes[static_cast<int>(next() * 9)];
      lines.push_back(std::move(l));
    }
    try {
      const LineSet s = validateLines(lines);
      ++accepted;
      for (const auto& l : s.lines)
        for (size_t k = 1; k < l.points.size(); ++k) ASSERT_GT((l.points[k] - l.points[k - 1]).norm(), 1e-12) << "set " << set;
    } catch (const LineError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(accepted, 100);
  EXPECT_GT(refused, 100);
}

TEST(WrinkleLines, MagnitudesOutOfScaleWithTheChartAreRefused) {
  auto with = [](auto edit) {
    WrinkleLine l = line("m", {{0.5, 0.5}, {0.6, 0.5}});
    edit(l);
    return okPlus(l);
  };
  expectLineError(with([](WrinkleLine& l) { l.a0 = 1e308; }), {"\"m\"", "#1", "a0", "too large"});
  expectLineError(with([](WrinkleLine& l) { l.a0 = 0.3; }), {"\"m\"", "#1", "reach (default 20/3 a0)", "chart diagonal"});
  expectLineError(with([](WrinkleLine& l) { l.reach = 1e308; }), {"\"m\"", "reach", "chart diagonal"});
  expectLineError(with([](WrinkleLine& l) { l.gain = 1e308; }), {"\"m\"", "gain", "[0, 100]"});
  expectLineError(with([](WrinkleLine& l) { l.sigma = 1e-300; }), {"\"m\"", "sigma too small", "half the chart diagonal"});
  expectLineError(with([](WrinkleLine& l) { l.sigma = 1e300; }), {"\"m\"", "a0 / sigma", "below 1e-6", "sigma too large"});
  expectLineError(with([](WrinkleLine& l) { l.a0 = 1e-7 * 0.36, l.h0 = 0, l.sigma = 0.36; }), {"\"m\"", "a0", "too small"});
  expectLineError(with([](WrinkleLine& l) { l.h0 = 1e308; }), {"\"m\"", "h0", "exceeds the reach"});
  expectLineError(with([](WrinkleLine& l) { l.depthLimit = 1e308; }), {"\"m\"", "depthLimit", "exceeds the reach"});
  expectLineError(with([](WrinkleLine& l) { l.depthLimit = INFINITY; }), {"\"m\"", "depthLimit", "not finite"});
  expectLineError(with([](WrinkleLine& l) { l.taper = 1e308; }), {"\"m\"", "taper", "chart diagonal"});
  // The bounds scale with the chart: the same reach fits a chart 10 times larger.
  WrinkleLine wide = line("w", {{0.5, 0.5}, {0.6, 0.5}});
  wide.reach = 3.0;
  expectLineError({wide}, {"\"w\"", "reach"});
  LineValidationOptions big;
  big.chart.max = {10.0, 10.0};
  EXPECT_NO_THROW(validateLines({wide}, big));
}

TEST(WrinkleLines, OptionsAndPointCountsAreChecked) {
  LineValidationOptions o;
  o.simplify_tolerance = 0.8;
  expectLineError({line("a", {{0.2, 0.5}, {0.6, 0.5}})}, {"simplify_tolerance", "[0, 0.5]"}, o);
  o = {};
  o.snap_tolerance = 1.0;
  expectLineError({line("a", {{0.2, 0.5}, {0.6, 0.5}})}, {"snap_tolerance", "chart diagonal"}, o);
  o = {};
  o.max_points_per_line = 10;
  std::vector<Vector2d> many;
  for (int k = 0; k < 11; ++k) many.push_back({0.2 + 0.01 * k, 0.5});
  expectLineError({line("long", many)}, {"\"long\"", "11 points", "max_points_per_line = 10"}, o);
}

TEST(WrinkleLines, NearParallelOverlapNamesBothLines) {
  // 50 parallel lines 1e-4 UV apart (a = 0.01 UV): the same crease drawn 50 times.
  std::vector<WrinkleLine> lines;
  for (int k = 0; k < 50; ++k) lines.push_back(line("p" + std::to_string(k), {{0.2, 0.5 + 1e-4 * k}, {0.6, 0.5 + 1e-4 * k}}));
  expectLineError(lines, {"line \"p0\" (#0)", "line \"p1\" (#1)", "overlap"});
  // A near-collinear overlap along part of both lines.
  expectLineError({line("a", {{0.2, 0.5}, {0.5, 0.5}}), line("b", {{0.4, 0.5003}, {0.7, 0.5003}})},
                  {"\"a\"", "\"b\"", "overlap"});
  // Lines at 2 a apart, lines crossing at 30 degrees and branches sharing an end at 30 degrees
  // are not overlaps.
  EXPECT_NO_THROW(validateLines({line("a", {{0.2, 0.5}, {0.6, 0.5}}), line("b", {{0.2, 0.52}, {0.6, 0.52}})}));
  EXPECT_NO_THROW(validateLines(
      {line("a", {{0.2, 0.5}, {0.6, 0.5}}), line("b", {{0.4 - 0.1 * std::cos(M_PI / 6), 0.5 - 0.1 * std::sin(M_PI / 6)},
                                                       {0.4 + 0.1 * std::cos(M_PI / 6), 0.5 + 0.1 * std::sin(M_PI / 6)}})}));
  EXPECT_NO_THROW(validateLines({line("a", {{0.2, 0.5}, {0.6, 0.5}}),
                                 line("b", {{0.6, 0.5}, {0.6 - 0.2 * std::cos(M_PI / 6), 0.5 + 0.2 * std::sin(M_PI / 6)}})}));
  // Shallow angles are creases too (a palm's branches): a crossing at 3 degrees, a branch at 2.
  const double c3 = std::cos(3.0 * M_PI / 180.0), s3 = std::sin(3.0 * M_PI / 180.0);
  EXPECT_NO_THROW(validateLines(
      {line("a", {{0.2, 0.5}, {0.6, 0.5}}), line("b", {{0.4 - 0.2 * c3, 0.5 - 0.2 * s3}, {0.4 + 0.2 * c3, 0.5 + 0.2 * s3}})}));
  const double c2 = std::cos(2.0 * M_PI / 180.0), s2 = std::sin(2.0 * M_PI / 180.0);
  EXPECT_NO_THROW(
      validateLines({line("a", {{0.2, 0.5}, {0.6, 0.5}}), line("b", {{0.6, 0.5}, {0.6 - 0.3 * c2, 0.5 + 0.3 * s2}})}));
  // ... but not the same stroke drawn twice at a twentieth of a apart.
  expectLineError({line("a", {{0.2, 0.5}, {0.6, 0.5}}), line("b", {{0.2, 0.5004}, {0.6, 0.5004}})},
                  {"\"a\"", "\"b\"", "overlap"});
}

TEST(WrinkleLines, CollinearOverlapIsAnError) {
  expectLineError({line("a", {{0.2, 0.5}, {0.6, 0.5}}), line("b", {{0.4, 0.5}, {0.8, 0.5}})}, {"\"a\"", "\"b\"", "overlap"});
}

TEST(WrinkleLines, DefaultReachPreservesVolume) {
  const WrinkleLine l = line("a", {{0.2, 0.5}, {0.6, 0.5}}, 0.03, 2.0);
  EXPECT_DOUBLE_EQ(reachModel(l), 20.0 / 3.0 * 0.03);
  EXPECT_DOUBLE_EQ(reachUv(l), 20.0 / 3.0 * 0.03 / 2.0);
}

TEST(WrinkleLines, NearEndsSnapTogether) {
  const LineSet s = validateLines({line("a", {{0.3, 0.5}, {0.5, 0.5}}), line("b", {{0.50004, 0.50003}, {0.6, 0.6}})});
  EXPECT_EQ(s.lines[1].points[0], s.lines[0].points[1]);
  EXPECT_EQ(s.groups.size(), 1u);
  // Beyond the tolerance they stay apart.
  LineValidationOptions o;
  o.snap_tolerance = 1e-5;
  const LineSet t = validateLines({line("a", {{0.3, 0.5}, {0.5, 0.5}}), line("b", {{0.50004, 0.50003}, {0.6, 0.6}})}, o);
  EXPECT_NE(t.lines[1].points[0], t.lines[0].points[1]);
}

TEST(WrinkleLines, EndOnInteriorMakesTJunction) {
  const LineSet s = validateLines({line("bar", {{0.3, 0.5}, {0.7, 0.5}}), line("leg", {{0.5, 0.3}, {0.5, 0.49995}})});
  ASSERT_EQ(s.lines[0].points.size(), 3u);  // the bar is split at the junction
  EXPECT_EQ(s.lines[0].points[1], s.lines[1].points[1]);
  EXPECT_NEAR(s.lines[0].points[1].y(), 0.5, 1e-15);
  EXPECT_EQ(s.source_index[0][1], -1);
  ASSERT_FALSE(s.junctions.empty());
  EXPECT_EQ(s.junctions[0].kind, Junction::Kind::TJunction);
}

// A branch drawn from a point of another line (its end exactly on that line's interior vertex, as a
// DCC's snapping draws it, and as the sample hand's palm-proximal-branch is) is a T-junction too,
// at either end of the branch, whichever line comes first.
TEST(WrinkleLines, EndExactlyOnAnotherLinesVertexMakesTJunction) {
  for (const bool branch_first : {false, true})
    for (const bool reversed : {false, true}) {
      WrinkleLine bar = line("bar", {{0.3, 0.5}, {0.5, 0.5}, {0.7, 0.5}});
      WrinkleLine leg = line("leg", {{0.5, 0.5}, {0.52, 0.4}, {0.5, 0.3}});
      if (reversed) std::reverse(leg.points.begin(), leg.points.end());
      const LineSet s = branch_first ? validateLines({leg, bar}) : validateLines({bar, leg});
      const int b = branch_first ? 1 : 0, l = 1 - b;
      const std::string at = std::string(branch_first ? "branch first" : "bar first") + (reversed ? ", reversed" : "");
      EXPECT_EQ(s.lines[static_cast<size_t>(b)].points.size(), 3u) << at;  // the vertex was there: no split
      ASSERT_EQ(s.junctions.size(), 1u) << at;
      EXPECT_EQ(s.junctions[0].kind, Junction::Kind::TJunction) << at;
      EXPECT_EQ(s.junctions[0].line, l) << at;
      EXPECT_EQ(s.junctions[0].other_line, b) << at;
      EXPECT_EQ(s.junctions[0].point, Eigen::Vector2d(0.5, 0.5)) << at;
      EXPECT_EQ(s.groups.size(), 1u) << at;
    }
}

// Two lines drawn through one common interior point of both meet there (a crossing, or two
// strokes touching at the point): one junction, so their depth and width are shared there.
TEST(WrinkleLines, LinesThroughACommonInteriorPointMeetThere) {
  for (const bool touching : {false, true}) {
    // Crossing: two diagonals through (0.5, 0.5); touching: a V and an upside-down V, apex to apex.
    const double end = touching ? 0.3 : 0.7;
    const LineSet s =
        validateLines({line("a", {{0.3, 0.3}, {0.5, 0.5}, {0.7, end}}), line("b", {{0.3, 0.7}, {0.5, 0.5}, {0.7, 1.0 - end}})});
    ASSERT_EQ(s.junctions.size(), 1u) << (touching ? "touching" : "crossing");
    EXPECT_EQ(s.junctions[0].kind, Junction::Kind::Crossing);
    EXPECT_EQ(s.junctions[0].point, Eigen::Vector2d(0.5, 0.5));
    EXPECT_EQ(s.lines[0].points.size(), 3u);
    EXPECT_EQ(s.lines[1].points.size(), 3u);
  }
}

TEST(WrinkleLines, CrossingBecomesSharedVertex) {
  const LineSet s = validateLines({line("a", {{0.3, 0.3}, {0.7, 0.7}}), line("b", {{0.3, 0.7}, {0.7, 0.3}})});
  ASSERT_EQ(s.lines[0].points.size(), 3u);
  ASSERT_EQ(s.lines[1].points.size(), 3u);
  EXPECT_EQ(s.lines[0].points[1], s.lines[1].points[1]);
  EXPECT_NEAR(s.lines[0].points[1].x(), 0.5, 1e-15);
  EXPECT_NEAR(s.lines[0].points[1].y(), 0.5, 1e-15);
}

TEST(WrinkleLines, GroupsByTouchOrOverlappingReach) {
  // reach = 20/3 * 0.01: lines 0.1 apart overlap (0.1 < 0.133), 0.2 apart do not.
  const LineSet s = validateLines({line("far", {{0.1, 0.9}, {0.3, 0.9}}), line("p", {{0.2, 0.3}, {0.6, 0.3}}),
                                   line("q", {{0.2, 0.4}, {0.6, 0.4}}), line("r", {{0.2, 0.6}, {0.6, 0.6}})});
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_EQ(s.groups[0], std::vector<int>({0}));
  EXPECT_EQ(s.groups[1], std::vector<int>({1, 2}));
  EXPECT_EQ(s.groups[2], std::vector<int>({3}));
  EXPECT_EQ(s.group_of_line, std::vector<int>({0, 1, 1, 2}));
}

void expectParseError(const std::string& text, const std::vector<std::string>& fragments) {
  try {
    parseLinesJson(nlohmann::json::parse(text), "f.json");
    FAIL() << "no error for " << text;
  } catch (const LineError& e) {
    for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

TEST(LinesJson, ParsesLinesFileAndRig) {
  const std::string block =
      R"({"sigma": 2, "chart": {"min": [0, 0], "max": [2, 1]}, "lines": [{"name": "h", "points": [[0.1, 0.2], [1.5, 0.3]],
          "a0": 0.03, "h0": 0.01, "reach": 0.25, "taper": 0.05, "joint": "index_1"}, {"name": "k", "points": [[0.1, 0.8], [0.4, 0.8]],
          "a0": 0.02, "h0": 0.01, "sigma": 3}]})";
  const LinesDocument d = parseLinesJson(nlohmann::json::parse(block));
  ASSERT_EQ(d.lines.size(), 2u);
  EXPECT_EQ(d.lines[0].name, "h");
  EXPECT_EQ(d.lines[0].points[1], Vector2d(1.5, 0.3));
  EXPECT_DOUBLE_EQ(*d.lines[0].reach, 0.25);
  EXPECT_DOUBLE_EQ(d.lines[0].taper, 0.05);
  EXPECT_EQ(d.lines[0].joint, "index_1");
  EXPECT_DOUBLE_EQ(d.lines[0].sigma, 2.0);
  EXPECT_DOUBLE_EQ(d.lines[1].sigma, 3.0);
  EXPECT_FALSE(d.lines[1].reach.has_value());
  EXPECT_EQ(d.chart.max, Vector2d(2, 1));
  EXPECT_NO_THROW(validateLines(d.lines, LineValidationOptions{d.chart}));

  // A rig node's values: the same block among other plugs. The rig format itself is the CLI's
  // (tests/cli: `furrow region` on a "nodes" document); this library refuses it as a lines file.
  nlohmann::json values = nlohmann::json::parse(block);
  values["snapTolerance"] = 1e-4;
  LinesDocument r;
  bool chart_seen = false;
  parseLinesBlock(values, "rig.json.nodes[1].values", r, chart_seen);
  EXPECT_EQ(r.lines.size(), 2u);
  EXPECT_EQ(r.lines[1].name, "k");
  EXPECT_TRUE(chart_seen);
  EXPECT_EQ(r.chart.max, Vector2d(2, 1));
  try {
    parseLinesBlock(values, "rig.json.nodes[2].values", r, chart_seen);
    FAIL() << "a second chart was accepted";
  } catch (const LineError& e) {
    EXPECT_NE(std::string(e.what()).find("rig.json.nodes[2].values.chart: a second chart is not supported"), std::string::npos)
        << e.what();
  }
  const std::string rig = R"({"format": 1, "nodes": [{"type": "wrinkleLines", "values": )" + block + "}]}";
  EXPECT_THROW(parseLinesJson(nlohmann::json::parse(rig)), LineError);
}

TEST(LinesJson, ErrorsNameLineAndPoint) {
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2]], "a0": 0.01, "h0": 0}]})",
                   {"f.json", "lines[0]", "\"a\"", "point 1", "[u, v]"});
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2, 0.2]], "h0": 0}]})", {"\"a\"", "missing \"a0\""});
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2, 0.2]], "a0": "x", "h0": 0}]})", {"a0", "number"});
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2, 0.2]], "a0": 1, "h0": 0, "raech": 3}]})",
                   {"unknown key \"raech\""});
  expectParseError(R"({"lines": 3})", {"lines", "array"});
  expectParseError(R"({"format": 1, "nodes": [{"type": "mesh"}]})", {"f.json", "unknown top-level key \"format\""});
  expectParseError(R"([1, 2])", {"f.json", "object"});
  expectParseError(R"({"sigmaa": 2, "lines": []})", {"f.json", "unknown top-level key \"sigmaa\""});
}

TEST(LinesJson, ReadsSamplePalmFile) {
  const LinesDocument d = readLinesFile(test::sourceDir() + "/tests/region/data/palm_lines.json");
  EXPECT_GE(d.lines.size(), 5u);
  EXPECT_LE(d.lines.size(), 8u);
  const LineSet s = validateLines(d.lines, LineValidationOptions{d.chart});
  EXPECT_FALSE(s.junctions.empty());
  EXPECT_THROW(readLinesFile(test::sourceDir() + "/tests/region/data/no_such_file.json"), LineError);
  EXPECT_THROW(validateLines(readLinesFile(test::sourceDir() + "/tests/region/data/bad_lines.json").lines), LineError);
}

}  // namespace

std::vector<WrinkleLine> test::palmLines() {
  return readLinesFile(test::sourceDir() + "/tests/region/data/palm_lines.json").lines;
}

}  // namespace furrow::region
