// Depth stations along the lines (furrow/region/line_stations.h): placement on named cases, the
// meetings and their blend, the bracket of an arc length, and properties over 1,000 generated
// line sets checked against a brute-force reading of the rules.
#include "furrow/region/line_stations.h"

#include "line_set_generator.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace furrow::region::test {
namespace {

double lineLength(const WrinkleLine& l) { return pointArcLengths(l).back(); }

// Brute force: every noded point of a line within 1e-9 UV of a junction point is a meeting point.
std::vector<double> meetingArcs(const LineSet& set, size_t l) {
  std::vector<double> arcs;
  const std::vector<double> along = pointArcLengths(set.lines[l]);
  for (const Junction& j : set.junctions) {
    if (j.line != static_cast<int>(l) && j.other_line != static_cast<int>(l)) continue;
    for (size_t k = 0; k < along.size(); ++k)
      if ((set.lines[l].points[k] - j.point).norm() <= 1e-9) arcs.push_back(along[k]);
  }
  return arcs;
}

void expectStationRules(const LineSet& set, const LineStations& st, const LineStationOptions& o, const std::string& what) {
  ASSERT_EQ(st.arc.size(), set.lines.size()) << what;
  ASSERT_EQ(st.offset.size(), set.lines.size() + 1) << what;
  ASSERT_EQ(static_cast<int>(st.line.size()), st.count()) << what;
  for (size_t l = 0; l < set.lines.size(); ++l) {
    const auto& arcs = st.arc[l];
    const double length = lineLength(set.lines[l]);
    ASSERT_GE(arcs.size(), 2u) << what;
    EXPECT_EQ(arcs.front(), 0.0) << what;
    EXPECT_EQ(arcs.back(), length) << what;
    EXPECT_EQ(st.offset[l + 1] - st.offset[l], static_cast<int>(arcs.size())) << what;
    for (size_t k = 0; k + 1 < arcs.size(); ++k) {
      EXPECT_LT(arcs[k], arcs[k + 1]) << what << " line " << l;
      // Uniform stations are at most `spacing` reaches apart; a meeting's stations may replace one
      // (closer than half a blend), so a gap may grow by up to that much.
      EXPECT_LE(arcs[k + 1] - arcs[k], o.spacing * reachModel(set.lines[l]) + o.blend * set.lines[l].a0 + 1e-12)
          << what << " line " << l;
    }
    for (int k = st.offset[l]; k < st.offset[l + 1]; ++k) EXPECT_EQ(st.line[static_cast<size_t>(k)], static_cast<int>(l));
    // A station at every meeting point of the line.
    for (double m : meetingArcs(set, l)) {
      const bool found =
          std::any_of(arcs.begin(), arcs.end(), [&](double s) { return std::abs(s - m) <= 1e-9 * std::max(1.0, length); });
      EXPECT_TRUE(found) << what << " line " << l << ": no station at the meeting arc " << m;
    }
  }
  // Every meeting holds stations of distinct lines, at their common UV point.
  for (const auto& meeting : st.meetings) {
    ASSERT_GE(meeting.size(), 2u) << what;
    std::vector<int> linesOf;
    for (int k : meeting) linesOf.push_back(st.line[static_cast<size_t>(k)]);
    std::sort(linesOf.begin(), linesOf.end());
    EXPECT_EQ(std::adjacent_find(linesOf.begin(), linesOf.end()), linesOf.end()) << what;
  }
}

TEST(LineStations, SingleLineIsSampledUniformlyWithinTheSpacing) {
  const LineSet set = validateLines({line("s", {{0.2, 0.5}, {0.4, 0.5}, {0.8, 0.5}}, 0.011, 2.0)});
  const LineStations st = lineStations(set, {1.0, 1.0});
  const double length = 0.6 * 2.0, reach = 20.0 / 3.0 * 0.011;
  ASSERT_EQ(st.arc.size(), 1u);
  const int pieces = static_cast<int>(std::ceil(length / reach));
  ASSERT_EQ(st.arc[0].size(), static_cast<size_t>(pieces + 1));
  for (size_t k = 0; k < st.arc[0].size(); ++k) EXPECT_NEAR(st.arc[0][k], length * k / pieces, 1e-12);
  EXPECT_TRUE(st.meetings.empty());
}

TEST(LineStations, TJunctionGetsAMeetingWithBlendStationsOnTheBar) {
  const LineSet set = validateLines({line("bar", {{0.3, 0.5}, {0.7, 0.5}}), line("leg", {{0.5, 0.3}, {0.5, 0.5}})});
  const LineStationOptions o{1.0, 1.0};
  const LineStations st = lineStations(set, o);
  expectStationRules(set, st, o, "t");
  ASSERT_EQ(st.meetings.size(), 1u);
  const auto& bar = st.arc[0];
  // The bar: a station at the meeting (0.2 along) and one a0 = 0.01 either side of it.
  for (double s : {0.19, 0.2, 0.21})
    EXPECT_TRUE(std::any_of(bar.begin(), bar.end(), [&](double a) { return std::abs(a - s) < 1e-12; })) << s;
  // The leg ends at the meeting: a station there and one a0 before it, none beyond its end.
  const auto& leg = st.arc[1];
  EXPECT_NEAR(leg.back(), 0.2, 1e-12);
  EXPECT_TRUE(std::any_of(leg.begin(), leg.end(), [&](double a) { return std::abs(a - 0.19) < 1e-12; }));

  // Blend: the meeting stations get the mean, nothing else changes.
  std::vector<double> h = stationsFromLines(st, {1.0, 3.0});
  const std::vector<double> before = h;
  blendAtMeetings(st, h);
  for (int k = 0; k < st.count(); ++k) {
    const bool meeting = std::find(st.meetings[0].begin(), st.meetings[0].end(), k) != st.meetings[0].end();
    EXPECT_EQ(h[static_cast<size_t>(k)], meeting ? 2.0 : before[static_cast<size_t>(k)]) << k;
  }
}

TEST(LineStations, StarAndCrossingShareOneDepthPerMeetingPoint) {
  for (const Case& c : namedCases()) {
    const LineSet set = validateLines(c.lines);
    const LineStationOptions o{1.0, 1.0};
    const LineStations st = lineStations(set, o);
    expectStationRules(set, st, o, c.name);
    std::vector<double> per_line;
    for (size_t l = 0; l < set.lines.size(); ++l) per_line.push_back(1.0 + static_cast<double>(l));
    std::vector<double> h = stationsFromLines(st, per_line);
    blendAtMeetings(st, h);
    for (const auto& meeting : st.meetings)
      for (int k : meeting) EXPECT_EQ(h[static_cast<size_t>(k)], h[static_cast<size_t>(meeting.front())]) << c.name;
    if (c.name == "y_bifurcation" || c.name == "x_crossing" || c.name == "t_junction")
      EXPECT_FALSE(st.meetings.empty()) << c.name;
  }
}

TEST(LineStations, BracketInterpolatesBetweenStationsAndClampsAtTheEnds) {
  const LineSet set = validateLines({line("p", {{0.2, 0.2}, {0.5, 0.2}}), line("q", {{0.2, 0.7}, {0.5, 0.8}})});
  const LineStations st = lineStations(set, {1.0, 1.0});
  const auto& arcs = st.arc[1];
  const double mid = 0.25 * arcs[1] + 0.75 * arcs[2];
  const StationBracket at = bracketStation(st, 1, mid);
  EXPECT_EQ(at.station, st.offset[1] + 1);
  EXPECT_NEAR(at.fraction, 0.75, 1e-12);
  EXPECT_EQ(bracketStation(st, 1, -1.0).station, st.offset[1]);
  EXPECT_EQ(bracketStation(st, 1, -1.0).fraction, 0.0);
  EXPECT_EQ(bracketStation(st, 1, 1e9).station, st.offset[2] - 1);
  EXPECT_EQ(bracketStation(st, 1, 1e9).fraction, 0.0);
  EXPECT_EQ(bracketStation(st, 1, arcs[3]).station, st.offset[1] + 3);
  EXPECT_EQ(bracketStation(st, 1, arcs[3]).fraction, 0.0);
}

TEST(LineStations, BadOptionsAndSizesAreRefused) {
  const LineSet set = validateLines({line("s", {{0.2, 0.5}, {0.8, 0.5}})});
  EXPECT_THROW(lineStations(set, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(lineStations(set, {1.0, NAN}), std::invalid_argument);
  const LineStations st = lineStations(set);
  std::vector<double> wrong(3);
  EXPECT_THROW(blendAtMeetings(st, wrong), std::invalid_argument);
  EXPECT_THROW(stationsFromLines(st, {1.0, 2.0}), std::invalid_argument);
}

TEST(LineStations, GeneratedLineSetsFollowTheRules) {
  LineSetGenerator generator(20261219);
  int meetings = 0;
  for (int i = 0; i < 1000; ++i) {
    const GeneratedSet g = generator.next();
    const LineSet set = validateLines(g.lines);
    const LineStationOptions o{0.5 + (i % 4) * 0.5, 0.5 + (i % 3) * 0.5};
    const LineStations st = lineStations(set, o);
    expectStationRules(set, st, o, std::string(kindName(g.kind)) + " #" + std::to_string(i));
    meetings += static_cast<int>(st.meetings.size());
    if (HasFatalFailure() || HasFailure()) return;
  }
  std::printf("1000 generated sets: %d meeting points\n", meetings);
  EXPECT_GT(meetings, 100);
}

}  // namespace
}  // namespace furrow::region::test
