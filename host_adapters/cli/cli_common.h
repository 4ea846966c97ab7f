#pragma once
// What every rig-reading subcommand shares: the registry (builtins + plugins from
// FURROW_PLUGIN_PATH) and rig loading with its problems printed.
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/types.h>
#include <furrow/region/region_io.h>

#include <memory>
#include <string>
#include <vector>

namespace furrow::cli {

// The builtin node types plus the plugins found on FURROW_PLUGIN_PATH (failures are printed
// to stderr as warnings, once).
graph::Registry& registry();

// Loads a rig; on failure prints every problem to stderr and throws a std::runtime_error
// summarising how many there were.
std::unique_ptr<graph::Graph> loadRigOrReport(const std::string& file);

// The outputs `validate` and `info --evaluate` pull, as "node.plug" in node order: every output
// that something reads (a connection), and every output of a node none of whose outputs is read
// (the rig's results, e.g. the skin's mesh). An unread output of a node whose other outputs are
// read (an OBJ mesh source's skeleton, when only its mesh is connected) is not pulled: nothing
// needs it, and a mesh without skin has no skeleton to give.
std::vector<std::string> outputsToEvaluate(const graph::Graph& graph);

// The names of the graph's nodes of `type` (a registered type name), in node order.
std::vector<std::string> nodesOfType(const graph::Graph& graph, const std::string& type);

// The graph's one node of `type`, for commands that find the nodes they read by type rather than
// by the sample rig's names. UsageError naming `rigFile` and the type when the rig has none of
// that type, or several (which one is meant would be ambiguous).
std::string onlyNodeOfType(const graph::Graph& graph, const std::string& type, const std::string& rigFile);

// The skin nodes whose posed mesh is the rig's output: all of them when there is at most one, else
// those whose `mesh` no other node reads (the strain rig also skins the base mesh, for its
// strainDriver); all of them again if every one is read.
std::vector<std::string> finalSkinNodes(const graph::Graph& graph);

// "a, b, c".
std::string joinedNames(const std::vector<std::string>& names);

// A mesh's UV triangles, for drawing under a region picture.
region::UvLayout uvLayoutOf(const mesh::TriangleMesh& mesh);

}  // namespace furrow::cli
