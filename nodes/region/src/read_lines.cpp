#include "furrow/region/read_lines.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace furrow::region {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw LineError(where + ": " + what);
}

double number(const json& j, const std::string& where) {
  if (!j.is_number()) fail(where, "must be a number");
  return j.get<double>();
}

Eigen::Vector2d uv(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    fail(where, "must be [u, v] with two numbers");
  return {j[0].get<double>(), j[1].get<double>()};
}

UvChart parseChart(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "must be an object");
  UvChart chart;
  if (j.contains("polygon")) {
    const json& poly = j["polygon"];
    if (!poly.is_array() || poly.size() < 3) fail(where + ".polygon", "needs at least 3 points");
    for (size_t k = 0; k < poly.size(); ++k)
      chart.polygon.push_back(uv(poly[k], where + ".polygon[" + std::to_string(k) + "]"));
    return chart;
  }
  if (!j.contains("min") || !j.contains("max")) fail(where, "needs \"min\" and \"max\", or \"polygon\"");
  chart.min = uv(j["min"], where + ".min");
  chart.max = uv(j["max"], where + ".max");
  if (!(chart.min.x() < chart.max.x() && chart.min.y() < chart.max.y())) fail(where, "min must be below max");
  return chart;
}

}  // namespace

void parseLinesBlock(const json& block, const std::string& where, LinesDocument& doc, bool& chart_seen) {
  if (!block.is_object() || !block.contains("lines")) fail(where, "needs a \"lines\" array");
  const json& arr = block["lines"];
  if (!arr.is_array()) fail(where + ".lines", "must be an array");
  double sigma = 1.0;
  if (block.contains("sigma")) sigma = number(block["sigma"], where + ".sigma");
  if (block.contains("chart")) {
    UvChart c = parseChart(block["chart"], where + ".chart");
    if (chart_seen) fail(where + ".chart", "a second chart is not supported");
    doc.chart = std::move(c);
    chart_seen = true;
  }
  static const std::set<std::string> known{"name", "points", "a0", "h0", "reach", "taper", "joint", "parentJoint", "gain", "depthLimit", "sigma"};
  for (size_t i = 0; i < arr.size(); ++i) {
    const json& j = arr[i];
    std::string at = where + ".lines[" + std::to_string(i) + "]";
    if (!j.is_object()) fail(at, "must be an object");
    WrinkleLine line;
    if (j.contains("name")) {
      if (!j["name"].is_string()) fail(at + ".name", "must be a string");
      line.name = j["name"].get<std::string>();
      at += " (\"" + line.name + "\")";
    }
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!known.count(it.key())) fail(at, "unknown key \"" + it.key() + "\"");
    for (const char* req : {"name", "points", "a0", "h0"})
      if (!j.contains(req)) fail(at, std::string("missing \"") + req + "\"");
    const json& pts = j["points"];
    if (!pts.is_array()) fail(at + ".points", "must be an array of [u, v]");
    for (size_t k = 0; k < pts.size(); ++k) line.points.push_back(uv(pts[k], at + " point " + std::to_string(k)));
    line.a0 = number(j["a0"], at + ".a0");
    line.h0 = number(j["h0"], at + ".h0");
    if (j.contains("reach")) line.reach = number(j["reach"], at + ".reach");
    if (j.contains("taper")) line.taper = number(j["taper"], at + ".taper");
    line.sigma = j.contains("sigma") ? number(j["sigma"], at + ".sigma") : sigma;
    if (j.contains("joint")) {
      if (!j["joint"].is_string()) fail(at + ".joint", "must be a string");
      line.joint = j["joint"].get<std::string>();
    }
    if (j.contains("parentJoint")) {
      if (!j["parentJoint"].is_string()) fail(at + ".parentJoint", "must be a string");
      line.parentJoint = j["parentJoint"].get<std::string>();
    }
    if (j.contains("gain")) line.gain = number(j["gain"], at + ".gain");
    if (j.contains("depthLimit")) line.depthLimit = number(j["depthLimit"], at + ".depthLimit");
    doc.lines.push_back(std::move(line));
  }
}

LinesDocument parseLinesJson(const json& doc, const std::string& source) {
  LinesDocument out;
  bool chart_seen = false;
  if (!doc.is_object()) fail(source, "must be a JSON object");
  // A lines file: its top-level keys are a closed set (a typo such as "sigmaa" would otherwise
  // silently fall back to the default). Blocks inside a rig node's values hold other plugs too.
  static const std::set<std::string> top_level{"lines", "sigma", "chart"};
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (!top_level.count(it.key()))
      fail(source, "unknown top-level key \"" + it.key() + "\" (expected \"lines\", \"sigma\", \"chart\")");
  parseLinesBlock(doc, source, out, chart_seen);
  return out;
}

json readLinesFileJson(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw LineError(path + ": is a directory, not a lines file");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxLinesFileBytes)
    throw LineError(path + ": " + std::to_string(bytes) + " bytes, over the limit of " +
                    std::to_string(kMaxLinesFileBytes) + " bytes for a lines file");
  std::ifstream in(path);
  if (!in) throw LineError(path + ": cannot open");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw LineError(path + ": invalid JSON: " + e.what());
  }
  return doc;
}

LinesDocument readLinesFile(const std::string& path) { return parseLinesJson(readLinesFileJson(path), path); }

}  // namespace furrow::region
