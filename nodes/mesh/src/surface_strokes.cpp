// Surface strokes -> UV polylines (surface_strokes.h). CGAL's AABB tree finds the candidate
// triangles; the closest point and its barycentric weights are computed here (Ericson's
// region test), so the weights are exact to rounding and the same on every platform.
#include "furrow/mesh/surface_strokes.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

namespace furrow::mesh {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle3 = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 toCgal(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// Closest point of p on triangle (a, b, c) as barycentric weights (Ericson, Real-Time Collision
// Detection 5.1.5): the Voronoi region of p among the triangle's vertices, edges and face.
Eigen::Vector3d closestBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

std::string formatPoint(const Eigen::Vector3d& p) {
  std::ostringstream os;
  os.precision(9);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

std::string formatNumber(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

std::string strokeLabel(const SurfaceStroke& stroke, int index) {
  return "stroke " + std::to_string(index) + (stroke.name.empty() ? "" : " '" + stroke.name + "'");
}

std::string pointLabel(const SurfaceStroke& stroke, int index, size_t k) {
  return strokeLabel(stroke, index) + ", point " + std::to_string(k) + " " + formatPoint(stroke.points[k]);
}

}  // namespace

struct SurfaceProjector::Impl {
  Positions positions;
  Uvs uvs;
  Triangles triangles;
  UvCharts charts;
  std::vector<Triangle3> solid;  // triangles of non-zero 3-D area, as CGAL triangles
  std::vector<int> solid_index;  // their mesh triangle index
  std::vector<double> uv_scale;  // per mesh triangle: sqrt(area_3d / area_uv), 0 if degenerate in UV
  Tree tree;
  std::unique_ptr<UvLocator> locator;  // chart-labelled: is a UV point inside a given chart
  double diagonal = 0;

  Eigen::Vector3d corner(int f, int k) const { return positions.row(triangles(f, k)).transpose(); }

  SurfacePoint pointOn(int f, const Eigen::Vector3d& query) const {
    SurfacePoint s;
    s.triangle = f;
    s.barycentric = closestBarycentric(query, corner(f, 0), corner(f, 1), corner(f, 2));
    for (int k = 0; k < 3; ++k) {
      s.position += s.barycentric[k] * corner(f, k);
      s.uv += s.barycentric[k] * uvs.row(triangles(f, k)).transpose();
    }
    s.distance = (query - s.position).norm();
    s.chart = charts.triangle_chart[static_cast<size_t>(f)];
    return s;
  }
};

SurfaceProjector::SurfaceProjector(const TriangleMesh& mesh, const UvChartOptions& chart_options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (mesh.uvs.rows() != mesh.positions.rows())
    throw std::invalid_argument("surface strokes: the mesh has no UVs for its " + std::to_string(mesh.vertexCount()) +
                                " vertices");
  m.charts = computeUvCharts(mesh, chart_options);  // checks indices and finiteness
  m.positions = mesh.positions;
  m.uvs = mesh.uvs;
  m.triangles = mesh.triangles;
  m.uv_scale.assign(static_cast<size_t>(mesh.triangleCount()), 0.0);
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Eigen::Vector3d a = m.corner(f, 0), b = m.corner(f, 1), c = m.corner(f, 2);
    const double area3 = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector2d p = m.uvs.row(m.triangles(f, 0)), q = m.uvs.row(m.triangles(f, 1)), r = m.uvs.row(m.triangles(f, 2));
    const Eigen::Vector2d e1 = q - p, e2 = r - p;
    const double area2 = 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
    if (area2 > 0) m.uv_scale[static_cast<size_t>(f)] = std::sqrt(area3 / area2);
    if (!(area3 > 0)) continue;
    m.solid.emplace_back(toCgal(a), toCgal(b), toCgal(c));
    m.solid_index.push_back(f);
  }
  if (m.solid.empty()) throw std::invalid_argument("surface strokes: the mesh has no triangle of non-zero area");
  m.tree.insert(m.solid.cbegin(), m.solid.cend());
  m.tree.build();
  m.tree.accelerate_distance_queries();
  m.locator = std::make_unique<UvLocator>(m.uvs, m.triangles, m.charts.triangle_chart);
  const Eigen::Vector3d lo = m.positions.colwise().minCoeff().transpose(), hi = m.positions.colwise().maxCoeff().transpose();
  m.diagonal = (hi - lo).norm();
}

SurfaceProjector::~SurfaceProjector() = default;

double SurfaceProjector::boundingBoxDiagonal() const { return impl_->diagonal; }
const UvCharts& SurfaceProjector::charts() const { return impl_->charts; }

double SurfaceProjector::distanceLimit(const SurfaceStrokeOptions& o) const {
  if (!std::isfinite(o.max_distance) || !std::isfinite(o.max_distance_fraction) || o.max_distance_fraction <= 0)
    throw std::invalid_argument("surface strokes: max_distance must be finite and max_distance_fraction finite and > 0");
  return o.max_distance > 0 ? o.max_distance : o.max_distance_fraction * impl_->diagonal;
}

SurfacePoint SurfaceProjector::closest(const Eigen::Vector3d& query, const SurfacePoint* previous) const {
  const Impl& m = *impl_;
  const auto hit = m.tree.closest_point_and_primitive(toCgal(query));
  const int first = m.solid_index[static_cast<size_t>(std::distance(m.solid.cbegin(), hit.second))];
  SurfacePoint best = m.pointOn(first, query);
  // Every triangle as close (to a tie tolerance): the AABB tree returns one of them, in an order
  // that depends on its construction; the choice here depends only on the mesh and `previous`.
  const double tie = 1e-12 * m.diagonal;
  const double r = best.distance + 2 * tie;
  const CGAL::Bbox_3 box(query.x() - r, query.y() - r, query.z() - r, query.x() + r, query.y() + r, query.z() + r);
  std::vector<Primitive::Id> near;
  m.tree.all_intersected_primitives(box, std::back_inserter(near));
  std::vector<SurfacePoint> candidates{best};
  double nearest = best.distance;
  for (const auto& id : near) {
    candidates.push_back(m.pointOn(m.solid_index[static_cast<size_t>(std::distance(m.solid.cbegin(), id))], query));
    nearest = std::min(nearest, candidates.back().distance);
  }
  auto preferred = [&](const SurfacePoint& a, const SurfacePoint& b) {  // is a preferred to b?
    if (previous) {
      const bool a_chart = a.chart == previous->chart, b_chart = b.chart == previous->chart;
      if (a_chart != b_chart) return a_chart;
      const double da = (a.uv - previous->uv).squaredNorm(), db = (b.uv - previous->uv).squaredNorm();
      if (da != db) return da < db;
    }
    return a.triangle < b.triangle;
  };
  const SurfacePoint* chosen = nullptr;
  for (const auto& c : candidates)
    if (c.distance <= nearest + tie && (!chosen || preferred(c, *chosen))) chosen = &c;
  return *chosen;
}

std::vector<Eigen::Vector2d> StrokeOnSurface::uvPoints() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.uv);
  return out;
}

namespace {

void checkStrokeInput(const SurfaceStroke& stroke, int index, const SurfaceStrokeOptions& o) {
  if (!(o.seam_jump_ratio > 1) || !std::isfinite(o.seam_jump_ratio))
    throw std::invalid_argument("surface strokes: seam_jump_ratio must be finite and > 1");
  if (stroke.points.size() < 2)
    throw StrokeError(strokeLabel(stroke, index) + ": has " + std::to_string(stroke.points.size()) +
                      " point(s); a line needs at least 2");
  for (size_t k = 0; k < stroke.points.size(); ++k)
    if (!stroke.points[k].allFinite()) throw StrokeError(pointLabel(stroke, index, k) + ": a coordinate is not finite");
}

double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// True if the UV segment pq leaves `chart`: it properly crosses a boundary edge of the chart
// (both cross at a point inside both), or its midpoint lies outside the chart (a chord between two
// points on the border, across a notch). Touching the border, or running along it, is not
// leaving: the border belongs to the chart. O(boundary edges of the chart).
bool leavesChart(const UvCharts& charts, const Uvs& uvs, const UvLocator& locator, int chart, const Eigen::Vector2d& p,
                 const Eigen::Vector2d& q) {
  if (!locator.locate(0.5 * (p + q), chart)) return true;
  for (const ChartBoundaryLoop& loop : charts.charts[static_cast<size_t>(chart)].boundary_loops) {
    const size_t n = loop.vertices.size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = uvs.row(loop.vertices[i]).transpose(), b = uvs.row(loop.vertices[(i + 1) % n]).transpose();
      const double o1 = orient(p, q, a), o2 = orient(p, q, b);
      if (!((o1 < 0 && o2 > 0) || (o1 > 0 && o2 < 0))) continue;
      const double o3 = orient(a, b, p), o4 = orient(a, b, q);
      if ((o3 < 0 && o4 > 0) || (o3 > 0 && o4 < 0)) return true;
    }
  }
  return false;
}

// Plain halvings of a segment before followChart tries a border corner.
constexpr int kPlainSplits = 4;

// The chart-border vertex of `chart` nearest to `p` in 3-D (brute force over its loops), -1 if none.
int nearestBorderVertex(const UvCharts& charts, const Positions& positions, int chart, const Eigen::Vector3d& p) {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const ChartBoundaryLoop& loop : charts.charts[static_cast<size_t>(chart)].boundary_loops)
    for (int v : loop.vertices) {
      const double d = (positions.row(v).transpose() - p).squaredNorm();
      if (d < best_distance) best_distance = d, best = v;
    }
  return best;
}

}  // namespace

// Where the straight UV segment from `from` to `to` (one chart) would leave the chart (its border
// bends in between), a point of the stroke's path on the surface goes in between, recursively, so
// the UV polyline follows the stroke on the surface: the 3-D midpoint snapped to the surface, or,
// where the path rounds a corner of the border (the snapped midpoint still leaves the chart on
// one side), the border vertex nearest to it. Appends the points after `from`, `to` last. A
// midpoint in another chart is a seam the stroke crosses. The corner is a fallback, taken only
// once kPlainSplits halvings have not settled the segment: where a stroke hugs the border, a
// corner taken at once can put three of its points on one border edge, folding the line back on
// itself (found by tests/nodes/drawn_strokes_rig_test.cpp on the body).
void SurfaceProjector::followChart(const SurfaceStroke& stroke, int index, size_t k, const SurfacePoint& from,
                                   const SurfacePoint& to, int depth, std::vector<SurfacePoint>& out) const {
  const Impl& m = *impl_;
  const auto leaves = [&](const SurfacePoint& a, const SurfacePoint& b) {
    return leavesChart(m.charts, m.uvs, *m.locator, from.chart, a.uv, b.uv);
  };
  if (!leaves(from, to)) {
    out.push_back(to);
    return;
  }
  if (depth == 0)
    throw StrokeError(pointLabel(stroke, index, k) + ": the UV segment from the point before leaves chart " +
                      std::to_string(from.chart) + " wherever it is split; draw the stroke inside the chart");
  SurfacePoint middle = closest(0.5 * (from.position + to.position), &from);
  if (middle.chart != from.chart)
    throw StrokeError(pointLabel(stroke, index, k) + ": the stroke between it and the point before passes through UV chart " +
                      std::to_string(middle.chart) + " (a UV seam; not supported yet, issue 14 item 2); split it there");
  if (depth <= kMaxChartSplits - kPlainSplits && (leaves(from, middle) || leaves(middle, to))) {
    const int v = nearestBorderVertex(m.charts, m.positions, from.chart, middle.position);
    if (v >= 0) {
      const SurfacePoint corner = closest(m.positions.row(v).transpose(), &from);
      // Only a corner between the two (in UV, along the segment): one beyond either end would
      // make the polyline fold back on itself.
      const Eigen::Vector2d along = to.uv - from.uv;
      const bool between = (corner.uv - from.uv).dot(along) > 0 && (to.uv - corner.uv).dot(along) > 0 && corner.uv != from.uv &&
                           corner.uv != to.uv;
      if (corner.chart == from.chart && between && !leaves(from, corner) && !leaves(corner, to)) middle = corner;
    }
  }
  followChart(stroke, index, k, from, middle, depth - 1, out);
  followChart(stroke, index, k, middle, to, depth - 1, out);
}

StrokeOnSurface SurfaceProjector::map(const SurfaceStroke& stroke, int index, const SurfaceStrokeOptions& o) const {
  checkStrokeInput(stroke, index, o);
  const double limit = distanceLimit(o);
  StrokeOnSurface out;
  out.name = stroke.name;
  // A first point on a seam (equally close to both sides) takes the side of the second point.
  const SurfacePoint hint = closest(stroke.points[1]);
  out.chart = hint.chart;
  for (size_t k = 0; k < stroke.points.size(); ++k) {
    const SurfacePoint s = closest(stroke.points[k], k == 0 ? &hint : &out.points.back());
    if (s.distance > limit)
      throw StrokeError(pointLabel(stroke, index, k) + " is " + formatNumber(s.distance) +
                        " model units from the surface (limit " + formatNumber(limit) + "); draw it on the mesh");
    if (s.chart != out.chart)
      throw StrokeError(pointLabel(stroke, index, k) + " lies in UV chart " + std::to_string(s.chart) +
                        " but the points before it in chart " + std::to_string(out.chart) +
                        ": the stroke crosses a UV seam (not supported yet, issue 14 item 2); split it there");
    if (k > 0) {
      const SurfacePoint& prev = out.points.back();
      const double step3 = (s.position - prev.position).norm(), stepUv = (s.uv - prev.uv).norm();
      const double scale =
          std::max(impl_->uv_scale[static_cast<size_t>(s.triangle)], impl_->uv_scale[static_cast<size_t>(prev.triangle)]);
      if (stepUv * scale > o.seam_jump_ratio * step3 + 1e-9 * impl_->diagonal)
        throw StrokeError(pointLabel(stroke, index, k) + " is " + formatNumber(step3) +
                          " model units from the point before it on the surface but " + formatNumber(stepUv) +
                          " apart in UV chart " + std::to_string(s.chart) +
                          ": the stroke crosses a UV seam (not supported yet, issue 14 item 2); split it there");
    }
    out.max_distance = std::max(out.max_distance, s.distance);
    if (k == 0) {
      out.points.push_back(s);
      continue;
    }
    const SurfacePoint prev = out.points.back();
    followChart(stroke, index, k, prev, s, kMaxChartSplits, out.points);
  }
  for (size_t k = 1; k < out.points.size(); ++k) {
    out.length_3d += (out.points[k].position - out.points[k - 1].position).norm();
    out.length_uv += (out.points[k].uv - out.points[k - 1].uv).norm();
  }
  if (out.length_uv == 0)
    throw StrokeError(strokeLabel(stroke, index) + ": every point maps to the same surface point; a line needs length");
  return out;
}

std::vector<StrokeOnSurface> mapStrokesToUv(const TriangleMesh& mesh, const std::vector<SurfaceStroke>& strokes,
                                            const SurfaceStrokeOptions& options) {
  const SurfaceProjector projector(mesh);
  std::vector<StrokeOnSurface> out;
  out.reserve(strokes.size());
  for (size_t i = 0; i < strokes.size(); ++i) out.push_back(projector.map(strokes[i], static_cast<int>(i), options));
  return out;
}

Eigen::Vector3d liftUvPoint(const TriangleMesh& mesh, const UvLocator& locator, const Eigen::Vector2d& uv, int chart,
                            const std::string& what) {
  const auto at = locator.nearest(uv, chart);
  if (!at) throw std::invalid_argument(what + ": no UV triangle of chart " + std::to_string(chart) + " to lift it onto");
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) p += at->barycentric[k] * mesh.positions.row(mesh.triangles(at->triangle, k)).transpose();
  return p;
}

}  // namespace furrow::mesh
