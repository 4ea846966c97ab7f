#include "mesh_bindings.h"

#include <furrow/animation/forward_kinematics.h>
#include <furrow/graph/errors.h>
#include <furrow/mesh/skeleton.h>
#include <furrow/nodes/mesh_view.h>
#include <furrow/nodes/objects.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace furrow::python {

namespace {

struct ObjectHandle {
  graph::ObjectPtr object;
};

struct MeshHandle {
  graph::ObjectPtr object;
  nodes::MeshView view;
};

// A read-only numpy array over `data` whose base keeps `owner` alive.
template <class T>
py::object viewOf(const graph::ObjectPtr& owner, const T* data, std::vector<py::ssize_t> shape) {
  if (!data) return py::none();
  auto* keep = new graph::ObjectPtr(owner);
  py::capsule base(keep, [](void* p) { delete static_cast<graph::ObjectPtr*>(p); });
  py::array array(py::dtype::of<T>(), std::move(shape), std::vector<py::ssize_t>{}, data, base);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

const merge::MergedMesh* mergedOf(const graph::Object& object) {
  if (auto* merged = dynamic_cast<const nodes::MergedMeshObject*>(&object)) return &merged->merged;
  if (auto* posed = dynamic_cast<const nodes::PosedMeshObject*>(&object)) return posed->rest ? mergedOf(*posed->rest) : nullptr;
  return nullptr;
}

py::array_t<double> matrices(const std::vector<Eigen::Matrix4d>& in) {
  py::array_t<double> out({static_cast<py::ssize_t>(in.size()), py::ssize_t(4), py::ssize_t(4)});
  for (size_t i = 0; i < in.size(); ++i)
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data() + 16 * i) = in[i];
  return out;
}

py::dict skeletonDict(const mesh::Skeleton& skeleton) {
  py::list names, parents;
  std::vector<Eigen::Matrix4d> inverseBind;
  for (const auto& joint : skeleton.joints) {
    names.append(joint.name);
    parents.append(joint.parent);
    inverseBind.push_back(joint.inverse_bind);
  }
  py::dict out;
  out["joints"] = names;
  out["parents"] = parents;
  out["rest"] = matrices(mesh::jointGlobalRestTransforms(skeleton));
  out["inverse_bind"] = matrices(inverseBind);
  return out;
}

}  // namespace

py::object objectToPython(const graph::ObjectPtr& object) {
  if (!object) return py::none();
  return py::cast(ObjectHandle{object});
}

std::optional<graph::ObjectPtr> objectFromPython(py::handle handle) {
  if (!py::isinstance<ObjectHandle>(handle)) return std::nullopt;
  return handle.cast<const ObjectHandle&>().object;
}

py::object meshOf(const graph::ObjectPtr& object, const std::string& where) {
  if (!object) throw graph::GraphError(where + " holds no object");
  auto view = nodes::meshViewOf(*object);
  if (!view)
    throw graph::GraphError(where + " holds a " + std::string(object->typeName()) +
                            " object, not a mesh (Mesh, MergedMesh or PosedMesh)");
  return py::cast(MeshHandle{object, *view});
}

void bindObjects(py::module_& m) {
  py::class_<ObjectHandle>(m, "Object", "An immutable graph object (mesh, skeleton, pose, ...).")
      .def_property_readonly("type_name", [](const ObjectHandle& h) { return std::string(h.object->typeName()); })
      .def_property_readonly("summary", [](const ObjectHandle& h) { return h.object->summary(); })
      .def_property_readonly("is_mesh", [](const ObjectHandle& h) { return nodes::meshViewOf(*h.object).has_value(); })
      .def_property_readonly(
          "mesh", [](const ObjectHandle& h) { return meshOf(h.object, "object"); },
          "Zero-copy furrow.Mesh view (GraphError if the object carries no mesh).")
      .def_property_readonly(
          "skeleton",
          [](const ObjectHandle& h) -> py::object {
            if (auto* s = dynamic_cast<const nodes::SkeletonObject*>(h.object.get())) return skeletonDict(s->skeleton);
            if (auto* p = dynamic_cast<const nodes::PoseObject*>(h.object.get()); p && p->skeleton)
              return skeletonDict(p->skeleton->skeleton);
            return py::none();
          },
          "For a Skeleton (or Pose) object: {'joints': [names], 'parents': [joint index or -1], "
          "'rest': (n, 4, 4) global rest transforms, 'inverse_bind': (n, 4, 4)}; else None.")
      .def_property_readonly(
          "joint_transforms",
          [](const ObjectHandle& h) -> py::object {
            auto* p = dynamic_cast<const nodes::PoseObject*>(h.object.get());
            if (!p || !p->skeleton) return py::none();
            return matrices(animation::globalJointTransforms(p->skeleton->skeleton, p->pose));
          },
          "For a Pose object: (n, 4, 4) model-space joint transforms (forward kinematics); else None.")
      .def_property_readonly(
          "frame",
          [](const ObjectHandle& h) -> py::object {
            auto* p = dynamic_cast<const nodes::PoseObject*>(h.object.get());
            return p ? py::object(py::float_(p->frame)) : py::object(py::none());
          },
          "For a Pose object: the context frame it was sampled at; else None.")
      .def_property_readonly(
          "line_charts",
          [](const ObjectHandle& h) -> py::object {
            auto* set = dynamic_cast<const nodes::LineSetObject*>(h.object.get());
            return set ? py::cast(set->chart) : py::object(py::none());
          },
          "For a LineSet object: per line, the base mesh's UV chart it lies in (-1 without a base mesh); else None.")
      .def_property_readonly(
          "line_groups",
          [](const ObjectHandle& h) -> py::object {
            auto* set = dynamic_cast<const nodes::LineSetObject*>(h.object.get());
            return set ? py::cast(set->set.group_of_line) : py::object(py::none());
          },
          "For a LineSet object: per line, its group (one region per group); else None.")
      .def(
          "same_as", [](const ObjectHandle& a, const ObjectHandle& b) { return a.object == b.object; },
          "True if both wrap the very same object (identity, not equality).")
      .def("__repr__", [](const ObjectHandle& h) { return "<furrow.Object " + h.object->summary() + ">"; });

  py::class_<MeshHandle>(m, "Mesh",
                         "Zero-copy, read-only numpy views of a mesh object; each array keeps the "
                         "object alive.")
      .def_property_readonly("vertex_count", [](const MeshHandle& h) { return h.view.vertex_count; })
      .def_property_readonly("triangle_count", [](const MeshHandle& h) { return h.view.triangle_count; })
      .def_property_readonly(
          "positions",
          [](const MeshHandle& h) {
            return viewOf(h.object, h.view.positions, {h.view.vertex_count, 3});
          },
          "(N, 3) float64")
      .def_property_readonly(
          "normals",
          [](const MeshHandle& h) {
            return viewOf(h.object, h.view.normals, {h.view.vertex_count, 3});
          },
          "(N, 3) float64 or None")
      .def_property_readonly(
          "uvs",
          [](const MeshHandle& h) {
            return viewOf(h.object, h.view.uvs, {h.view.vertex_count, 2});
          },
          "(N, 2) float64 (glTF v down) or None")
      .def_property_readonly(
          "triangles",
          [](const MeshHandle& h) {
            return viewOf(h.object, h.view.triangles, {h.view.triangle_count, 3});
          },
          "(F, 3) int32, counter-clockwise")
      .def_property_readonly(
          "joints",
          [](const MeshHandle& h) -> py::object {
            const mesh::TriangleMesh* rest = nodes::restMeshOf(*h.object);
            if (!rest || !rest->hasSkin()) return py::none();
            return viewOf(h.object, rest->joints.data(), {rest->joints.rows(), 4});
          },
          "(N, 4) int32 skin joint indices (Skeleton order), or None for an unskinned mesh")
      .def_property_readonly(
          "weights",
          [](const MeshHandle& h) -> py::object {
            const mesh::TriangleMesh* rest = nodes::restMeshOf(*h.object);
            if (!rest || !rest->hasSkin()) return py::none();
            return viewOf(h.object, rest->weights.data(), {rest->weights.rows(), 4});
          },
          "(N, 4) float64 skin weights (rows sum to 1), or None for an unskinned mesh")
      .def_property_readonly(
          "base_vertex",
          [](const MeshHandle& h) -> py::object {
            const auto* merged = mergedOf(*h.object);
            if (!merged) return py::none();
            py::array_t<int> out(static_cast<py::ssize_t>(merged->origin.size()));
            for (size_t v = 0; v < merged->origin.size(); ++v)
              out.mutable_data()[v] =
                  merged->origin[v].kind == merge::VertexOrigin::Kind::Base ? merged->origin[v].base_vertex : -1;
            return out;
          },
          "Merged meshes: per vertex, its index in the base mesh (-1 for region vertices); else None.")
      .def_property_readonly(
          "wrinkle_line",
          [](const MeshHandle& h) -> py::object {
            const auto* merged = mergedOf(*h.object);
            if (!merged) return py::none();
            return py::array_t<int>(static_cast<py::ssize_t>(merged->wrinkle.line.size()), merged->wrinkle.line.data());
          },
          "Merged meshes: per vertex, the line it wrinkles with (-1 = none); else None.")
      .def_property_readonly("object", [](const MeshHandle& h) { return objectToPython(h.object); })
      .def("__repr__", [](const MeshHandle& h) { return "<furrow.Mesh " + h.object->summary() + ">"; });
}

}  // namespace furrow::python
