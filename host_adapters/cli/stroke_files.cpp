#include "stroke_files.h"

#include "cli_inputs.h"
#include "cli_registry.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace furrow::cli {
namespace {

std::string readWholeFile(const std::string& path, const std::string& what) {
  requireInputFile(path, what);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxStrokeFileBytes)
    throw UsageError(path + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxStrokeFileBytes) +
                     " a stroke file may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One `l` element: its vertex indices (0-based) and the file line it is on.
struct ObjElement {
  std::vector<int> vertices;
  int line = 0;
};

struct ObjObject {
  std::string name;
  std::vector<ObjElement> elements;
};

double objNumber(const std::string& token, const std::string& where) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(token, &used);
  } catch (const std::exception&) { used = 0; }
  if (used != token.size() || !std::isfinite(value)) throw UsageError(where + ": '" + token + "' is not a finite number");
  return value;
}

// A `l` corner ("i" or "i/t"): the vertex index, 0-based, checked against the vertices read so far.
int objIndex(const std::string& token, int vertex_count, const std::string& where) {
  const std::string index = token.substr(0, token.find('/'));
  long long value = 0;
  size_t used = 0;
  try {
    value = std::stoll(index, &used);
  } catch (const std::exception&) { used = 0; }
  if (used == 0 || used != index.size()) throw UsageError(where + ": '" + token + "' is not a vertex index");
  const long long resolved = value < 0 ? vertex_count + value : value - 1;
  if (value == 0 || resolved < 0 || resolved >= vertex_count)
    throw UsageError(where + ": vertex index " + index + " names no vertex (" + std::to_string(vertex_count) +
                     " defined before this line)");
  return static_cast<int>(resolved);
}

// Joins an object's elements into polylines at shared end vertices.
std::vector<ObjElement> chainElements(const std::vector<ObjElement>& elements, const std::string& path,
                                      const std::string& object) {
  std::map<int, std::vector<size_t>> ends;  // vertex -> elements ending there
  for (size_t e = 0; e < elements.size(); ++e) {
    ends[elements[e].vertices.front()].push_back(e);
    ends[elements[e].vertices.back()].push_back(e);
  }
  for (const auto& [vertex, at] : ends)
    if (at.size() > 2)
      throw UsageError(path + ":" + std::to_string(elements[at[2]].line) + ": object '" + object +
                       "': " + std::to_string(at.size()) + " line ends meet at vertex " + std::to_string(vertex + 1) +
                       "; a stroke cannot branch");
  std::vector<bool> used(elements.size(), false);
  std::vector<ObjElement> chains;
  auto other = [&](int vertex, size_t e) -> long {
    for (size_t f : ends[vertex])
      if (f != e && !used[f]) return static_cast<long>(f);
    return -1;
  };
  auto append = [&](ObjElement& chain, size_t e, bool reversed) {
    used[e] = true;
    auto vs = elements[e].vertices;
    if (reversed) std::reverse(vs.begin(), vs.end());
    chain.vertices.insert(chain.vertices.end(), vs.begin() + 1, vs.end());
  };
  for (size_t e = 0; e < elements.size(); ++e) {
    if (used[e]) continue;
    ObjElement chain = elements[e];
    used[e] = true;
    for (long next; (next = other(chain.vertices.back(), static_cast<size_t>(-1))) >= 0;)  // grow forward
      append(chain, static_cast<size_t>(next), elements[static_cast<size_t>(next)].vertices.front() != chain.vertices.back());
    for (long prev; (prev = other(chain.vertices.front(), static_cast<size_t>(-1))) >= 0;) {  // and backward
      std::reverse(chain.vertices.begin(), chain.vertices.end());
      append(chain, static_cast<size_t>(prev), elements[static_cast<size_t>(prev)].vertices.front() != chain.vertices.back());
      std::reverse(chain.vertices.begin(), chain.vertices.end());
    }
    if (chain.vertices.size() > 2 && chain.vertices.front() == chain.vertices.back())
      throw UsageError(path + ":" + std::to_string(chain.line) + ": object '" + object +
                       "': the stroke is a closed loop; wrinkle lines are open (delete one edge)");
    chains.push_back(std::move(chain));
  }
  return chains;
}

// Parses `v`, `l`, `o` and `g`; returns the objects in file order with their vertices.
std::vector<ObjObject> parseObj(const std::string& path, std::vector<Eigen::Vector3d>& vertices) {
  std::istringstream in(readWholeFile(path, "--from-obj"));
  std::vector<ObjObject> objects(1);
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream words(text);
    std::string kind, token;
    words >> kind;
    const std::string where = path + ":" + std::to_string(number);
    if (kind == "v") {
      std::vector<double> xyz;
      while (words >> token) xyz.push_back(objNumber(token, where));
      if (xyz.size() < 3 || xyz.size() > 4) throw UsageError(where + ": a vertex needs 3 coordinates (x y z [w])");
      vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (kind == "l") {
      ObjElement element;
      element.line = number;
      while (words >> token) element.vertices.push_back(objIndex(token, static_cast<int>(vertices.size()), where));
      if (element.vertices.size() < 2) throw UsageError(where + ": a line element needs at least 2 vertices");
      objects.back().elements.push_back(std::move(element));
    } else if (kind == "o" || kind == "g") {
      std::string name;
      std::getline(words >> std::ws, name);
      objects.push_back({name, {}});
    }
  }
  return objects;
}

}  // namespace

std::vector<StrokeRecord> readStrokesObj(const std::string& path) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<StrokeRecord> strokes;
  for (const ObjObject& object : parseObj(path, vertices)) {
    const std::string base = object.name.empty() ? "stroke" : object.name;
    const auto chains = chainElements(object.elements, path, base);
    for (size_t c = 0; c < chains.size(); ++c) {
      StrokeRecord r;
      r.name = chains.size() == 1 ? base : base + "-" + std::to_string(c + 1);
      r.origin = path + ":" + std::to_string(chains[c].line);
      for (int v : chains[c].vertices) r.points.push_back(vertices[static_cast<size_t>(v)]);
      strokes.push_back(std::move(r));
    }
  }
  // Unnamed strokes of several objects would share names: number them over the file instead.
  std::map<std::string, int> uses;
  for (const auto& s : strokes) ++uses[s.name];
  for (auto& [name, count] : uses)
    if (count > 1) {
      int k = 0;
      for (auto& s : strokes)
        if (s.name == name) s.name += "-" + std::to_string(++k);
    }
  if (strokes.empty()) throw UsageError(path + ": no line elements ('l'): nothing to add");
  return strokes;
}

namespace {

double jsonNumber(const nlohmann::json& value, const std::string& where) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) throw UsageError(where + " must be a finite number");
  return value.get<double>();
}

StrokeRecord strokeFromJson(const nlohmann::json& item, const std::string& where) {
  if (!item.is_object()) throw UsageError(where + ": must be an object {\"name\", \"points\", ...}");
  StrokeRecord r;
  r.origin = where;
  for (const auto& [key, value] : item.items()) {
    if (key == "name") {
      if (!value.is_string() || value.get<std::string>().empty()) throw UsageError(where + ": name must be a non-empty string");
      r.name = value.get<std::string>();
    } else if (key == "points") {
      if (!value.is_array()) throw UsageError(where + ": points must be an array of [x, y, z]");
      for (size_t k = 0; k < value.size(); ++k) {
        const std::string at = where + ": points[" + std::to_string(k) + "]";
        if (!value[k].is_array() || value[k].size() != 3) throw UsageError(at + " must be [x, y, z]");
        r.points.emplace_back(jsonNumber(value[k][0], at), jsonNumber(value[k][1], at), jsonNumber(value[k][2], at));
      }
    } else if (key == "a0" || key == "h0") {
      (key == "a0" ? r.a0 : r.h0) = jsonNumber(value, where + ": " + key);
    } else if (key == "joint" || key == "parentJoint") {
      if (!value.is_string()) throw UsageError(where + ": " + key + " must be a string");
      (key == "joint" ? r.joint : r.parent_joint) = value.get<std::string>();
    } else {
      throw UsageError(where + ": unknown key '" + key + "' (known: name, points, a0, h0, joint, parentJoint)");
    }
  }
  if (r.name.empty()) throw UsageError(where + ": has no name");
  return r;
}

}  // namespace

std::vector<StrokeRecord> readStrokesJson(const std::string& path) {
  const std::string text = readWholeFile(path, "--from-json");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) { throw UsageError(path + ": not JSON: " + e.what()); }
  if (!doc.is_array()) throw UsageError(path + ": must be a JSON array of strokes [{\"name\", \"points\": [[x, y, z], ...]}]");
  std::vector<StrokeRecord> strokes;
  for (size_t i = 0; i < doc.size(); ++i) {
    const std::string where = path + ": stroke " + std::to_string(i) +
                              (doc[i].is_object() && doc[i].contains("name") && doc[i]["name"].is_string()
                                   ? " '" + doc[i]["name"].get<std::string>() + "'"
                                   : std::string());
    strokes.push_back(strokeFromJson(doc[i], where));
  }
  if (strokes.empty()) throw UsageError(path + ": no strokes: nothing to add");
  return strokes;
}

}  // namespace furrow::cli
