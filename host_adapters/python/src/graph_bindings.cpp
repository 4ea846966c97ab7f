#include "graph_bindings.h"

#include "conversions.h"
#include "mesh_bindings.h"

#include <furrow/graph/errors.h>
#include <furrow/graph/serialization.h>
#include <furrow/nodes/builtin.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>

namespace furrow::python {

namespace {

using graph::GraphError;

struct NodeRef {
  GraphPtr graph;
  std::string name;
  const graph::NodeType& type() const { return graph->nodeType(name); }
};

struct PlugRef {
  GraphPtr graph;
  std::string node, name;
  std::string path() const { return node + "." + name; }
  const graph::PlugSpec& spec() const { return plugSpec(*graph, path()); }
};

// A sequence of `n` finite numbers, for set_pose; `what` names it in errors.
std::vector<double> finiteNumbers(py::handle object, size_t n, const std::string& what) {
  std::vector<double> out;
  try {
    if (py::isinstance<py::str>(object)) throw py::cast_error();
    for (auto item : py::reinterpret_borrow<py::iterable>(object)) out.push_back(item.cast<double>());
  } catch (const py::error_already_set&) {
    throw GraphError(what + ": expected " + std::to_string(n) + " numbers, got " + Py_TYPE(object.ptr())->tp_name);
  } catch (const py::cast_error&) {
    throw GraphError(what + ": expected " + std::to_string(n) + " numbers, got " + Py_TYPE(object.ptr())->tp_name);
  }
  if (out.size() != n) throw GraphError(what + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(out.size()));
  for (double v : out)
    if (!std::isfinite(v)) throw GraphError(what + ": has a non-finite component");
  return out;
}

py::dict contextDict(const graph::EvaluationContext& c) {
  py::dict d;
  d["time"] = c.time;
  d["frame"] = c.frame;
  d["fps"] = c.fps;
  return d;
}

py::dict statisticsDict(const graph::NodeStatistics& s) {
  py::dict d;
  d["computes"] = s.computes;
  d["seconds"] = s.seconds;
  return d;
}

GraphPtr shared(std::unique_ptr<graph::Graph> g) { return GraphPtr(std::move(g)); }

void setPlug(graph::Graph& g, const std::string& plug, py::handle value) {
  const auto& spec = plugSpec(g, plug);
  g.setValue(plug, valueFromPython(value, spec, "plug '" + plug + "'"));
}

void setPose(graph::Graph& g, py::handle joints, py::handle translations, const std::string& node, const std::string& space) {
  graph::Json json = poseJoints(joints, translations);
  const std::string spacePlug = node + ".space";
  const auto& current = g.authoredValue(spacePlug);
  if (!std::holds_alternative<std::string>(current) || std::get<std::string>(current) != space) g.setValue(spacePlug, space);
  g.setValue(node + ".joints", std::move(json));
}

}  // namespace

const graph::PlugSpec& plugSpec(const graph::Graph& g, const std::string& plug) {
  g.isDirty(plug);  // resolves the address: the graph's own message for unknown nodes / plugs
  const auto dot = plug.rfind('.');
  const auto& type = g.nodeType(plug.substr(0, dot));
  return type.plugs()[type.findPlug(plug.substr(dot + 1))];
}

graph::Json poseJoints(py::handle rotations, py::handle translations) {
  graph::Json out = graph::Json::object();
  auto add = [&](py::handle mapping, const char* key, size_t n) {
    if (mapping.is_none()) return;
    if (!py::isinstance<py::dict>(mapping))
      throw GraphError(std::string("set_pose: ") + key + "s must be a dict {joint name: values}");
    for (auto [name, value] : py::reinterpret_borrow<py::dict>(mapping)) {
      if (!py::isinstance<py::str>(name)) throw GraphError("set_pose: joint names must be strings");
      const auto joint = name.cast<std::string>();
      out[joint][key] = finiteNumbers(value, n, std::string("set_pose: joint '") + joint + "' " + key);
    }
  };
  add(rotations, "rotation", 4);
  add(translations, "translation", 3);
  return out;
}

void bindGraph(py::module_& m) {
  py::class_<graph::Graph, GraphPtr> graphClass(m, "Graph", "A Furrow evaluation graph with the builtin node types.");
  py::class_<NodeRef> nodeClass(m, "Node", "A node of a graph: graph['pose'].");
  py::class_<PlugRef> plugClass(m, "Plug", "A plug of a node: graph['pose']['file'] or graph.plug('pose.file').");

  m.def(
      "load_rig", [](const std::filesystem::path& p) { return shared(graph::loadRig(p, nodes::builtinRegistry())); },
      py::arg("path"), "Loads a rig file (paths in it resolve against its folder). RigLoadError lists every problem.");
  m.def(
      "load_rig_text",
      [](const std::string& text, const std::filesystem::path& base, const std::string& source) {
        return shared(graph::loadRigText(text, source, base, nodes::builtinRegistry()));
      },
      py::arg("text"), py::arg("base_directory") = std::filesystem::path("."), py::arg("source_name") = "<text>");
  m.def(
      "node_types", [] { return nodes::builtinRegistry().typeNames(); }, "Registered node type names, sorted.");
  m.def(
      "describe_node_type", [](const std::string& t) { return jsonToPython(nodes::builtinRegistry().require(t).describe()); },
      py::arg("type"), "The type's name, version, doc and plugs (types, defaults, ranges, docs) as a dict.");

  graphClass.def(py::init([] { return std::make_shared<graph::Graph>(nodes::builtinRegistry()); }))
      .def("save_rig_text", [](const graph::Graph& g) { return graph::saveRigText(g); })
      .def(
          "save_rig", [](const graph::Graph& g, const std::filesystem::path& p) { graph::saveRig(g, p); }, py::arg("path"))
      .def(
          "add_node",
          [](const GraphPtr& g, const std::string& type, const std::string& name) {
            g->addNode(type, name);
            return NodeRef{g, name};
          },
          py::arg("type"), py::arg("name"))
      .def("remove_node", &graph::Graph::removeNode, py::arg("name"))
      .def("connect", &graph::Graph::connect, py::arg("source"), py::arg("destination"))
      .def("disconnect", &graph::Graph::disconnect, py::arg("destination"))
      .def(
          "connections",
          [](const graph::Graph& g) {
            std::vector<std::pair<std::string, std::string>> out;
            for (const auto& c : g.connections()) out.emplace_back(c.source, c.destination);
            return out;
          },
          "[(source, destination)] in destination order.")
      .def("set", &setPlug, py::arg("plug"), py::arg("value"), "Sets an input ('node.plug'), converted by its declared type.")
      .def(
          "get", [](graph::Graph& g, const std::string& p) { return valueToPython(g.value(p)); }, py::arg("plug"),
          "The plug's value, computing what it needs. ComputeError if a compute on the way fails.")
      .def(
          "mesh", [](graph::Graph& g, const std::string& p) { return meshOf(g.get<graph::ObjectPtr>(p), "plug '" + p + "'"); },
          py::arg("plug"), "The mesh object at a plug as a zero-copy furrow.Mesh (e.g. 'skin.mesh').")
      .def("reset", &graph::Graph::resetValue, py::arg("plug"), "Restores an input's default.")
      .def(
          "authored", [](const graph::Graph& g, const std::string& p) { return valueToPython(g.authoredValue(p)); },
          py::arg("plug"))
      .def("is_dirty", &graph::Graph::isDirty, py::arg("plug"))
      .def("source_of", &graph::Graph::sourceOf, py::arg("input"))
      .def(
          "set_context",
          [](graph::Graph& g, std::optional<double> frame, std::optional<double> time, std::optional<double> fps) {
            graph::EvaluationContext c = g.context();
            if (fps) c.fps = *fps;
            if (!(c.fps > 0) || !std::isfinite(c.fps)) throw GraphError("set_context: fps must be > 0");
            if (frame && time) throw GraphError("set_context: give frame or time, not both");
            if (frame) c = graph::EvaluationContext::atFrame(*frame, c.fps);
            else if (time) c.time = *time, c.frame = *time * c.fps;
            else c.time = c.frame / c.fps;
            if (!std::isfinite(c.time) || !std::isfinite(c.frame)) throw GraphError("set_context: time must be finite");
            g.setContext(c);
          },
          py::kw_only(), py::arg("frame") = py::none(), py::arg("time") = py::none(), py::arg("fps") = py::none(),
          "Sets the evaluation time; time = frame / fps is kept.")
      .def_property_readonly("context", [](const graph::Graph& g) { return contextDict(g.context()); })
      .def_property_readonly("base_directory", &graph::Graph::baseDirectory)
      .def("node_names", &graph::Graph::nodeNames, "Node names in the order they were added.")
      .def_property_readonly("nodes",
                             [](const GraphPtr& g) {
                               std::vector<NodeRef> out;
                               for (const auto& n : g->nodeNames()) out.push_back({g, n});
                               return out;
                             })
      .def("__contains__", &graph::Graph::hasNode)
      .def("__getitem__",
           [](const GraphPtr& g, const std::string& n) {
             if (!g->hasNode(n)) throw py::key_error("no node named '" + n + "'");
             return NodeRef{g, n};
           })
      .def(
          "plug",
          [](const GraphPtr& g, const std::string& p) {
            plugSpec(*g, p);
            const auto dot = p.rfind('.');
            return PlugRef{g, p.substr(0, dot), p.substr(dot + 1)};
          },
          py::arg("path"))
      .def(
          "node_type", [](const graph::Graph& g, const std::string& n) { return g.nodeType(n).name(); }, py::arg("node"))
      .def("node_types", [](const graph::Graph& g) { return g.registry().typeNames(); })
      .def("node_error", &graph::Graph::nodeError, py::arg("node"))
      .def("node_warnings", &graph::Graph::nodeWarnings, py::arg("node"))
      .def(
          "statistics", [](const graph::Graph& g, const std::string& n) { return statisticsDict(g.statistics(n)); },
          py::arg("node"))
      .def("computed_nodes", &graph::Graph::computedNodes)
      .def("reset_statistics", &graph::Graph::resetStatistics)
      .def("set_pose", &setPose, py::arg("rotations"), py::arg("translations") = py::none(), py::kw_only(),
           py::arg("node") = "pose", py::arg("space") = "local",
           "Sets the pose node's `joints` ({joint: (x, y, z, w)} and optional {joint: (x, y, z)}) and `space` "
           "('local' = glTF node TRS, 'model' = skin-space transform), replacing earlier overrides.")
      .def("__repr__", [](const graph::Graph& g) { return "<furrow.Graph " + std::to_string(g.nodeNames().size()) + " nodes>"; });

  nodeClass.def_property_readonly("name", [](const NodeRef& n) { return n.name; })
      .def_property_readonly("type", [](const NodeRef& n) { return n.type().name(); })
      .def_property_readonly("doc", [](const NodeRef& n) { return n.type().doc(); })
      .def_property_readonly("graph", [](const NodeRef& n) { return n.graph; })
      .def_property_readonly("plugs",
                             [](const NodeRef& n) {
                               std::vector<PlugRef> out;
                               for (const auto& p : n.type().plugs()) out.push_back({n.graph, n.name, p.name});
                               return out;
                             })
      .def("__getitem__",
           [](const NodeRef& n, const std::string& p) {
             if (n.type().findPlug(p) < 0) throw py::key_error("node '" + n.name + "' has no plug '" + p + "'");
             return PlugRef{n.graph, n.name, p};
           })
      .def("__contains__", [](const NodeRef& n, const std::string& p) { return n.type().findPlug(p) >= 0; })
      .def_property_readonly("error", [](const NodeRef& n) { return n.graph->nodeError(n.name); })
      .def_property_readonly("warnings", [](const NodeRef& n) { return n.graph->nodeWarnings(n.name); })
      .def_property_readonly("statistics", [](const NodeRef& n) { return statisticsDict(n.graph->statistics(n.name)); })
      .def("__repr__", [](const NodeRef& n) { return "<furrow.Node '" + n.name + "' (" + n.type().name() + ")>"; });

  plugClass.def_property_readonly("name", [](const PlugRef& p) { return p.name; })
      .def_property_readonly("path", &PlugRef::path)
      .def_property_readonly("node",
                             [](const PlugRef& p) {
                               return NodeRef{p.graph, p.node};
                             })
      .def_property_readonly("direction",
                             [](const PlugRef& p) { return p.spec().direction == graph::Direction::In ? "in" : "out"; })
      .def_property_readonly("type", [](const PlugRef& p) { return std::string(graph::valueTypeName(p.spec().type)); })
      .def_property_readonly("object_type", [](const PlugRef& p) { return p.spec().objectType; })
      .def_property_readonly("doc", [](const PlugRef& p) { return p.spec().doc; })
      .def_property_readonly("default", [](const PlugRef& p) { return valueToPython(p.spec().defaultValue); })
      .def_property_readonly("minimum", [](const PlugRef& p) { return p.spec().minimum; })
      .def_property_readonly("maximum", [](const PlugRef& p) { return p.spec().maximum; })
      .def_property_readonly("choices", [](const PlugRef& p) { return p.spec().choices; })
      .def_property_readonly("is_path", [](const PlugRef& p) { return p.spec().isPath; })
      .def_property(
          "value", [](const PlugRef& p) { return valueToPython(p.graph->value(p.path())); },
          [](const PlugRef& p, py::handle v) { setPlug(*p.graph, p.path(), v); })
      .def_property_readonly(
          "mesh", [](const PlugRef& p) { return meshOf(p.graph->get<graph::ObjectPtr>(p.path()), "plug '" + p.path() + "'"); })
      .def_property_readonly("source", [](const PlugRef& p) { return p.graph->sourceOf(p.path()); })
      .def_property_readonly("is_dirty", [](const PlugRef& p) { return p.graph->isDirty(p.path()); })
      .def("reset", [](const PlugRef& p) { p.graph->resetValue(p.path()); })
      .def("__repr__", [](const PlugRef& p) {
        return "<furrow.Plug '" + p.path() + "' " + std::string(graph::valueTypeName(p.spec().type)) + ">";
      });
}

}  // namespace furrow::python
