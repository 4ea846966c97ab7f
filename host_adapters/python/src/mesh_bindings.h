#pragma once
// furrow.Object (a graph object held by the Python side) and furrow.Mesh (zero-copy numpy views).
//
// A furrow.Mesh's arrays point INTO the graph object (positions N x 3 float64, normals N x 3,
// uvs N x 2, triangles F x 3 int32; C order, read-only). Each array's base is a capsule owning
// a reference to the object (graph::ObjectPtr), so an array stays valid after the graph has
// recomputed, been edited or been deleted: it still shows the frame it was read at. Reading the
// same plug again without an edit in between gives arrays over the same memory (no copy).
#include <furrow/graph/value.h>

#include <pybind11/pybind11.h>

#include <optional>

namespace furrow::python {

namespace py = pybind11;

// None for a null pointer, else a furrow.Object.
py::object objectToPython(const graph::ObjectPtr& object);
// The object inside a furrow.Object; nullopt if `handle` is not one.
std::optional<graph::ObjectPtr> objectFromPython(py::handle handle);
// The furrow.Mesh of a mesh-carrying object (Mesh, MergedMesh, PosedMesh); throws GraphError
// naming `where` for any other object or a null one.
py::object meshOf(const graph::ObjectPtr& object, const std::string& where);

void bindObjects(py::module_& module);

}  // namespace furrow::python
