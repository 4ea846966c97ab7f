#pragma once
// Measures of the crease as the user gets it, on an output mesh (issue 12):
//  - crossSectionDeviation: plane cuts through the displaced mesh, perpendicular to a line at
//    points along it; along each cut (sampled between the edge crossings, so between vertices)
//    the displacement along the rest normal is compared with h phi(x / a0), x the model's own
//    distance of that point (the merged mesh's profile distance x0, MergedMesh::wrinkle.distance,
//    interpolated: what the mesh's piecewise-linear sampling of phi adds; whether x0 is the
//    distance on the skin is tests/nodes/posed_crease_test.cpp's RestCreaseWidth).
//  - regionBoundaryDihedrals: the dihedral angle across every edge between a region triangle and
//    a band triangle (the region boundary) and between a band and a base triangle (the cut
//    boundary), against the base mesh's own dihedral at that place: the same two triangles with
//    their vertices on the base facets, and the base facets under their UV footprint.
// Shared by tests/merge (procedural finger, merge only) and tests/nodes (the sample rig).
#include <furrow/merge/merged_mesh.h>
#include <furrow/mesh/types.h>
#include <furrow/mesh/uv_charts.h>
#include <furrow/mesh/uv_locator.h>
#include <furrow/mesh/weld.h>
#include <furrow/profile/shape_function.h>
#include <furrow/region/voronoi_region.h>
#include <furrow/region/wrinkle_lines.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace furrow::test_support {

struct SectionSample {
  int triangle = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
};

/// The plane {p : (p - origin) . normal = 0} cut through the triangles `keep(f)` accepts: per
/// crossed triangle the straight segment between its two crossings, sampled at `samples` + 1
/// evenly spaced points, ends included.
template <class Keep>
std::vector<SectionSample> planeSection(const mesh::Positions& x, const mesh::Triangles& t, const Eigen::Vector3d& origin,
                                        const Eigen::Vector3d& normal, Keep&& keep, int samples = 16) {
  std::vector<SectionSample> out;
  for (int f = 0; f < static_cast<int>(t.rows()); ++f) {
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = (x.row(t(f, k)).transpose() - origin).dot(normal);
    if ((s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0) || !keep(f)) continue;
    std::vector<Eigen::Vector3d> ends;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if (s[k] == 0) ends.push_back(Eigen::Vector3d::Unit(k));
      if ((s[k] < 0 && s[j] > 0) || (s[k] > 0 && s[j] < 0)) {
        const double l = s[k] / (s[k] - s[j]);
        ends.push_back((1 - l) * Eigen::Vector3d::Unit(k) + l * Eigen::Vector3d::Unit(j));
      }
    }
    if (ends.size() != 2) continue;  // touches at a vertex only, or lies in the plane
    for (int i = 0; i <= samples; ++i) {
      const double u = static_cast<double>(i) / samples;
      out.push_back({f, (1 - u) * ends[0] + u * ends[1]});
    }
  }
  return out;
}

/// What crossSectionDeviation reads. All arrays over the output mesh's vertices.
struct CreaseSurface {
  const merge::MergedMesh* merged = nullptr;   // topology, UVs, wrinkle attributes
  const mesh::Positions* flat = nullptr;       // the surface without the wrinkle (same pose)
  const mesh::Positions* displaced = nullptr;  // the surface with it
  const mesh::Normals* normals = nullptr;      // normals of `flat`
  const Eigen::VectorXd* weight = nullptr;     // the deformer's w per vertex (taper filter)
  const region::LineSet* lines = nullptr;
  std::vector<const region::Region*> group_region;  // per group of `lines`
  std::vector<double> depth;                        // h per line, model units
};

struct SectionDeviation {
  double worst = 0;  // max |displacement - h phi(x/a0)| / h over every sample
  int sections = 0;  // planes that crossed at least one accepted triangle
  long samples = 0;
  int worst_line = -1;
  double worst_x_over_a = 0;
};

inline Eigen::Vector3d barycentricPoint(const mesh::Positions& x, const mesh::Triangles& t, const SectionSample& s) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) p += s.barycentric(k) * x.row(t(s.triangle, k)).transpose();
  return p;
}

// One plane at UV point `at` of line `l`, perpendicular to the line's 3-D direction there. Only
// region triangles of line l at full taper (every vertex's w is phi(x0/a0) exactly, so no end
// taper or clip fade is involved, to 1e-12) within 1.5 reach of the point are cut.
inline void measureSection(const CreaseSurface& c, const mesh::UvLocator& locator, int l, const Eigen::Vector2d& at,
                           const Eigen::Vector2d& direction_uv, SectionDeviation& out) {
  const merge::MergedMesh& m = *c.merged;
  const mesh::Triangles& t = m.mesh.triangles;
  const region::WrinkleLine& line = c.lines->lines[static_cast<size_t>(l)];
  const double a0 = line.a0, reach = region::reachModel(line), k = reach / a0, h = c.depth[static_cast<size_t>(l)];
  const auto here = locator.locate(at), ahead = locator.locate(at + 1e-3 * region::halfWidthUv(line) * direction_uv);
  if (!here || !ahead) return;
  const Eigen::Vector3d origin = barycentricPoint(*c.flat, t, {here->triangle, here->barycentric});
  const Eigen::Vector3d normal = (barycentricPoint(*c.flat, t, {ahead->triangle, ahead->barycentric}) - origin).normalized();
  const auto fullTaper = [&](int v) {
    return m.wrinkle.line[static_cast<size_t>(v)] == l &&
           std::abs((*c.weight)(v)-profile::normalizedShape(m.wrinkle.distance(v) / a0, k)) <= 1e-12;
  };
  const auto keep = [&](int f) {
    if (m.triangle_origin[static_cast<size_t>(f)].kind != merge::TriangleOrigin::Kind::Region) return false;
    for (int q = 0; q < 3; ++q)
      if (!fullTaper(t(f, q)) || (c.flat->row(t(f, q)).transpose() - origin).norm() > 1.5 * reach) return false;
    return true;
  };
  const std::vector<SectionSample> cut = planeSection(*c.displaced, t, origin, normal, keep);
  if (cut.empty()) return;
  ++out.sections;
  const region::Region& region = *c.group_region[static_cast<size_t>(c.lines->group_of_line[static_cast<size_t>(l)])];
  for (const SectionSample& s : cut) {
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int q = 0; q < 3; ++q) uv += s.barycentric(q) * m.mesh.uvs.row(t(s.triangle, q)).transpose();
    for (int q = 0; q < 3; ++q) n += s.barycentric(q) * c.normals->row(t(s.triangle, q)).transpose();
    if (region.nearest(uv).line != l) continue;
    double x = 0;  // the deformer's x0 at the sample (every corner is on line l: `keep`)
    for (int q = 0; q < 3; ++q) x += s.barycentric(q) * m.wrinkle.distance(t(s.triangle, q));
    const double shown = (barycentricPoint(*c.displaced, t, s) - barycentricPoint(*c.flat, t, s)).dot(n.normalized());
    const double deviation = std::abs(shown - h * profile::normalizedShape(x / a0, k)) / h;
    ++out.samples;
    if (deviation > out.worst) out.worst = deviation, out.worst_line = l, out.worst_x_over_a = x / a0;
  }
}

/// Sections every `step_over_a0` a0 (model units, through sigma) along every line with h > 0.
inline SectionDeviation crossSectionDeviation(const CreaseSurface& c, double step_over_a0 = 1.0) {
  const merge::MergedMesh& m = *c.merged;
  const mesh::UvLocator locator(m.mesh.uvs, m.mesh.triangles);
  SectionDeviation out;
  for (size_t l = 0; l < c.lines->lines.size(); ++l) {
    const region::WrinkleLine& line = c.lines->lines[l];
    if (!(c.depth[l] > 0)) continue;
    const double step = step_over_a0 * region::halfWidthUv(line);
    double carried = 0.5 * step;  // UV arc length to the next section from the segment start
    for (size_t i = 0; i + 1 < line.points.size(); ++i) {
      const Eigen::Vector2d a = line.points[i], d = line.points[i + 1] - a;
      const double len = d.norm();
      for (; carried < len; carried += step) measureSection(c, locator, static_cast<int>(l), a + carried / len * d, d / len, out);
      carried -= len;
    }
  }
  return out;
}

struct BoundaryDihedrals {
  // Against the same two triangles on the base surface itself (`reference`: the merge with the
  // flat lift, no wrinkle): what the lift and the displacement add to the base's own bend there.
  double worst_excess_deg = -180;                          // max over region | band edges
  double worst_dihedral_deg = 0, worst_reference_deg = 0;  // at that edge
  double cut_worst_excess_deg = -180;                      // the same over band | base edges
  // Against the base facets under the two triangles' UV footprint (largest angle between their
  // face normals; 0 when both lie on one facet). Band triangles are chords between points on the
  // facets, and nearly collinear ones (slivers of the band triangulation) have any normal, so this
  // one also counts what the band's triangulation adds.
  double worst_footprint_excess_deg = -180;
  int edges = 0, cut_edges = 0;
};

inline double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

inline Eigen::Vector3d faceNormal(const mesh::Positions& x, const mesh::Triangles& t, int f) {
  const Eigen::Vector3d p = x.row(t(f, 0)), q = x.row(t(f, 1)), r = x.row(t(f, 2));
  return (q - p).cross(r - p).normalized();
}

// Base triangles under the UV footprint of output triangle f: itself for a kept base triangle,
// else the base triangles of its chart under its corners and edge midpoints (pulled 1 % towards
// the centroid) and its centroid.
inline void baseFootprint(const merge::MergedMesh& merged, int f, const mesh::UvLocator& base, std::vector<int>& under) {
  using Kind = merge::TriangleOrigin::Kind;
  const merge::TriangleOrigin o = merged.triangle_origin[static_cast<size_t>(f)];
  if (o.kind == Kind::Base) {
    under.push_back(o.index);
    return;
  }
  const int chart = o.kind == Kind::Band ? o.index : merged.group_chart[static_cast<size_t>(o.index)];
  const mesh::TriangleMesh& out = merged.mesh;
  Eigen::Vector2d c[3];
  for (int k = 0; k < 3; ++k) c[k] = out.uvs.row(out.triangles(f, k)).transpose();
  const Eigen::Vector2d centroid = (c[0] + c[1] + c[2]) / 3.0;
  std::vector<Eigen::Vector2d> probes{centroid};
  for (int k = 0; k < 3; ++k) probes.push_back(c[k]), probes.push_back(0.5 * (c[k] + c[(k + 1) % 3]));
  for (const Eigen::Vector2d& p : probes)
    if (const auto loc = base.locate(p + 0.01 * (centroid - p), chart)) under.push_back(loc->triangle);
}

/// Dihedral angles (degrees) across the region and cut boundaries of `merged`, with the output
/// positions `x` (e.g. the rest mesh, or the evaluated mesh at rest) and the positions of the same
/// topology on the base surface (`reference`, the merge with LiftMode::Flat).
inline BoundaryDihedrals regionBoundaryDihedrals(const mesh::TriangleMesh& base, const merge::MergedMesh& merged,
                                                 const mesh::Positions& x, const mesh::Positions& reference) {
  using Kind = merge::TriangleOrigin::Kind;
  const mesh::TriangleMesh& out = merged.mesh;
  const mesh::UvCharts charts = mesh::computeUvCharts(base);
  const mesh::UvLocator locator(base.uvs, base.triangles, charts.triangle_chart);
  const std::vector<int> weld = mesh::weldByPosition(x, mesh::defaultWeldTolerance(x)).class_id;
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < out.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = weld[static_cast<size_t>(out.triangles(f, k))], b = weld[static_cast<size_t>(out.triangles(f, (k + 1) % 3))];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  BoundaryDihedrals r;
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() != 2) continue;
    const merge::TriangleOrigin o0 = merged.triangle_origin[static_cast<size_t>(faces[0])],
                                o1 = merged.triangle_origin[static_cast<size_t>(faces[1])];
    const auto has = [&](Kind k) { return o0.kind == k || o1.kind == k; };
    const bool region_edge = has(Kind::Region) && has(Kind::Band), cut_edge = has(Kind::Band) && has(Kind::Base);
    if (!region_edge && !cut_edge) continue;
    std::vector<int> under;
    for (int f : faces) baseFootprint(merged, f, locator, under);
    std::sort(under.begin(), under.end());
    under.erase(std::unique(under.begin(), under.end()), under.end());
    double base_deg = 0;
    for (size_t i = 0; i < under.size(); ++i)
      for (size_t j = i + 1; j < under.size(); ++j)
        base_deg = std::max(base_deg, angleDeg(faceNormal(base.positions, base.triangles, under[i]),
                                               faceNormal(base.positions, base.triangles, under[j])));
    const auto dihedralOf = [&](const mesh::Positions& p) {
      return angleDeg(faceNormal(p, out.triangles, faces[0]), faceNormal(p, out.triangles, faces[1]));
    };
    const double dihedral = dihedralOf(x), on_base = dihedralOf(reference);
    if (region_edge) {
      ++r.edges;
      if (dihedral - on_base > r.worst_excess_deg)
        r.worst_excess_deg = dihedral - on_base, r.worst_dihedral_deg = dihedral, r.worst_reference_deg = on_base;
      r.worst_footprint_excess_deg = std::max(r.worst_footprint_excess_deg, dihedral - base_deg);
    } else {
      ++r.cut_edges;
      r.cut_worst_excess_deg = std::max(r.cut_worst_excess_deg, dihedral - on_base);
    }
  }
  return r;
}

}  // namespace furrow::test_support
