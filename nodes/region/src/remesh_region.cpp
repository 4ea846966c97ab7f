// The only translation unit with CGAL's constrained triangulation and mesher (about 25 s).
#include "furrow/region/remesh_region.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "cgal_time_stamp.h"
#include "segment_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <unordered_map>
#include <numbers>
#include <stdexcept>
#include <string>

namespace furrow::region {
namespace {

using Eigen::Vector2d;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = detail::TimeStamped<CGAL::Delaunay_mesh_vertex_base_2<K>>;
using Fb = detail::TimeStamped<CGAL::Delaunay_mesh_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
static_assert(CGAL::internal::Has_timestamp<Tds::Vertex>::value && CGAL::internal::Has_timestamp<Tds::Face>::value);
using CDT = CGAL::Constrained_triangulation_plus_2<
    CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>>;

// Edge-length bound at a point: spacing of its nearest line, growing with distance.
struct SizeField {
  const Region* region;
  std::vector<double> spacing, half_width;  // per line id (UV)
  double growth, max_size;
  double operator()(const Vector2d& p) const {
    const NearestSite s = region->nearest(p);
    double h = spacing[s.line] * (1.0 + growth * s.distance / half_width[s.line]);
    return max_size > 0.0 ? std::min(h, max_size) : h;
  }
};

// Delaunay_mesh_size_criteria_2 with a size field instead of one bound (MeshingCriteria_2).
class ProfileCriteria {
 public:
  using Face_handle = CDT::Face_handle;
  using Quality = CGAL::Delaunay_mesh_size_criteria_2<CDT>::Quality;

  ProfileCriteria(double bound, const SizeField* field) : bound_(bound), field_(field) {}

  class Is_bad {
   public:
    Is_bad(double bound, const SizeField* field) : B(bound), field(field) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const Face_handle& fh, Quality& q) const {
      const K::Point_2& pa = fh->vertex(0)->point();
      const K::Point_2& pb = fh->vertex(1)->point();
      const K::Point_2& pc = fh->vertex(2)->point();
      const double a = CGAL::squared_distance(pb, pc), b = CGAL::squared_distance(pc, pa),
                   c = CGAL::squared_distance(pa, pb);
      double sq[3] = {a, b, c};
      std::sort(sq, sq + 3);
      const Vector2d centroid((pa.x() + pb.x() + pc.x()) / 3.0, (pa.y() + pb.y() + pc.y()) / 3.0);
      const double h = (*field)(centroid);
      q.second = sq[2] / (h * h);
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area = 2.0 * CGAL::area(pa, pb, pc);
      q.first = (area * area) / (sq[2] * sq[1]);
      return q.sine() < B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double B;
    const SizeField* field;
  };

  Is_bad is_bad_object() const { return Is_bad(bound_, field_); }

 private:
  double bound_;
  const SizeField* field_;
};

// Merges constraint points closer than eps onto the first one seen (lines are inserted first,
// so their points are kept exactly).
class PointSnapper {
 public:
  explicit PointSnapper(double eps) : eps_(eps) {}
  Vector2d operator()(const Vector2d& p) {
    const long cx = static_cast<long>(std::floor(p.x() / eps_)), cy = static_cast<long>(std::floor(p.y() / eps_));
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = grid_.find({cx + dx, cy + dy});
        if (it == grid_.end()) continue;
        for (const Vector2d& q : it->second)
          if ((q - p).norm() <= eps_) return q;
      }
    grid_[{cx, cy}].push_back(p);
    return p;
  }

 private:
  double eps_;
  std::map<std::pair<long, long>, std::vector<Vector2d>> grid_;
};

double minAngleDeg(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  auto angle = [](const Vector2d& p, const Vector2d& q, const Vector2d& r) {
    const Vector2d u = q - p, v = r - p;
    return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / std::numbers::pi;
}

}  // namespace

RegionMesh remeshRegion(const Region& region, const RemeshOptions& o) {
  auto check = [](const char* name, double v, bool ok) {
    if (!std::isfinite(v) || !ok)
      throw std::invalid_argument(std::string("RemeshOptions::") + name + " = " + std::to_string(v) + " is invalid");
  };
  check("spacing", o.spacing, o.spacing >= 0.0);
  check("growth", o.growth, o.growth >= 0.0);
  check("max_size", o.max_size, o.max_size >= 0.0);
  check("angle_bound", o.angle_bound, o.angle_bound > 0.0 && o.angle_bound <= 0.125);
  if (o.max_vertices < 3) throw std::invalid_argument("RemeshOptions::max_vertices = " + std::to_string(o.max_vertices) + " is invalid");
  check("min_cell_angle_deg", o.min_cell_angle_deg, o.min_cell_angle_deg >= 0.0 && o.min_cell_angle_deg < 180.0);
  const LineSet& ls = *region.line_set;

  SizeField field{&region, {}, {}, o.growth, o.max_size};
  field.spacing.assign(ls.lines.size(), 0.0);
  field.half_width.assign(ls.lines.size(), 1.0);
  Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (int l : region.lines) {
    const WrinkleLine& line = ls.lines[l];
    field.spacing[l] = (o.spacing > 0.0 ? o.spacing : 0.5 * line.a0) / line.sigma;
    field.half_width[l] = halfWidthUv(line);
  }
  for (const auto& poly : region.boundary)
    for (const auto& p : poly.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  PointSnapper snap(4e-9 * (hi - lo).norm());

  std::vector<std::vector<Vector2d>> polylines;
  // 1. The lines, split at their spacing.
  for (int l : region.lines) {
    const auto& pts = ls.lines[l].points;
    std::vector<Vector2d> poly{pts[0]};
    for (size_t s = 0; s + 1 < pts.size(); ++s) {
      const int n = std::max(1, static_cast<int>(std::ceil((pts[s + 1] - pts[s]).norm() / field.spacing[l] - 1e-9)));
      for (int k = 1; k < n; ++k) poly.push_back(pts[s] + (pts[s + 1] - pts[s]) * (static_cast<double>(k) / n));
      poly.push_back(pts[s + 1]);
    }
    polylines.push_back(std::move(poly));
  }
  // 2. Voronoi edges, except the sides of sliver cells of end points.
  std::map<std::pair<double, double>, std::vector<std::pair<int, double>>> incident;  // point -> (edge, angle)
  for (int k = 0; k < static_cast<int>(region.voronoi_edges.size()); ++k) {
    const auto& e = region.voronoi_edges[k];
    if (!e.incident || e.points.size() < 2) continue;
    const Vector2d d = e.points[1] - e.points[0];
    incident[{e.points[0].x(), e.points[0].y()}].push_back({k, std::atan2(d.y(), d.x())});
  }
  std::vector<bool> skip(region.voronoi_edges.size(), false);
  const double min_cell = o.min_cell_angle_deg * std::numbers::pi / 180.0;
  for (const auto& [p, list] : incident)
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t j = i + 1; j < list.size(); ++j) {
        double diff = std::abs(list[i].second - list[j].second);
        diff = std::min(diff, 2.0 * std::numbers::pi - diff);
        if (diff < min_cell) skip[list[i].first] = skip[list[j].first] = true;
      }
  for (size_t k = 0; k < region.voronoi_edges.size(); ++k)
    if (!skip[k]) polylines.push_back(region.voronoi_edges[k].points);
  // 3. Contours.
  for (const auto& c : region.contours) {
    polylines.push_back(c.points);
    if (c.closed) polylines.back().push_back(c.points.front());
  }

  CDT cdt;
  RegionMesh mesh;
  for (auto& poly : polylines) {
    std::vector<K::Point_2> pts;
    for (const auto& p : poly) {
      const Vector2d q = snap(p);
      if (pts.empty() || pts.back() != K::Point_2(q.x(), q.y())) pts.emplace_back(q.x(), q.y());
    }
    if (pts.size() < 2) continue;
    cdt.insert_constraint(pts.begin(), pts.end());
    ++mesh.constraint_count;
  }
  // Step by step, so a pathological input fails loudly instead of refining forever.
  CGAL::Delaunay_mesher_2<CDT, ProfileCriteria> mesher(cdt, ProfileCriteria(o.angle_bound, &field));
  mesher.init();
  while (mesher.step_by_step_refine_mesh())
    if (static_cast<long>(cdt.number_of_vertices()) > o.max_vertices)
      throw std::runtime_error("remeshRegion: group " + std::to_string(region.group) + " exceeded " +
                               std::to_string(o.max_vertices) + " vertices (RemeshOptions::max_vertices)");

  // Faces inside the region polygon: flood from the infinite faces, switching sides across the
  // constrained edges that lie on a boundary ring (contours and Voronoi edges inside the region
  // also close loops, so plain odd/even nesting over all constraints would be wrong).
  std::vector<detail::GridSegment> ring_segments;
  for (const auto& poly : region.boundary) {
    auto add = [&](const std::vector<Vector2d>& ring) {
      for (size_t k = 0; k < ring.size(); ++k) ring_segments.push_back({ring[k], ring[(k + 1) % ring.size()], 0, 0});
    };
    add(poly.outer);
    for (const auto& h : poly.holes) add(h);
  }
  detail::SegmentGrid rings;
  rings.build(std::move(ring_segments));
  const double on_ring = 1e-10 * (hi - lo).norm();
  auto isBoundary = [&](CDT::Face_handle f, int i) {
    if (!cdt.is_constrained({f, i})) return false;
    const auto& a = f->vertex((i + 1) % 3)->point();
    const auto& b = f->vertex((i + 2) % 3)->point();
    const Vector2d m(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()));
    double best = INFINITY;
    rings.visitNearest(m, [&](const detail::GridSegment& g) {
      return best = std::min(best, pointSegmentDistance(m, g.a, g.b));
    });
    return best <= on_ring;
  };
  std::unordered_map<const void*, int> side;
  std::deque<CDT::Face_handle> queue;
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if (cdt.is_infinite(f)) {
      side[&*f] = 0;
      queue.push_back(f);
    }
  while (!queue.empty()) {
    const CDT::Face_handle f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const CDT::Face_handle g = f->neighbor(i);
      if (side.count(&*g)) continue;
      side[&*g] = side[&*f] ^ (isBoundary(f, i) ? 1 : 0);
      queue.push_back(g);
    }
  }

  std::map<CDT::Vertex_handle, int> index;
  std::vector<Eigen::Vector3i> tris;
  std::vector<Vector2d> uv;
  mesh.min_angle_deg = 180.0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    Vector2d p[3];
    for (int k = 0; k < 3; ++k) p[k] = {f->vertex(k)->point().x(), f->vertex(k)->point().y()};
    if (side[&*f] != 1) continue;
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = index.try_emplace(f->vertex(k), static_cast<int>(uv.size()));
      if (inserted) uv.push_back(p[k]);
      t[k] = it->second;
    }
    tris.push_back(t);
    mesh.min_angle_deg = std::min(mesh.min_angle_deg, minAngleDeg(p[0], p[1], p[2]));
  }
  mesh.uv.resize(static_cast<Eigen::Index>(uv.size()), 2);
  mesh.site.resize(uv.size());
  mesh.distance_model.resize(static_cast<Eigen::Index>(uv.size()));
  for (size_t i = 0; i < uv.size(); ++i) {
    mesh.uv.row(static_cast<Eigen::Index>(i)) = uv[i].transpose();
    mesh.site[i] = region.nearest(uv[i]);
    mesh.distance_model[static_cast<Eigen::Index>(i)] = mesh.site[i].distance * ls.lines[mesh.site[i].line].sigma;
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i) mesh.triangles.row(static_cast<Eigen::Index>(i)) = tris[i].transpose();
  if (tris.empty()) mesh.min_angle_deg = 0.0;
  return mesh;
}

}  // namespace furrow::region
