/* Furrow C API: a plain C99 interface over the Furrow graph, for DCC hosts (Maya, Houdini, ...)
 * and for foreign-function interfaces (ctypes, cffi). Library: libfurrow_c (CMake Furrow::c).
 *
 * THE CONTRACT
 *
 * Handles. FurrowGraph is one evaluation graph (furrow/graph/graph.h) using the builtin node
 * types and any loaded plugins. FurrowObject is one heavy, immutable output (a mesh, a posed
 * mesh, ...) held alive by the caller. Both are opaque; create them with the functions below
 * and free them with furrow_graph_destroy / furrow_object_release (both accept NULL).
 *
 * Errors. Every function that can fail returns a FurrowStatus; FURROW_OK is 0. No C++ exception
 * ever crosses this interface. On failure, furrow_last_error() gives a message naming what is
 * at fault (node, plug, file and location, cycle members), and out-parameters are left untouched.
 * A refused edit changes nothing: the graph stays usable after any error. A failed compute puts
 * the failing node in an error state (furrow_graph_node_error) until an edit upstream of it.
 *
 * Plugs are addressed "node.plug". Reads pull: reading an output computes what it needs (only
 * the dirty nodes upstream, each once); reading an input gives its connection's value or its
 * authored value. Edits compute nothing.
 *
 * Lifetime of returned pointers.
 *  - Strings and arrays returned by a function taking a FurrowGraph* (node names, string values,
 *    JSON text, rig text, array data, messages) are owned by the graph and stay valid until the
 *    next call with the same graph, or its destruction. Copy them if you need them longer.
 *  - Node type and plug descriptions (FurrowNodeTypeInfo, FurrowPlugInfo, choices) are owned by
 *    the type registry and valid for the life of the process.
 *  - A FurrowMeshView points into its FurrowObject (no copy) and is valid until that object is
 *    released. An object is independent of the graph it came from: it outlives edits,
 *    re-evaluations and destruction of the graph.
 *  - furrow_last_error() is valid until the next furrow_* call on the same thread.
 *
 * Threading. A graph is used by one thread at a time (even reads compute into its cache).
 * Separate graphs share nothing mutable and may be used on separate threads concurrently.
 * FurrowObject handles may be read and released on any thread. The error message is per thread.
 * Loading a plugin adds node types to the process-wide registry: do it while no other thread is
 * using Furrow (typically at start-up, before creating graphs).
 *
 * Conventions. Vectors are arrays of doubles; quaternions are [x, y, z, w] (glTF order);
 * 4x4 matrices are 16 doubles, row-major (m[4 * row + col]; translation in m[3], m[7], m[11];
 * points transform as column vectors). Booleans are int (0 = false, anything else = true).
 * Counts are size_t. Mesh triangle indices are int32_t.
 */
#ifndef FURROW_C_FURROW_H
#define FURROW_C_FURROW_H

#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__)
#define FURROW_C_EXPORT __attribute__((visibility("default")))
#else
#define FURROW_C_EXPORT
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped on any incompatible change of this header; compare with furrow_c_api_version(). */
#define FURROW_C_API_VERSION 1

typedef struct FurrowGraph FurrowGraph;
typedef struct FurrowObject FurrowObject;

typedef enum FurrowStatus {
  FURROW_OK = 0,
  FURROW_ERROR_INVALID_ARGUMENT = 1,  /* NULL pointer, malformed "node.plug", index out of range */
  FURROW_ERROR_UNKNOWN_NODE_TYPE = 2, /* no registered type of that name (message lists them) */
  FURROW_ERROR_UNKNOWN_NODE = 3,      /* no node of that name in the graph */
  FURROW_ERROR_UNKNOWN_PLUG = 4,      /* the node has no plug of that name (message lists them) */
  FURROW_ERROR_WRONG_TYPE = 5,        /* the plug holds another value type than the call's */
  FURROW_ERROR_INVALID_VALUE = 6,     /* refused by the plug: range, choices, NaN, bad JSON, an
                                         output, a connected input */
  FURROW_ERROR_INVALID_EDIT = 7,      /* refused edit: duplicate/bad node name, connection refused
                                         (cycle, type mismatch, already connected, direction) */
  FURROW_ERROR_COMPUTE = 8,           /* a compute failed; the message names node and plug */
  FURROW_ERROR_FILE = 9,              /* a file could not be found, read or written */
  FURROW_ERROR_RIG_LOAD = 10,         /* a rig file with problems (every problem is listed) */
  FURROW_ERROR_PLUGIN = 11,           /* a plugin could not be loaded */
  FURROW_ERROR_NOT_A_MESH = 12,       /* the object has no mesh view */
  FURROW_ERROR_OUT_OF_MEMORY = 13,
  FURROW_ERROR_INTERNAL = 14 /* anything else; please report it */
} FurrowStatus;

/* Mirrors furrow::graph::ValueType. */
typedef enum FurrowValueType {
  FURROW_TYPE_BOOL = 0,
  FURROW_TYPE_INT,
  FURROW_TYPE_DOUBLE,
  FURROW_TYPE_STRING,
  FURROW_TYPE_VEC2,
  FURROW_TYPE_VEC3,
  FURROW_TYPE_VEC4,
  FURROW_TYPE_QUAT,
  FURROW_TYPE_MAT4,
  FURROW_TYPE_INT_ARRAY,
  FURROW_TYPE_DOUBLE_ARRAY,
  FURROW_TYPE_STRING_ARRAY,
  FURROW_TYPE_VEC2_ARRAY,
  FURROW_TYPE_VEC3_ARRAY,
  FURROW_TYPE_QUAT_ARRAY,
  FURROW_TYPE_MAT4_ARRAY,
  FURROW_TYPE_JSON,
  FURROW_TYPE_OBJECT
} FurrowValueType;

typedef enum FurrowDirection { FURROW_INPUT = 0, FURROW_OUTPUT = 1 } FurrowDirection;

/* ----- Library --------------------------------------------------------------------------- */

/* "0.1.0": the Furrow version this library was built from (static storage). */
FURROW_C_EXPORT const char* furrow_version(void);
FURROW_C_EXPORT int furrow_c_api_version(void); /* FURROW_C_API_VERSION of the library */
/* The message of the latest failure on this thread ("" after a success). Never NULL. */
FURROW_C_EXPORT const char* furrow_last_error(void);
/* "FURROW_ERROR_COMPUTE", ... (static storage; "FURROW_UNKNOWN_STATUS" for other values). */
FURROW_C_EXPORT const char* furrow_status_name(FurrowStatus status);
/* Loads a node plugin (.so with FURROW_PLUGIN) into the process-wide registry; loading a file
 * that is already loaded does nothing. See Threading. */
FURROW_C_EXPORT FurrowStatus furrow_load_plugin(const char* path);

/* ----- Node types (process-wide registry: builtin types and plugins) ---------------------- */

typedef struct FurrowNodeTypeInfo {
  const char* name; /* "meshSource" */
  int version;      /* type version */
  const char* doc;
  size_t plug_count;
} FurrowNodeTypeInfo;

typedef struct FurrowPlugInfo {
  const char* name;
  FurrowDirection direction;
  FurrowValueType type;
  const char* type_name;   /* "double", "vec3[]", "json", "object", ... (as in rig files) */
  const char* object_type; /* for objects the required object type ("Mesh"); else "" */
  const char* doc;
  int has_minimum, has_maximum; /* numeric plugs: inclusive bounds (element-wise for arrays) */
  double minimum, maximum;
  int is_path;         /* a file path, resolved relative to the rig file's folder */
  size_t choice_count; /* string plugs with a fixed set of values */
} FurrowPlugInfo;

/* Types are listed in name order, index 0 .. count-1. */
FURROW_C_EXPORT FurrowStatus furrow_node_type_count(size_t* count);
FURROW_C_EXPORT FurrowStatus furrow_node_type_at(size_t index, FurrowNodeTypeInfo* info);
FURROW_C_EXPORT FurrowStatus furrow_node_type_find(const char* type, FurrowNodeTypeInfo* info);
/* Plugs in declaration order, 0 .. plug_count-1. */
FURROW_C_EXPORT FurrowStatus furrow_node_type_plug(const char* type, size_t index, FurrowPlugInfo* info);
FURROW_C_EXPORT FurrowStatus furrow_node_type_plug_choice(const char* type, size_t plug_index, size_t choice_index,
                                                          const char** choice);

/* ----- Graphs ------------------------------------------------------------------------------ */

/* An empty graph over the builtin node types (and loaded plugins). */
FURROW_C_EXPORT FurrowStatus furrow_graph_create(FurrowGraph** graph);
/* Loads a rig file; path plugs resolve against its folder. Missing file: FURROW_ERROR_FILE;
 * any problem in the file: FURROW_ERROR_RIG_LOAD listing every problem. Nothing half-loaded. */
FURROW_C_EXPORT FurrowStatus furrow_graph_load_rig(const char* path, FurrowGraph** graph);
/* Rig text; source_name prefixes problems; base_directory (may be NULL = current folder). */
FURROW_C_EXPORT FurrowStatus furrow_graph_load_rig_text(const char* text, const char* source_name, const char* base_directory,
                                                        FurrowGraph** graph);
FURROW_C_EXPORT void furrow_graph_destroy(FurrowGraph* graph);
/* The rig's authored state as JSON text (see Lifetime), or written to a file. */
FURROW_C_EXPORT FurrowStatus furrow_graph_save_rig_text(FurrowGraph* graph, const char** text);
FURROW_C_EXPORT FurrowStatus furrow_graph_save_rig(FurrowGraph* graph, const char* path);

/* Editing. Node names: non-empty, unique, letters, digits, '_' and '-'. */
FURROW_C_EXPORT FurrowStatus furrow_graph_add_node(FurrowGraph* graph, const char* type, const char* name);
FURROW_C_EXPORT FurrowStatus furrow_graph_remove_node(FurrowGraph* graph, const char* name);
/* source "node.output" -> destination "node.input". Refused: see FURROW_ERROR_INVALID_EDIT. */
FURROW_C_EXPORT FurrowStatus furrow_graph_connect(FurrowGraph* graph, const char* source, const char* destination);
FURROW_C_EXPORT FurrowStatus furrow_graph_disconnect(FurrowGraph* graph, const char* destination);
/* The source feeding an input, or "" if it is not connected. */
FURROW_C_EXPORT FurrowStatus furrow_graph_source_of(FurrowGraph* graph, const char* input, const char** source);
FURROW_C_EXPORT FurrowStatus furrow_graph_reset_value(FurrowGraph* graph, const char* input);

/* Introspection. Nodes are listed in the order they were added. */
FURROW_C_EXPORT FurrowStatus furrow_graph_node_count(FurrowGraph* graph, size_t* count);
FURROW_C_EXPORT FurrowStatus furrow_graph_node_name(FurrowGraph* graph, size_t index, const char** name);
/* The node's type name (registry-owned, process lifetime). */
FURROW_C_EXPORT FurrowStatus furrow_graph_node_type(FurrowGraph* graph, const char* node, const char** type);
/* The description of plug "node.plug" (registry-owned, process lifetime). */
FURROW_C_EXPORT FurrowStatus furrow_graph_plug_info(FurrowGraph* graph, const char* plug, FurrowPlugInfo* info);

/* Evaluation context: hosts keep time_seconds = frame / fps. Time-dependent outputs are dirtied
 * only when the context changes. */
FURROW_C_EXPORT FurrowStatus furrow_graph_set_context(FurrowGraph* graph, double time_seconds, double frame, double fps);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_context(FurrowGraph* graph, double* time_seconds, double* frame, double* fps);

/* Computes the plug if dirty (and what it needs). Compute failure: FURROW_ERROR_COMPUTE. */
FURROW_C_EXPORT FurrowStatus furrow_graph_evaluate(FurrowGraph* graph, const char* plug);
/* The node's error (its first failing output), or "" when it has none. */
FURROW_C_EXPORT FurrowStatus furrow_graph_node_error(FurrowGraph* graph, const char* node, const char** message);
/* Non-fatal notes of the node's latest computes. */
FURROW_C_EXPORT FurrowStatus furrow_graph_node_warning_count(FurrowGraph* graph, const char* node, size_t* count);
FURROW_C_EXPORT FurrowStatus furrow_graph_node_warning(FurrowGraph* graph, const char* node, size_t index, const char** message);

/* ----- Values ---------------------------------------------------------------------------------
 * Setters take an input; they fail with FURROW_ERROR_WRONG_TYPE unless the plug has the setter's
 * type (set_int is also accepted by double plugs), and FURROW_ERROR_INVALID_VALUE for a value
 * the plug refuses. Getters read any plug (outputs are computed) and fail with
 * FURROW_ERROR_WRONG_TYPE unless the plug holds that type. */
FURROW_C_EXPORT FurrowStatus furrow_graph_set_bool(FurrowGraph* graph, const char* plug, int value);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_bool(FurrowGraph* graph, const char* plug, int* value);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_int(FurrowGraph* graph, const char* plug, int64_t value);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_int(FurrowGraph* graph, const char* plug, int64_t* value);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_double(FurrowGraph* graph, const char* plug, double value);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_double(FurrowGraph* graph, const char* plug, double* value);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_string(FurrowGraph* graph, const char* plug, const char* value);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_string(FurrowGraph* graph, const char* plug, const char** value);
/* Fixed-size vectors: vec2 (2), vec3 (3), vec4 (4), quat (4, x y z w), mat4 (16, row-major). */
FURROW_C_EXPORT FurrowStatus furrow_graph_set_vec2(FurrowGraph* graph, const char* plug, const double value[2]);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_vec2(FurrowGraph* graph, const char* plug, double value[2]);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_vec3(FurrowGraph* graph, const char* plug, const double value[3]);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_vec3(FurrowGraph* graph, const char* plug, double value[3]);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_vec4(FurrowGraph* graph, const char* plug, const double value[4]);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_vec4(FurrowGraph* graph, const char* plug, double value[4]);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_quat(FurrowGraph* graph, const char* plug, const double xyzw[4]);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_quat(FurrowGraph* graph, const char* plug, double xyzw[4]);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_mat4(FurrowGraph* graph, const char* plug, const double row_major[16]);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_mat4(FurrowGraph* graph, const char* plug, double row_major[16]);
/* Arrays. Setters copy `count` elements (data may be NULL when count is 0). Getters return a
 * pointer into the graph's storage (no copy; see Lifetime); vec3 arrays as count x 3 doubles. */
FURROW_C_EXPORT FurrowStatus furrow_graph_set_double_array(FurrowGraph* graph, const char* plug, const double* data,
                                                           size_t count);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_double_array(FurrowGraph* graph, const char* plug, const double** data,
                                                           size_t* count);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_int_array(FurrowGraph* graph, const char* plug, const int64_t* data, size_t count);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_int_array(FurrowGraph* graph, const char* plug, const int64_t** data,
                                                        size_t* count);
FURROW_C_EXPORT FurrowStatus furrow_graph_set_vec3_array(FurrowGraph* graph, const char* plug, const double* xyz, size_t count);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_vec3_array(FurrowGraph* graph, const char* plug, const double** xyz, size_t* count);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_string_array_count(FurrowGraph* graph, const char* plug, size_t* count);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_string_array_item(FurrowGraph* graph, const char* plug, size_t index,
                                                                const char** value);
/* JSON text. For json plugs (e.g. wrinkleLines.lines, pose.joints) the record itself; for any
 * other non-object plug, the value's rig-file JSON form (so every plug type can be set and read
 * this way). Malformed text: FURROW_ERROR_INVALID_VALUE with line and column. */
FURROW_C_EXPORT FurrowStatus furrow_graph_set_json(FurrowGraph* graph, const char* plug, const char* json);
FURROW_C_EXPORT FurrowStatus furrow_graph_get_json(FurrowGraph* graph, const char* plug, const char** json);

/* Sets `<pose_node>.joints` (a pose node's host overrides) to `count` joints:
 *   {"<joint_names[i]>": {"rotation": quats_xyzw[4i .. 4i+3],
 *                         "translation": translations[3i .. 3i+2]}, ...}
 * translations may be NULL (rotation only). The pose node's `space` plug says whether these are
 * local (glTF node TRS) or model-space transforms. Names must be distinct. */
FURROW_C_EXPORT FurrowStatus furrow_graph_set_pose(FurrowGraph* graph, const char* pose_node, size_t count,
                                                   const char* const* joint_names, const double* quats_xyzw,
                                                   const double* translations);

/* ----- Objects ------------------------------------------------------------------------------ */

/* Takes a reference to the object a plug holds (computing it if needed). *object is set to
 * NULL, with FURROW_OK, when the plug holds no object (an unconnected object input). The
 * handle must be released with furrow_object_release. */
FURROW_C_EXPORT FurrowStatus furrow_graph_get_object(FurrowGraph* graph, const char* plug, FurrowObject** object);
/* Sets an object input from a held object (e.g. a mesh from another graph). Such a graph cannot
 * be saved as a rig until the input is reset. */
FURROW_C_EXPORT FurrowStatus furrow_graph_set_object(FurrowGraph* graph, const char* plug, const FurrowObject* object);
/* Another handle to the same object (release both). */
FURROW_C_EXPORT FurrowObject* furrow_object_retain(const FurrowObject* object);
FURROW_C_EXPORT void furrow_object_release(FurrowObject* object);
/* "Mesh", "PosedMesh", ... and a one-line summary; owned by the handle. */
FURROW_C_EXPORT const char* furrow_object_type_name(const FurrowObject* object);
FURROW_C_EXPORT const char* furrow_object_summary(const FurrowObject* object);

/* Zero-copy view of the mesh in a Mesh, MergedMesh or PosedMesh object: pointers into the
 * object, valid until the handle is released. Row-major arrays. */
typedef struct FurrowMeshView {
  int32_t vertex_count;     /* N */
  int32_t triangle_count;   /* F */
  const double* positions;  /* N x 3, model units (posed, for a PosedMesh) */
  const double* normals;    /* N x 3, unit; NULL if the mesh has none */
  const double* uvs;        /* N x 2, glTF convention; NULL if none */
  const int32_t* triangles; /* F x 3, counter-clockwise */
} FurrowMeshView;

FURROW_C_EXPORT FurrowStatus furrow_object_mesh_view(const FurrowObject* object, FurrowMeshView* view);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* FURROW_C_FURROW_H */
