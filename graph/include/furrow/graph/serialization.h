#pragma once
// Rig files: a graph's authored state as JSON.
//
//     {"format": 1,
//      "nodes": [{"type": "add", "typeVersion": 1, "name": "sum", "values": {"a": 2.0}}, ...],
//      "connections": [{"from": "sum.out", "to": "scale.x"}, ...]}
//
// Only inputs whose authored value differs from the default are written, with keys in name
// order; nodes in the order they were added; connections in destination order. Numbers are
// written in their shortest round-trip form, so save -> load -> save gives identical text.
// Path plugs keep the text as authored; computes resolve it against the rig file's folder.
//
// Loading checks everything and reports every problem at once (RigLoadError::problems), each
// with its location: malformed JSON (line and column), wrong format, unknown node type, newer
// type version than registered, unknown plug, value of the wrong type or out of range,
// duplicate node name, bad connection (unknown plug, type mismatch, cycle), a typeVersion
// outside [1, INT_MAX] (never wrapped), an integer that does not fit Int, a number out of double
// range (named by its JSON path: "nodes[1] 'lines': values.lines[0] 'palm': a0"); loadRig: a directory, a file
// over 256 MiB. A rig with any
// problem gives no graph at all: nothing is half-loaded. A node saved with an older type
// version is passed through the type's migration first.
#include "furrow/graph/graph.h"

#include <filesystem>
#include <memory>
#include <string>

namespace furrow::graph {

inline constexpr int kRigFormat = 1;

// Loads a rig file; the graph's base directory is the file's folder.
std::unique_ptr<Graph> loadRig(const std::filesystem::path& file, const Registry& registry = Registry::global());
// Loads rig text; `sourceName` prefixes every problem ("rig.json: nodes[2] ...").
std::unique_ptr<Graph> loadRigText(const std::string& text, const std::string& sourceName,
                                   const std::filesystem::path& baseDirectory, const Registry& registry = Registry::global());

// The rig as JSON / as text (2-space indented, newline-terminated). Throws GraphError if an
// input holds an object set by a host, which has no JSON form.
Json rigToJson(const Graph& graph);
std::string saveRigText(const Graph& graph);
// Writes the rig text atomically (atomic_file.h: a temporary beside the file, renamed onto it),
// so a failure never leaves a half-written rig. GraphError naming the file and the reason.
void saveRig(const Graph& graph, const std::filesystem::path& file);

}  // namespace furrow::graph
