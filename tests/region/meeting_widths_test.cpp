// Crease widths where lines meet (furrow/region/meeting_widths.h): a T-junction of a wide bar and
// a narrow leg, a shared end, the reach limit, and properties over generated line sets (the
// width at every meeting point is the same for all its lines; it is each line's a0 beyond the
// blend; it is continuous along the line).
#include "furrow/region/meeting_widths.h"

#include "line_set_generator.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace furrow::region::test {
namespace {

WrinkleLine withA0(WrinkleLine l, double a0) {
  l.a0 = a0;
  return l;
}

TEST(MeetingWidths, TJunctionSharesTheMeanAndFadesBackOverTheBlend) {
  // sigma 1: arc lengths in UV. The bar (a0 0.01) meets the leg (a0 0.006) 0.2 along it.
  const LineSet set =
      validateLines({withA0(line("bar", {{0.3, 0.5}, {0.7, 0.5}}), 0.01), withA0(line("leg", {{0.5, 0.3}, {0.5, 0.5}}), 0.006)});
  const LineStations st = lineStations(set);
  const MeetingWidths w(set, st, 3.0);
  EXPECT_TRUE(w.varies());
  EXPECT_TRUE(w.warnings().empty());
  EXPECT_DOUBLE_EQ(w.halfWidth(0, 0.2), 0.008);  // both lines at the meeting: the mean
  EXPECT_DOUBLE_EQ(w.halfWidth(1, 0.2), 0.008);  // the leg ends there
  EXPECT_EQ(w.halfWidth(0, 0.2 + 0.03), 0.01);   // beyond 3 a0 of the bar: its own, exactly
  EXPECT_EQ(w.halfWidth(0, 0.0), 0.01);
  EXPECT_EQ(w.halfWidth(1, 0.2 - 0.018), 0.006);  // 3 a0 of the leg
  EXPECT_EQ(w.halfWidth(1, 0.0), 0.006);
  // Half way along the fade (smoothstep(1/2) = 1/2): half way between.
  EXPECT_NEAR(w.halfWidth(0, 0.2 - 0.015), 0.009, 1e-15);
  EXPECT_NEAR(w.halfWidth(1, 0.2 - 0.009), 0.007, 1e-15);
}

TEST(MeetingWidths, EqualWidthsOrNoMeetingChangeNothing) {
  const LineSet same = validateLines({line("a", {{0.3, 0.5}, {0.5, 0.5}}), line("b", {{0.5, 0.5}, {0.7, 0.6}})});
  EXPECT_FALSE(MeetingWidths(same, lineStations(same), 3.0).varies());
  const LineSet apart =
      validateLines({withA0(line("a", {{0.3, 0.5}, {0.5, 0.5}}), 0.01), withA0(line("b", {{0.3, 0.8}, {0.5, 0.8}}), 0.005)});
  const MeetingWidths w(apart, lineStations(apart), 3.0);
  EXPECT_FALSE(w.varies());
  EXPECT_EQ(w.halfWidth(1, 0.1), 0.005);
  EXPECT_THROW(MeetingWidths(apart, lineStations(apart), 0.0), std::invalid_argument);
  EXPECT_THROW(MeetingWidths(apart, lineStations(apart), NAN), std::invalid_argument);
}

TEST(MeetingWidths, ASharedWidthBeyondALinesReachIsHeldThereWithAWarning) {
  // The thin line's reach 0.02 (2 a0 of the wide one would need A > 2 * 0.0255): held at 0.4 A.
  WrinkleLine thin = withA0(line("thin", {{0.5, 0.3}, {0.5, 0.5}}), 0.001);
  thin.reach = 0.02;
  const LineSet set = validateLines({withA0(line("wide", {{0.3, 0.5}, {0.7, 0.5}}), 0.05), thin});
  const MeetingWidths w(set, lineStations(set), 3.0);
  ASSERT_EQ(w.warnings().size(), 1u);
  EXPECT_NE(w.warnings()[0].find("line 'thin'"), std::string::npos);
  EXPECT_DOUBLE_EQ(w.halfWidth(1, 0.2), 0.4 * 0.02);
  EXPECT_DOUBLE_EQ(w.halfWidth(0, 0.2), 0.0255);  // the wide one still takes the mean
}

// Over generated line sets: at every meeting all its lines have one width; each line has its a0
// farther than blend a0 from every meeting of its own; along a line the width has no jump (two
// samples 1e-9 a0 apart differ by a 1e-6 share of the widths' spread at most).
TEST(MeetingWidths, PropertiesOnGeneratedLineSets) {
  LineSetGenerator generator(20261224);
  int meetings = 0, varying = 0;
  for (int i = 0; i < 300; ++i) {
    const LineSet set = validateLines(generator.next().lines);
    const LineStations st = lineStations(set);
    const double blend = 3.0;
    const MeetingWidths w(set, st, blend);
    varying += w.varies();
    const std::string at = "set " + std::to_string(i);
    const auto arcOf = [&](int k) {
      const int l = st.line[static_cast<size_t>(k)];
      return st.arc[static_cast<size_t>(l)][static_cast<size_t>(k - st.offset[static_cast<size_t>(l)])];
    };
    for (const std::vector<int>& meeting : st.meetings) {
      const double first = w.halfWidth(st.line[static_cast<size_t>(meeting.front())], arcOf(meeting.front()));
      for (int k : meeting)
        if (w.warnings().empty()) EXPECT_NEAR(w.halfWidth(st.line[static_cast<size_t>(k)], arcOf(k)), first, 1e-12 * first) << at;
      ++meetings;
    }
    for (size_t l = 0; l < set.lines.size(); ++l) {
      const int li = static_cast<int>(l);
      const double a0 = set.lines[l].a0, length = st.arc[l].back();
      std::vector<double> own;  // this line's meeting arcs
      for (const auto& meeting : st.meetings)
        for (int k : meeting)
          if (st.line[static_cast<size_t>(k)] == li) own.push_back(arcOf(k));
      double lo = a0, hi = a0;
      for (double x : own) lo = std::min(lo, w.halfWidth(li, x)), hi = std::max(hi, w.halfWidth(li, x));
      for (double s = 0; s <= length; s += a0 / 16) {
        const double here = w.halfWidth(li, s);
        EXPECT_GE(here, lo - 1e-12 * a0) << at << " line " << l;
        EXPECT_LE(here, hi + 1e-12 * a0) << at << " line " << l;
        EXPECT_LE(std::abs(w.halfWidth(li, s + 1e-9 * a0) - here), 1e-6 * (hi - lo) + 1e-15 * a0)
            << at << " line " << l << " s " << s;
        const bool far =
            std::none_of(own.begin(), own.end(), [&](double x) { return std::abs(s - x) >= blend * a0 ? false : true; });
        if (far) EXPECT_EQ(here, a0) << at << " line " << l << " s " << s;
      }
    }
  }
  std::printf("300 generated sets: %d meeting points, %d sets whose widths vary\n", meetings, varying);
  EXPECT_GT(meetings, 30);
  EXPECT_GT(varying, 10);
}

}  // namespace
}  // namespace furrow::region::test
