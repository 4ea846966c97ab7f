#pragma once
// Shared fixtures and checks for the merge tests (and the merge benchmark): line sets on the
// procedural finger and on the sample hand, the region pipeline in front of the merge, and the
// invariants the merge must keep.
#include "furrow/merge/merge_regions.h"
#include "furrow/mesh/edge_topology.h"
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"
#include "furrow/mesh/weld.h"
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"
#include "furrow/region/wrinkle_lines.h"
#include "furrow/rig/line_scale.h"

#include <Eigen/Geometry>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace furrow::merge::test {

using Eigen::Vector2d;

inline region::WrinkleLine makeLine(const std::string& name, std::vector<Vector2d> points, double a0) {
  region::WrinkleLine l;
  l.name = name;
  l.points = std::move(points);
  l.a0 = a0;
  l.h0 = 0.4 * a0;
  return l;
}

// The region pipeline of issue 4 in front of the merge. Not movable: regions point at `lines`.
struct Pipeline {
  region::LineSet lines;
  std::vector<region::Region> regions;
  std::vector<region::RegionMesh> meshes;

  std::vector<MergeGroup> groups() const {
    std::vector<MergeGroup> g;
    for (size_t i = 0; i < regions.size(); ++i) g.push_back({&regions[i], &meshes[i]});
    return g;
  }
  Pipeline() = default;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;
};

// sigma of every line from the mesh (furrow/rig/line_scale.h). Lines that share a point get the
// mean of their sigmas: buildRegion (region helper) cannot yet close a boundary where two lines
// with different reaches meet at a shared end point.
inline std::vector<region::WrinkleLine> withMeshScale(const mesh::TriangleMesh& base, std::vector<region::WrinkleLine> lines) {
  const mesh::UvLocator locator(base.uvs, base.triangles);
  for (region::WrinkleLine& l : lines) l.sigma = rig::estimateLineScale(base, locator, {}, l.name, l.points).sigma;
  std::vector<size_t> root(lines.size());
  for (size_t i = 0; i < lines.size(); ++i) root[i] = i;
  const auto find = [&](size_t i) {
    while (root[i] != i) i = root[i];
    return i;
  };
  for (size_t i = 0; i < lines.size(); ++i)
    for (size_t j = i + 1; j < lines.size(); ++j)
      for (const Vector2d& a : lines[i].points)
        for (const Vector2d& b : lines[j].points)
          if (a == b) root[find(j)] = find(i);
  std::vector<double> sum(lines.size(), 0.0), count(lines.size(), 0.0);
  for (size_t i = 0; i < lines.size(); ++i) sum[find(i)] += lines[i].sigma, count[find(i)] += 1;
  for (size_t i = 0; i < lines.size(); ++i) lines[i].sigma = sum[find(i)] / count[find(i)];
  return lines;
}

// withMeshScale, then validate, regions, remesh.
inline std::unique_ptr<Pipeline> buildPipeline(const mesh::TriangleMesh& base, std::vector<region::WrinkleLine> lines,
                                               const region::RemeshOptions& remesh = {}) {
  auto p = std::make_unique<Pipeline>();
  p->lines = region::validateLines(withMeshScale(base, std::move(lines)));
  for (int g = 0; g < static_cast<int>(p->lines.groups.size()); ++g) p->regions.push_back(region::buildRegion(p->lines, g));
  for (const region::Region& r : p->regions) p->meshes.push_back(region::remeshRegion(r, remesh));
  return p;
}

inline mesh::TriangleMesh finger() {
  mesh::FingerOptions o;  // radius 8 mm, length 80 mm, 3 bones, 16 x 24 quads, capped
  return mesh::makeProceduralFinger(o).mesh;
}

// Joint 1 of the default finger sits at y = 80/3 mm, i.e. v = 0.5 - 1/6 on the side chart.
constexpr double kFingerJointV = 0.5 - 1.0 / 6.0;

// A flexion crease around part of the finger at joint 1, away from the seam at u = 0.
inline std::vector<region::WrinkleLine> fingerCrease() {
  return {makeLine("joint1_crease", {{0.15, kFingerJointV}, {0.25, kFingerJointV + 0.004}, {0.35, kFingerJointV}}, 0.0015)};
}

// A crease whose region reaches the UV seam at u = 0 (the side chart's boundary): clipped.
inline std::vector<region::WrinkleLine> fingerSeamCrease() {
  return {makeLine("seam_crease", {{0.02, kFingerJointV - 0.05}, {0.2, kFingerJointV - 0.05}}, 0.0015)};
}

inline std::filesystem::path sampleHandPath() {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  const std::filesystem::path p = std::filesystem::path(src ? src : ".") / "samples" / "assets" / "left.glb";
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

// Lines on the sample hand's palm chart (chart 0; samples/README.md, joint projections of
// furrow_mesh_hand_report). UV: u grows from the little finger to the thumb, v from the finger
// tips to the wrist.
//  - palm creases: distal ("heart", reaches the ulnar border of the palm: clipped there),
//    proximal ("head") and thenar ("life") sharing their radial end: a bifurcation;
//  - a flexion crease across each finger at its PIP and DIP joints and the thumb's IP joint,
//    perpendicular to the finger at the joint's palm-side projection.
inline std::vector<region::WrinkleLine> handLines() {
  std::vector<region::WrinkleLine> l;
  l.push_back(makeLine("palm_distal", {{0.604, 0.44}, {0.627, 0.423}, {0.66, 0.39}, {0.70, 0.368}, {0.735, 0.35}}, 0.0012));
  l.push_back(makeLine("palm_proximal", {{0.79, 0.372}, {0.75, 0.40}, {0.70, 0.43}, {0.66, 0.462}}, 0.0012));
  l.push_back(makeLine("palm_thenar", {{0.79, 0.372}, {0.772, 0.42}, {0.757, 0.47}, {0.752, 0.52}}, 0.0012));
  struct Joint {
    const char* name;
    Vector2d at, towards_tip;
  };
  const Joint joints[] = {{"index_pip", {0.7940, 0.1866}, {0.8156, 0.1184}},  {"index_dip", {0.8156, 0.1184}, {0.8239, 0.0889}},
                          {"middle_pip", {0.6959, 0.1625}, {0.7030, 0.0788}}, {"middle_dip", {0.7030, 0.0788}, {0.7066, 0.0466}},
                          {"ring_pip", {0.5841, 0.2226}, {0.5320, 0.1683}},   {"ring_dip", {0.5320, 0.1683}, {0.5109, 0.1461}},
                          {"pinky_pip", {0.5364, 0.3103}, {0.4818, 0.2937}},  {"pinky_dip", {0.4818, 0.2937}, {0.4533, 0.2828}},
                          {"thumb_ip", {0.9164, 0.3744}, {0.9516, 0.3725}}};
  for (const Joint& j : joints) {
    const Vector2d d = (j.towards_tip - j.at).normalized(), across(-d.y(), d.x());
    l.push_back(makeLine(j.name, {j.at - 0.016 * across, j.at, j.at + 0.016 * across}, 0.0007));
  }
  return l;
}

// ---- invariants ----

inline double uvArea(const mesh::Uvs& uv, int a, int b, int c) {
  const Vector2d p = uv.row(a), q = uv.row(b), r = uv.row(c);
  return 0.5 * ((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x());
}

inline double area3(const mesh::Positions& x, int a, int b, int c) {
  const Eigen::Vector3d p = x.row(a), q = x.row(b), r = x.row(c);
  return 0.5 * (q - p).cross(r - p).norm();
}

struct CutAreas {
  double uv_removed = 0, uv_added = 0;  // |signed| UV areas: removed input triangles, band + region
  double area3_removed = 0, area3_added = 0;
};

inline CutAreas cutAreas(const mesh::TriangleMesh& base, const MergedMesh& m) {
  CutAreas a;
  for (int f : m.removed_triangles) {
    a.uv_removed += std::abs(uvArea(base.uvs, base.triangles(f, 0), base.triangles(f, 1), base.triangles(f, 2)));
    a.area3_removed += area3(base.positions, base.triangles(f, 0), base.triangles(f, 1), base.triangles(f, 2));
  }
  for (int f = 0; f < m.mesh.triangleCount(); ++f) {
    if (m.triangle_origin[static_cast<size_t>(f)].kind == TriangleOrigin::Kind::Base) continue;
    const auto& t = m.mesh.triangles;
    a.uv_added += std::abs(uvArea(m.mesh.uvs, t(f, 0), t(f, 1), t(f, 2)));
    a.area3_added += area3(m.mesh.positions, t(f, 0), t(f, 1), t(f, 2));
  }
  return a;
}

inline mesh::EdgeTopology weldedTopology(const mesh::TriangleMesh& m, double tolerance) {
  return mesh::countEdges(m.triangles, mesh::weldByPosition(m.positions, tolerance).class_id);
}

}  // namespace furrow::merge::test
