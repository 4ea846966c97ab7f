#pragma once
// The crease width where lines meet: lines through a meeting point share one half-width there
// (issue 13, item 2), fading back to each line's own a0 along it.
// Method: docs/method.md#depth-along-the-line
//
// At every meeting point of the line set (LineStations::meetings: shared ends, T-junctions,
// crossings) the lines through it share the mean of their a0. Along a line the half-width is set
// at its meetings (the shared width) and one fade length L = blend a0 either side of each (its
// a0), and runs between these points by a smoothstep in arc length; where two meetings are closer
// than 2 L it runs from one's width straight to the other's. So it is C1 along the line, exactly
// shared at every meeting, and a0 farther than L from every meeting. The fade is longer than
// the depth's (LineStationOptions::blend, 1 a0): the crease edges of two lines meeting at an angle
// theta meet a / tan(theta / 2) from the meeting point along them, so blend = 3 shares the width
// where the edges meet down to about 37 degrees. The profile needs its reach A > 2 a: a shared
// width of 0.4 of a line's reach or more is held at max(a0, 0.4 A) for that line, and a warning
// names it.
//
// Inputs: a validated LineSet, its LineStations, blend > 0 (multiples of each line's a0).
// Output: MeetingWidths; halfWidth(l, s) is a0 exactly away from every meeting (so a binding that
// uses it gives the same bits there as one without it).
// Errors: std::invalid_argument for blend not finite or <= 0, or stations of another line set.
// Complexity: O(stations) to build; halfWidth is O(meetings on the line). Pure, deterministic.
#include "furrow/region/line_stations.h"
#include "furrow/region/wrinkle_lines.h"

#include <string>
#include <vector>

namespace furrow::region {

class MeetingWidths {
 public:
  MeetingWidths(const LineSet& set, const LineStations& stations, double blend);

  /// The half-width of line `line` at arc length `s` (model units, the stations' measure).
  double halfWidth(int line, double s) const;
  /// Whether any line's width differs from its a0 anywhere (lines of equal a0 meet, or none do: false).
  bool varies() const { return varies_; }
  /// One per line whose shared width was held at 0.4 of its reach.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Control {
    double arc, width;  // an arc length on the line; the width there
  };
  std::vector<double> a0_;
  std::vector<std::vector<Control>> controls_;  // per line, ascending: where the width is set
  bool varies_ = false;
  std::vector<std::string> warnings_;
};

}  // namespace furrow::region
