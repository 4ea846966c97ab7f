#include "furrow/region/line_stations.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace furrow::region {

namespace {

constexpr double kSamePointUv = 1e-9;

struct MeetingPoint {
  Eigen::Vector2d uv;
  std::vector<std::pair<int, double>> members;  // (line, arc length at the point)
};

// Arc length of `line` at its noded point nearest to p (junction points are noded points).
double arcAtPoint(const WrinkleLine& line, const std::vector<double>& arcs, const Eigen::Vector2d& p) {
  size_t best = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < line.points.size(); ++k) {
    const double d = (line.points[k] - p).norm();
    if (d < bestDistance) bestDistance = d, best = k;
  }
  return arcs[best];
}

// Step 1: the meeting points, each with the lines through it (a line once per point).
std::vector<MeetingPoint> meetingPoints(const LineSet& set, const std::vector<std::vector<double>>& arcs) {
  std::vector<MeetingPoint> points;
  auto add = [&](const Eigen::Vector2d& uv, int line) {
    if (line < 0 || line >= static_cast<int>(set.lines.size())) return;
    auto it =
        std::find_if(points.begin(), points.end(), [&](const MeetingPoint& m) { return (m.uv - uv).norm() <= kSamePointUv; });
    if (it == points.end()) it = points.insert(points.end(), MeetingPoint{uv, {}});
    for (const auto& [l, s] : it->members)
      if (l == line) return;
    const auto& wrinkle = set.lines[static_cast<size_t>(line)];
    it->members.emplace_back(line, arcAtPoint(wrinkle, arcs[static_cast<size_t>(line)], uv));
  };
  for (const Junction& j : set.junctions) {
    add(j.point, j.line);
    add(j.point, j.other_line);
  }
  return points;
}

// Step 2: the stations of one line from its length, reach, a0 and meeting arc lengths.
std::vector<double> stationsOfLine(double length, double spacingModel, double blendModel, std::vector<double> meets) {
  std::sort(meets.begin(), meets.end());
  std::vector<double> fixed{0.0, length};
  for (double m : meets) fixed.push_back(m);
  const double tooClose = 0.5 * blendModel;
  for (size_t i = 0; i < meets.size(); ++i) {
    const double before = meets[i] - blendModel, after = meets[i] + blendModel;
    const double previous = i > 0 ? meets[i - 1] : -1.0;
    const double next = i + 1 < meets.size() ? meets[i + 1] : length + 1.0;
    if (before > 0.0 && before > previous) fixed.push_back(before);
    if (after < length && after < next) fixed.push_back(after);
  }
  std::sort(fixed.begin(), fixed.end());
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / spacingModel)));
  std::vector<double> stations = fixed;
  for (int k = 1; k < pieces; ++k) {
    const double s = length * k / pieces;
    const bool near = std::any_of(fixed.begin(), fixed.end(), [&](double f) { return std::abs(f - s) < tooClose; });
    if (!near) stations.push_back(s);
  }
  std::sort(stations.begin(), stations.end());
  // Strictly increasing: points closer than 1e-9 of the line's length are one station.
  const double same = 1e-9 * std::max(length, 1e-300);
  stations.erase(std::unique(stations.begin(), stations.end(), [&](double a, double b) { return b - a <= same; }),
                 stations.end());
  if (stations.size() < 2) stations = {0.0, length};
  stations.back() = length;
  return stations;
}

int stationIndex(const LineStations& stations, int line, double s) {
  const auto& arcs = stations.arc[static_cast<size_t>(line)];
  const auto it =
      std::min_element(arcs.begin(), arcs.end(), [&](double a, double b) { return std::abs(a - s) < std::abs(b - s); });
  return stations.offset[static_cast<size_t>(line)] + static_cast<int>(it - arcs.begin());
}

}  // namespace

std::vector<double> pointArcLengths(const WrinkleLine& line) {
  std::vector<double> arcs(line.points.size(), 0.0);
  double uv = 0.0;
  for (size_t k = 1; k < line.points.size(); ++k) {
    uv += (line.points[k] - line.points[k - 1]).norm();
    arcs[k] = uv * alongScale(line);
  }
  return arcs;
}

LineStations lineStations(const LineSet& set, const LineStationOptions& options) {
  if (!std::isfinite(options.spacing) || options.spacing <= 0.0)
    throw std::invalid_argument("line stations: spacing must be finite and > 0 (got " + std::to_string(options.spacing) + ")");
  if (!std::isfinite(options.blend) || options.blend <= 0.0)
    throw std::invalid_argument("line stations: blend must be finite and > 0 (got " + std::to_string(options.blend) + ")");
  const size_t lineCount = set.lines.size();
  std::vector<std::vector<double>> arcs(lineCount);
  for (size_t l = 0; l < lineCount; ++l) arcs[l] = pointArcLengths(set.lines[l]);
  const std::vector<MeetingPoint> meetings = meetingPoints(set, arcs);

  std::vector<std::vector<double>> meetsOfLine(lineCount);
  for (const MeetingPoint& m : meetings)
    for (const auto& [l, s] : m.members) meetsOfLine[static_cast<size_t>(l)].push_back(s);

  LineStations result;
  result.offset.push_back(0);
  for (size_t l = 0; l < lineCount; ++l) {
    const WrinkleLine& line = set.lines[l];
    const double length = arcs[l].empty() ? 0.0 : arcs[l].back();
    result.arc.push_back(stationsOfLine(length, options.spacing * reachModel(line), options.blend * line.a0, meetsOfLine[l]));
    result.offset.push_back(result.offset.back() + static_cast<int>(result.arc.back().size()));
    result.line.insert(result.line.end(), result.arc.back().size(), static_cast<int>(l));
  }
  for (const MeetingPoint& m : meetings) {
    if (m.members.size() < 2) continue;
    std::vector<int> flat;
    for (const auto& [l, s] : m.members) flat.push_back(stationIndex(result, l, s));
    result.meetings.push_back(std::move(flat));
  }
  return result;
}

void blendAtMeetings(const LineStations& stations, std::vector<double>& values) {
  if (static_cast<int>(values.size()) != stations.count())
    throw std::invalid_argument("blendAtMeetings: " + std::to_string(values.size()) + " values for " +
                                std::to_string(stations.count()) + " stations");
  for (const std::vector<int>& meeting : stations.meetings) {
    double sum = 0.0;
    for (int k : meeting) sum += values[static_cast<size_t>(k)];
    const double mean = sum / static_cast<double>(meeting.size());
    for (int k : meeting) values[static_cast<size_t>(k)] = mean;
  }
}

std::vector<double> stationsFromLines(const LineStations& stations, const std::vector<double>& per_line) {
  if (per_line.size() != stations.arc.size())
    throw std::invalid_argument("stationsFromLines: " + std::to_string(per_line.size()) + " values for " +
                                std::to_string(stations.arc.size()) + " lines");
  std::vector<double> values(static_cast<size_t>(stations.count()));
  for (size_t k = 0; k < values.size(); ++k) values[k] = per_line[static_cast<size_t>(stations.line[k])];
  return values;
}

StationBracket bracketArc(const std::vector<double>& arcs, double s) {
  if (!(s > arcs.front())) return {0, 0.0};
  if (!(s < arcs.back())) return {static_cast<int>(arcs.size()) - 1, 0.0};
  const auto upper = std::upper_bound(arcs.begin(), arcs.end(), s);
  const size_t k = static_cast<size_t>(upper - arcs.begin()) - 1;
  const double t = (s - arcs[k]) / (arcs[k + 1] - arcs[k]);
  return {static_cast<int>(k), std::clamp(t, 0.0, 1.0)};
}

StationBracket bracketStation(const LineStations& stations, int line, double s) {
  StationBracket at = bracketArc(stations.arc.at(static_cast<size_t>(line)), s);
  at.station += stations.offset[static_cast<size_t>(line)];
  return at;
}

}  // namespace furrow::region
