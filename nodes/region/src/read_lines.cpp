#include "furrow/region/read_lines.h"

#include "furrow/region/line_fields.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace furrow::region {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw LineError(where + ": " + what); }

double number(const json& j, const std::string& where) {
  if (!j.is_number()) fail(where, "must be a number");
  return j.get<double>();
}

Eigen::Vector2d uv(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) fail(where, "must be [u, v] with two numbers");
  return {j[0].get<double>(), j[1].get<double>()};
}

UvChart parseChart(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "must be an object");
  UvChart chart;
  if (j.contains("polygon")) {
    const json& poly = j["polygon"];
    if (!poly.is_array() || poly.size() < 3) fail(where + ".polygon", "needs at least 3 points");
    for (size_t k = 0; k < poly.size(); ++k) chart.polygon.push_back(uv(poly[k], where + ".polygon[" + std::to_string(k) + "]"));
    return chart;
  }
  if (!j.contains("min") || !j.contains("max")) fail(where, "needs \"min\" and \"max\", or \"polygon\"");
  chart.min = uv(j["min"], where + ".min");
  chart.max = uv(j["max"], where + ".max");
  if (!(chart.min.x() < chart.max.x() && chart.min.y() < chart.max.y())) fail(where, "min must be below max");
  return chart;
}

// One field of a line record (`at` names the line) into `line`.
void readField(const LineField& f, const json& j, const std::string& at, WrinkleLine& line) {
  const std::string where = at + "." + f.key;
  switch (f.type) {
    case LineFieldType::String:
      if (!j.is_string()) fail(where, "must be a string");
      line.*f.text = j.get<std::string>();
      break;
    case LineFieldType::UvPoints:
      if (!j.is_array()) fail(where, "must be an array of [u, v]");
      for (size_t k = 0; k < j.size(); ++k) (line.*f.points).push_back(uv(j[k], at + " point " + std::to_string(k)));
      break;
    case LineFieldType::Number:
      if (f.optional_number) line.*f.optional_number = number(j, where);
      else line.*f.number = number(j, where);
      break;
  }
}

}  // namespace

void parseLinesBlock(const json& block, const std::string& where, LinesDocument& doc, bool& chart_seen) {
  if (!block.is_object() || !block.contains("lines")) fail(where, "needs a \"lines\" array");
  const json& arr = block["lines"];
  if (!arr.is_array()) fail(where + ".lines", "must be an array");
  // Block-level defaults of the lines' fields (a lines file's "sigma").
  std::map<std::string, double> inherited;
  for (const LineField& f : kLineFields)
    if (f.block_default && block.contains(f.key)) inherited[f.key] = number(block[f.key], where + "." + f.key);
  if (block.contains("chart")) {
    UvChart c = parseChart(block["chart"], where + ".chart");
    if (chart_seen) fail(where + ".chart", "a second chart is not supported");
    doc.chart = std::move(c);
    chart_seen = true;
  }
  const LineField& name = kLineFields[0];  // read first: messages name the line
  for (size_t i = 0; i < arr.size(); ++i) {
    const json& j = arr[i];
    std::string at = where + ".lines[" + std::to_string(i) + "]";
    if (!j.is_object()) fail(at, "must be an object");
    WrinkleLine line;
    if (j.contains(name.key)) {
      readField(name, j[name.key], at, line);
      at += " (\"" + line.name + "\")";
    }
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!findLineField(it.key())) fail(at, "unknown key \"" + it.key() + "\"");
    for (const LineField& f : kLineFields)
      if (f.required && !j.contains(f.key)) fail(at, std::string("missing \"") + f.key + "\"");
    for (const LineField& f : kLineFields) {
      if (&f == &name) continue;
      if (j.contains(f.key)) readField(f, j[f.key], at, line);
      else if (const auto it = inherited.find(f.key); it != inherited.end()) line.*f.number = it->second;
    }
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
    throw LineError(path + ": " + std::to_string(bytes) + " bytes, over the limit of " + std::to_string(kMaxLinesFileBytes) +
                    " bytes for a lines file");
  std::ifstream in(path);
  if (!in) throw LineError(path + ": cannot open");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) { throw LineError(path + ": invalid JSON: " + e.what()); }
  return doc;
}

LinesDocument readLinesFile(const std::string& path) { return parseLinesJson(readLinesFileJson(path), path); }

}  // namespace furrow::region
