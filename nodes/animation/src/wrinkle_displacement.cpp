#include "furrow/animation/wrinkle_displacement.h"

#include "furrow/animation/errors.h"
#include "furrow/profile/errors.h"
#include "furrow/profile/shape_function.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace furrow::animation {
namespace {

template <class T>
[[noreturn]] void fail(const std::string& what, const T& value) {
  std::ostringstream m;
  m.precision(17);
  m << "wrinkle: " << what << " (got " << value << ")";
  throw InvalidPoseInput(m.str());
}

std::string vertexLabel(int v) { return "vertex " + std::to_string(v); }

}  // namespace

double wrinkleTaper(double distance_to_free_end, double taper_length, double clip_fade) {
  if (!(distance_to_free_end >= 0)) fail("distance to the free end must be >= 0", distance_to_free_end);
  if (!(std::isfinite(taper_length) && taper_length > 0)) fail("taper length must be finite and > 0", taper_length);
  if (!(clip_fade >= 0 && clip_fade <= 1)) fail("clip fade must be in [0, 1]", clip_fade);
  const double u = distance_to_free_end >= taper_length ? 1.0 : distance_to_free_end / taper_length;
  return u * u * (3.0 - 2.0 * u) * clip_fade;
}

namespace {

// Step of bindWrinkles: each depth entry's line, and per wrinkle vertex its two entries and the
// fraction between them (the attributes' or, without them, its line's single entry).
void bindDepthEntries(const WrinkleVertexAttributes& a, const std::vector<int>& depth_line, WrinkleBinding& b) {
  const Eigen::Index n = a.line.size();
  const bool along = a.depth_first.size() > 0 || a.depth_second.size() > 0 || a.depth_fraction.size() > 0;
  if (along && (a.depth_first.size() != n || a.depth_second.size() != n || a.depth_fraction.size() != n))
    throw InvalidPoseInput("wrinkle: depth_first, depth_second and depth_fraction need one entry per vertex (" +
                           std::to_string(n) + ")");
  if (along && depth_line.empty())
    throw InvalidPoseInput("wrinkle: depth along the lines needs depth_line (the line of every depth entry)");
  b.depth_line = depth_line;
  if (b.depth_line.empty())
    for (int l = 0; l < b.line_count; ++l) b.depth_line.push_back(l);
  for (size_t e = 0; e < b.depth_line.size(); ++e)
    if (b.depth_line[e] < 0 || b.depth_line[e] >= b.line_count)
      fail("depth entry " + std::to_string(e) + ": line outside [0, " + std::to_string(b.line_count) + ")", b.depth_line[e]);
  const int entries = b.depthCount();
  b.depth_first = Eigen::VectorXi::Constant(n, -1);
  b.depth_second = Eigen::VectorXi::Constant(n, -1);
  b.depth_fraction = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < static_cast<int>(n); ++v) {
    const int l = a.line[v];
    if (l < 0) continue;
    if (!along) {
      b.depth_first[v] = b.depth_second[v] = l;
      continue;
    }
    const int first = a.depth_first[v], second = a.depth_second[v];
    const double f = a.depth_fraction[v];
    for (int e : {first, second})
      if (e < 0 || e >= entries || b.depth_line[static_cast<size_t>(e)] != l)
        fail(
            vertexLabel(v) + ": depth entry outside [0, " + std::to_string(entries) + ") or not of its line " + std::to_string(l),
            e);
    if (!(f >= 0 && f <= 1)) fail(vertexLabel(v) + ": depth fraction must be in [0, 1]", f);
    b.depth_first[v] = first;
    b.depth_second[v] = second;
    b.depth_fraction[v] = f;
  }
}

}  // namespace

WrinkleBinding bindWrinkles(const WrinkleVertexAttributes& a, const std::vector<WrinkleLineShape>& lines,
                            const std::vector<int>& depth_line) {
  const Eigen::Index n = a.line.size();
  if (a.rest_distance.size() != n || a.rest_normal.rows() != n || a.taper.size() != n) {
    std::ostringstream m;
    m << "wrinkle: attribute sizes disagree (line " << n << ", rest_distance " << a.rest_distance.size() << ", rest_normal "
      << a.rest_normal.rows() << ", taper " << a.taper.size() << ")";
    throw InvalidPoseInput(m.str());
  }
  if (a.half_width.size() != 0 && a.half_width.size() != n)
    throw InvalidPoseInput("wrinkle: half_width needs one entry per vertex (" + std::to_string(n) + ") or none, not " +
                           std::to_string(a.half_width.size()));
  const int line_count = static_cast<int>(lines.size());
  for (int l = 0; l < line_count; ++l) {
    try {
      profile::normalizedShape(0.0, lines[static_cast<size_t>(l)].reach_ratio);
    } catch (const profile::InvalidProfileInput& e) {
      throw InvalidPoseInput("wrinkle line " + std::to_string(l) + ": " + e.what());
    }
    const double a0 = lines[static_cast<size_t>(l)].half_width;
    if (!(std::isfinite(a0) && a0 > 0)) fail("line " + std::to_string(l) + ": half-width a0 must be finite and > 0", a0);
  }
  WrinkleBinding b;
  b.line_count = line_count;
  b.line = a.line;
  b.weight = Eigen::VectorXd::Zero(n);
  b.unit_displacement = mesh::Displacements::Zero(n, 3);
  b.rest_normal = mesh::Normals::Zero(n, 3);
  for (int v = 0; v < static_cast<int>(n); ++v) {
    const int l = a.line[v];
    if (l == -1) continue;
    if (l < -1 || l >= line_count) fail(vertexLabel(v) + ": line id outside [-1, " + std::to_string(line_count) + ")", l);
    const double x0 = a.rest_distance[v], taper = a.taper[v];
    if (!(std::isfinite(x0) && x0 >= 0)) fail(vertexLabel(v) + ": rest distance x0 must be finite and >= 0", x0);
    if (!(taper >= 0 && taper <= 1)) fail(vertexLabel(v) + ": taper must be in [0, 1]", taper);
    const Eigen::Vector3d normal = a.rest_normal.row(v).transpose();
    if (!normal.allFinite() || !(std::abs(normal.norm() - 1.0) <= 1e-3))
      fail(vertexLabel(v) + ": rest normal must be unit", normal.transpose());
    const WrinkleLineShape& shape = lines[static_cast<size_t>(l)];
    const double half_width = a.half_width.size() ? a.half_width[v] : shape.half_width;
    double reach_ratio = shape.reach_ratio;  // A / a, the same bits where a is the line's a0
    if (half_width != shape.half_width) {
      const double reach = shape.reach_ratio * shape.half_width;
      if (!(std::isfinite(half_width) && half_width > 0 && reach > 2.0 * half_width))
        fail(vertexLabel(v) + ": half-width must be finite, > 0 and below half its line's reach " + std::to_string(reach),
             half_width);
      reach_ratio = reach / half_width;
    }
    const double w = profile::normalizedShape(x0 / half_width, reach_ratio) * taper;
    b.weight[v] = w;
    b.unit_displacement.row(v) = w * a.rest_normal.row(v);
    b.rest_normal.row(v) = a.rest_normal.row(v);
    b.vertices.push_back(v);
  }
  bindDepthEntries(a, depth_line, b);
  return b;
}

void computeWrinkleNormalDeltas(WrinkleBinding& b, const mesh::Positions& p, const mesh::Triangles& t) {
  const Eigen::Index n = b.line.size();
  if (p.rows() != n || b.rest_normal.rows() != n || b.weight.size() != n)
    throw InvalidPoseInput("wrinkle normal deltas: " + std::to_string(p.rows()) + " positions for " + std::to_string(n) +
                           " bound vertices (or a binding not made by bindWrinkles)");
  mesh::Displacements gradient_sum = mesh::Displacements::Zero(n, 3);
  Eigen::VectorXd area_sum = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < static_cast<int>(t.rows()); ++f) {
    const int i[3] = {t(f, 0), t(f, 1), t(f, 2)};
    for (int c = 0; c < 3; ++c)
      if (i[c] < 0 || i[c] >= n)
        throw InvalidPoseInput("wrinkle normal deltas: triangle " + std::to_string(f) + " has vertex index " +
                               std::to_string(i[c]) + " outside [0, " + std::to_string(n) + ")");
    const bool touches = b.line[i[0]] >= 0 || b.line[i[1]] >= 0 || b.line[i[2]] >= 0;
    if (!touches) continue;
    const Eigen::Vector3d p0 = p.row(i[0]).transpose(), p1 = p.row(i[1]).transpose(), p2 = p.row(i[2]).transpose();
    const Eigen::Vector3d cross = (p1 - p0).cross(p2 - p0);
    const double twice_area = cross.norm();
    if (!(twice_area > 0)) continue;
    const Eigen::Vector3d unit = cross / twice_area;
    // grad w = sum_c w_c (N x e_c) / (2 A), e_c the edge opposite corner c, counter-clockwise.
    const Eigen::Vector3d g =
        (b.weight[i[0]] * unit.cross(p2 - p1) + b.weight[i[1]] * unit.cross(p0 - p2) + b.weight[i[2]] * unit.cross(p1 - p0)) /
        twice_area;
    for (int c = 0; c < 3; ++c) {  // area weighted: A g
      gradient_sum.row(i[c]) += 0.5 * twice_area * g.transpose();
      area_sum[i[c]] += 0.5 * twice_area;
    }
  }
  b.normal_delta = mesh::Displacements::Zero(n, 3);
  for (int v : b.vertices) {
    if (!(area_sum[v] > 0)) continue;
    const Eigen::Vector3d normal = b.rest_normal.row(v).normalized().transpose();
    Eigen::Vector3d g = gradient_sum.row(v).transpose() / area_sum[v];
    g -= g.dot(normal) * normal;
    b.normal_delta.row(v) = -g.transpose();
  }
}

void validateWrinkleDepths(const WrinkleBinding& b, const Eigen::VectorXd& depths, const std::vector<std::string>& line_names) {
  const int entries = b.depthCount();
  const bool perLine = entries == b.line_count;
  if (depths.size() != entries)
    throw InvalidPoseInput("wrinkle depths: " + std::to_string(depths.size()) + " values for " + std::to_string(entries) +
                           (perLine ? " lines" : " depth stations of " + std::to_string(b.line_count) + " lines"));
  const bool named = line_names.size() == static_cast<size_t>(b.line_count);
  for (int e = 0; e < entries; ++e) {
    if (std::isfinite(depths[e]) && depths[e] >= 0) continue;
    const int l = b.depth_line[static_cast<size_t>(e)];
    const std::string line =
        named ? "line '" + line_names[static_cast<size_t>(l)] + "' (" + std::to_string(l) + ")" : "line " + std::to_string(l);
    fail(line + (perLine ? "" : " station entry " + std::to_string(e)) + ": depth h must be finite and >= 0", depths[e]);
  }
}

Eigen::VectorXd deepestPerLine(const WrinkleBinding& b, const Eigen::VectorXd& depths) {
  validateWrinkleDepths(b, depths);
  Eigen::VectorXd deepest = Eigen::VectorXd::Zero(b.line_count);
  for (int e = 0; e < b.depthCount(); ++e) {
    double& d = deepest[b.depth_line[static_cast<size_t>(e)]];
    d = std::max(d, depths[e]);
  }
  return deepest;
}

void displaceRestSpace(const WrinkleBinding& b, const Eigen::VectorXd& depths, mesh::Positions& positions,
                       mesh::Normals* normals) {
  validateWrinkleDepths(b, depths);
  if (positions.rows() != b.line.size() || (normals && normals->rows() != b.line.size()))
    throw InvalidPoseInput("displaceRestSpace: row counts differ from the binding's " + std::to_string(b.line.size()));
  const bool with_normals = normals && b.normal_delta.rows() == b.line.size();
  for (int v : b.vertices) {
    const double h = vertexDepth(b, depths.data(), v);
    positions.row(v) += h * b.unit_displacement.row(v);
    if (with_normals) normals->row(v) = (normals->row(v) + h * b.normal_delta.row(v)).normalized();
  }
}

void displaceAlongSkinnedNormals(const WrinkleBinding& b, const Eigen::VectorXd& depths, const mesh::Normals& skinned_normals,
                                 mesh::Positions& skinned_positions) {
  validateWrinkleDepths(b, depths);
  if (skinned_positions.rows() != b.line.size() || skinned_normals.rows() != b.line.size())
    throw InvalidPoseInput("displaceAlongSkinnedNormals: row counts differ from the binding's " + std::to_string(b.line.size()));
  for (int v : b.vertices) {
    const double h = vertexDepth(b, depths.data(), v);
    skinned_positions.row(v) += (h * b.weight[v]) * skinned_normals.row(v).normalized();
  }
}

const std::vector<std::string>& wrinkleModeNames() {
  static const std::vector<std::string> names{"restSpace", "skinnedNormal", "posedDistance"};
  return names;
}

const std::string& wrinkleModeName(WrinkleMode mode) { return wrinkleModeNames()[static_cast<size_t>(mode)]; }

WrinkleMode wrinkleModeNamed(const std::string& name) {
  const std::vector<std::string>& names = wrinkleModeNames();
  const auto at = std::find(names.begin(), names.end(), name);
  if (at == names.end()) {
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InvalidPoseInput("unknown wrinkle mode '" + name + "' (known: " + known + ")");
  }
  return static_cast<WrinkleMode>(at - names.begin());
}

}  // namespace furrow::animation
