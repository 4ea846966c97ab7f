// `furrow region`: wrinkle lines -> deformation regions and region meshes, as SVG and JSON.
#include "cli_common.h"
#include "cli_registry.h"

#include <furrow/nodes/objects.h>

#include "furrow/region/read_lines.h"
#include "furrow/region/region_io.h"
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"
#include "furrow/region/wrinkle_lines.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {

struct RegionArgs {
  std::string rig, lines, svg, json;
  double snap_tolerance = furrow::region::LineValidationOptions{}.snap_tolerance;
  furrow::region::RegionOptions region;
  furrow::region::RemeshOptions remesh;
  bool no_mesh = false;
};

bool isGraphRig(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  const auto doc = nlohmann::json::parse(in, nullptr, false);
  return doc.is_object() && doc.contains("format") && doc.contains("nodes");
}

furrow::region::LineSet linesOfRig(const std::string& path, std::unique_ptr<furrow::region::UvLayout>& layout) {
  namespace nodes = furrow::nodes;
  auto graph = furrow::cli::loadRigOrReport(path);
  for (const auto& name : graph->nodeNames()) {
    if (graph->nodeType(name).name() != "wrinkleLines") continue;
    if (const auto base = graph->getObject<nodes::MeshObject>(name + ".mesh")) {
      layout = std::make_unique<furrow::region::UvLayout>(furrow::cli::uvLayoutOf(base->mesh));
    }
    return graph->getObject<nodes::LineSetObject>(name + ".lineSet")->set;
  }
  throw furrow::cli::UsageError("region: " + path + " has no wrinkleLines node");
}

void runRegion(const RegionArgs& a) {
  using namespace furrow::region;
  using furrow::cli::UsageError;
  if (a.rig.empty() == a.lines.empty()) throw UsageError("region: give exactly one of RIG.json or --lines LINES.json");
  const std::string path = a.rig.empty() ? a.lines : a.rig;
  LineSet set;
  std::vector<Region> regions;
  std::vector<RegionMesh> meshes;
  std::unique_ptr<UvLayout> layout;
  try {
    if (isGraphRig(path)) {
      // A node-graph rig: its wrinkleLines node gives the lines, with each line's scale measured
      // on the base mesh connected to it, whose UV layout is then drawn under the picture.
      set = linesOfRig(path, layout);
    } else {
      LinesDocument doc = readLinesFile(path);
      LineValidationOptions vo;
      vo.chart = doc.chart;
      vo.snap_tolerance = a.snap_tolerance;
      set = validateLines(std::move(doc.lines), vo);
    }
    for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
      regions.push_back(buildRegion(set, g, a.region));
      if (!a.no_mesh) meshes.push_back(remeshRegion(regions.back(), a.remesh));
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("region: ") + e.what());
  } catch (const furrow::graph::ComputeError& e) {
    throw UsageError(std::string("region: ") + e.what());
  }
  if (!a.json.empty()) {
    std::ofstream out(a.json);
    if (!out) throw UsageError("region: cannot write --json " + a.json);
    out << regionResultJson(set, regions, meshes).dump(1) << "\n";
  }
  if (!a.svg.empty()) {
    std::ofstream out(a.svg);
    if (!out) throw UsageError("region: cannot write --svg " + a.svg);
    writeRegionSvg(out, set, regions, meshes, layout.get());
  }
  long v = 0, f = 0;
  for (const auto& m : meshes) v += m.uv.rows(), f += m.triangles.rows();
  std::cout << set.lines.size() << " lines, " << regions.size() << " groups, " << v << " vertices, " << f
            << " triangles\n";
}

}  // namespace

void addRegionCommand(CLI::App& app) {
  auto args = std::make_shared<RegionArgs>();
  CLI::App* cmd = app.add_subcommand("region", "Wrinkle-line deformation regions and region meshes (SVG / JSON)");
  cmd->add_option("rig", args->rig,
                  "Rig JSON: a top-level \"lines\" array, or {\"format\":1,\"nodes\":[...]} with a "
                  "\"wrinkleLines\" node whose values hold \"lines\"");
  cmd->add_option("--lines", args->lines, "A plain lines file (schema: nodes/region/README.md)");
  cmd->add_option("--svg", args->svg, "Write a picture of lines, Voronoi edges, contours and mesh");
  cmd->add_option("--json", args->json, "Write boundary polygons and meshes per group, plus a summary");
  cmd->add_option("--snap-tolerance", args->snap_tolerance, "UV distance under which line ends snap")
      ->capture_default_str();
  cmd->add_option("--levels", args->region.levels, "Contour levels in units of a (x/a)")->delimiter(',');
  cmd->add_option("--arc-tolerance", args->region.arc_tolerance, "Chord error of arcs, fraction of a")
      ->capture_default_str();
  cmd->add_option("--spacing", args->remesh.spacing, "Edge length along lines, model units (0 = a0/2)")
      ->capture_default_str();
  cmd->add_option("--growth", args->remesh.growth, "Growth of the edge length with x/a")->capture_default_str();
  cmd->add_flag("--no-mesh", args->no_mesh, "Regions only, no remesh");
  cmd->callback([args] { runRegion(*args); });
}

FURROW_CLI_COMMAND(addRegionCommand)
