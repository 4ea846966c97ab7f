// Held objects, zero-copy mesh views, and the pose convenience.
#include "c_api_internal.h"

#include <furrow/nodes/mesh_view.h>

#include <cmath>

using namespace furrow;
using namespace furrow::capi;

static_assert(sizeof(int) == sizeof(int32_t), "mesh triangle indices are handed out as int32_t");

namespace {

FurrowObject* hold(graph::ObjectPtr object) {
  auto handle = std::make_unique<FurrowObject>();
  handle->typeName = std::string(object->typeName());
  handle->object = std::move(object);
  return handle.release();
}

// The plug, which must hold objects (FURROW_ERROR_WRONG_TYPE otherwise).
ResolvedPlug resolveObjectPlug(graph::Graph& g, const char* plug) {
  ResolvedPlug resolved = resolvePlug(g, plug);
  if (resolved.spec->type != graph::ValueType::Object) {
    fail(FURROW_ERROR_WRONG_TYPE, "plug '" + resolved.address + "' is " + typeNameOf(resolved.spec->type) + ", not an object");
  }
  return resolved;
}

}  // namespace

extern "C" {

FurrowStatus furrow_graph_get_object(FurrowGraph* graph, const char* plug, FurrowObject** object) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(object, "object");
    const ResolvedPlug resolved = resolveObjectPlug(g, plug);
    const graph::Value& value = g.value(resolved.address);
    const auto* held = std::get_if<graph::ObjectPtr>(&value);
    *object = held && *held ? hold(*held) : nullptr;
  });
}

FurrowStatus furrow_graph_set_object(FurrowGraph* graph, const char* plug, const FurrowObject* object) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(object, "object");
    const ResolvedPlug resolved = resolveObjectPlug(g, plug);
    if (resolved.spec->direction != graph::Direction::In) {
      fail(FURROW_ERROR_INVALID_VALUE, "plug '" + resolved.address + "' is an output; only inputs can be set");
    }
    g.setValue(resolved.address, graph::Value(object->object));
  });
}

FurrowObject* furrow_object_retain(const FurrowObject* object) {
  if (!object) return nullptr;
  try {
    return hold(object->object);
  } catch (...) {
    return nullptr;  // out of memory
  }
}

void furrow_object_release(FurrowObject* object) { delete object; }

const char* furrow_object_type_name(const FurrowObject* object) { return object ? object->typeName.c_str() : ""; }

const char* furrow_object_summary(const FurrowObject* object) {
  if (!object) return "";
  try {
    std::call_once(object->summaryOnce, [&] { object->summary = object->object->summary(); });
  } catch (...) {
    return "";  // the summary could not be built; call_once lets a later call retry
  }
  return object->summary.c_str();
}

FurrowStatus furrow_object_mesh_view(const FurrowObject* object, FurrowMeshView* view) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    requireArgument(object, "object");
    requireArgument(view, "view");
    const std::optional<nodes::MeshView> mesh = nodes::meshViewOf(*object->object);
    if (!mesh) {
      fail(FURROW_ERROR_NOT_A_MESH, "a " + object->typeName +
                                        " object has no mesh view (Mesh, MergedMesh and "
                                        "PosedMesh have one)");
    }
    view->vertex_count = mesh->vertex_count;
    view->triangle_count = mesh->triangle_count;
    view->positions = mesh->positions;
    view->normals = mesh->normals;
    view->uvs = mesh->uvs;
    view->triangles = reinterpret_cast<const int32_t*>(mesh->triangles);
  });
}

FurrowStatus furrow_graph_set_pose(FurrowGraph* graph, const char* pose_node, size_t count, const char* const* joint_names,
                                   const double* quats_xyzw, const double* translations) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(pose_node, "pose_node");
    if (count > 0) {
      requireArgument(joint_names, "joint_names");
      requireArgument(quats_xyzw, "quats_xyzw");
    }
    const ResolvedPlug plug = resolvePlug(g, (std::string(pose_node) + ".joints").c_str());
    if (plug.spec->type != graph::ValueType::Json || plug.spec->direction != graph::Direction::In) {
      fail(FURROW_ERROR_WRONG_TYPE,
           "plug '" + plug.address + "' is not a json input: node '" + plug.node + "' is not a pose node");
    }
    graph::Json joints = graph::Json::object();
    for (size_t i = 0; i < count; ++i) {
      const char* name = joint_names[i];
      if (!name) fail(FURROW_ERROR_INVALID_ARGUMENT, "joint_names[" + std::to_string(i) + "] is NULL");
      if (joints.contains(name)) {
        fail(FURROW_ERROR_INVALID_ARGUMENT,
             std::string("joint '") + name + "' is given twice (joint_names[" + std::to_string(i) + "])");
      }
      const double* q = quats_xyzw + 4 * i;
      const double* t = translations ? translations + 3 * i : nullptr;
      for (int k = 0; k < (t ? 7 : 4); ++k) {
        if (!std::isfinite(k < 4 ? q[k] : t[k - 4])) {
          fail(FURROW_ERROR_INVALID_VALUE,
               std::string("joint '") + name + "': non-finite " + (k < 4 ? "rotation" : "translation") + " component");
        }
      }
      graph::Json joint = {{"rotation", {q[0], q[1], q[2], q[3]}}};
      if (t) { joint["translation"] = {t[0], t[1], t[2]}; }
      joints[name] = std::move(joint);
    }
    g.setValue(plug.address, graph::Value(std::move(joints)));
  });
}

}  // extern "C"
