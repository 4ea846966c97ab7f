// Loop subdivision through CGAL (the only CGAL translation unit of furrow_mesh).
//
// Attributes ride along as extra "coordinates": the mesh is copied once per three attribute
// channels with the channel values as its points, and each copy is subdivided like the positions.
// CGAL's PTQ step numbers new vertices and faces from the connectivity alone, so every copy
// comes out in the same order; subdivideChannels checks that (the face lists must be identical).
#include "furrow/mesh/loop_subdivision.h"

#include "furrow/mesh/vertex_normals.h"
#include "furrow/mesh/weld.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace furrow::mesh {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Channels = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument("loopSubdivide: " + message); }

template <typename Matrix>
void requireRowsAndFinite(const Matrix& a, int n, const char* name) {
  if (a.rows() == 0) return;
  if (a.rows() != n) fail(std::string(name) + " has " + std::to_string(a.rows()) + " rows, positions have " + std::to_string(n));
  for (Eigen::Index v = 0; v < a.rows(); ++v)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      if (!std::isfinite(static_cast<double>(a(v, c))))
        fail(std::string(name) + " of vertex " + std::to_string(v) + " is not finite");
}

void validate(const TriangleMesh& mesh, int steps) {
  if (steps < 0) fail("steps = " + std::to_string(steps) + " is negative");
  const int n = mesh.vertexCount();
  if (n == 0 || mesh.triangleCount() == 0) fail("the mesh has no vertices or no triangles");
  requireRowsAndFinite(mesh.positions, n, "position");
  requireRowsAndFinite(mesh.normals, n, "normal");
  requireRowsAndFinite(mesh.uvs, n, "uv");
  requireRowsAndFinite(mesh.weights, n, "skin weight");
  if (mesh.joints.rows() != mesh.weights.rows())
    fail("joints has " + std::to_string(mesh.joints.rows()) + " rows, weights " + std::to_string(mesh.weights.rows()));
  for (int v = 0; v < mesh.weights.rows(); ++v) {
    if ((mesh.weights.row(v).array() < 0).any()) fail("skin weight of vertex " + std::to_string(v) + " is negative");
    if (mesh.weights.row(v).sum() <= 0) fail("skin weights of vertex " + std::to_string(v) + " sum to zero");
    if ((mesh.joints.row(v).array() < 0).any()) fail("joint index of vertex " + std::to_string(v) + " is negative");
  }
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int c = 0; c < 3; ++c)
      if (mesh.triangles(t, c) < 0 || mesh.triangles(t, c) >= n)
        fail("triangle " + std::to_string(t) + " has vertex index " + std::to_string(mesh.triangles(t, c)) + " outside [0, " +
             std::to_string(n) + ")");
}

// The welded connectivity with the class positions; throws on what Loop subdivision cannot take.
SurfaceMesh buildSurfaceMesh(const TriangleMesh& mesh, const WeldResult& weld) {
  SurfaceMesh sm;
  sm.reserve(static_cast<SurfaceMesh::size_type>(weld.class_count), 0, static_cast<SurfaceMesh::size_type>(mesh.triangleCount()));
  std::vector<int> representative(static_cast<size_t>(weld.class_count), -1);
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (representative[static_cast<size_t>(weld.class_id[static_cast<size_t>(v)])] < 0)
      representative[static_cast<size_t>(weld.class_id[static_cast<size_t>(v)])] = v;
  for (int rep : representative) sm.add_vertex(Point(mesh.positions(rep, 0), mesh.positions(rep, 1), mesh.positions(rep, 2)));
  std::vector<int> incident(static_cast<size_t>(weld.class_count), 0);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    std::array<SurfaceMesh::Vertex_index, 3> corner;
    for (int c = 0; c < 3; ++c) {
      const int id = weld.class_id[static_cast<size_t>(mesh.triangles(t, c))];
      corner[static_cast<size_t>(c)] = SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(id));
      ++incident[static_cast<size_t>(id)];
    }
    if (corner[0] == corner[1] || corner[1] == corner[2] || corner[0] == corner[2])
      fail("triangle " + std::to_string(t) + " is degenerate after welding (two corners at one position)");
    if (sm.add_face(corner[0], corner[1], corner[2]) == SurfaceMesh::null_face())
      fail("triangle " + std::to_string(t) + " makes an edge non-manifold or inconsistently oriented");
  }
  for (SurfaceMesh::Vertex_index v : sm.vertices()) {
    const int id = static_cast<int>(v.idx());
    const int member = representative[static_cast<size_t>(id)];
    if (sm.is_isolated(v)) fail("vertex " + std::to_string(member) + " is used by no triangle");
    // Fans joined at a vertex are linked through border halfedges, so count both: a manifold
    // vertex is one fan (at most one border gap) holding all of its triangles.
    int fan = 0, gaps = 0;
    for (SurfaceMesh::Halfedge_index h : CGAL::halfedges_around_target(sm.halfedge(v), sm)) {
      if (sm.is_border(h)) ++gaps;
      else ++fan;
    }
    if (gaps > 1 || fan != incident[static_cast<size_t>(id)])
      fail("vertex " + std::to_string(member) + " is non-manifold (its triangles form more than one fan)");
  }
  return sm;
}

Triangles trianglesOf(const SurfaceMesh& sm) {
  Triangles out(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  Eigen::Index t = 0;
  for (SurfaceMesh::Face_index f : sm.faces()) {
    int c = 0;
    for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm)) out(t, c++) = static_cast<int>(v.idx());
    ++t;
  }
  return out;
}

void subdivide(SurfaceMesh& sm, int steps) {
  if (steps > 0) CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(steps));
}

// Subdivides the columns of `channels` (rows = base vertices, cols a multiple of 3) on copies of
// `base`; every copy must reproduce `triangles` exactly, or the attributes would be misassigned.
Channels subdivideChannels(const SurfaceMesh& base, const Channels& channels, int steps, const Triangles& triangles,
                           Eigen::Index vertex_count) {
  Channels out(vertex_count, channels.cols());
  for (Eigen::Index k = 0; k < channels.cols(); k += 3) {
    SurfaceMesh copy = base;
    for (SurfaceMesh::Vertex_index v : copy.vertices()) {
      const auto i = static_cast<Eigen::Index>(v.idx());
      copy.point(v) = Point(channels(i, k), channels(i, k + 1), channels(i, k + 2));
    }
    subdivide(copy, steps);
    if (static_cast<Eigen::Index>(copy.number_of_vertices()) != vertex_count || trianglesOf(copy) != triangles)
      throw std::logic_error("loopSubdivide: CGAL numbered an attribute copy differently from the positions");
    for (SurfaceMesh::Vertex_index v : copy.vertices()) {
      const auto i = static_cast<Eigen::Index>(v.idx());
      const Point& p = copy.point(v);
      out(i, k) = p.x();
      out(i, k + 1) = p.y();
      out(i, k + 2) = p.z();
    }
  }
  return out;
}

// Where each attribute sits in the channel matrix of a welded vertex:
// [normal 3][uv 2][dense weight per used joint], padded to a multiple of 3 columns.
struct ChannelLayout {
  bool has_normals = false, has_uvs = false, has_skin = false;
  std::vector<int> used_joints;  ///< ascending joint indices with a positive weight somewhere
  Eigen::Index normal_col = 0, uv_col = 0, weight_col = 0;
  Eigen::Index columns() const { return (weight_col + static_cast<Eigen::Index>(used_joints.size()) + 2) / 3 * 3; }
};

// The channel layout of the mesh's attributes (the joints any vertex uses with a positive weight).
ChannelLayout layoutChannels(const TriangleMesh& mesh) {
  ChannelLayout l;
  l.has_normals = mesh.normals.rows() > 0;
  l.has_uvs = mesh.uvs.rows() > 0;
  l.has_skin = mesh.hasSkin();
  if (l.has_skin) {
    for (int v = 0; v < mesh.vertexCount(); ++v)
      for (int c = 0; c < 4; ++c)
        if (mesh.weights(v, c) > 0) l.used_joints.push_back(mesh.joints(v, c));
    std::sort(l.used_joints.begin(), l.used_joints.end());
    l.used_joints.erase(std::unique(l.used_joints.begin(), l.used_joints.end()), l.used_joints.end());
  }
  l.normal_col = 0;
  l.uv_col = l.has_normals ? 3 : 0;
  l.weight_col = l.uv_col + (l.has_uvs ? 2 : 0);
  return l;
}

// Attribute channels per welded vertex: the members' summed normals, the smallest member's uv,
// the members' mean of their normalised dense weights.
Channels gatherChannels(const TriangleMesh& mesh, const WeldResult& weld, const ChannelLayout& l) {
  const int classes = weld.class_count;
  Channels channels = Channels::Zero(classes, l.columns());
  std::vector<int> members(static_cast<size_t>(classes), 0);
  std::vector<bool> has_uv(static_cast<size_t>(classes), false);
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const int id = weld.class_id[static_cast<size_t>(v)];
    ++members[static_cast<size_t>(id)];
    if (l.has_normals) channels.block<1, 3>(id, l.normal_col) += mesh.normals.row(v);
    if (l.has_uvs && !has_uv[static_cast<size_t>(id)]) {  // the smallest member's uv (v ascends)
      channels.block<1, 2>(id, l.uv_col) = mesh.uvs.row(v);
      has_uv[static_cast<size_t>(id)] = true;
    }
    if (l.has_skin) {
      const double sum = mesh.weights.row(v).sum();
      for (int c = 0; c < 4; ++c) {
        if (mesh.weights(v, c) <= 0) continue;
        const auto col = std::lower_bound(l.used_joints.begin(), l.used_joints.end(), mesh.joints(v, c)) - l.used_joints.begin();
        channels(id, l.weight_col + col) += mesh.weights(v, c) / sum;
      }
    }
  }
  for (int id = 0; id < classes; ++id)
    channels.block(id, l.weight_col, 1, static_cast<Eigen::Index>(l.used_joints.size())) /= members[static_cast<size_t>(id)];
  return channels;
}

// The subdivided positions and triangles (no attributes yet), in CGAL's vertex order.
TriangleMesh subdividePositions(const SurfaceMesh& base, int steps) {
  SurfaceMesh positioned = base;
  subdivide(positioned, steps);
  TriangleMesh out;
  out.triangles = trianglesOf(positioned);
  const auto n = static_cast<Eigen::Index>(positioned.number_of_vertices());
  out.positions.resize(n, 3);
  for (SurfaceMesh::Vertex_index v : positioned.vertices()) {
    const Point& p = positioned.point(v);
    out.positions.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  return out;
}

// The Loop-averaged normals renormalised; one shorter than 1e-12 takes the area-weighted normal.
void setSubdividedNormals(TriangleMesh& out, const Channels& result, Eigen::Index normal_col) {
  out.normals = result.middleCols<3>(normal_col);
  Normals fallback;
  for (Eigen::Index v = 0; v < out.positions.rows(); ++v) {
    const double length = out.normals.row(v).norm();
    if (length >= 1e-12) {
      out.normals.row(v) /= length;
      continue;
    }
    if (fallback.rows() == 0) fallback = computeAreaWeightedNormals(out.positions, out.triangles).normals;
    out.normals.row(v) = fallback.row(v);
  }
}

// Each vertex keeps its 4 largest dense weights (ties: lower joint), renormalised to sum 1.
void setSubdividedSkin(TriangleMesh& out, const Channels& result, const ChannelLayout& l) {
  const Eigen::Index n = out.positions.rows();
  const std::vector<int>& used_joints = l.used_joints;
  out.joints = JointIndices::Zero(n, 4);
  out.weights = JointWeights::Zero(n, 4);
  std::vector<std::pair<double, int>> dense(used_joints.size());
  for (Eigen::Index v = 0; v < n; ++v) {
    for (size_t j = 0; j < used_joints.size(); ++j)
      dense[j] = {result(v, l.weight_col + static_cast<Eigen::Index>(j)), used_joints[j]};
    const auto keep = std::min<size_t>(4, dense.size());
    std::partial_sort(
        dense.begin(), dense.begin() + static_cast<std::ptrdiff_t>(keep), dense.end(),
        [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    double sum = 0;
    for (size_t c = 0; c < keep; ++c) sum += std::max(dense[c].first, 0.0);
    for (size_t c = 0; c < keep; ++c) {
      const double w = std::max(dense[c].first, 0.0);  // stencils are convex: only -0.0 can occur
      if (w <= 0) continue;
      out.joints(v, static_cast<Eigen::Index>(c)) = dense[c].second;
      out.weights(v, static_cast<Eigen::Index>(c)) = w / sum;
    }
  }
}

}  // namespace

TriangleMesh loopSubdivide(const TriangleMesh& mesh, int steps, const LoopSubdivisionOptions& options) {
  validate(mesh, steps);
  double tolerance = options.weld_tolerance;
  if (std::isnan(tolerance)) fail("options.weld_tolerance is NaN");
  if (tolerance < 0) tolerance = defaultWeldTolerance(mesh.positions);
  const WeldResult weld = weldByPosition(mesh.positions, tolerance);
  const SurfaceMesh base = buildSurfaceMesh(mesh, weld);
  const ChannelLayout layout = layoutChannels(mesh);
  const Channels channels = gatherChannels(mesh, weld, layout);

  TriangleMesh out = subdividePositions(base, steps);
  if (channels.cols() == 0) return out;
  const auto n = static_cast<Eigen::Index>(out.positions.rows());
  const Channels result = subdivideChannels(base, channels, steps, out.triangles, n);
  if (layout.has_normals) setSubdividedNormals(out, result, layout.normal_col);
  if (layout.has_uvs) out.uvs = result.middleCols<2>(layout.uv_col);
  if (layout.has_skin) setSubdividedSkin(out, result, layout);
  return out;
}

}  // namespace furrow::mesh
