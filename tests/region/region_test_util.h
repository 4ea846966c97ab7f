#pragma once
// Shared fixtures for the region tests: the named cases of issue 4 and brute-force references.
#include "furrow/region/nearest_site.h"
#include "furrow/region/voronoi_region.h"
#include "furrow/region/wrinkle_lines.h"

#include <Eigen/Core>

#include <cstdlib>
#include <string>
#include <vector>

namespace furrow::region::test {

using Eigen::Vector2d;

inline WrinkleLine line(const std::string& name, std::vector<Vector2d> pts, double a0 = 0.01, double sigma = 1.0) {
  WrinkleLine l;
  l.name = name;
  l.points = std::move(pts);
  l.a0 = a0;
  l.h0 = 0.5 * a0;
  l.sigma = sigma;
  return l;
}

struct Case {
  std::string name;
  std::vector<WrinkleLine> lines;
  int expected_groups;
};

inline std::string sourceDir() {
  const char* s = std::getenv("FURROW_SOURCE_DIR");
  return s ? s : ".";
}

// Geometric cases with a = 0.01 UV, reach 20/3 a ~ 0.0667 unless stated.
inline std::vector<Case> namedCases() {
  std::vector<Case> c;
  c.push_back({"straight", {line("s", {{0.3, 0.5}, {0.45, 0.5}, {0.7, 0.5}})}, 1});
  c.push_back({"sharp_bend", {line("b", {{0.3, 0.5}, {0.6, 0.5}, {0.35, 0.56}})}, 1});
  c.push_back({"y_bifurcation",
               {line("stem", {{0.3, 0.5}, {0.5, 0.5}}), line("up", {{0.50003, 0.50002}, {0.65, 0.6}}),
                line("down", {{0.5, 0.5}, {0.66, 0.42}})},
               1});
  c.push_back({"t_junction", {line("bar", {{0.3, 0.5}, {0.7, 0.5}}), line("leg", {{0.5, 0.3}, {0.5, 0.49995}})}, 1});
  c.push_back({"x_crossing", {line("a", {{0.3, 0.3}, {0.7, 0.7}}), line("b", {{0.3, 0.68}, {0.72, 0.32}})}, 1});
  c.push_back({"close_parallel", {line("p", {{0.3, 0.5}, {0.7, 0.5}}), line("q", {{0.3, 0.6}, {0.7, 0.6}})}, 1});
  c.push_back({"far_lines", {line("p", {{0.2, 0.2}, {0.5, 0.2}}), line("q", {{0.2, 0.7}, {0.5, 0.8}})}, 2});
  c.push_back({"closed_loop_hole", {line("loop", {{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}, {0.4, 0.4}})}, 1});
  {
    WrinkleLine l = line("loop", {{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}, {0.4, 0.4}});
    l.reach = 0.12;  // > half the side: the enclosed square is covered, no hole
    c.push_back({"closed_loop_filled", {l}, 1});
  }
  c.push_back(
      {"different_widths", {line("wide", {{0.3, 0.5}, {0.7, 0.5}}, 0.015), line("thin", {{0.3, 0.58}, {0.7, 0.62}}, 0.008)}, 1});
  return c;
}

// The palm case reads its lines from tests/region/data when first used (not at test discovery).
std::vector<WrinkleLine> palmLines();
inline const std::vector<WrinkleLine>& caseLines(const Case& c) {
  if (c.name != "palm") return c.lines;
  static const std::vector<WrinkleLine> palm = palmLines();
  return palm;
}

inline std::vector<Case> allCases() {
  auto c = namedCases();
  c.push_back({"palm", {}, 2});
  return c;
}

// Exact distance to the nearest segment of the given lines (all if empty).
inline NearestSite bruteNearest(const LineSet& set, const Vector2d& p, const std::vector<int>& ids = {}) {
  NearestSite best;
  std::vector<int> all = ids;
  if (all.empty())
    for (int i = 0; i < static_cast<int>(set.lines.size()); ++i) all.push_back(i);
  for (int l : all) {
    const auto& pts = set.lines[l].points;
    for (int s = 0; s + 1 < static_cast<int>(pts.size()); ++s) {
      double t = 0.0;
      const double d = pointSegmentDistance(p, pts[s], pts[s + 1], &t);
      if (d < best.distance) best = NearestSite{l, s, t, -1, d, Vector2d::Zero()};
    }
  }
  return best;
}

inline bool insideRingEvenOdd(const std::vector<Vector2d>& ring, const Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const auto& a = ring[j];
    const auto& b = ring[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

inline bool insideBoundary(const Region& r, const Vector2d& p) {
  for (const auto& poly : r.boundary) {
    if (!insideRingEvenOdd(poly.outer, p)) continue;
    bool in_hole = false;
    for (const auto& h : poly.holes) in_hole = in_hole || insideRingEvenOdd(h, p);
    if (!in_hole) return true;
  }
  return false;
}

inline double ringArea(const std::vector<Vector2d>& ring) {
  double a = 0.0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % ring.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

}  // namespace furrow::region::test
