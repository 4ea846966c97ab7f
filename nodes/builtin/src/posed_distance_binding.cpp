#include "posed_distance_binding.h"

#include <furrow/mesh/uv_jacobian.h>
#include <furrow/mesh/uv_locator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace furrow::nodes::detail {
namespace {

constexpr int kMaxPiecesPerSegment = 4096;

// The region triangles labelled by group + 1 (others 0), so a line's points are located on its
// own group's triangles even where charts overlap in UV.
std::vector<int> regionLabels(const merge::MergedMesh& m) {
  std::vector<int> labels(m.triangle_origin.size(), 0);
  for (size_t f = 0; f < labels.size(); ++f)
    if (m.triangle_origin[f].kind == merge::TriangleOrigin::Kind::Region) labels[f] = m.triangle_origin[f].index + 1;
  return labels;
}

animation::SurfacePoint surfacePoint(const mesh::Triangles& t, const mesh::UvLocation& at) {
  animation::SurfacePoint p;
  for (int c = 0; c < 3; ++c) p.corner[c] = t(at.triangle, c), p.weight[c] = at.barycentric[c];
  return p;
}

template <class Rows>
Eigen::Vector3d blend(const Rows& rows, const animation::SurfacePoint& p) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) r += p.weight[c] * rows.row(p.corner[c]).transpose();
  return r;
}

// The UV step that moves a point of triangle f by `step` (3-D, in its plane): J^+ step, J the
// triangle's UV -> 3-D Jacobian. Zero for a triangle degenerate in UV or 3-D.
Eigen::Vector2d uvStep(const merge::MergedMesh& m, int f, const Eigen::Vector3d& step) {
  const std::optional<mesh::UvJacobian> jacobian = mesh::uvJacobian(m.mesh, f);
  if (!jacobian) return Eigen::Vector2d::Zero();
  const Eigen::Matrix2d normal = jacobian->transpose() * *jacobian;
  if (!(std::abs(normal.determinant()) > 0)) return Eigen::Vector2d::Zero();
  return normal.ldlt().solve(jacobian->transpose() * step);
}

struct Sampler {
  const merge::MergedMesh& m;
  const region::LineSet& set;
  const mesh::UvLocator locator;
  animation::PosedDistanceBinding& out;
  // Per line, per segment: its first sample and its piece count.
  std::vector<std::vector<int>> first, pieces;

  mesh::UvLocation locate(const Eigen::Vector2d& uv, int label) const {
    if (const auto at = locator.locate(uv, label)) return *at;
    if (const auto at = locator.nearest(uv, label)) return *at;  // a line point on its region's edge, off by rounding
    throw std::logic_error("wrinkleDeformer: region group " + std::to_string(label - 1) +
                           " has no triangles in the merged mesh to place its lines on (internal error)");
  }

  // Step: the samples of one segment, their tangent samples and anchors.
  void sampleSegment(int l, size_t s) {
    const region::WrinkleLine& line = set.lines[static_cast<size_t>(l)];
    const int label = set.group_of_line[static_cast<size_t>(l)] + 1;
    const mesh::Triangles& t = m.mesh.triangles;
    const Eigen::Vector2d a = line.points[s], b = line.points[s + 1];
    const double length =
        (blend(m.mesh.positions, surfacePoint(t, locate(b, label))) - blend(m.mesh.positions, surfacePoint(t, locate(a, label))))
            .norm();
    const int count = static_cast<int>(std::clamp(std::ceil(length / (0.5 * line.a0)), 1.0, double(kMaxPiecesPerSegment)));
    const int base = out.sampleCount();
    first[static_cast<size_t>(l)].push_back(base);
    pieces[static_cast<size_t>(l)].push_back(count);
    std::vector<mesh::UvLocation> at;
    for (int j = 0; j <= count; ++j) {
      at.push_back(locate(a + (static_cast<double>(j) / count) * (b - a), label));
      out.foot.push_back(surfacePoint(t, at.back()));
      out.tangent_from.push_back(base + std::max(j - 1, 0));
      out.tangent_to.push_back(base + std::min(j + 1, count));
    }
    for (int j = 0; j <= count; ++j) {
      const int k = base + j;
      const Eigen::Vector3d foot = blend(m.mesh.positions, out.foot[static_cast<size_t>(k)]);
      const Eigen::Vector3d tangent = (blend(m.mesh.positions, out.foot[static_cast<size_t>(out.tangent_to[k])]) -
                                       blend(m.mesh.positions, out.foot[static_cast<size_t>(out.tangent_from[k])]))
                                          .normalized();
      const Eigen::Vector3d normal = blend(m.mesh.normals, out.foot[static_cast<size_t>(k)]).normalized();
      const Eigen::Vector3d across = normal.cross(tangent).normalized();
      const Eigen::Vector2d uv = a + (static_cast<double>(j) / count) * (b - a);
      const Eigen::Vector2d step = uvStep(m, at[static_cast<size_t>(j)].triangle, line.a0 * across);
      for (int side = 0; side < 2; ++side) {
        const auto anchor = across.allFinite() && step.allFinite() && step.squaredNorm() > 0
                                ? locator.locate(uv + (side ? -1.0 : 1.0) * step, label)
                                : std::nullopt;
        animation::SurfacePoint p = anchor ? surfacePoint(t, *anchor) : animation::SurfacePoint{};
        const double chord = anchor ? (blend(m.mesh.positions, p) - foot).norm() : 0.0;
        const bool keep = anchor && chord > 0.1 * line.a0;  // a rounded-away anchor measures nothing
        out.anchor[side].push_back(keep ? p : animation::SurfacePoint{});
        out.has_anchor[side].push_back(keep ? 1 : 0);
        out.anchor_rest_chord[side].push_back(0.0);  // bindRestChords
      }
    }
  }
};

}  // namespace

void bindPosedDistance(const merge::MergedMesh& m, const region::LineSet& set, const animation::WrinkleVertexAttributes& a,
                       animation::WrinkleBinding& binding) {
  animation::PosedDistanceBinding out;
  Sampler sampler{m, set, mesh::UvLocator(m.mesh.uvs, m.mesh.triangles, regionLabels(m)), out, {}, {}};
  sampler.first.resize(set.lines.size());
  sampler.pieces.resize(set.lines.size());
  for (size_t l = 0; l < set.lines.size(); ++l)
    for (size_t s = 0; s + 1 < set.lines[l].points.size(); ++s) sampler.sampleSegment(static_cast<int>(l), s);
  for (const int v : binding.vertices) {
    const int l = a.line[v];
    const region::WrinkleLine& line = set.lines[static_cast<size_t>(l)];
    const size_t s = static_cast<size_t>(std::max(0, m.wrinkle.segment[static_cast<size_t>(v)]));
    const int count = sampler.pieces[static_cast<size_t>(l)][s];
    const double along = std::clamp(m.wrinkle.t[static_cast<size_t>(v)], 0.0, 1.0) * count;
    const int j = std::min(static_cast<int>(along), count - 1);
    const int first = sampler.first[static_cast<size_t>(l)][s] + j;
    const double half_width = a.half_width.size() ? a.half_width[v] : line.a0;
    out.vertex.push_back(v);
    out.sample_first.push_back(first);
    out.sample_second.push_back(first + 1);
    out.fraction.push_back(std::clamp(along - j, 0.0, 1.0));
    out.to_point.push_back(m.wrinkle.endpoint[static_cast<size_t>(v)] >= 0 ? 1 : 0);
    out.rest_distance.push_back(a.rest_distance[v]);
    out.half_width.push_back(half_width);
    out.reach_ratio.push_back(region::reachModel(line) / half_width);
    out.taper.push_back(a.taper[v]);
    out.rest_weight.push_back(binding.weight[v]);
  }
  animation::bindRestChords(out, m.mesh.positions.data());
  animation::validatePosedDistanceBinding(out, m.mesh.vertexCount());
  binding.posed_distance = std::move(out);
}

}  // namespace furrow::nodes::detail
