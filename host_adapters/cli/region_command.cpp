// `furrow region`: wrinkle lines -> deformation regions and region meshes, as SVG and JSON.
//
// A node-graph rig is evaluated as the rig itself does: its remesh node (found by type) gives the
// region meshes, built with the rig's own region and remesh options; flags override those plugs.
// A plain lines file (or a {"nodes": [...]} document without "format": the lines of its
// wrinkleLines nodes) is built with the library defaults, which flags override.
#include "cli_common.h"
#include "cli_inputs.h"
#include "cli_registry.h"

#include <furrow/mesh/atomic_file.h>
#include <furrow/nodes/objects.h>

#include "furrow/region/read_lines.h"
#include "furrow/region/region_io.h"
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"
#include "furrow/region/wrinkle_lines.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace nodes = furrow::nodes;
using furrow::cli::UsageError;

// Flags given on the command line (unset = the rig's value, or the library default).
struct RegionArgs {
  std::string rig, lines, svg, json;
  std::optional<double> snap_tolerance, arc_tolerance, spacing, growth;
  std::optional<std::string> mesh;  // "anisotropic" or "isotropic"
  std::vector<double> levels;
  bool no_mesh = false;
};

// What the picture and the JSON are made of.
struct RegionResult {
  furrow::region::LineSet set;
  std::vector<furrow::region::Region> regions;
  std::vector<furrow::region::RegionMesh> meshes;
  std::unique_ptr<furrow::region::UvLayout> layout;
};

// The rig format is read here, not by the region library: a document with "format" and "nodes" is
// a node-graph rig (loaded and evaluated); one with "nodes" alone is read for the lines of its
// wrinkleLines nodes; anything else is a lines file.
bool isGraphRig(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  const auto doc = nlohmann::json::parse(in, nullptr, false);
  return doc.is_object() && doc.contains("format") && doc.contains("nodes");
}

// The rig's only node of `type`; "" if it has none; UsageError if it has several.
std::string atMostOneNodeOfType(const furrow::graph::Graph& g, const std::string& type, const std::string& rig) {
  const std::vector<std::string> found = furrow::cli::nodesOfType(g, type);
  if (found.size() > 1)
    throw UsageError("region: " + rig + " has " + std::to_string(found.size()) + " nodes of type '" + type +
                     "'; which one to draw is ambiguous");
  return found.empty() ? "" : found.front();
}

void overridePlug(furrow::graph::Graph& g, const std::string& node, const std::string& plug, const furrow::graph::Value& value) {
  if (!node.empty()) g.setValue(node + "." + plug, value);
}

// r.set's regions (and meshes) with the library's default options, overridden by the flags.
void buildWithDefaults(const RegionArgs& a, RegionResult& r) {
  using namespace furrow::region;
  RegionOptions ro;
  if (!a.levels.empty()) ro.levels = a.levels;
  if (a.arc_tolerance) ro.arc_tolerance = *a.arc_tolerance;
  RemeshOptions mo;
  if (a.spacing) mo.spacing = *a.spacing;
  if (a.growth) mo.growth = *a.growth;
  if (a.mesh) mo.anisotropic = *a.mesh == "anisotropic";
  for (int g = 0; g < static_cast<int>(r.set.groups.size()); ++g) {
    r.regions.push_back(buildRegion(r.set, g, ro));
    if (!a.no_mesh) r.meshes.push_back(remeshRegion(r.regions.back(), mo));
  }
}

// Regions (and meshes) of a node-graph rig: the rig's remesh node, else its voronoiRegion node,
// else its wrinkleLines node with the library's region and remesh defaults (and the flags).
void regionsOfRig(const std::string& path, const RegionArgs& a, RegionResult& r) {
  using namespace furrow::region;
  auto graph = furrow::cli::loadRigOrReport(path);
  const std::string lines = atMostOneNodeOfType(*graph, "wrinkleLines", path);
  const std::string region = atMostOneNodeOfType(*graph, "voronoiRegion", path);
  const std::string remesh = a.no_mesh ? "" : atMostOneNodeOfType(*graph, "remesh", path);
  if (lines.empty()) throw UsageError("region: " + path + " has no wrinkleLines node");
  if (a.snap_tolerance) overridePlug(*graph, lines, "snapTolerance", *a.snap_tolerance);
  if (!a.levels.empty()) overridePlug(*graph, region, "levels", a.levels);
  if (a.arc_tolerance) overridePlug(*graph, region, "arcTolerance", *a.arc_tolerance);
  if (a.spacing) overridePlug(*graph, remesh, "spacing", *a.spacing);
  if (a.growth) overridePlug(*graph, remesh, "growth", *a.growth);
  if (a.mesh) overridePlug(*graph, remesh, "anisotropic", *a.mesh == "anisotropic");
  if (const auto base = graph->getObject<nodes::MeshObject>(lines + ".mesh"))
    r.layout = std::make_unique<UvLayout>(furrow::cli::uvLayoutOf(base->mesh));

  std::shared_ptr<const nodes::RegionsObject> regions;
  if (!remesh.empty()) {
    const auto meshes = graph->getObject<nodes::RegionMeshesObject>(remesh + ".regionMeshes");
    for (const auto& m : meshes->meshes) r.meshes.push_back(*m);
    regions = meshes->regions;
  } else if (!region.empty()) {
    regions = graph->getObject<nodes::RegionsObject>(region + ".regions");
  }
  if (regions) {
    r.set = regions->lines->set;
    for (const auto& group : regions->groups) r.regions.push_back(*group.region);
    return;
  }
  r.set = graph->getObject<nodes::LineSetObject>(lines + ".lineSet")->set;
  buildWithDefaults(a, r);
}

// The lines of every wrinkleLines node of a {"nodes": [...]} document, in node order (each node's
// values a lines block); LineError naming `source` and the node when there are none, or a node has
// no values.
furrow::region::LinesDocument linesOfRigNodes(const nlohmann::json& doc, const std::string& source) {
  using furrow::region::LineError;
  furrow::region::LinesDocument out;
  bool chart_seen = false;
  const nlohmann::json& nodes = doc["nodes"];
  if (!nodes.is_array()) throw LineError(source + ".nodes: must be an array");
  bool found = false;
  for (size_t n = 0; n < nodes.size(); ++n) {
    const nlohmann::json& node = nodes[n];
    if (!node.is_object() || !node.contains("type") || node["type"] != "wrinkleLines") continue;
    found = true;
    const std::string at = source + ".nodes[" + std::to_string(n) + "].values";
    if (!node.contains("values")) throw LineError(at + ": missing");
    furrow::region::parseLinesBlock(node["values"], at, out, chart_seen);
  }
  if (!found) throw LineError(source + ": rig has no node of type \"wrinkleLines\"");
  return out;
}

// Regions (and meshes) of a plain lines file (or a "nodes" document without "format"), with the
// library defaults and the flags.
void regionsOfLinesFile(const std::string& path, const RegionArgs& a, RegionResult& r) {
  using namespace furrow::region;
  const nlohmann::json json = readLinesFileJson(path);
  LinesDocument doc = json.is_object() && json.contains("nodes") ? linesOfRigNodes(json, path) : parseLinesJson(json, path);
  LineValidationOptions vo;
  vo.chart = doc.chart;
  if (a.snap_tolerance) vo.snap_tolerance = *a.snap_tolerance;
  r.set = validateLines(std::move(doc.lines), vo);
  buildWithDefaults(a, r);
}

void runRegion(const RegionArgs& a) {
  using namespace furrow::region;
  if (a.rig.empty() == a.lines.empty()) throw UsageError("region: give exactly one of RIG.json or --lines LINES.json");
  const std::string path = a.rig.empty() ? a.lines : a.rig;
  furrow::cli::requireInputFile(path, a.rig.empty() ? "--lines" : "rig");
  // Both outputs are checked before any work and renamed into place together at the end: a
  // failure leaves neither (and never half of one).
  furrow::mesh::AtomicFileSet files;
  const fs::path json = a.json.empty() ? fs::path() : files.stage(a.json);
  const fs::path svg = a.svg.empty() ? fs::path() : files.stage(a.svg);
  RegionResult r;
  try {
    if (isGraphRig(path)) {
      regionsOfRig(path, a, r);
    } else {
      regionsOfLinesFile(path, a, r);
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("region: ") + e.what());
  } catch (const furrow::graph::ComputeError& e) {
    throw UsageError(std::string("region: ") + e.what());
  } catch (const furrow::graph::GraphError& e) { throw UsageError(std::string("region: ") + e.what()); }
  if (!json.empty()) furrow::mesh::writeBytes(json, regionResultJson(r.set, r.regions, r.meshes).dump(1) + "\n", a.json);
  if (!svg.empty()) {
    std::ostringstream out;
    writeRegionSvg(out, r.set, r.regions, r.meshes, r.layout.get());
    furrow::mesh::writeBytes(svg, out.str(), a.svg);
  }
  files.commit();
  long v = 0, f = 0;
  for (const auto& m : r.meshes) v += m.uv.rows(), f += m.triangles.rows();
  std::cout << r.set.lines.size() << " lines, " << r.regions.size() << " groups, " << v << " vertices, " << f << " triangles\n";
}

}  // namespace

void addRegionCommand(CLI::App& app) {
  using furrow::cli::decimalNumber;
  auto args = std::make_shared<RegionArgs>();
  CLI::App* cmd = app.add_subcommand("region", "Wrinkle-line deformation regions and region meshes (SVG / JSON)");
  cmd->add_option("rig", args->rig,
                  "Rig JSON: a top-level \"lines\" array, or {\"format\":1,\"nodes\":[...]} with a "
                  "\"wrinkleLines\" node (its voronoiRegion and remesh nodes, found by type, give the options)");
  cmd->add_option("--lines", args->lines, "A plain lines file (schema: nodes/region/README.md)");
  cmd->add_option("--svg", args->svg, "Write a picture of lines, Voronoi edges, contours and mesh");
  cmd->add_option("--json", args->json, "Write boundary polygons and meshes per group, plus a summary");
  const furrow::region::RegionOptions ro;
  const furrow::region::RemeshOptions mo;
  cmd->add_option("--snap-tolerance", args->snap_tolerance,
                  "UV distance under which line ends snap (default: the rig's, else " +
                      std::to_string(furrow::region::LineValidationOptions{}.snap_tolerance) + ")")
      ->check(decimalNumber());
  cmd->add_option("--levels", args->levels, "Contour levels in units of a (x/a) (default: the rig's, else the library's)")
      ->delimiter(',')
      ->check(decimalNumber());
  cmd->add_option("--arc-tolerance", args->arc_tolerance,
                  "Chord error of arcs, fraction of a (default: the rig's, else " + std::to_string(ro.arc_tolerance) + ")")
      ->check(decimalNumber());
  cmd->add_option("--mesh", args->mesh,
                  "Region meshes: anisotropic (long along the lines) or isotropic (Delaunay refinement to the angle bound) "
                  "(default: the rig's remesh.anisotropic, else anisotropic)")
      ->check(CLI::IsMember({"anisotropic", "isotropic"}));
  cmd->add_option("--spacing", args->spacing,
                  "Edge length along lines, model units, 0 = a0/2, a0 * 0.75 anisotropic (default: the rig's, else 0)")
      ->check(decimalNumber());
  cmd->add_option("--growth", args->growth,
                  "Growth of the edge length with x/a (default: the rig's, else " + std::to_string(mo.growth) + ")")
      ->check(decimalNumber());
  cmd->add_flag("--no-mesh", args->no_mesh, "Regions only, no remesh");
  cmd->callback([args] { runRegion(*args); });
}

FURROW_CLI_COMMAND(addRegionCommand)
