#pragma once
// Cross-sections of a POSED crease as the user gets it (issue 13, item 3 "realised geometry").
//
// A section at a point of a line is the cut of a mesh by the plane through the point,
// perpendicular to the line's tangent there, chained into an ordered polyline (edge crossing to
// edge crossing through the line's own full-taper region triangles). Every point of a chain
// carries its material coordinate: x0, the signed rest distance from the line (the merged mesh's
// profile distance, interpolated; positive on the left of the line's UV direction), so cuts of
// different meshes of one topology (rest, bare posed, wrinkled posed) can be compared over the
// same piece of skin.
//
// What measurePosedSection compares, per section:
//  - S_mesh, the skin's realised compression across the line: the bare posed section's arc
//    length between the material points x0 = -a0 and +a0, over 2 a0;
//  - the wrinkled posed section against h phi(x / (S_mesh a0)): from each sample of the bare
//    section, at arc length x from the line, the offset to the wrinkled section along the bare
//    surface normal there (projected into the cut plane) against the profile, h the depth
//    actually applied where that normal meets the wrinkled section;
//  - the wrinkled posed section's arc length between x0 = -A0 and +A0 against the rest wrinkled
//    section's over the same material (the skin's length across the whole profile).
// Used by tests/nodes/posed_crease_test.cpp. Cost per section O(triangles of the line) plus
// O(samples x bare chain length).
#include <furrow/animation/wrinkle_displacement.h>
#include <furrow/merge/merged_mesh.h>
#include <furrow/mesh/types.h>
#include <furrow/profile/shape_function.h>
#include <furrow/region/voronoi_region.h>
#include <furrow/region/wrinkle_lines.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace furrow::test_support {

/// A point on edge (a, b): (1 - t) X[a] + t X[b].
struct EdgePoint {
  int a = -1, b = -1;
  double t = 0;
};

/// An ordered plane cut: triangles[i] holds the segment points[i] -> points[i + 1].
struct Chain {
  std::vector<EdgePoint> points;
  std::vector<int> triangles;
};

/// The connected cut of the plane {(p - origin) . normal = 0} through `candidates` (triangles of
/// `t`) within `radius` of origin, that passes nearest the origin, walked both ways across shared
/// edges (by vertex index: a UV seam ends the chain). Empty when the plane crosses none.
inline Chain chainedCut(const mesh::Positions& x, const mesh::Triangles& t, const std::vector<int>& candidates,
                        const Eigen::Vector3d& origin, const Eigen::Vector3d& normal, double radius) {
  struct Segment {
    int f;
    EdgePoint end[2];
  };
  std::vector<Segment> segments;
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  const auto point = [&](const EdgePoint& e) { return ((1 - e.t) * x.row(e.a) + e.t * x.row(e.b)).transpose().eval(); };
  for (int f : candidates) {
    double s[3];
    bool near = true;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = x.row(t(f, k)).transpose() - origin;
      s[k] = p.dot(normal), near = near && p.norm() <= radius;
    }
    if (!near) continue;
    Segment seg{f, {}};
    int ends = 0;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if ((s[k] > 0) == (s[j] > 0)) continue;
      EdgePoint e{t(f, k), t(f, j), s[k] / (s[k] - s[j])};
      if (e.a > e.b) std::swap(e.a, e.b), e.t = 1 - e.t;
      seg.end[ends++] = e;
    }
    if (ends != 2) continue;
    for (const EdgePoint& e : seg.end) by_edge[{e.a, e.b}].push_back(static_cast<int>(segments.size()));
    segments.push_back(seg);
  }
  Chain chain;
  if (segments.empty()) return chain;
  int start = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < segments.size(); ++i) {
    const double d = (0.5 * (point(segments[i].end[0]) + point(segments[i].end[1])) - origin).norm();
    if (d < best) best = d, start = static_cast<int>(i);
  }
  std::vector<char> used(segments.size(), 0);
  used[static_cast<size_t>(start)] = 1;
  // From the start segment out through its end `side`: the points beyond it and their triangles.
  const auto walk = [&](int side, std::vector<EdgePoint>& points, std::vector<int>& triangles) {
    EdgePoint at = segments[static_cast<size_t>(start)].end[side];
    for (;;) {
      int next = -1;
      for (int c : by_edge[{at.a, at.b}])
        if (!used[static_cast<size_t>(c)]) next = c;
      if (next < 0) return;
      used[static_cast<size_t>(next)] = 1;
      const Segment& seg = segments[static_cast<size_t>(next)];
      const int other = seg.end[0].a == at.a && seg.end[0].b == at.b ? 1 : 0;
      at = seg.end[other];
      points.push_back(at), triangles.push_back(seg.f);
    }
  };
  std::vector<EdgePoint> back_points, front_points;
  std::vector<int> back_triangles, front_triangles;
  walk(0, back_points, back_triangles);
  walk(1, front_points, front_triangles);
  chain.points.assign(back_points.rbegin(), back_points.rend());
  chain.triangles.assign(back_triangles.rbegin(), back_triangles.rend());
  chain.points.push_back(segments[static_cast<size_t>(start)].end[0]);
  chain.points.push_back(segments[static_cast<size_t>(start)].end[1]);
  chain.triangles.push_back(segments[static_cast<size_t>(start)].f);
  chain.points.insert(chain.points.end(), front_points.begin(), front_points.end());
  chain.triangles.insert(chain.triangles.end(), front_triangles.begin(), front_triangles.end());
  return chain;
}

/// A chain sampled: `subdivisions` samples per segment plus the last point. Per sample the four
/// vertices and weights it interpolates, its position, signed rest distance x0 and the cumulative
/// arc length from the first sample.
struct SectionCurve {
  std::vector<std::array<std::pair<int, double>, 4>> weights;
  std::vector<Eigen::Vector3d> p;
  std::vector<double> x0, arc;
  std::vector<int> triangle;  // per sample, the triangle of the segment it starts (last: the last one)
  bool trimmed = false;       // samples whose nearest site is on another line were cut off the ends

  template <class Field>
  double interpolate(size_t i, Field&& field) const {
    double v = 0;
    for (const auto& [vertex, w] : weights[i]) v += w * field(vertex);
    return v;
  }
  /// The arc length where x0 = target, x0 increasing along the curve (caller checks coverage).
  double arcAt(double target) const {
    const size_t i = static_cast<size_t>(std::upper_bound(x0.begin(), x0.end(), target) - x0.begin());
    if (i == 0) return arc.front();
    if (i >= x0.size()) return arc.back();
    const double u = (target - x0[i - 1]) / (x0[i] - x0[i - 1]);
    return (1 - u) * arc[i - 1] + u * arc[i];
  }
  bool monotone() const {
    for (size_t i = 1; i < x0.size(); ++i)
      if (!(x0[i] > x0[i - 1])) return false;
    return true;
  }
};

/// The 3-D distance from p to a polyline (the nearest point of any of its segments).
inline double distanceToPolyline(const std::vector<Eigen::Vector3d>& line, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d d = line[i + 1] - line[i];
    const double u = d.squaredNorm() > 0 ? std::clamp((p - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (line[i] + u * d - p).norm());
  }
  return best;
}

/// The side of line `l` UV point `uv` lies on (+1 left of the line's UV direction, -1 right),
/// 0 when its nearest site is on another line.
inline double sideOfLine(const region::Region& region, int l, const Eigen::Vector2d& uv) {
  const region::NearestSite site = region.nearest(uv);
  if (site.line != l) return 0.0;
  const region::WrinkleLine& line = region.line_set->lines[static_cast<size_t>(l)];
  const Eigen::Vector2d d = line.points[static_cast<size_t>(site.segment) + 1] - line.points[static_cast<size_t>(site.segment)];
  const Eigen::Vector2d r = uv - site.foot;
  return d.x() * r.y() - d.y() * r.x() >= 0 ? 1.0 : -1.0;
}

/// Signed rest distance x0 (model units) of a section sample: the merged mesh's own profile
/// distance (MergedMesh::wrinkle.distance, the deformer's x0) interpolated from the four vertices
/// when all of them belong to line l, else (beyond the line's region, where it is the UV distance
/// times sigma) that UV distance; NaN when its nearest site is on another line.
inline double signedRestDistance(const region::Region& region, const merge::MergedMesh& m, int l, const Eigen::Vector2d& uv,
                                 const std::array<std::pair<int, double>, 4>& weights) {
  const double side = sideOfLine(region, l, uv);
  if (side == 0) return std::numeric_limits<double>::quiet_NaN();
  double x0 = 0;
  for (const auto& [v, w] : weights) {
    if (m.wrinkle.line[static_cast<size_t>(v)] != l) {
      const region::WrinkleLine& line = region.line_set->lines[static_cast<size_t>(l)];
      return side * region.nearest(uv).distance * line.sigma;
    }
    x0 += w * m.wrinkle.distance(v);
  }
  return side * x0;
}

/// Samples `chain` of positions `x` (topology and UVs of `m`), oriented so that x0 increases.
inline SectionCurve sampleSection(const Chain& chain, const mesh::Positions& x, const merge::MergedMesh& m,
                                  const region::Region& region, const region::LineSet& lines, int l, int subdivisions) {
  SectionCurve c;
  const auto add = [&](const EdgePoint& e0, const EdgePoint& e1, double u, int f) {
    const std::array<std::pair<int, double>, 4> w{
        {{e0.a, (1 - u) * (1 - e0.t)}, {e0.b, (1 - u) * e0.t}, {e1.a, u * (1 - e1.t)}, {e1.b, u * e1.t}}};
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    for (const auto& [v, k] : w) p += k * x.row(v).transpose(), uv += k * m.mesh.uvs.row(v).transpose();
    const double x0 = signedRestDistance(region, m, l, uv, w);
    c.arc.push_back(c.p.empty() ? 0.0 : c.arc.back() + (p - c.p.back()).norm());
    c.weights.push_back(w), c.p.push_back(p), c.x0.push_back(x0), c.triangle.push_back(f);
  };
  for (size_t i = 0; i + 1 < chain.points.size(); ++i)
    for (int k = 0; k < subdivisions; ++k)
      add(chain.points[i], chain.points[i + 1], static_cast<double>(k) / subdivisions, chain.triangles[i]);
  if (!chain.points.empty())
    add(chain.points.back(), chain.points.back(), 0.0, chain.triangles.empty() ? -1 : chain.triangles.back());
  // Keep the run of samples on this line's side of the Voronoi split around the line itself.
  size_t mid = 0;
  for (size_t i = 0; i < c.x0.size(); ++i)
    if (std::isfinite(c.x0[i]) && (!std::isfinite(c.x0[mid]) || std::abs(c.x0[i]) < std::abs(c.x0[mid]))) mid = i;
  size_t lo = mid, hi = mid + 1;
  while (lo > 0 && std::isfinite(c.x0[lo - 1])) --lo;
  while (hi < c.x0.size() && std::isfinite(c.x0[hi])) ++hi;
  c.trimmed = lo > 0 || hi < c.x0.size();
  const auto keep = [&](auto& v) {
    v = std::vector<typename std::decay_t<decltype(v)>::value_type>(v.begin() + lo, v.begin() + hi);
  };
  if (!c.x0.empty()) keep(c.weights), keep(c.p), keep(c.x0), keep(c.arc), keep(c.triangle);
  if (c.x0.size() > 1 && c.x0.front() > c.x0.back()) {
    std::reverse(c.weights.begin(), c.weights.end()), std::reverse(c.p.begin(), c.p.end());
    std::reverse(c.x0.begin(), c.x0.end()), std::reverse(c.triangle.begin(), c.triangle.end());
    std::reverse(c.arc.begin(), c.arc.end());
  }
  const double base = c.arc.empty() ? 0.0 : c.arc.front();
  for (double& s : c.arc) s = std::abs(s - base);
  return c;
}

/// Where the line {o + t d} (d a unit vector in the cut plane, plane_normal that plane's normal)
/// crosses the polyline c.p: the crossing with the smallest |t|, as t, the segment and the
/// fraction along it; segment = -1 when the line misses the polyline.
struct RayHit {
  double t = std::numeric_limits<double>::infinity();
  int segment = -1;
  double u = 0;
};
inline RayHit rayHit(const SectionCurve& c, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                     const Eigen::Vector3d& plane_normal) {
  const Eigen::Vector3d across = plane_normal.cross(d).normalized();
  RayHit hit;
  for (size_t i = 0; i + 1 < c.p.size(); ++i) {
    const double v0 = (c.p[i] - o).dot(across), v1 = (c.p[i + 1] - o).dot(across);
    if ((v0 > 0) == (v1 > 0) || v0 == v1) continue;
    const double u = v0 / (v0 - v1);
    const double t = ((1 - u) * c.p[i] + u * c.p[i + 1] - o).dot(d);
    if (std::abs(t) < std::abs(hit.t)) hit = {t, static_cast<int>(i), u};
  }
  return hit;
}

}  // namespace furrow::test_support
