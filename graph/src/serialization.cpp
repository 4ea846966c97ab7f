#include "furrow/graph/serialization.h"

#include "furrow/graph/atomic_file.h"

#include <functional>
#include <optional>

#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace furrow::graph {
namespace {

std::string lineAndColumn(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// Where the parser is while it reads a document ("nodes[2] 'lines': values.a0"), so an error the
// parser raises itself (a number out of double range) names the node and plug it belongs to. An
// object's "name" is shown once it has been read (rig nodes give it before their values).
class JsonPathTracker {
 public:
  bool operator()(int, Json::parse_event_t event, Json& parsed) {
    using E = Json::parse_event_t;
    if (event == E::object_start || event == E::array_start) {
      frames_.push_back({event == E::array_start, "", "", 0});
    } else if (event == E::key && !frames_.empty()) {
      frames_.back().key = parsed.get<std::string>();
    } else if (event == E::object_end || event == E::array_end) {
      if (!frames_.empty()) frames_.pop_back();
      nextElement();
    } else if (event == E::value) {
      if (!frames_.empty() && !frames_.back().array && frames_.back().key == "name" && parsed.is_string())
        frames_.back().name = parsed.get<std::string>();
      nextElement();
    }
    return true;
  }
  std::string path() const {
    std::string out;
    for (const auto& f : frames_) {
      if (f.array) {
        out += "[" + std::to_string(f.index) + "]";
        continue;
      }
      if (!f.name.empty()) out += " '" + f.name + "':";
      if (f.key.empty()) continue;
      out += out.empty() ? "" : (out.back() == ':' ? " " : ".");
      out += f.key;
    }
    return out;
  }

 private:
  void nextElement() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  struct Frame {
    bool array;
    std::string key, name;
    size_t index;
  };
  std::vector<Frame> frames_;
};

// Every integer inside `json` fits Int (nlohmann keeps integers above INT64_MAX as unsigned,
// which get<Int>() would wrap); the first one that does not is returned as text.
std::optional<std::string> integerOutOfRange(const Json& json) {
  if (json.is_number_unsigned() && json.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<Int>::max()))
    return json.dump();
  if (json.is_structured())
    for (const auto& element : json)
      if (auto bad = integerOutOfRange(element)) return bad;
  return std::nullopt;
}

class Loader {
 public:
  Loader(const std::string& source, const Registry& registry) : source_(source), registry_(registry) {}

  std::unique_ptr<Graph> load(const std::string& text, const std::filesystem::path& baseDirectory) {
    Json rig;
    JsonPathTracker tracker;
    try {
      rig = Json::parse(text, std::ref(tracker));
    } catch (const Json::parse_error& e) {
      problem(lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0) + ": malformed JSON: " + e.what());
      throw RigLoadError(problems_);
    } catch (const Json::exception& e) {  // a number out of double range (1e400)
      const std::string at = tracker.path();
      problem((at.empty() ? "" : at + ": ") + "number out of range: " + e.what());
      throw RigLoadError(problems_);
    }
    auto graph = std::make_unique<Graph>(registry_);
    graph->setBaseDirectory(baseDirectory);
    if (!rig.is_object()) {
      problem("the rig must be a JSON object with \"format\", \"nodes\" and \"connections\"");
      throw RigLoadError(problems_);
    }
    for (const auto& [key, value] : rig.items()) {
      if (key != "format" && key != "nodes" && key != "connections") { problem("unknown top-level key \"" + key + "\""); }
    }
    if (!rig.contains("format") || rig["format"] != kRigFormat) {
      problem("\"format\" must be " + std::to_string(kRigFormat) + ", found " +
              (rig.contains("format") ? rig["format"].dump() : "nothing"));
    }
    loadNodes(rig, *graph);
    loadConnections(rig, *graph);
    if (!problems_.empty()) throw RigLoadError(problems_);
    return graph;
  }

 private:
  void problem(const std::string& text) { problems_.push_back(source_ + ": " + text); }

  void loadNodes(const Json& rig, Graph& graph) {
    if (!rig.contains("nodes")) return;
    const Json& nodes = rig["nodes"];
    if (!nodes.is_array()) {
      problem("\"nodes\" must be an array");
      return;
    }
    for (size_t i = 0; i < nodes.size(); ++i) loadNode(nodes[i], "nodes[" + std::to_string(i) + "]", graph);
  }

  void loadNode(const Json& entry, std::string where, Graph& graph) {
    if (!entry.is_object()) return problem(where + ": must be an object");
    for (const auto& [key, value] : entry.items()) {
      if (key != "type" && key != "typeVersion" && key != "name" && key != "values") {
        problem(where + ": unknown key \"" + key + "\"");
      }
    }
    if (!entry.contains("name") || !entry["name"].is_string()) return problem(where + ": needs a \"name\" string");
    const std::string name = entry["name"];
    where += " '" + name + "'";
    if (!entry.contains("type") || !entry["type"].is_string()) return problem(where + ": needs a \"type\" string");
    const std::string typeName = entry["type"];
    const NodeType* type = registry_.find(typeName);
    if (!type) {
      try {
        registry_.require(typeName);
      } catch (const GraphError& e) { problem(where + ": " + e.what()); }
      return;
    }
    int version = type->version();
    if (entry.contains("typeVersion")) {
      const Json& v = entry["typeVersion"];
      if (!v.is_number_integer()) return problem(where + ": \"typeVersion\" must be an integer");
      // Compared before narrowing: 4294967297 must not wrap to 1.
      if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                                 : (v.get<std::int64_t>() > std::numeric_limits<int>::max() || v.get<std::int64_t>() < 1))
        return problem(where + ": \"typeVersion\" " + v.dump() + " is out of range (node type '" + typeName + "' has version " +
                       std::to_string(type->version()) + ")");
      version = v.get<int>();
    }
    if (version > type->version()) {
      return problem(where + ": saved by version " + std::to_string(version) + " of node type '" + typeName +
                     "', this SDK has version " + std::to_string(type->version()));
    }
    if (version < 1) return problem(where + ": \"typeVersion\" must be >= 1");
    Json values = entry.value("values", Json::object());
    if (!values.is_object()) return problem(where + ": \"values\" must be an object");
    if (version < type->version() && type->migration()) {
      try {
        type->migration()(version, values);
      } catch (const std::exception& e) {
        return problem(where + ": migration from version " + std::to_string(version) + " failed: " + e.what());
      }
    }
    try {
      graph.addNode(typeName, name);
    } catch (const GraphError& e) { return problem(where + ": " + e.what()); }
    for (const auto& [plugName, json] : values.items()) {
      const int plug = type->findPlug(plugName);
      if (plug < 0) {
        problem(where + ": unknown plug '" + plugName + "' on node type '" + typeName + "'");
        continue;
      }
      const PlugSpec& spec = type->plugs()[plug];
      if (spec.direction == Direction::Out) {
        problem(where + ": plug '" + plugName + "' is an output; it cannot be given a value");
        continue;
      }
      if (spec.type == ValueType::Int || spec.type == ValueType::IntArray)
        if (auto bad = integerOutOfRange(json)) {
          problem(where + ": plug '" + plugName + "': " + *bad + " does not fit a 64-bit integer");
          continue;
        }
      try {
        graph.setValue(name + "." + plugName, valueFromJson(json, spec.type));
      } catch (const GraphError& e) {
        problem(where + ": plug '" + plugName + "': " + e.what());
      } catch (const Json::exception& e) {  // a conversion the value reader did not anticipate
        problem(where + ": plug '" + plugName + "': " + e.what());
      }
    }
  }

  void loadConnections(const Json& rig, Graph& graph) {
    if (!rig.contains("connections")) return;
    const Json& connections = rig["connections"];
    if (!connections.is_array()) return problem("\"connections\" must be an array");
    for (size_t i = 0; i < connections.size(); ++i) {
      const std::string where = "connections[" + std::to_string(i) + "]";
      const Json& c = connections[i];
      if (!c.is_object() || !c.contains("from") || !c.contains("to") || !c["from"].is_string() || !c["to"].is_string() ||
          c.size() != 2) {
        problem(where + ": must be {\"from\": \"node.plug\", \"to\": \"node.plug\"}");
        continue;
      }
      try {
        graph.connect(c["from"], c["to"]);
      } catch (const GraphError& e) { problem(where + ": " + e.what()); }
    }
  }

  std::string source_;
  const Registry& registry_;
  std::vector<std::string> problems_;
};

}  // namespace

std::unique_ptr<Graph> loadRigText(const std::string& text, const std::string& sourceName,
                                   const std::filesystem::path& baseDirectory, const Registry& registry) {
  return Loader(sourceName, registry).load(text, baseDirectory);
}

std::unique_ptr<Graph> loadRig(const std::filesystem::path& file, const Registry& registry) {
  // The whole file is parsed in memory: 256 MiB is far beyond any rig (the sample is 12 kB; a
  // 100,000-point line about 4 MB) and bounds what a wrong file can cost.
  constexpr std::uintmax_t kMaxRigFileBytes = std::uintmax_t{256} << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw RigLoadError({file.string() + ": is a directory, not a rig file"});
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxRigFileBytes)
    throw RigLoadError({file.string() + ": is " + std::to_string(size) + " bytes; rig files are limited to " +
                        std::to_string(kMaxRigFileBytes) + " bytes"});
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RigLoadError({file.string() + ": cannot open the rig file"});
  std::stringstream text;
  text << in.rdbuf();
  return loadRigText(text.str(), file.string(), std::filesystem::absolute(file).parent_path(), registry);
}

Json rigToJson(const Graph& graph) {
  Json nodes = Json::array();
  for (const auto& name : graph.nodeNames()) {
    const NodeType& type = graph.nodeType(name);
    Json values = Json::object();
    for (const auto& plug : type.plugs()) {
      if (plug.direction == Direction::Out) continue;
      const Value& authored = graph.authoredValue(name + "." + plug.name);
      if (plug.type == ValueType::Object) {
        if (std::get<ObjectPtr>(authored)) {
          throw GraphError("node '" + name + "' plug '" + plug.name +
                           "' holds an object set by a host; objects cannot be saved in a rig");
        }
        continue;
      }
      if (!valuesEqual(authored, plug.defaultValue)) values[plug.name] = valueToJson(authored);
    }
    Json node = {{"type", type.name()}, {"typeVersion", type.version()}, {"name", name}};
    if (!values.empty()) node["values"] = values;
    nodes.push_back(node);
  }
  Json connections = Json::array();
  for (const auto& c : graph.connections()) connections.push_back({{"from", c.source}, {"to", c.destination}});
  return {{"format", kRigFormat}, {"nodes", nodes}, {"connections", connections}};
}

std::string saveRigText(const Graph& graph) { return rigToJson(graph).dump(2) + "\n"; }

void saveRig(const Graph& graph, const std::filesystem::path& file) {
  const std::string text = saveRigText(graph);
  try {
    writeFileAtomically(file, text);
  } catch (const FileError& e) { throw GraphError(std::string(e.what()) + " (the rig file)"); }
}

}  // namespace furrow::graph
