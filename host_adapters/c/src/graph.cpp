// Graph lifetime, rig files, editing, introspection, context and evaluation.
#include "c_api_internal.h"

#include <furrow/graph/atomic_file.h>
#include <furrow/graph/serialization.h>
#include <furrow/nodes/builtin.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace furrow;
using namespace furrow::capi;

namespace {

FurrowGraph* wrap(std::unique_ptr<graph::Graph> graph) {
  auto handle = std::make_unique<FurrowGraph>();
  handle->graph = std::move(graph);
  return handle.release();
}

const char* keep(FurrowGraph* graph, std::string text) {
  graph->text = std::move(text);
  return graph->text.c_str();
}

}  // namespace

extern "C" {

FurrowStatus furrow_graph_create(FurrowGraph** graph) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    requireArgument(graph, "graph");
    *graph = wrap(std::make_unique<graph::Graph>(nodes::builtinRegistry()));
  });
}

FurrowStatus furrow_graph_load_rig(const char* path, FurrowGraph** graph) {
  return guard(FURROW_ERROR_RIG_LOAD, [&] {
    requireArgument(path, "path");
    requireArgument(graph, "graph");
    std::error_code ignored;
    if (!std::filesystem::is_regular_file(path, ignored)) { fail(FURROW_ERROR_FILE, std::string(path) + ": rig file not found"); }
    *graph = wrap(graph::loadRig(path, nodes::builtinRegistry()));
  });
}

FurrowStatus furrow_graph_load_rig_text(const char* text, const char* source_name, const char* base_directory,
                                        FurrowGraph** graph) {
  return guard(FURROW_ERROR_RIG_LOAD, [&] {
    requireArgument(text, "text");
    requireArgument(graph, "graph");
    const std::filesystem::path base = base_directory ? std::filesystem::path(base_directory) : std::filesystem::current_path();
    *graph = wrap(graph::loadRigText(text, source_name ? source_name : "rig", base, nodes::builtinRegistry()));
  });
}

void furrow_graph_destroy(FurrowGraph* graph) { delete graph; }

FurrowStatus furrow_graph_save_rig_text(FurrowGraph* graph, const char** text) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(text, "text");
    *text = keep(graph, graph::saveRigText(g));
  });
}

FurrowStatus furrow_graph_save_rig(FurrowGraph* graph, const char* path) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(path, "path");
    const std::string text = graph::saveRigText(g);
    try {
      graph::writeFileAtomically(path, text);  // never a half-written rig
    } catch (const graph::FileError& e) { fail(FURROW_ERROR_FILE, e.what()); }
  });
}

FurrowStatus furrow_graph_add_node(FurrowGraph* graph, const char* type, const char* name) {
  return guard(FURROW_ERROR_INVALID_EDIT, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(type, "type");
    requireArgument(name, "name");
    if (!g.registry().find(type)) {
      std::string known;
      for (const auto& t : g.registry().typeNames()) known += (known.empty() ? "" : ", ") + t;
      fail(FURROW_ERROR_UNKNOWN_NODE_TYPE,
           std::string("cannot add node '") + name + "': unknown node type '" + type + "'; known types: " + known);
    }
    g.addNode(type, name);
  });
}

FurrowStatus furrow_graph_remove_node(FurrowGraph* graph, const char* name) {
  return guard(FURROW_ERROR_INVALID_EDIT, [&] {
    graph::Graph& g = graphOf(graph);
    requireNode(g, name);
    g.removeNode(name);
  });
}

FurrowStatus furrow_graph_connect(FurrowGraph* graph, const char* source, const char* destination) {
  return guard(FURROW_ERROR_INVALID_EDIT, [&] {
    graph::Graph& g = graphOf(graph);
    const ResolvedPlug from = resolvePlug(g, source);
    const ResolvedPlug to = resolvePlug(g, destination);
    g.connect(from.address, to.address);
  });
}

FurrowStatus furrow_graph_disconnect(FurrowGraph* graph, const char* destination) {
  return guard(FURROW_ERROR_INVALID_EDIT, [&] {
    graph::Graph& g = graphOf(graph);
    g.disconnect(resolvePlug(g, destination).address);
  });
}

FurrowStatus furrow_graph_source_of(FurrowGraph* graph, const char* input, const char** source) {
  return guard(FURROW_ERROR_INVALID_ARGUMENT, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(source, "source");
    *source = keep(graph, g.sourceOf(resolvePlug(g, input).address).value_or(""));
  });
}

FurrowStatus furrow_graph_reset_value(FurrowGraph* graph, const char* input) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    g.resetValue(resolvePlug(g, input).address);
  });
}

FurrowStatus furrow_graph_node_count(FurrowGraph* graph, size_t* count) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(count, "count");
    *count = g.nodeNames().size();
  });
}

FurrowStatus furrow_graph_node_name(FurrowGraph* graph, size_t index, const char** name) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(name, "name");
    std::vector<std::string> names = g.nodeNames();
    if (index >= names.size()) {
      fail(FURROW_ERROR_INVALID_ARGUMENT,
           "node index " + std::to_string(index) + " out of range: the graph has " + std::to_string(names.size()) + " nodes");
    }
    *name = keep(graph, std::move(names[index]));
  });
}

FurrowStatus furrow_graph_node_type(FurrowGraph* graph, const char* node, const char** type) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(type, "type");
    requireNode(g, node);
    *type = g.nodeType(node).name().c_str();
  });
}

FurrowStatus furrow_graph_plug_info(FurrowGraph* graph, const char* plug, FurrowPlugInfo* info) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(info, "info");
    fillPlugInfo(*resolvePlug(g, plug).spec, *info);
  });
}

FurrowStatus furrow_graph_set_context(FurrowGraph* graph, double time_seconds, double frame, double fps) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    if (!std::isfinite(time_seconds) || !std::isfinite(frame) || !std::isfinite(fps) || !(fps > 0.0)) {
      fail(FURROW_ERROR_INVALID_VALUE, "evaluation context refused: time " + std::to_string(time_seconds) + ", frame " +
                                           std::to_string(frame) + ", fps " + std::to_string(fps) + " (all finite, fps > 0)");
    }
    g.setContext(graph::EvaluationContext{time_seconds, frame, fps});
  });
}

FurrowStatus furrow_graph_get_context(FurrowGraph* graph, double* time_seconds, double* frame, double* fps) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    const graph::EvaluationContext& context = graphOf(graph).context();
    if (time_seconds) *time_seconds = context.time;
    if (frame) *frame = context.frame;
    if (fps) *fps = context.fps;
  });
}

FurrowStatus furrow_graph_evaluate(FurrowGraph* graph, const char* plug) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    g.value(resolvePlug(g, plug).address);
  });
}

FurrowStatus furrow_graph_node_error(FurrowGraph* graph, const char* node, const char** message) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(message, "message");
    requireNode(g, node);
    *message = keep(graph, g.nodeError(node));
  });
}

FurrowStatus furrow_graph_node_warning_count(FurrowGraph* graph, const char* node, size_t* count) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(count, "count");
    requireNode(g, node);
    *count = g.nodeWarnings(node).size();
  });
}

FurrowStatus furrow_graph_node_warning(FurrowGraph* graph, const char* node, size_t index, const char** message) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(message, "message");
    requireNode(g, node);
    std::vector<std::string> warnings = g.nodeWarnings(node);
    if (index >= warnings.size()) {
      fail(FURROW_ERROR_INVALID_ARGUMENT, "warning index " + std::to_string(index) + " out of range: node '" + node + "' has " +
                                              std::to_string(warnings.size()) + " warnings");
    }
    *message = keep(graph, std::move(warnings[index]));
  });
}

}  // extern "C"
