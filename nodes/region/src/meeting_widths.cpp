#include "furrow/region/meeting_widths.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace furrow::region {

MeetingWidths::MeetingWidths(const LineSet& set, const LineStations& stations, double blend) {
  if (!(std::isfinite(blend) && blend > 0))
    throw std::invalid_argument("MeetingWidths: blend must be finite and > 0, not " + std::to_string(blend));
  if (stations.arc.size() != set.lines.size())
    throw std::invalid_argument("MeetingWidths: stations of " + std::to_string(stations.arc.size()) + " lines for " +
                                std::to_string(set.lines.size()) + " lines");
  for (const WrinkleLine& line : set.lines) a0_.push_back(line.a0);
  std::vector<std::vector<Control>> meetings(set.lines.size());
  std::vector<char> held(set.lines.size(), 0);
  for (const std::vector<int>& meeting : stations.meetings) {
    double sum = 0.0;
    for (int k : meeting) sum += a0_[static_cast<size_t>(stations.line[static_cast<size_t>(k)])];
    const double mean = sum / static_cast<double>(meeting.size());
    for (int k : meeting) {
      const size_t l = static_cast<size_t>(stations.line[static_cast<size_t>(k)]);
      const WrinkleLine& line = set.lines[l];
      const double limit = 0.4 * reachModel(line);
      double width = mean;
      if (width != line.a0 && width >= limit) {
        width = std::max(line.a0, limit);
        if (!held[l])
          warnings_.push_back("line '" + line.name + "': the crease width shared where it meets other lines (" +
                              std::to_string(mean) + ") is held at 0.4 of its reach (" + std::to_string(width) +
                              ") there, so the widths differ; give it a larger reach to share it");
        held[l] = 1;
      }
      if (width == line.a0) continue;
      meetings[l].push_back({stations.arc[l][static_cast<size_t>(k - stations.offset[l])], width});
      varies_ = true;
    }
  }
  // Per line, the widths at its meetings and a0 one fade length either side, unless two meetings'
  // fades overlap: then the width runs from one meeting's straight to the next's.
  controls_.resize(set.lines.size());
  for (size_t l = 0; l < set.lines.size(); ++l) {
    std::vector<Control>& m = meetings[l];
    std::sort(m.begin(), m.end(), [](const Control& x, const Control& y) { return x.arc < y.arc; });
    // One station in two meetings (meeting points closer than the station spacing): the first.
    m.erase(std::unique(m.begin(), m.end(), [](const Control& x, const Control& y) { return x.arc == y.arc; }), m.end());
    const double fade = blend * a0_[l];
    for (size_t i = 0; i < m.size(); ++i) {
      if (i == 0 || m[i].arc - m[i - 1].arc > 2 * fade) controls_[l].push_back({m[i].arc - fade, a0_[l]});
      controls_[l].push_back(m[i]);
      if (i + 1 == m.size() || m[i + 1].arc - m[i].arc > 2 * fade) controls_[l].push_back({m[i].arc + fade, a0_[l]});
    }
  }
}

double MeetingWidths::halfWidth(int line, double s) const {
  const std::vector<Control>& c = controls_.at(static_cast<size_t>(line));
  const double a0 = a0_[static_cast<size_t>(line)];
  if (c.empty() || s <= c.front().arc || s >= c.back().arc) return a0;
  const size_t j =
      static_cast<size_t>(std::upper_bound(c.begin(), c.end(), s, [](double x, const Control& k) { return x < k.arc; }) -
                          c.begin()) -
      1;
  if (c[j].width == c[j + 1].width) return c[j].width;
  const double t = (s - c[j].arc) / (c[j + 1].arc - c[j].arc);
  return c[j].width + t * t * (3.0 - 2.0 * t) * (c[j + 1].width - c[j].width);
}

}  // namespace furrow::region
