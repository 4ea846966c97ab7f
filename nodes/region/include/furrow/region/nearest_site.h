#pragma once
// Nearest wrinkle site of a UV point: which line, which segment, where along it, and how far.
//
// Sites are the segments of a set of validated lines and their end points, as in the paper's
// segment Voronoi diagram. The query is exact up to double rounding: it compares the distance
// to every candidate segment of a uniform grid, so it agrees with brute force to ~1e-15.
#include "furrow/region/wrinkle_lines.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <vector>

namespace furrow::region {

struct NearestSite {
  int line = -1;     // index into LineSet::lines
  int segment = -1;  // segment id on that line (points[segment] -> points[segment + 1])
  double t = 0.0;    // parameter of the closest point along the segment, in [0, 1]
  int vertex = -1;   // point index on the line when the closest point is a segment end, else -1
  double distance = std::numeric_limits<double>::infinity();  // UV units
  Eigen::Vector2d foot{0.0, 0.0};                             // closest point on the site
  bool isEndpoint() const { return vertex >= 0; }
};

// Distance from p to segment [a, b] and the parameter of the closest point (clamped; a segment
// end is returned exactly, so ties between segments sharing a vertex are exact ties).
double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double* t = nullptr);

// Spatial index over the segments of some lines of a LineSet (all lines if `line_ids` is empty).
// Build O(n) for n segments; query O(1) expected for points near the lines.
// Ties: the lowest (line, segment) wins, so results are deterministic.
class SiteIndex {
 public:
  SiteIndex(const LineSet& lines, const std::vector<int>& line_ids = {});
  ~SiteIndex();
  SiteIndex(SiteIndex&&) noexcept;
  SiteIndex& operator=(SiteIndex&&) noexcept;

  NearestSite nearest(const Eigen::Vector2d& p) const;
  const std::vector<int>& lineIds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace furrow::region
