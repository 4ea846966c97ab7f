#pragma once
// Depth stations: where along each wrinkle line the depth is sampled, so that a line's depth can
// vary along it and lines that meet share one depth at the meeting point.
// Method: docs/method.md#depth-along-the-line
//
// A station is a point of a line at arc length s (model units: UV arc length times the line's
// along scale, alongScale(line), which the merge's per-vertex arc lengths use too). Between
// stations the depth is linear in s; it is constant beyond the ends. Every line has a station at
// each end and
//   - uniform interior stations, at most `spacing * reach` apart;
//   - at every meeting point (a shared end, a T-junction, a crossing: LineSet::junctions, whose
//     points are noded points of every line through them) a meeting station, and blend stations
//     `blend * a0` before and after it along the line (where the line continues), so a change
//     of the depth at the meeting station fades out linearly over about one a0.
//   Uniform stations closer than half the blend length to a meeting or blend station are left
//   out; blend stations that would pass another meeting station are left out.
// Meetings: the stations of all lines through one meeting point (points within 1e-9 UV of each
// other are one point), so blendAtMeetings can give them one depth.
//
// Inputs: a validated LineSet (region::validateLines), options. Output: LineStations.
// Errors: std::invalid_argument for spacing or blend not finite or <= 0.
// Complexity: O(points + junctions x points of the lines involved + stations). Pure, deterministic.
#include "furrow/region/wrinkle_lines.h"

#include <vector>

namespace furrow::region {

struct LineStationOptions {
  double spacing = 1.0;  ///< largest gap between stations, in multiples of the line's reach (> 0)
  double blend = 1.0;    ///< blend length either side of a meeting point, in multiples of a0 (> 0)
};

struct LineStations {
  /// Per line, the stations' arc lengths (model units), strictly increasing, first 0, last the
  /// line's length. Station k of line l has the flat index offset[l] + k.
  std::vector<std::vector<double>> arc;
  std::vector<int> offset;  ///< per line, then the total: offset[L] = station count
  /// Per meeting point, the flat indices of the meeting stations of the lines through it.
  std::vector<std::vector<int>> meetings;
  /// Per flat station, its line.
  std::vector<int> line;

  int count() const { return offset.empty() ? 0 : offset.back(); }
};

/// Arc length (model units) of every point of `line`: 0 at the first point.
std::vector<double> pointArcLengths(const WrinkleLine& line);

LineStations lineStations(const LineSet& set, const LineStationOptions& options = {});

/// Values per station (count() entries): at every meeting, each meeting station's value becomes
/// the mean of the meeting stations' values. Only meeting stations change; with the blend
/// stations beside them the change fades out linearly over the blend length.
/// Errors: std::invalid_argument for a size other than stations.count().
void blendAtMeetings(const LineStations& stations, std::vector<double>& values);

/// A value per station from a value per line (each line's value at all its stations).
/// Errors: std::invalid_argument for a size other than the line count.
std::vector<double> stationsFromLines(const LineStations& stations, const std::vector<double>& per_line);

/// Where arc length s falls on line l's stations: station index k (flat) and the fraction
/// t in [0, 1) towards station k + 1 (t = 0 at and beyond the ends, where k is the end station).
struct StationBracket {
  int station = 0;
  double fraction = 0.0;
};
StationBracket bracketStation(const LineStations& stations, int line, double s);

/// The same for any ascending arc lengths (station = the index into `arcs`): k and the fraction
/// t in [0, 1) towards k + 1, t = 0 at and beyond the ends. `arcs` must not be empty.
StationBracket bracketArc(const std::vector<double>& arcs, double s);

}  // namespace furrow::region
