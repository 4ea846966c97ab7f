#pragma once
// Checks of one line set through the region stage against brute force (issue 11), shared by the
// generator test (tests/region/region_generator_test.cpp) and the long run (region_stress.cpp).
// What a user gets: validateLines accepts the drawn set; every group gives a region and a mesh;
// sampled points within reach of some line are meshed and points beyond every reach are not;
// every vertex's distance is the exact distance; an edge loop lies on every (noded) line; no
// triangle is flipped or degenerate; angles below 20 degrees only near input angles below 60
// degrees (kSmallInputAngleDeg).
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"
#include "furrow/region/wrinkle_lines.h"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace furrow::region::test {

struct SetResult {
  std::vector<std::string> failures;  // empty = every check passed
  double seconds = 0.0;
  long vertices = 0;
  int segments = 0;
  double min_angle_deg = 180.0;
  int small_angle_triangles = 0;  // below 20 degrees, all near small input angles (else a failure)
};

// Delaunay refinement (CGAL's Delaunay_mesher_2, after Ruppert and Shewchuk) reaches its angle
// bound (20.7 degrees for B = 0.125) everywhere except near input angles below 60 degrees, where
// it protects the small angle's "cluster" of constraints instead of splitting them for ever.
// Measured on 2,000 generated sets: every triangle below 20 degrees lies within 2 a of such an
// angle (lines meeting at a junction, a sharp contour corner, contours of different levels
// crossing). So a triangle below 20 degrees farther than 2 a from every input angle below 60
// degrees is a failure.
inline constexpr double kSmallInputAngleDeg = 60.0;
inline constexpr double kNearSmallInputAngle = 2.0;  // in units of the group's smallest a

namespace detail_checks {

using V = Eigen::Vector2d;

inline double segmentDistance(const V& p, const V& a, const V& b) {
  const V d = b - a;
  const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

inline double bruteDistance(const LineSet& set, int line, const V& p) {
  const auto& pts = set.lines[static_cast<size_t>(line)].points;
  double best = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s + 1 < pts.size(); ++s) best = std::min(best, segmentDistance(p, pts[s], pts[s + 1]));
  return best;
}

// min over the group's lines of d_l(p) - R_l (<= 0: inside the region).
inline double regionFunction(const LineSet& set, const std::vector<int>& lines, const V& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int l : lines) best = std::min(best, bruteDistance(set, l, p) - reachUv(set.lines[static_cast<size_t>(l)]));
  return best;
}

inline double angleAt(const V& p, const V& q, const V& r) {
  const V u = q - p, v = r - p;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)) * 180.0 / std::numbers::pi;
}

// Points where the constraints meet at an angle below kSmallInputAngleDeg: line vertices with a sharp
// turn or where lines meet, and contour ring vertices with a sharp corner.
inline std::vector<V> smallInputAngles(const LineSet& set, const Region& region) {
  std::map<std::pair<double, double>, std::vector<V>> directions;  // point -> unit directions leaving it
  for (int l : region.lines) {
    const auto& pts = set.lines[static_cast<size_t>(l)].points;
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      directions[{pts[k].x(), pts[k].y()}].push_back((pts[k + 1] - pts[k]).normalized());
      directions[{pts[k + 1].x(), pts[k + 1].y()}].push_back((pts[k] - pts[k + 1]).normalized());
    }
  }
  std::vector<V> out;
  for (const auto& [p, dirs] : directions)
    for (size_t i = 0; i < dirs.size(); ++i)
      for (size_t j = i + 1; j < dirs.size(); ++j)
        if (std::acos(std::clamp(dirs[i].dot(dirs[j]), -1.0, 1.0)) * 180.0 / std::numbers::pi < kSmallInputAngleDeg)
          out.push_back({p.first, p.second});
  for (const Contour& c : region.contours) {
    const size_t n = c.points.size();
    for (size_t k = 0; k < n; ++k) {
      const V& a = c.points[(k + n - 1) % n];
      const V& b = c.points[k];
      const V& d = c.points[(k + 1) % n];
      if (angleAt(b, a, d) < kSmallInputAngleDeg) out.push_back(b);
    }
  }
  // Where contours of different levels cross (lines of different reach), at any angle.
  struct Seg {
    V a, b;
    int level;
  };
  std::vector<Seg> segs;
  for (const Contour& c : region.contours)
    for (size_t k = 0; k < c.points.size(); ++k) segs.push_back({c.points[k], c.points[(k + 1) % c.points.size()], c.level});
  auto cross = [](const V& u, const V& v) { return u.x() * v.y() - u.y() * v.x(); };
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = i + 1; j < segs.size(); ++j) {
      if (segs[i].level == segs[j].level) continue;
      const V r = segs[i].b - segs[i].a, s = segs[j].b - segs[j].a, w = segs[j].a - segs[i].a;
      const double den = cross(r, s);
      if (den == 0.0) continue;
      const double t = cross(w, s) / den, u = cross(w, r) / den;
      if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) out.push_back(segs[i].a + t * r);
    }
  return out;
}

}  // namespace detail_checks

// samples: random points per group for the coverage check. anisotropic: the mesh the remesh
// builds (RemeshOptions::anisotropic); the angle check applies to the isotropic mesh only (the
// anisotropic one is long along the lines by design).
inline SetResult checkLineSet(const std::vector<WrinkleLine>& input, unsigned samples = 400, std::uint64_t seed = 1,
                              bool anisotropic = false) {
  using namespace detail_checks;
  SetResult r;
  auto fail = [&](const std::string& what) { r.failures.push_back(what); };
  const auto start = std::chrono::steady_clock::now();
  LineSet set;
  try {
    set = validateLines(input);
  } catch (const std::exception& e) {
    fail(std::string("validateLines: ") + e.what());
    return r;
  }
  for (const auto& l : set.lines) r.segments += static_cast<int>(l.points.size()) - 1;
  std::vector<Region> regions;
  std::vector<RegionMesh> meshes;
  try {
    for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
      regions.push_back(buildRegion(set, g));
      RemeshOptions options;
      options.anisotropic = anisotropic;
      meshes.push_back(remeshRegion(regions.back(), options));
    }
  } catch (const std::exception& e) {
    fail(std::string("region stage: ") + e.what());
    return r;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  auto unit = [&] {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (size_t g = 0; g < regions.size(); ++g) {
    const Region& region = regions[g];
    const RegionMesh& m = meshes[g];
    r.vertices += m.uv.rows();
    std::ostringstream where;
    where << "group " << g << ": ";
    if (m.triangles.rows() == 0) {
      fail(where.str() + "empty mesh");
      continue;
    }
    // Vertex distances: exact against brute force.
    double size = 0.0, max_reach = 0.0, max_tol = region.arc_tolerance_uv;
    V lo = m.uv.colwise().minCoeff().transpose(), hi = m.uv.colwise().maxCoeff().transpose();
    size = (hi - lo).norm();
    for (int l : region.lines) max_reach = std::max(max_reach, reachUv(set.lines[static_cast<size_t>(l)]));
    // The boundary is built on Clipper's integer grid (2^29 units for half the lines' extent plus
    // 1.25 reach, voronoi_region.cpp) and approximates arcs by chords within the chord tolerance:
    // where a ring vertex is a corner of two offsets, or where two nearly parallel offsets join,
    // it may lie a grid unit or a hundredth of the chord tolerance outside the exact level set.
    // Beyond by more than 4 grid units and 1 % of the chord tolerance is a failure.
    V lines_lo = V::Constant(INFINITY), lines_hi = V::Constant(-INFINITY);
    for (int l : region.lines)
      for (const V& q : set.lines[static_cast<size_t>(l)].points)
        lines_lo = lines_lo.cwiseMin(q), lines_hi = lines_hi.cwiseMax(q);
    const double beyond_tolerance =
        std::max(4.0 * (0.5 * (lines_hi - lines_lo).maxCoeff() + 1.25 * max_reach) / 536870912.0, 0.01 * max_tol);
    for (Eigen::Index i = 0; i < m.uv.rows(); ++i) {
      const V p = m.uv.row(i).transpose();
      double best = std::numeric_limits<double>::infinity();
      for (int l : region.lines) best = std::min(best, bruteDistance(set, l, p));
      if (std::abs(m.site[static_cast<size_t>(i)].distance - best) > 1e-12 * (1.0 + size)) {
        fail(where.str() + "vertex " + std::to_string(i) + " distance differs from brute force");
        break;
      }
      if (const double beyond = regionFunction(set, region.lines, p); beyond > beyond_tolerance) {
        std::ostringstream msg;
        msg << where.str() << "vertex " << i << " at (" << p.x() << ", " << p.y() << ") lies beyond every reach by " << beyond
            << " (" << beyond / region.arc_tolerance_uv << " chord tolerances)";
        fail(msg.str());
        break;
      }
    }
    // Triangles: counter-clockwise, not degenerate; small angles only near small input angles.
    const std::vector<V> sharp = smallInputAngles(set, region);
    double min_a = std::numeric_limits<double>::infinity();
    for (int l : region.lines) min_a = std::min(min_a, halfWidthUv(set.lines[static_cast<size_t>(l)]));
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
      const V a = m.uv.row(m.triangles(f, 0)).transpose(), b = m.uv.row(m.triangles(f, 1)).transpose(),
              c = m.uv.row(m.triangles(f, 2)).transpose();
      const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      if (!(area2 > 1e-12 * longest)) {
        fail(where.str() + "triangle " + std::to_string(f) + " is flipped or degenerate");
        break;
      }
      const double angle = std::min({angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)});
      r.min_angle_deg = std::min(r.min_angle_deg, angle);
      if (anisotropic || angle >= 20.0) continue;
      ++r.small_angle_triangles;
      const V centroid = (a + b + c) / 3.0;
      double nearest_sharp = std::numeric_limits<double>::infinity();
      for (const V& s : sharp) nearest_sharp = std::min(nearest_sharp, (s - centroid).norm());
      if (nearest_sharp > kNearSmallInputAngle * min_a) {
        std::ostringstream msg;
        msg << where.str() << "triangle " << f << " has a " << angle << " degree angle at (" << centroid.x() << ", "
            << centroid.y() << "), " << nearest_sharp / min_a << " a from the nearest input angle below " << kSmallInputAngleDeg
            << " degrees";
        fail(msg.str());
        break;
      }
    }
    // Coverage: points within reach (less the chord tolerance) are meshed, points beyond are not.
    // Triangles are bucketed on a grid so each sample tests only a few.
    const V box_lo = lo - V::Constant(0.1 * max_reach), box_hi = hi + V::Constant(0.1 * max_reach);
    const int cells = 64;
    const V cell = (box_hi - box_lo) / cells;
    std::vector<std::vector<int>> buckets(cells * cells);
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
      V tlo = V::Constant(INFINITY), thi = V::Constant(-INFINITY);
      for (int k = 0; k < 3; ++k)
        tlo = tlo.cwiseMin(m.uv.row(m.triangles(f, k)).transpose()), thi = thi.cwiseMax(m.uv.row(m.triangles(f, k)).transpose());
      const int x0 = std::clamp(static_cast<int>((tlo.x() - box_lo.x()) / cell.x()), 0, cells - 1);
      const int x1 = std::clamp(static_cast<int>((thi.x() - box_lo.x()) / cell.x()), 0, cells - 1);
      const int y0 = std::clamp(static_cast<int>((tlo.y() - box_lo.y()) / cell.y()), 0, cells - 1);
      const int y1 = std::clamp(static_cast<int>((thi.y() - box_lo.y()) / cell.y()), 0, cells - 1);
      for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y) buckets[static_cast<size_t>(x * cells + y)].push_back(static_cast<int>(f));
    }
    auto meshed = [&](const V& p) {
      const int x = std::clamp(static_cast<int>((p.x() - box_lo.x()) / cell.x()), 0, cells - 1);
      const int y = std::clamp(static_cast<int>((p.y() - box_lo.y()) / cell.y()), 0, cells - 1);
      for (int f : buckets[static_cast<size_t>(x * cells + y)]) {
        const V a = m.uv.row(m.triangles(f, 0)).transpose(), b = m.uv.row(m.triangles(f, 1)).transpose(),
                c = m.uv.row(m.triangles(f, 2)).transpose();
        auto side = [](const V& u, const V& v, const V& w) { return (v - u).x() * (w - u).y() - (v - u).y() * (w - u).x(); };
        if (side(a, b, p) >= 0 && side(b, c, p) >= 0 && side(c, a, p) >= 0) return true;
      }
      return false;
    };
    for (unsigned k = 0; k < samples; ++k) {
      const V p = box_lo + V(unit() * (box_hi - box_lo).x(), unit() * (box_hi - box_lo).y());
      const double f = regionFunction(set, region.lines, p);
      if (f <= -max_tol - 1e-9 * size && !meshed(p)) {
        std::ostringstream msg;
        msg << where.str() << "point (" << p.x() << ", " << p.y() << ") within reach (margin " << -f << ") is not meshed";
        fail(msg.str());
        break;
      }
      if (f > beyond_tolerance && meshed(p)) {
        std::ostringstream msg;
        msg << where.str() << "point (" << p.x() << ", " << p.y() << ") beyond every reach (by " << f << ") is meshed";
        fail(msg.str());
        break;
      }
    }
    // Edge loop: every noded line segment is a chain of mesh edges.
    std::map<std::pair<int, int>, bool> edges;
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int i = m.triangles(f, k), j = m.triangles(f, (k + 1) % 3);
        edges[{std::min(i, j), std::max(i, j)}] = true;
      }
    bool loop_ok = true;
    for (int l : region.lines) {
      const auto& pts = set.lines[static_cast<size_t>(l)].points;
      for (size_t s = 0; s + 1 < pts.size() && loop_ok; ++s) {
        std::vector<std::pair<double, int>> on;
        const V d = pts[s + 1] - pts[s];
        for (Eigen::Index i = 0; i < m.uv.rows(); ++i) {
          const V p = m.uv.row(i).transpose();
          if (segmentDistance(p, pts[s], pts[s + 1]) <= 1e-12 * (1.0 + size))
            on.push_back({(p - pts[s]).dot(d) / d.squaredNorm(), static_cast<int>(i)});
        }
        std::sort(on.begin(), on.end());
        loop_ok = on.size() >= 2 && V(m.uv.row(on.front().second).transpose()) == pts[s] &&
                  V(m.uv.row(on.back().second).transpose()) == pts[s + 1];
        for (size_t k = 0; loop_ok && k + 1 < on.size(); ++k)
          loop_ok = edges.count({std::min(on[k].second, on[k + 1].second), std::max(on[k].second, on[k + 1].second)}) > 0;
        if (!loop_ok) fail(where.str() + "line " + std::to_string(l) + " segment " + std::to_string(s) + " is not an edge chain");
      }
    }
  }
  return r;
}

}  // namespace furrow::region::test
