#pragma once
// furrow.Graph, furrow.Node, furrow.Plug and the exception types.
//
// Node and Plug are handles (graph + name): they hold the graph alive and look the node up on
// every use, so a handle to a removed node raises GraphError instead of dangling.
//
// Threading: every call holds the GIL, which serialises access to a graph (graph.h: one thread
// edits and evaluates a graph at a time); separate graphs in separate threads still serialise.
#include <furrow/graph/graph.h>

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace furrow::python {

namespace py = pybind11;

using GraphPtr = std::shared_ptr<graph::Graph>;

// The spec of plug "node.plug" (GraphError naming the node / plug if there is none).
const graph::PlugSpec& plugSpec(const graph::Graph& graph, const std::string& plug);

// {joint: (x, y, z, w)} and optional {joint: (x, y, z)} as the pose node's `joints` Json
// ({"joint": {"rotation": [...], "translation": [...]}}). GraphError names the joint at fault.
graph::Json poseJoints(py::handle rotations, py::handle translations);

void bindExceptions(py::module_& module);
void bindGraph(py::module_& module);

}  // namespace furrow::python
