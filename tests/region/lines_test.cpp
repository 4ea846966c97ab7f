// WrinkleLines: validation errors, JSON schema, snapping, junctions and groups.
#include "furrow/region/read_lines.h"
#include "furrow/region/wrinkle_lines.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace furrow::region {
namespace {

using test::line;
using Eigen::Vector2d;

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

std::vector<WrinkleLine> okPlus(WrinkleLine bad) {
  return {line("ok", {{0.1, 0.1}, {0.2, 0.1}}), std::move(bad)};
}

TEST(WrinkleLines, FewerThanTwoPoints) {
  expectLineError(okPlus(line("lonely", {{0.5, 0.5}})), {"\"lonely\"", "#1", "at least 2 points"});
}

TEST(WrinkleLines, DuplicatePointIsZeroLengthSegment) {
  expectLineError(okPlus(line("dup", {{0.5, 0.5}, {0.6, 0.5}, {0.6, 0.5}})), {"\"dup\"", "point 2", "zero-length"});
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

TEST(WrinkleLines, CollinearOverlapIsAnError) {
  expectLineError({line("a", {{0.2, 0.5}, {0.6, 0.5}}), line("b", {{0.4, 0.5}, {0.8, 0.5}})}, {"overlaps"});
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

  const std::string rig = R"({"format": 1, "nodes": [{"type": "mesh", "values": {}}, {"type": "wrinkleLines", "values": )" +
                          block + "}]}";
  const LinesDocument r = parseLinesJson(nlohmann::json::parse(rig));
  EXPECT_EQ(r.lines.size(), 2u);
  EXPECT_EQ(r.lines[1].name, "k");
}

TEST(LinesJson, ErrorsNameLineAndPoint) {
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2]], "a0": 0.01, "h0": 0}]})",
                   {"f.json", "lines[0]", "\"a\"", "point 1", "[u, v]"});
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2, 0.2]], "h0": 0}]})", {"\"a\"", "missing \"a0\""});
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2, 0.2]], "a0": "x", "h0": 0}]})", {"a0", "number"});
  expectParseError(R"({"lines": [{"name": "a", "points": [[0.1, 0.1], [0.2, 0.2]], "a0": 1, "h0": 0, "raech": 3}]})",
                   {"unknown key \"raech\""});
  expectParseError(R"({"lines": 3})", {"lines", "array"});
  expectParseError(R"({"format": 1, "nodes": [{"type": "mesh"}]})", {"no node of type \"wrinkleLines\""});
  expectParseError(R"([1, 2])", {"f.json", "object"});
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
