// The extension module furrow._furrow; the package furrow (furrow/__init__.py) re-exports it.
#include "conversions.h"
#include "graph_bindings.h"
#include "mesh_bindings.h"
#include "stroke_bindings.h"

#include <furrow/graph/errors.h>
#include <furrow/graph/version.h>
#include <furrow/nodes/mesh_view.h>
#include <furrow/region/line_fields.h>

#include <chrono>
#include <cmath>

namespace py = pybind11;
using namespace furrow;

namespace {

// The C++ baseline of bench/python: the per-frame loop a host runs (set the time, set the pose
// overrides, read the mesh), with the poses converted to Json before timing. Seconds in total.
double benchEvalFrames(graph::Graph& g, const py::list& poses, const std::string& meshPlug, const std::string& poseNode,
                       int rounds) {
  std::vector<graph::Json> joints;
  for (auto pose : poses) joints.push_back(python::poseJoints(pose, py::none()));
  if (joints.empty()) throw graph::GraphError("_bench_eval_frames: no poses");
  py::gil_scoped_release release;
  double checksum = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int round = 0; round < rounds; ++round) {
    for (size_t frame = 0; frame < joints.size(); ++frame) {
      g.setContext(graph::EvaluationContext::atFrame(static_cast<double>(frame), g.context().fps));
      g.setValue(poseNode + ".joints", joints[frame]);
      const auto view = nodes::meshViewOf(*g.get<graph::ObjectPtr>(meshPlug));
      checksum += view->positions[0];
    }
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  volatile double sink = checksum;
  (void)sink;
  return elapsed.count();
}

// furrow.line_fields(): the line record fields of kLineFields (furrow/region/line_fields.h), so
// that Python code and its tests name the fields the C++ reader knows.
py::list lineFields() {
  py::list fields;
  for (const region::LineField& f : region::kLineFields) {
    py::dict d;
    d["key"] = f.key;
    d["type"] = f.type == region::LineFieldType::String     ? "string"
                : f.type == region::LineFieldType::UvPoints ? "uv_points"
                                                            : "number";
    d["unit"] = f.unit;
    d["required"] = f.required;
    d["default"] = f.type == region::LineFieldType::Number && !std::isnan(f.default_value)
                       ? py::object(py::float_(f.default_value))
                       : py::none();
    d["default_doc"] = f.default_doc;
    d["doc"] = f.doc;
    fields.append(std::move(d));
  }
  return fields;
}

}  // namespace

PYBIND11_MODULE(_furrow, m) {
  m.doc() = "Furrow: animated skin wrinkles as a node graph (C++ core bindings).";
  python::bindExceptions(m);
  python::bindObjects(m);
  python::bindGraph(m);
  python::bindStrokes(m);
  const auto version = graph::sdkVersion();
  m.attr("sdk_version") = py::make_tuple(version.major, version.minor);
  m.def("line_fields", &lineFields,
        "The fields of a wrinkle line record, in order: [{'key', 'type' ('string', 'uv_points', 'number'), 'unit', "
        "'required', 'default' (a number field's value when absent, else None), 'default_doc', 'doc'}] "
        "(furrow/region/line_fields.h).");
  m.def("_bench_eval_frames", &benchEvalFrames, py::arg("graph"), py::arg("poses"), py::arg("mesh_plug") = "skin.mesh",
        py::arg("pose_node") = "pose", py::arg("rounds") = 1,
        "Benchmark baseline: the per-frame loop in C++ (seconds for rounds x len(poses) frames).");
}
