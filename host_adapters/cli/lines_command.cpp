// `furrow lines`: draw wrinkle lines on the surface instead of typing UV numbers.
//
//   furrow lines add RIG.json --from-obj strokes.obj | --from-json strokes.json
//                    [--a0 A] [--h0 H] [--joint J] [--parent-joint PJ] [--name-prefix P] [--max-distance D] [--out OUT.json]
//   furrow lines list RIG.json
//   furrow lines remove RIG.json NAME [--out OUT.json]
//   furrow lines mirror RIG.json --plane x|y|z [--align-centers] --to OTHER_MESH.glb --out OUT.json
//                       [--rename FROM=TO ...]
//
// The rig's only wrinkleLines node holds the lines; its base mesh (what feeds its `mesh` input,
// the rig's meshSource) is the surface strokes are mapped onto (furrow/mesh/surface_strokes.h).
// Every edit is checked as `furrow validate` checks a rig (the rig is loaded from the new text and
// every output evaluated: validateLines, the UV-scale measurement and chart checks, the drivers'
// joints, region, remesh, merge) and the rig file is then rewritten atomically (furrow/mesh/atomic_file.h), keeping its key
// order; nothing is written when anything fails. Bad input: UsageError (exit code 2) naming the file, the stroke or line and the
// point.
#include "cli_common.h"
#include "cli_inputs.h"
#include "cli_registry.h"
#include "stroke_files.h"

#include <furrow/mesh/atomic_file.h>
#include <furrow/mesh/read_mesh.h>
#include <furrow/mesh/surface_strokes.h>
#include <furrow/mesh/uv_charts.h>
#include <furrow/mesh/uv_locator.h>
#include <furrow/nodes/objects.h>
#include <furrow/region/line_fields.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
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
using Json = nlohmann::ordered_json;

// ---- The rig file ---------------------------------------------------------------------------

// The rig as its text has it (key order kept), and where its lines are.
struct RigFile {
  std::string path;
  Json doc;
  size_t lines_node = 0;  // index in doc["nodes"] of the wrinkleLines node
  std::string lines_name;

  Json& lineRecords() {
    Json& values = doc["nodes"][lines_node]["values"];
    if (!values.contains("lines")) values["lines"] = Json::array();
    return values["lines"];
  }
};

RigFile readRigFile(const std::string& path) {
  furrow::cli::requireInputFile(path, "rig");
  RigFile rig;
  rig.path = path;
  std::ifstream in(path, std::ios::binary);
  try {
    rig.doc = Json::parse(in);
  } catch (const nlohmann::json::parse_error& e) { throw UsageError(path + ": not JSON: " + e.what()); }
  if (!rig.doc.is_object() || !rig.doc.contains("nodes") || !rig.doc["nodes"].is_array())
    throw UsageError(path + ": not a node-graph rig ({\"format\": 1, \"nodes\": [...]})");
  std::vector<size_t> found;
  for (size_t i = 0; i < rig.doc["nodes"].size(); ++i) {
    const Json& node = rig.doc["nodes"][i];
    if (node.is_object() && node.value("type", "") == "wrinkleLines") found.push_back(i);
  }
  if (found.size() != 1)
    throw UsageError(path + ": has " + std::to_string(found.size()) +
                     " wrinkleLines nodes; `furrow lines` edits a rig with exactly one");
  rig.lines_node = found[0];
  rig.lines_name = rig.doc["nodes"][found[0]].value("name", "");
  if (!rig.doc["nodes"][found[0]].contains("values")) rig.doc["nodes"][found[0]]["values"] = Json::object();
  if (rig.lineRecords().is_array()) return rig;
  throw UsageError(path + ": node '" + rig.lines_name + "': values.lines is not an array");
}

std::string rigText(const Json& doc) { return doc.dump(2) + "\n"; }

// A loaded graph, or UsageError listing every load problem.
std::unique_ptr<furrow::graph::Graph> loadGraph(const std::string& text, const std::string& name, const fs::path& base) {
  try {
    return furrow::graph::loadRigText(text, name, base, furrow::cli::registry());
  } catch (const furrow::graph::RigLoadError& e) {
    std::string all;
    for (const auto& p : e.problems) all += "\n  " + p;
    throw UsageError(name + ": " + std::to_string(e.problems.size()) + " problem(s):" + all);
  }
}

fs::path folderOf(const std::string& path) { return fs::absolute(path).parent_path(); }

// What `rig` evaluates its lines to (loaded from `text` as if it were the file `as_file`), after
// the whole rig is evaluated as `furrow validate` does (outputsToEvaluate): any compute error
// (of the lines, or of what reads them: a driver whose joint has no parent, a group that will not
// merge) refuses the edit with every error listed. Warnings go to stderr.
struct EvaluatedLines {
  std::unique_ptr<furrow::graph::Graph> graph;
  std::shared_ptr<const nodes::LineSetObject> set;
  std::vector<double> sigma;
};

EvaluatedLines evaluateLines(const std::string& text, const std::string& as_file, const std::string& lines_node) {
  EvaluatedLines out;
  out.graph = loadGraph(text, as_file, folderOf(as_file));
  std::vector<std::string> errors;
  for (const auto& output : furrow::cli::outputsToEvaluate(*out.graph)) {
    try {
      out.graph->value(output);
    } catch (const furrow::graph::ComputeError& e) {
      if (std::find(errors.begin(), errors.end(), e.what()) == errors.end()) errors.push_back(e.what());
    }
  }
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += "\n  " + e;
    throw UsageError(as_file + ": the edited rig would not validate (nothing written):" + all);
  }
  for (const auto& node : out.graph->nodeNames())
    for (const auto& w : out.graph->nodeWarnings(node)) std::cerr << "furrow: warning: node '" << node << "': " << w << "\n";
  out.set = out.graph->getObject<nodes::LineSetObject>(lines_node + ".lineSet");
  out.sigma = out.graph->get<std::vector<double>>(lines_node + ".lineSigma");
  return out;
}

// The rig's base mesh: what feeds the wrinkleLines node's `mesh` input.
struct BaseMesh {
  std::shared_ptr<const nodes::MeshObject> mesh;
  std::shared_ptr<const nodes::SkeletonObject> skeleton;  // null if the mesh source has none
  std::string source_node;
};

BaseMesh baseMeshOf(furrow::graph::Graph& g, const std::string& rig, const std::string& lines_node) {
  BaseMesh base;
  const auto source = g.sourceOf(lines_node + ".mesh");
  if (!source)
    throw UsageError(rig + ": node '" + lines_node +
                     "' has no base mesh connected to its 'mesh' input; strokes are mapped onto it");
  base.source_node = source->substr(0, source->find('.'));
  try {
    base.mesh = g.getObject<nodes::MeshObject>(*source);
  } catch (const furrow::graph::ComputeError& e) { throw UsageError(rig + ": the base mesh: " + e.what()); }
  if (g.nodeType(base.source_node).findPlug("skeleton") >= 0) {
    try {
      base.skeleton = g.getObject<nodes::SkeletonObject>(base.source_node + ".skeleton");
    } catch (const furrow::graph::ComputeError&) {
      // An unskinned mesh has no skeleton: lines then name no joint (checked where joints are set).
    }
  }
  return base;
}

void writeRig(const Json& doc, const std::string& target) {
  try {
    furrow::mesh::writeFileAtomically(target, rigText(doc));
  } catch (const furrow::mesh::MeshFileError& e) { throw UsageError(e.what()); }
}

// Refuses an output that cannot be written before any work.
void checkOutput(const std::string& target) {
  try {
    furrow::mesh::checkWritableTarget(target);
  } catch (const furrow::mesh::MeshFileError& e) { throw UsageError(e.what()); }
}

std::string formatLength(double x) {
  std::ostringstream os;
  os.precision(4);
  os << x;
  return os.str();
}

std::vector<std::string> lineNames(RigFile& rig) {
  std::vector<std::string> names;
  for (const auto& record : rig.lineRecords()) names.push_back(record.is_object() ? record.value("name", "") : "");
  return names;
}

void checkJoint(const BaseMesh& base, const std::string& joint, const std::string& where) {
  if (joint.empty()) return;
  if (!base.skeleton)
    throw UsageError(where + ": joint '" + joint + "' given, but the base mesh (node '" + base.source_node +
                     "') has no skeleton");
  if (base.skeleton->skeleton.findJoint(joint) < 0)
    throw UsageError(where + ": joint '" + joint + "' is not a joint of the base mesh's skeleton (node '" + base.source_node +
                     "')");
}

Json uvPoints(const furrow::mesh::StrokeOnSurface& mapped) {
  Json points = Json::array();
  for (const auto& p : mapped.points) points.push_back({p.uv.x(), p.uv.y()});
  return points;
}

// ---- add ------------------------------------------------------------------------------------

struct AddArgs {
  std::string rig, from_obj, from_json, joint, parent_joint, prefix, out;
  std::optional<double> a0, h0, max_distance;
};

// One line record per stroke, mapped onto the base mesh; what was done, for the summary.
struct AddedLine {
  std::string name;
  size_t points = 0;
  double a0 = 0, h0 = 0, max_distance = 0;
  std::string joint, parent_joint;
  double stroke_scale = 0;  // the stroke's 3-D length over its UV length, beside the node's sigma
};

std::vector<AddedLine> appendStrokes(RigFile& rig, const AddArgs& a, const std::vector<furrow::cli::StrokeRecord>& strokes,
                                     const BaseMesh& base) {
  const furrow::mesh::SurfaceProjector projector(base.mesh->mesh);
  furrow::mesh::SurfaceStrokeOptions options;
  if (a.max_distance) options.max_distance = *a.max_distance;
  // Defaults relative to the mesh: 1/200 of its bounding-box diagonal is 1.15 mm on the sample
  // hand, whose creases have a0 = 0.8-1 mm; h0 = 0.4 a0 as the sample's palm creases.
  const double default_a0 = a.a0.value_or(projector.boundingBoxDiagonal() / 200);
  std::vector<std::string> names = lineNames(rig);
  std::vector<AddedLine> added;
  for (size_t i = 0; i < strokes.size(); ++i) {
    const auto& s = strokes[i];
    AddedLine line{a.prefix + s.name,
                   s.points.size(),
                   s.a0.value_or(default_a0),
                   0,
                   0,
                   s.joint.value_or(a.joint),
                   s.parent_joint.value_or(a.parent_joint)};
    line.h0 = s.h0.value_or(a.h0.value_or(0.4 * line.a0));
    if (std::find(names.begin(), names.end(), line.name) != names.end())
      throw UsageError(s.origin + ": a line named '" + line.name + "' is already in node '" + rig.lines_name +
                       "' (remove it, or add with --name-prefix)");
    checkJoint(base, line.joint, s.origin);
    checkJoint(base, line.parent_joint, s.origin);
    furrow::mesh::StrokeOnSurface mapped;
    try {
      mapped = projector.map({line.name, s.points}, static_cast<int>(i), options);
    } catch (const std::invalid_argument& e) { throw UsageError(s.origin + ": " + e.what()); }
    line.max_distance = mapped.max_distance;
    line.stroke_scale = mapped.scale();
    furrow::region::WrinkleLine record;  // written by the table (line_fields.h): unset fields left out
    record.name = line.name;
    for (const auto& p : mapped.points) record.points.push_back(p.uv);
    record.a0 = line.a0;
    record.h0 = line.h0;
    record.joint = line.joint;
    record.parentJoint = line.parent_joint;
    rig.lineRecords().push_back(furrow::region::lineRecordJson(record));
    names.push_back(line.name);
    added.push_back(line);
  }
  return added;
}

void runAdd(const AddArgs& a) {
  if (a.from_obj.empty() == a.from_json.empty()) throw UsageError("lines add: give exactly one of --from-obj or --from-json");
  const std::string out = a.out.empty() ? a.rig : a.out;
  checkOutput(out);
  RigFile rig = readRigFile(a.rig);
  const auto strokes = a.from_obj.empty() ? furrow::cli::readStrokesJson(a.from_json) : furrow::cli::readStrokesObj(a.from_obj);
  auto graph = loadGraph(rigText(rig.doc), a.rig, folderOf(a.rig));
  const BaseMesh base = baseMeshOf(*graph, a.rig, rig.lines_name);
  const auto added = appendStrokes(rig, a, strokes, base);
  const EvaluatedLines check = evaluateLines(rigText(rig.doc), out, rig.lines_name);
  writeRig(rig.doc, out);
  const size_t first = check.sigma.size() - added.size();
  std::cout << "added " << added.size() << " line(s) to node '" << rig.lines_name << "' of " << out << " (now "
            << check.sigma.size() << " lines in " << check.set->set.groups.size() << " groups):\n";
  for (size_t i = 0; i < added.size(); ++i)
    std::cout << "  " << added[i].name << ": " << added[i].points << " points, a0 " << formatLength(added[i].a0) << ", h0 "
              << formatLength(added[i].h0) << ", joint " << (added[i].joint.empty() ? "(none)" : "'" + added[i].joint + "'")
              << ", max distance to the surface " << formatLength(added[i].max_distance) << ", sigma "
              << formatLength(check.sigma[first + i]) << " (the stroke's 3-D / UV length " << formatLength(added[i].stroke_scale)
              << ")\n";
}

// ---- list / remove --------------------------------------------------------------------------

void runList(const std::string& path) {
  RigFile rig = readRigFile(path);
  const Json& records = rig.lineRecords();
  std::cout << path << ": node '" << rig.lines_name << "': " << records.size() << " line(s)\n";
  for (const auto& r : records) {
    if (!r.is_object()) continue;
    std::cout << "  " << r.value("name", "(no name)") << ": "
              << (r.contains("points") && r["points"].is_array() ? r["points"].size() : 0) << " points";
    for (const char* key : {"a0", "h0"})
      if (r.contains(key) && r[key].is_number()) std::cout << ", " << key << " " << formatLength(r[key].get<double>());
    std::cout << ", joint "
              << (r.contains("joint") && r["joint"].is_string() ? "'" + r["joint"].get<std::string>() + "'" : "(none)") << "\n";
  }
}

void runRemove(const std::string& path, const std::string& name, const std::string& out_arg) {
  const std::string out = out_arg.empty() ? path : out_arg;
  checkOutput(out);
  RigFile rig = readRigFile(path);
  const std::vector<std::string> names = lineNames(rig);
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw UsageError(path + ": node '" + rig.lines_name + "' has no line '" + name +
                     "' (lines: " + (known.empty() ? "none" : known) + ")");
  }
  rig.lineRecords().erase(static_cast<size_t>(it - names.begin()));
  const EvaluatedLines check = evaluateLines(rigText(rig.doc), out, rig.lines_name);
  writeRig(rig.doc, out);
  std::cout << "removed line '" << name << "' from node '" << rig.lines_name << "' of " << out << " (" << check.sigma.size()
            << " lines left)\n";
}

// ---- mirror ---------------------------------------------------------------------------------

struct MirrorArgs {
  std::string rig, plane, to, out;
  std::vector<std::string> renames;
  std::optional<double> max_distance;
  bool align_centers = false;
};

struct Rename {
  std::string from, to;
};

std::vector<Rename> parseRenames(const std::vector<std::string>& rules) {
  std::vector<Rename> out;
  for (const auto& rule : rules) {
    const size_t eq = rule.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("lines mirror: --rename '" + rule + "' is not FROM=TO (e.g. l_=r_)");
    out.push_back({rule.substr(0, eq), rule.substr(eq + 1)});
  }
  return out;
}

// Every occurrence of each rule's FROM replaced by its TO, rules in order.
std::string renamed(std::string text, const std::vector<Rename>& rules) {
  for (const auto& r : rules)
    for (size_t at = text.find(r.from); at != std::string::npos; at = text.find(r.from, at + r.to.size()))
      text.replace(at, r.from.size(), r.to);
  return text;
}

// The 3-D rest points of each authored line of `set` (its drawn points, lifted on its chart).
std::vector<std::vector<Eigen::Vector3d>> liftedLines(RigFile& rig, const nodes::LineSetObject& set,
                                                      const furrow::mesh::TriangleMesh& mesh) {
  const furrow::mesh::UvCharts charts = furrow::mesh::computeUvCharts(mesh);
  const furrow::mesh::UvLocator locator(mesh.uvs, mesh.triangles, charts.triangle_chart);
  std::vector<std::vector<Eigen::Vector3d>> out;
  const Json& records = rig.lineRecords();
  for (size_t i = 0; i < records.size(); ++i) {
    std::vector<Eigen::Vector3d> points;
    const Json& pts = records[i]["points"];
    for (size_t k = 0; k < pts.size(); ++k)
      points.push_back(furrow::mesh::liftUvPoint(mesh, locator, {pts[k][0].get<double>(), pts[k][1].get<double>()}, set.chart[i],
                                                 "line '" + records[i].value("name", "") + "' point " + std::to_string(k)));
    out.push_back(std::move(points));
  }
  return out;
}

Eigen::Vector3d boxCentre(const furrow::mesh::TriangleMesh& m) {
  return 0.5 * (m.positions.colwise().minCoeff() + m.positions.colwise().maxCoeff()).transpose();
}

int planeAxis(const std::string& plane) {
  if (plane == "x") return 0;
  if (plane == "y") return 1;
  if (plane == "z") return 2;
  throw UsageError("lines mirror: --plane '" + plane + "' is not x, y or z (the plane x = 0, y = 0 or z = 0 of model space)");
}

void runMirror(const MirrorArgs& a) {
  const int axis = planeAxis(a.plane);
  const auto rules = parseRenames(a.renames);
  checkOutput(a.out);
  furrow::cli::requireInputFile(a.to, "--to");
  RigFile rig = readRigFile(a.rig);
  const EvaluatedLines source = evaluateLines(rigText(rig.doc), a.rig, rig.lines_name);
  const BaseMesh base = baseMeshOf(*source.graph, a.rig, rig.lines_name);
  furrow::mesh::LoadedMesh other;
  try {
    other = furrow::mesh::readMesh(a.to);
  } catch (const furrow::mesh::MeshFileError& e) { throw UsageError(std::string("lines mirror: --to: ") + e.what()); }
  const auto lifted = liftedLines(rig, *source.set, base.mesh->mesh);
  const furrow::mesh::SurfaceProjector projector(other.mesh);
  furrow::mesh::SurfaceStrokeOptions options;
  if (a.max_distance) options.max_distance = *a.max_distance;
  auto reflect = [axis](Eigen::Vector3d p) {
    p[axis] = -p[axis];
    return p;
  };
  // --align-centers: the reflected base mesh's bounding-box centre moved onto the other mesh's.
  const Eigen::Vector3d shift =
      a.align_centers ? Eigen::Vector3d(boxCentre(other.mesh) - reflect(boxCentre(base.mesh->mesh))) : Eigen::Vector3d::Zero();

  Json& records = rig.lineRecords();
  std::vector<double> distances;
  for (size_t i = 0; i < records.size(); ++i) {
    furrow::mesh::SurfaceStroke stroke{records[i].value("name", ""), lifted[i]};
    for (auto& p : stroke.points) p = reflect(p) + shift;
    furrow::mesh::StrokeOnSurface mapped;
    try {
      mapped = projector.map(stroke, static_cast<int>(i), options);
    } catch (const std::invalid_argument& e) { throw UsageError(a.to + ": the mirrored line: " + e.what()); }
    distances.push_back(mapped.max_distance);
    records[i]["points"] = uvPoints(mapped);
    for (const auto& field : furrow::region::kLineFields) {  // names: the line's and its joints'
      const char* key = field.key;
      if (field.type == furrow::region::LineFieldType::String && records[i].contains(key) && records[i][key].is_string())
        records[i][key] = renamed(records[i][key].get<std::string>(), rules);
    }
  }
  // The mirrored rig reads the other mesh, named relative to the output's folder.
  Json& source_node = rig.doc["nodes"];
  for (auto& node : source_node)
    if (node.value("name", "") == base.source_node) {
      std::error_code ec;
      // Lexically, so a folder reached through a symbolic link stays as the user named it.
      const fs::path to = fs::absolute(a.to).lexically_normal();
      const fs::path relative = to.lexically_relative(folderOf(a.out).lexically_normal());
      node["values"]["file"] = relative.empty() ? to.string() : relative.string();
    }
  const EvaluatedLines check = evaluateLines(rigText(rig.doc), a.out, rig.lines_name);
  writeRig(rig.doc, a.out);
  std::cout << "mirrored " << records.size() << " line(s) across " << a.plane << " = 0"
            << (a.align_centers ? " (moved by (" + formatLength(shift.x()) + ", " + formatLength(shift.y()) + ", " +
                                      formatLength(shift.z()) + ") to align the meshes' centres)"
                                : std::string())
            << " onto " << a.to << ", wrote " << a.out << ":\n";
  for (size_t i = 0; i < records.size(); ++i)
    std::cout << "  " << records[i].value("name", "") << ": " << records[i]["points"].size()
              << " points, max distance of the reflected points to the surface " << formatLength(distances[i]) << "\n";
}

// ---- command line ---------------------------------------------------------------------------

// Runs `body`, turning the library's bad-input exceptions into UsageError (exit code 2).
template <class F>
void asUsage(const char* what, F&& body) {
  try {
    body();
  } catch (const UsageError&) { throw; } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(what) + ": " + e.what());
  } catch (const furrow::graph::GraphError& e) {
    throw UsageError(std::string(what) + ": " + e.what());
  } catch (const furrow::graph::ComputeError& e) { throw UsageError(std::string(what) + ": " + e.what()); }
}

void addAdd(CLI::App& lines) {
  using furrow::cli::decimalNumber;
  auto a = std::make_shared<AddArgs>();
  CLI::App* cmd = lines.add_subcommand("add", "Add lines drawn on the surface (3-D polylines) to a rig");
  cmd->add_option("rig", a->rig, "Rig JSON with one wrinkleLines node whose mesh input is connected")->required();
  cmd->add_option("--from-obj", a->from_obj, "OBJ polylines: 'v' vertices and 'l' elements, model space of the base mesh");
  cmd->add_option("--from-json", a->from_json,
                  "JSON [{\"name\", \"points\": [[x, y, z], ...], \"a0\"?, \"h0\"?, \"joint\"?, \"parentJoint\"?}]");
  cmd->add_option("--a0", a->a0, "Half-width, model units (default: 1/200 of the base mesh's bounding-box diagonal)")
      ->check(decimalNumber());
  cmd->add_option("--h0", a->h0, "Rest depth, model units (default: 0.4 a0)")->check(decimalNumber());
  cmd->add_option("--joint", a->joint, "Driving joint of every new line (default: none)");
  cmd->add_option("--parent-joint", a->parent_joint,
                  "The joint the new lines' joint bends against (default: its parent in the skeleton; the sample hand's is flat, "
                  "so give one)");
  cmd->add_option("--name-prefix", a->prefix, "Prefix of the new lines' names");
  cmd->add_option(
         "--max-distance", a->max_distance,
         "Largest distance of a stroke point from the surface, model units (default: 1/100 of the mesh's bounding-box diagonal)")
      ->check(decimalNumber());
  cmd->add_option("--out", a->out, "Write the edited rig here instead of over RIG.json");
  cmd->callback([a] { asUsage("lines add", [&] { runAdd(*a); }); });
}

void addListRemove(CLI::App& lines) {
  auto rig = std::make_shared<std::string>();
  CLI::App* list = lines.add_subcommand("list", "List a rig's wrinkle lines");
  list->add_option("rig", *rig, "Rig JSON")->required();
  list->callback([rig] { asUsage("lines list", [&] { runList(*rig); }); });

  auto args = std::make_shared<std::vector<std::string>>(3);
  CLI::App* remove = lines.add_subcommand("remove", "Remove a wrinkle line from a rig");
  remove->add_option("rig", (*args)[0], "Rig JSON")->required();
  remove->add_option("name", (*args)[1], "Name of the line")->required();
  remove->add_option("--out", (*args)[2], "Write the edited rig here instead of over RIG.json");
  remove->callback([args] { asUsage("lines remove", [&] { runRemove((*args)[0], (*args)[1], (*args)[2]); }); });
}

void addMirror(CLI::App& lines) {
  using furrow::cli::decimalNumber;
  auto a = std::make_shared<MirrorArgs>();
  CLI::App* cmd = lines.add_subcommand("mirror", "Mirror a rig's lines onto another mesh (e.g. the other hand)");
  cmd->add_option("rig", a->rig, "Rig JSON")->required();
  cmd->add_option("--plane", a->plane, "Mirror plane through the origin of model space: x, y or z (x = 0, ...)")->required();
  cmd->add_option("--to", a->to, "The other mesh (.glb, .gltf, .obj), in the mirrored model space")->required();
  cmd->add_option("--out", a->out, "The mirrored rig: RIG.json with the other mesh and the mirrored lines")->required();
  cmd->add_flag(
      "--align-centers", a->align_centers,
      "After reflecting, move the lines by the offset between the reflected base mesh's bounding-box centre and the other "
      "mesh's (the WebXR hands are mirror images up to such an offset, 2 mm)");
  cmd->add_option("--rename", a->renames, "FROM=TO, applied to line and joint names (repeatable; e.g. l_=r_)");
  cmd->add_option("--max-distance", a->max_distance,
                  "Largest distance of a reflected point from the other surface, model units (default: 1/100 of its bounding-box "
                  "diagonal)")
      ->check(decimalNumber());
  cmd->callback([a] { asUsage("lines mirror", [&] { runMirror(*a); }); });
}

}  // namespace

void addLinesCommand(CLI::App& app) {
  CLI::App* lines = app.add_subcommand("lines", "Draw wrinkle lines on the surface: add, list, remove, mirror");
  lines->require_subcommand(1);
  addAdd(*lines);
  addListRemove(*lines);
  addMirror(*lines);
}

FURROW_CLI_COMMAND(addLinesCommand)
