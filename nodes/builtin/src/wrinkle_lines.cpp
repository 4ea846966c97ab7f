#include "furrow/nodes/wrinkle_lines.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/mesh/uv_charts.h>
#include <furrow/mesh/uv_locator.h>
#include <furrow/region/line_fields.h>
#include <furrow/region/line_stations.h>
#include <furrow/region/read_lines.h>
#include <furrow/rig/line_scale.h>

#include <algorithm>
#include <memory>
#include <sstream>

namespace furrow::nodes {

using graph::Json;
using graph::Vec2;

void WrinkleLines::declare(graph::NodeTypeBuilder& t) {
  t.doc("Wrinkle lines drawn in UV (paper section 3.1), validated, noded at junctions and grouped.");
  t.input(Plugs::lines, Json::array())
      .doc("Array of line records: " + region::lineFieldKeys() + " (furrow/region/line_fields.h).");
  t.objectInput(Plugs::mesh).doc("Optional base mesh: gives each line's UV-to-model scale and the UV charts lines must lie in.");
  t.input(Plugs::sigma, 1.0).minimum(1e-12).doc("UV-to-model scale for lines without one when no mesh is connected.");
  t.input(Plugs::chartMin, Vec2(0, 0)).doc("UV chart lower corner (without a mesh).");
  t.input(Plugs::chartMax, Vec2(1, 1)).doc("UV chart upper corner (without a mesh).");
  t.input(Plugs::snapTolerance, 1e-4).minimum(0.0).doc("UV distance under which line ends snap.");
  t.input(Plugs::simplifyTolerance, region::LineValidationOptions{}.simplify_tolerance)
      .range(0.0, 0.5)
      .doc(
          "Stroke cleaning tolerance as a fraction of each line's a0 (model units): drawn points closer than it to the cleaned "
          "line are dropped.");
  t.input(Plugs::stationSpacing, region::LineStationOptions{}.spacing)
      .minimum(1e-3)
      .doc("Largest gap between depth stations along a line, in multiples of its reach.");
  t.input(Plugs::junctionBlend, region::LineStationOptions{}.blend)
      .minimum(1e-3)
      .doc("Length over which lines that meet blend to one depth, either side of the meeting point, in multiples of a0.");
  t.objectOutput(Plugs::lineSet).doc("Validated, noded, grouped lines.");
  t.output(Plugs::groupCount).doc("Number of line groups (one region each).");
  t.output(Plugs::lineNames).doc("Line names, in line order.");
  t.output(Plugs::lineSigma).doc("UV-to-model scale per line (its region's scale).");
  t.output(Plugs::anisotropy).doc("UV layout anisotropy under each line.");
  t.output(Plugs::lineDeviation).doc("Per line: largest distance (model units) of a drawn point from the cleaned line.");
  t.output(Plugs::droppedPoints).doc("Per line: drawn points removed by stroke cleaning.");
  t.output(Plugs::stationLine).doc("Per depth station: its line.");
  t.output(Plugs::stationArc).doc("Per depth station: its arc length along its line (model units).");
  t.affects({Plugs::lines, Plugs::mesh, Plugs::sigma, Plugs::chartMin, Plugs::chartMax, Plugs::snapTolerance,
             Plugs::simplifyTolerance, Plugs::stationSpacing, Plugs::junctionBlend},
            {Plugs::lineSet, Plugs::groupCount, Plugs::lineNames, Plugs::lineSigma, Plugs::anisotropy, Plugs::lineDeviation,
             Plugs::droppedPoints, Plugs::stationLine, Plugs::stationArc});
}

namespace {

using Plugs = WrinkleLines::Plugs;

struct BaseUv {
  explicit BaseUv(const mesh::TriangleMesh& m)
      : base(m), charts(mesh::computeUvCharts(m)), locator(m.uvs, m.triangles, charts.triangle_chart) {}
  const mesh::TriangleMesh& base;
  mesh::UvCharts charts;
  mesh::UvLocator locator;
};

// Drawn strokes can have 100,000 points: sample each segment fewer times (at least once, at its
// midpoint) so measuring the scale stays O(4096 + segments) locator queries per line.
int scaleSamplesPerSegment(size_t points) {
  return static_cast<int>(std::clamp<size_t>(4096 / std::max<size_t>(points - 1, 1), 1, 16));
}

std::string formatUv(const Vec2& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

// What merge requires of the validated lines (merge_validate.cpp, chartOfGroup): every noded
// point lies in a UV triangle of the base mesh, of its line's chart, and every group lies in one
// chart. Checked here so that what wrinkleLines accepts never fails there.
void checkLinesOnCharts(const region::LineSet& set, const BaseUv& uv, const std::vector<int>& chart, const std::string& node) {
  for (size_t i = 0; i < set.lines.size(); ++i) {
    const auto& line = set.lines[i];
    for (size_t k = 0; k < line.points.size(); ++k) {
      const int source = set.source_index[i][k];
      const std::string where = "node '" + node + "': line '" + line.name + "' (#" + std::to_string(i) + "), " +
                                (source >= 0 ? "point " + std::to_string(source) : "junction point") + " " +
                                formatUv(line.points[k]);
      const auto at = uv.locator.locate(line.points[k]);
      if (!at) {
        const auto near = uv.locator.nearest(line.points[k], chart[i]);
        throw std::invalid_argument(
            where + " lies outside every UV chart of the base mesh (" +
            (near ? std::to_string(near->distance) + " UV from chart " + std::to_string(chart[i]) : std::string("no chart")) +
            "); move it inside");
      }
      const int c = uv.charts.triangle_chart[static_cast<size_t>(at->triangle)];
      if (c != chart[i])
        throw std::invalid_argument(where + " lies in UV chart " + std::to_string(c) + " but the line lies in chart " +
                                    std::to_string(chart[i]) + ": a line must stay inside one chart");
    }
  }
  for (const auto& group : set.groups)
    for (int id : group)
      if (chart[static_cast<size_t>(id)] != chart[static_cast<size_t>(group[0])])
        throw std::invalid_argument("node '" + node + "': line '" + set.lines[static_cast<size_t>(id)].name + "' (chart " +
                                    std::to_string(chart[static_cast<size_t>(id)]) + ") and line '" +
                                    set.lines[static_cast<size_t>(group[0])].name + "' (chart " +
                                    std::to_string(chart[static_cast<size_t>(group[0])]) +
                                    ") are one group (their regions meet) but lie in different UV charts; move them apart");
}

// The node's line records with its sigma and chart inputs, parsed as a lines document.
region::LinesDocument parseLineRecords(graph::ComputeContext& c, const Json& records) {
  const Vec2 lo = c.get(Plugs::chartMin), hi = c.get(Plugs::chartMax);
  Json document = {
      {"lines", records}, {"sigma", c.get(Plugs::sigma)}, {"chart", {{"min", {lo.x(), lo.y()}}, {"max", {hi.x(), hi.y()}}}}};
  return region::parseLinesJson(document, "node '" + c.nodeName() + "' lines");
}

// Measures each line on the base mesh: its chart, anisotropy (warned above 1.5) and, unless its
// record gives a sigma, its isotropic scale and its scale along it; then widens the rectangle
// test to the mesh's UV box.
void measureLinesOnMesh(graph::ComputeContext& c, const BaseUv& uv, const Json& records, region::LinesDocument& parsed,
                        std::vector<int>& chart, std::vector<double>& anisotropy, region::LineValidationOptions& options) {
  for (size_t i = 0; i < parsed.lines.size(); ++i) {
    auto& line = parsed.lines[i];
    const rig::LineScale scale = rig::estimateLineScale(uv.base, uv.locator, uv.charts.triangle_chart, line.name, line.points,
                                                        scaleSamplesPerSegment(line.points.size()));
    // One isotropic scale sizes the region (UV distances); arc lengths along the line use the
    // line's own 3-D length per UV length.
    if (!records[i].contains("sigma")) line.sigma = scale.sigma, line.sigma_along = scale.along;
    chart[i] = scale.chart;
    anisotropy[i] = scale.anisotropy;
    if (scale.anisotropy > 1.5) {
      std::ostringstream note;
      note << "line '" << line.name << "': the UV layout under it is anisotropic (" << scale.anisotropy
           << "x): the region's reach, and the crease beyond 2 a0, follow UV distances and may be off the skin's "
              "by up to that factor (the crease itself is measured on the skin: merge.distance = skin)";
      c.warn(note.str());
    }
  }
  // With a mesh, the charts themselves are the bound: keep the rectangle test permissive.
  options.chart.min = uv.base.uvs.colwise().minCoeff().transpose();
  options.chart.max = uv.base.uvs.colwise().maxCoeff().transpose();
}

// One UV scale per group: the region of a group is built in UV, and lines that meet with
// different UV reaches leave notches (and, at shared end points, unclosable boundaries).
// The group's scale is the length-weighted mean of its lines' measured scales (a line
// record's own "sigma" still wins). Sets it on `parsed`; returns whether any line's changed.
bool shareGroupSigma(const region::LineSet& set, const Json& records, region::LinesDocument& parsed) {
  bool changed = false;
  for (const auto& group : set.groups) {
    double weighted = 0, length = 0;
    for (int id : group) {
      const auto& pts = set.lines[id].points;
      double l = 0;
      for (size_t k = 0; k + 1 < pts.size(); ++k) l += (pts[k + 1] - pts[k]).norm();
      weighted += l * set.lines[id].sigma;
      length += l;
    }
    for (int id : group) {
      if (records[id].contains("sigma")) continue;
      const double shared = weighted / length;
      changed |= parsed.lines[id].sigma != shared;
      parsed.lines[id].sigma = shared;
    }
  }
  return changed;
}

// Each noded point lifted to the base mesh's surface (model units) through its line's chart.
std::vector<std::vector<Eigen::Vector3d>> liftLines(const region::LineSet& set, const BaseUv& uv, const std::vector<int>& chart) {
  std::vector<std::vector<Eigen::Vector3d>> rest;
  const auto& base = uv.base;
  for (size_t i = 0; i < set.lines.size(); ++i) {
    std::vector<Eigen::Vector3d> lifted;
    for (const Vec2& point : set.lines[i].points) {
      const auto at = uv.locator.nearest(point, chart[i]);
      if (!at) throw std::invalid_argument("line '" + set.lines[i].name + "': a point is not on its UV chart");
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) p += at->barycentric[k] * base.positions.row(base.triangles(at->triangle, k)).transpose();
      lifted.push_back(p);
    }
    rest.push_back(std::move(lifted));
  }
  return rest;
}

// Sets every output but lineSet from the finished object (per-line arrays in line order).
void setLineOutputs(graph::ComputeContext& c, const LineSetObject& object, std::vector<double> anisotropy) {
  std::vector<std::string> names;
  std::vector<double> sigma;
  for (const auto& line : object.set.lines) {
    names.push_back(line.name);
    sigma.push_back(line.sigma);
  }
  c.set(Plugs::groupCount, graph::Int(object.set.groups.size()));
  c.set(Plugs::lineNames, std::move(names));
  c.set(Plugs::lineSigma, std::move(sigma));
  c.set(Plugs::anisotropy, std::move(anisotropy));
  c.set(Plugs::lineDeviation, object.set.max_deviation);
  c.set(Plugs::droppedPoints, std::vector<graph::Int>(object.set.dropped_points.begin(), object.set.dropped_points.end()));
  std::vector<double> stationArc;
  for (const auto& arcs : object.stations.arc) stationArc.insert(stationArc.end(), arcs.begin(), arcs.end());
  c.set(Plugs::stationLine, std::vector<graph::Int>(object.stations.line.begin(), object.stations.line.end()));
  c.set(Plugs::stationArc, std::move(stationArc));
}

}  // namespace

void WrinkleLines::compute(graph::ComputeContext& c) const {
  const Json& records = c.get(Plugs::lines);
  region::LinesDocument parsed = parseLineRecords(c, records);

  auto object = std::make_shared<LineSetObject>();
  std::vector<int> chart(parsed.lines.size(), -1);
  std::vector<double> anisotropy(parsed.lines.size(), 1.0);
  region::LineValidationOptions options;
  options.chart = parsed.chart;
  options.snap_tolerance = c.get(Plugs::snapTolerance);
  options.simplify_tolerance = c.get(Plugs::simplifyTolerance);
  // The base mesh's charts and UV locator, built once: they measure sigma and lift the points.
  std::unique_ptr<BaseUv> uv;
  if (const auto meshObject = c.getOptional(Plugs::mesh)) uv = std::make_unique<BaseUv>(meshObject->mesh);
  if (uv) measureLinesOnMesh(c, *uv, records, parsed, chart, anisotropy, options);
  object->set = region::validateLines(parsed.lines, options);
  if (uv && shareGroupSigma(object->set, records, parsed)) object->set = region::validateLines(std::move(parsed.lines), options);
  if (uv) {
    checkLinesOnCharts(object->set, *uv, chart, c.nodeName());
    object->restPoints = liftLines(object->set, *uv, chart);
  }
  // validateLines keeps line order, so the per-line data stays aligned.
  object->chart = std::move(chart);
  object->anisotropy = anisotropy;
  object->stations = region::lineStations(object->set, {c.get(Plugs::stationSpacing), c.get(Plugs::junctionBlend)});
  setLineOutputs(c, *object, std::move(anisotropy));
  c.set(Plugs::lineSet, std::move(object));
}

FURROW_BUILTIN_NODE(WrinkleLines, "wrinkleLines", 1)

}  // namespace furrow::nodes
