// Graph exceptions as Python exceptions, with the graph's message unchanged:
//   furrow.Error (Exception)
//   ├── furrow.GraphError     a refused edit or a bad read (unknown node/plug, wrong type, ...)
//   ├── furrow.ComputeError   a failed compute; .node and .plug name where it started
//   ├── furrow.RigLoadError   a rig that could not be loaded; .problems lists every problem
//   └── furrow.PluginError
#include "graph_bindings.h"

#include <furrow/graph/errors.h>

#include <pybind11/stl.h>

namespace furrow::python {

namespace {

PyObject* errorType = nullptr;
PyObject* graphErrorType = nullptr;
PyObject* computeErrorType = nullptr;
PyObject* rigLoadErrorType = nullptr;
PyObject* pluginErrorType = nullptr;

PyObject* newType(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("furrow.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // add_object takes a new reference; ours stays alive
  return type;
}

// Raises `type(message)` with extra attributes set on the instance.
void raise(PyObject* type, const char* message, const std::vector<std::pair<const char*, py::object>>& attributes) {
  py::object instance = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", message));
  if (!instance) return;  // the call has set a Python error already
  for (const auto& [name, value] : attributes) instance.attr(name) = value;
  PyErr_SetObject(type, instance.ptr());
}

}  // namespace

void bindExceptions(py::module_& m) {
  errorType = newType(m, "Error", PyExc_Exception, "Base of every Furrow error.");
  graphErrorType =
      newType(m, "GraphError", errorType, "A refused edit or read: unknown node or plug, wrong value type, out of range, cycle.");
  computeErrorType = newType(m, "ComputeError", errorType, "A compute failed; .node and .plug name where the failure started.");
  rigLoadErrorType =
      newType(m, "RigLoadError", errorType, "A rig file could not be loaded; .problems lists every problem found.");
  pluginErrorType = newType(m, "PluginError", errorType, "A plugin could not be loaded.");

  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const graph::ComputeError& e) {
      raise(computeErrorType, e.what(), {{"node", py::str(e.node)}, {"plug", py::str(e.plug)}});
    } catch (const graph::RigLoadError& e) {
      raise(rigLoadErrorType, e.what(), {{"problems", py::cast(e.problems)}});
    } catch (const graph::GraphError& e) { PyErr_SetString(graphErrorType, e.what()); } catch (const graph::PluginError& e) {
      PyErr_SetString(pluginErrorType, e.what());
    }
  });
}

}  // namespace furrow::python
