#include "furrow/nodes/strain_driver.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/mesh/strain_shrink.h>
#include <furrow/mesh/uv_charts.h>
#include <furrow/region/line_stations.h>
#include <furrow/region/wrinkle_lines.h>

#include <algorithm>
#include <cmath>

namespace furrow::nodes {

using graph::Int;

namespace {

// |S - 1| at or below this is "unchanged" (side 0): a glTF skin's float32 inverse bind matrices
// leave the skinned identity pose ~1e-8 model units off the rest mesh (per vertex, at random),
// which moves S by up to ~1e-6 on the sample hand.
constexpr double kUnchanged = 1e-5;

}  // namespace

// The kernel's binding and what it was made from (identity of the inputs, by object and value).
struct StrainBindingObject final : graph::Object {
  mesh::StrainShrinkBinding binding;
  graph::ObjectPtr rest;
  std::shared_ptr<const LineSetObject> lines;
  mesh::StrainShrinkOptions options;
  static constexpr std::string_view kTypeName = "StrainShrinkBinding";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override {
    size_t samples = 0;
    for (const auto& l : binding.lines) samples += l.samples.size();
    return std::to_string(binding.lines.size()) + " lines, " + std::to_string(samples) + " strain samples";
  }
  bool matches(const graph::ObjectPtr& r, const std::shared_ptr<const LineSetObject>& l,
               const mesh::StrainShrinkOptions& o) const {
    return rest == r && lines == l && options.neighbourhood == o.neighbourhood && options.sample_spacing == o.sample_spacing &&
           options.smoothing == o.smoothing;
  }
};

namespace {

std::shared_ptr<const StrainBindingObject> bindLines(const graph::ObjectPtr& rest,
                                                     const std::shared_ptr<const LineSetObject>& lines,
                                                     const mesh::StrainShrinkOptions& options) {
  const mesh::TriangleMesh& base = static_cast<const MeshObject&>(*rest).mesh;
  std::vector<mesh::StrainLine> strainLines;
  for (size_t l = 0; l < lines->set.lines.size(); ++l) {
    const region::WrinkleLine& line = lines->set.lines[l];
    if (lines->chart.size() != lines->set.lines.size() || lines->chart[l] < 0)
      throw std::invalid_argument("line '" + line.name +
                                  "': the line set was built without a base mesh (connect it to wrinkleLines.mesh)");
    strainLines.push_back({line.points, region::reachModel(line), lines->chart[l], line.name});
  }
  auto object = std::make_shared<StrainBindingObject>();
  object->rest = rest;
  object->lines = lines;
  object->options = options;
  object->binding = mesh::bindStrainShrink(base, strainLines, mesh::computeUvCharts(base).triangle_chart, options);
  return object;
}

// The deformed positions, after checking that they lie over the rest mesh's topology.
const mesh::Positions& deformedPositions(const graph::Object& deformed, const graph::ObjectPtr& rest) {
  const mesh::TriangleMesh* topology = restMeshOf(deformed);
  if (!topology) throw std::invalid_argument("input 'deformedMesh': expects a mesh, got " + std::string(deformed.typeName()));
  const mesh::TriangleMesh& base = static_cast<const MeshObject&>(*rest).mesh;
  const auto* posed = dynamic_cast<const PosedMeshObject*>(&deformed);
  const mesh::Positions& positions = posed ? posed->positions : topology->positions;
  const bool sameMesh = posed && posed->rest == rest;
  if (!sameMesh && (positions.rows() != base.vertexCount() || topology->triangles.rows() != base.triangles.rows() ||
                    topology->triangles != base.triangles))
    throw std::invalid_argument(
        "input 'deformedMesh' (" + std::to_string(positions.rows()) + " vertices, " + std::to_string(topology->triangleCount()) +
        " triangles) does not have the topology of input 'restMesh' (" + std::to_string(base.vertexCount()) + " vertices, " +
        std::to_string(base.triangleCount()) + " triangles): deform the base mesh, not the merged one");
  return positions;
}

// S at each depth station of line l: the smoothed samples interpolated linearly in arc length.
// Stations are placed in the merge's arc length (UV arc times the line's along scale), so the
// samples' positions are measured the same way here (their own 3-D arc differs where the UV
// layout's stretch varies along the line).
void appendStationShrink(const mesh::StrainLineBinding& samples, const mesh::LineStrainShrink& measured,
                         const region::WrinkleLine& line, const std::vector<double>& stations, std::vector<double>& out) {
  std::vector<double> arc(samples.samples.size(), 0.0);
  for (size_t k = 1; k < arc.size(); ++k)
    arc[k] = arc[k - 1] + (samples.samples[k].uv - samples.samples[k - 1].uv).norm() * region::alongScale(line);
  for (double s : stations) {
    const region::StationBracket at = region::bracketArc(arc, s);
    const size_t k = static_cast<size_t>(at.station);
    out.push_back(at.fraction > 0.0
                      ? (1.0 - at.fraction) * measured.sample_shrink[k] + at.fraction * measured.sample_shrink[k + 1]
                      : measured.sample_shrink[k]);
  }
}

}  // namespace

void StrainDriver::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "Skin shrink ratio S of every wrinkle line measured on the deformed base mesh: the stretch of the "
      "skin across the line, area-weighted around it and smoothed along it (same outputs as wrinkleDriver).");
  t.objectInput(Plugs::lineSet).doc("Lines built on the base mesh (wrinkleLines.lineSet).");
  t.objectInput(Plugs::restMesh).doc("The base mesh the lines were drawn on (meshSource.mesh).");
  t.objectInput(Plugs::deformedMesh)
      .doc("The base mesh deformed (skin.mesh of a skin node on the base mesh, or a Mesh of its topology).");
  const mesh::StrainShrinkOptions defaults;
  t.input(Plugs::neighbourhood, defaults.neighbourhood)
      .minimum(1e-6)
      .doc("Radius of the area average around a sample, in units of the line's reach.");
  t.input(Plugs::sampleSpacing, defaults.sample_spacing)
      .minimum(1e-6)
      .doc("Largest gap between samples along a line, in units of its reach.");
  t.input(Plugs::smoothing, defaults.smoothing)
      .minimum(0.0)
      .doc("Half-width of the smoothing along the line, in units of its reach (0 = none).");
  t.output(Plugs::shrink).doc("S per line (arc-length mean over its samples).");
  t.output(Plugs::stationShrink)
      .doc("S per depth station (the lineSet's stations, wrinkleLines.stationArc): S along the lines, for wrinkleSolver.shrink.");
  t.output(Plugs::angle).doc("Per line pi |1 - S| (radians): the joint driver's ratio-mode bend for that S.");
  t.output(Plugs::side).doc("Per line: 1 compressed (inner side), -1 stretched, 0 unchanged.");
  t.objectOutput(Plugs::binding).doc("Samples and neighbourhoods (reused while the rest data is the same).");
  t.affects({Plugs::lineSet, Plugs::restMesh, Plugs::deformedMesh, Plugs::neighbourhood, Plugs::sampleSpacing, Plugs::smoothing},
            {Plugs::shrink, Plugs::stationShrink, Plugs::angle, Plugs::side, Plugs::binding});
}

void StrainDriver::compute(graph::ComputeContext& c) const {
  auto lines = c.get(Plugs::lineSet);
  const graph::ObjectPtr rest = c.getOptional(Plugs::restMesh);
  const graph::ObjectPtr deformed = c.getOptional(Plugs::deformedMesh);
  if (!rest) throw std::invalid_argument("input 'restMesh': no mesh connected");
  if (!deformed) throw std::invalid_argument("input 'deformedMesh': no mesh connected");
  mesh::StrainShrinkOptions options;
  options.neighbourhood = c.get(Plugs::neighbourhood);
  options.sample_spacing = c.get(Plugs::sampleSpacing);
  options.smoothing = c.get(Plugs::smoothing);

  std::shared_ptr<const StrainBindingObject> binding;
  if (auto old = c.previous(Plugs::binding); old && old->matches(rest, lines, options)) binding = std::move(old);
  if (!binding) binding = bindLines(rest, lines, options);

  std::vector<mesh::LineStrainShrink> measured;
  try {
    measured = mesh::measureStrainShrink(binding->binding, deformedPositions(*deformed, rest));
  } catch (const std::invalid_argument& e) { throw std::invalid_argument(std::string("input 'deformedMesh': ") + e.what()); }
  const size_t n = measured.size();
  std::vector<double> shrink(n), angle(n);
  std::vector<Int> side(n);
  for (size_t l = 0; l < n; ++l) {
    const double s = measured[l].shrink;
    shrink[l] = s;
    angle[l] = M_PI * std::abs(1.0 - s);
    side[l] = s < 1.0 - kUnchanged ? 1 : s > 1.0 + kUnchanged ? -1 : 0;
  }
  std::vector<double> stationShrink;
  for (size_t l = 0; l < n; ++l)
    appendStationShrink(binding->binding.lines[l], measured[l], lines->set.lines[l], lines->stations.arc.at(l), stationShrink);
  c.set(Plugs::shrink, std::move(shrink));
  c.set(Plugs::stationShrink, std::move(stationShrink));
  c.set(Plugs::angle, std::move(angle));
  c.set(Plugs::side, std::move(side));
  c.set(Plugs::binding, std::move(binding));
}

FURROW_BUILTIN_NODE(StrainDriver, "strainDriver", 1)

}  // namespace furrow::nodes
