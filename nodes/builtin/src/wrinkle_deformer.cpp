#include "furrow/nodes/wrinkle_deformer.h"

#include "furrow/nodes/objects.h"
#include "posed_distance_binding.h"
#include "registration.h"

#include <furrow/region/line_stations.h>
#include <furrow/region/meeting_widths.h>
#include <furrow/region/wrinkle_lines.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow::nodes {

namespace {

// Which ends of each line are free (not a shared end or T-junction with another line).
std::vector<std::array<bool, 2>> freeEnds(const region::LineSet& set) {
  std::vector<std::array<bool, 2>> free(set.lines.size(), {true, true});
  auto mark = [&](int line, const Eigen::Vector2d& p) {
    if (line < 0 || line >= static_cast<int>(set.lines.size())) return;
    const auto& pts = set.lines[static_cast<size_t>(line)].points;
    const double tol = 1e-9;
    if ((pts.front() - p).norm() <= tol) free[static_cast<size_t>(line)][0] = false;
    if ((pts.back() - p).norm() <= tol) free[static_cast<size_t>(line)][1] = false;
  };
  for (const region::Junction& j : set.junctions) {
    if (j.kind == region::Junction::Kind::Crossing) continue;
    mark(j.line, j.point);
    if (j.kind == region::Junction::Kind::SharedEnd) mark(j.other_line, j.point);
  }
  return free;
}

// Per wrinkle vertex, the two depth stations of its line around its foot point's arc length.
void bindDepthStations(const merge::MergedMesh& m, const region::LineStations& stations,
                       animation::WrinkleVertexAttributes& attributes) {
  const int n = m.mesh.vertexCount();
  attributes.depth_first = Eigen::VectorXi::Constant(n, -1);
  attributes.depth_second = Eigen::VectorXi::Constant(n, -1);
  attributes.depth_fraction = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    const int l = m.wrinkle.line[static_cast<size_t>(v)];
    if (l < 0) continue;
    const region::StationBracket at = region::bracketStation(stations, l, m.wrinkle.arc_length[v]);
    attributes.depth_first[v] = at.station;
    attributes.depth_second[v] = at.fraction > 0.0 ? at.station + 1 : at.station;
    attributes.depth_fraction[v] = at.fraction;
  }
}

// Per wrinkle vertex, the crease's half-width where lines meet (region/meeting_widths.h); left
// empty when no line's width varies. Returns the kernel's warnings.
std::vector<std::string> bindMeetingWidths(const merge::MergedMesh& m, const region::LineSet& set,
                                           const region::LineStations& stations, double blend,
                                           animation::WrinkleVertexAttributes& attributes) {
  const region::MeetingWidths widths(set, stations, blend);
  if (!widths.varies()) return widths.warnings();
  const int n = m.mesh.vertexCount();
  attributes.half_width = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    const int l = m.wrinkle.line[static_cast<size_t>(v)];
    if (l >= 0) attributes.half_width[v] = widths.halfWidth(l, m.wrinkle.arc_length[v]);
  }
  return widths.warnings();
}

std::shared_ptr<WrinkleBindingObject> bindMergedMesh(const std::shared_ptr<const MergedMeshObject>& merged, double width_blend,
                                                     bool posed_distance) {
  const merge::MergedMesh& m = merged->merged;
  const region::LineSet& set = merged->regionMeshes->regions->lines->set;
  const region::LineStations& stations = merged->regionMeshes->regions->lines->stations;
  const int n = m.mesh.vertexCount();
  const auto free = freeEnds(set);
  std::vector<double> total(set.lines.size());
  std::vector<animation::WrinkleLineShape> shapes;
  auto result = std::make_shared<WrinkleBindingObject>();
  for (size_t l = 0; l < set.lines.size(); ++l) {
    const region::WrinkleLine& line = set.lines[l];
    total[l] = stations.arc[l].back();  // the line's length, as the merge's arc lengths measure it
    shapes.push_back({line.a0, region::reachModel(line) / line.a0});
    result->lineNames.push_back(line.name);
  }
  animation::WrinkleVertexAttributes attributes;
  attributes.line = Eigen::Map<const Eigen::VectorXi>(m.wrinkle.line.data(), n);
  attributes.rest_distance = m.wrinkle.distance;
  attributes.rest_normal = m.wrinkle.rest_normal;
  attributes.taper = Eigen::VectorXd::Zero(n);
  bindDepthStations(m, stations, attributes);
  if (width_blend > 0) result->warnings = bindMeetingWidths(m, set, stations, width_blend, attributes);
  const double inf = std::numeric_limits<double>::infinity();
  for (int v = 0; v < n; ++v) {
    const int l = m.wrinkle.line[static_cast<size_t>(v)];
    if (l < 0) continue;
    const region::WrinkleLine& line = set.lines[static_cast<size_t>(l)];
    const double s = m.wrinkle.arc_length[v];
    double toFreeEnd = inf;
    if (free[static_cast<size_t>(l)][0]) toFreeEnd = std::min(toFreeEnd, std::max(0.0, s));
    if (free[static_cast<size_t>(l)][1]) toFreeEnd = std::min(toFreeEnd, std::max(0.0, total[static_cast<size_t>(l)] - s));
    const double fade = m.wrinkle.clip_fade[v];
    attributes.taper[v] = line.taper > 0 ? animation::wrinkleTaper(toFreeEnd, line.taper, fade) : fade;
  }
  result->binding = animation::bindWrinkles(attributes, shapes, stations.line);
  animation::computeWrinkleNormalDeltas(result->binding, m.mesh.positions, m.mesh.triangles);
  if (posed_distance) detail::bindPosedDistance(m, set, attributes, result->binding);
  result->posedDistanceBound = posed_distance;
  result->merged = merged;
  result->widthBlend = width_blend;
  return result;
}

}  // namespace

void WrinkleDeformer::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "The wrinkle displacement of the frame: each wrinkle vertex moves by h(t) phi(x0/a0) taper "
      "along its rest normal, in rest space before skinning or along the skinned normal after it.");
  t.objectInput(Plugs::merged).doc("The merged mesh (merge.merged).");
  t.input(Plugs::depth, std::vector<double>{})
      .doc("h per depth station (wrinkleSolver.stationDepth) or per line (wrinkleSolver.depth); empty = all 0.");
  t.input(Plugs::mode, "restSpace")
      .choices(animation::wrinkleModeNames())
      .doc(
          "restSpace: before skinning, as the glTF export plays it; skinnedNormal: along the skinned normal; "
          "posedDistance: along the skinned normal, the profile at the posed distance from the line.");
  t.input(Plugs::widthBlend, 3.0)
      .doc(
          "Lines that meet share one crease width at the meeting point (the mean of their a0), fading back to each "
          "line's own a0 over this many a0 along it; 0: each line keeps its a0 up to the meeting.");
  t.objectOutput(Plugs::binding).doc("Per-vertex weights and directions (bind time).");
  t.objectOutput(Plugs::deformation).doc("This frame's displacement.");
  t.output(Plugs::maxDepth).doc("Deepest line this frame (model units).");
  t.affects({Plugs::merged, Plugs::widthBlend, Plugs::mode}, {Plugs::binding, Plugs::deformation, Plugs::maxDepth});
  t.affects({Plugs::depth}, {Plugs::deformation, Plugs::maxDepth});
}

void WrinkleDeformer::compute(graph::ComputeContext& c) const {
  auto merged = c.get(Plugs::merged);
  const double widthBlend = c.get(Plugs::widthBlend);
  if (!(std::isfinite(widthBlend) && widthBlend >= 0 && widthBlend <= 1e3))
    throw std::invalid_argument("input 'widthBlend' must be in [0, 1000] (multiples of a0), not " + std::to_string(widthBlend));
  const animation::WrinkleMode mode = animation::wrinkleModeNamed(c.get(Plugs::mode));  // the plug's choices checked it
  const bool posedDistance = mode == animation::WrinkleMode::PosedDistance;
  std::shared_ptr<const WrinkleBindingObject> binding = c.previous(Plugs::binding);
  if (binding &&
      (binding->merged != merged || binding->widthBlend != widthBlend || (posedDistance && !binding->posedDistanceBound)))
    binding = nullptr;
  if (!binding) binding = bindMergedMesh(merged, widthBlend, posedDistance);
  for (const std::string& w : binding->warnings) c.warn(w);

  const auto& depth = c.get(Plugs::depth);
  const int lineCount = binding->binding.line_count;
  auto deformation = std::make_shared<WrinkleDeformationObject>();
  deformation->binding = binding;
  deformation->mode = mode;
  const region::LineStations& stations = merged->regionMeshes->regions->lines->stations;
  const std::vector<double> perStation = depth.empty() ? std::vector<double>(static_cast<size_t>(stations.count()), 0.0)
                                         : static_cast<int>(depth.size()) == lineCount && lineCount != stations.count()
                                             ? region::stationsFromLines(stations, depth)
                                             : depth;
  if (static_cast<int>(perStation.size()) != stations.count())
    throw std::invalid_argument("input 'depth' has " + std::to_string(depth.size()) + " entries; the lines have " +
                                std::to_string(lineCount) + " lines and " + std::to_string(stations.count()) +
                                " depth stations (connect wrinkleSolver.stationDepth or .depth)");
  deformation->depths = Eigen::Map<const Eigen::VectorXd>(perStation.data(), static_cast<Eigen::Index>(perStation.size()));
  try {
    animation::validateWrinkleDepths(binding->binding, deformation->depths, binding->lineNames);
  } catch (const std::exception& e) { throw std::invalid_argument(std::string("input 'depth': ") + e.what()); }
  c.set(Plugs::maxDepth, lineCount ? deformation->depths.maxCoeff() : 0.0);
  c.set(Plugs::binding, binding);
  c.set(Plugs::deformation, std::move(deformation));
}

FURROW_BUILTIN_NODE(WrinkleDeformer, "wrinkleDeformer", 1)

}  // namespace furrow::nodes
