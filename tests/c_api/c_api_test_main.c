/* Tests of the Furrow C API, written in C99 (compiled as C). One section per ctest case:
 *   c_api_test <section> <probe plugin path>
 * Sections: types, values (c_api_test_values.c), errors (c_api_test_errors.c), mesh, rig
 * (c_api_test_mesh.c), threads. */
#include "c_api_check.h"

#include <pthread.h>

int failures = 0;
const char* plugin_path = NULL;

void expect_error(FurrowStatus got, FurrowStatus want, const char* needle1, const char* needle2, const char* call, int line) {
  const char* message = furrow_last_error();
  if (got != want) {
    fprintf(stderr, "line %d: %s -> %s, expected %s (%s)\n", line, call, furrow_status_name(got), furrow_status_name(want),
            message);
    ++failures;
    return;
  }
  if ((needle1 && !strstr(message, needle1)) || (needle2 && !strstr(message, needle2))) {
    fprintf(stderr, "line %d: %s: message '%s' lacks '%s' / '%s'\n", line, call, message, needle1 ? needle1 : "",
            needle2 ? needle2 : "");
    ++failures;
  }
}
#define EXPECT_ERROR(call, want, n1, n2) expect_error((call), (want), (n1), (n2), #call, __LINE__)

FurrowGraph* probe_graph(void) {
  FurrowGraph* graph = NULL;
  CHECK_OK(furrow_load_plugin(plugin_path));
  CHECK_OK(furrow_graph_create(&graph));
  CHECK_OK(furrow_graph_add_node(graph, "cProbe", "probe"));
  return graph;
}

/* ----- types: the registry and a graph's nodes and plugs --------------------------------- */
void test_types(void) {
  size_t count = 0, i;
  FurrowNodeTypeInfo info = {0}, found = {0};
  FurrowPlugInfo plug = {0};
  const char* previous = "";
  const char* text = NULL;
  int saw_mesh_output = 0, saw_file = 0;
  FurrowGraph* graph = NULL;

  CHECK(strcmp(furrow_version(), "") != 0);
  CHECK(furrow_c_api_version() == FURROW_C_API_VERSION);
  CHECK_OK(furrow_node_type_count(&count));
  CHECK(count >= 7); /* the builtin nodes: meshSource, wrinkleLines, voronoiRegion, remesh, merge, ... */
  for (i = 0; i < count; ++i) {
    CHECK_OK(furrow_node_type_at(i, &info));
    if (!info.name) break;
    CHECK(strcmp(previous, info.name) < 0); /* name order, no duplicates */
    CHECK(info.doc && info.version >= 1);
    CHECK_OK(furrow_node_type_find(info.name, &found));
    CHECK(found.name == info.name && found.plug_count == info.plug_count); /* registry-owned */
    previous = info.name;
  }
  EXPECT_ERROR(furrow_node_type_at(count, &info), FURROW_ERROR_INVALID_ARGUMENT, "out of range", NULL);
  EXPECT_ERROR(furrow_node_type_find("noSuchType", &info), FURROW_ERROR_UNKNOWN_NODE_TYPE, "noSuchType", "meshSource");

  CHECK_OK(furrow_node_type_find("meshSource", &info));
  CHECK(info.doc && strlen(info.doc) > 0);
  for (i = 0; i < info.plug_count; ++i) {
    CHECK_OK(furrow_node_type_plug("meshSource", i, &plug));
    if (!plug.name) break;
    if (strcmp(plug.name, "file") == 0) {
      saw_file = 1;
      CHECK(plug.direction == FURROW_INPUT && plug.type == FURROW_TYPE_STRING && plug.is_path);
      CHECK(strcmp(plug.type_name, "string") == 0 && strlen(plug.doc) > 0);
    }
    if (strcmp(plug.name, "mesh") == 0) {
      saw_mesh_output = 1;
      CHECK(plug.direction == FURROW_OUTPUT && plug.type == FURROW_TYPE_OBJECT);
      CHECK(strcmp(plug.object_type, "Mesh") == 0 && strcmp(plug.type_name, "object") == 0);
    }
  }
  CHECK(saw_file && saw_mesh_output);
  EXPECT_ERROR(furrow_node_type_plug("meshSource", info.plug_count, &plug), FURROW_ERROR_INVALID_ARGUMENT, "meshSource", NULL);

  /* Ranges and choices, on the probe plugin's node. */
  graph = probe_graph();
  CHECK_OK(furrow_graph_plug_info(graph, "probe.unit", &plug));
  CHECK(plug.has_minimum && plug.has_maximum && plug.minimum == 0.0 && plug.maximum == 1.0);
  CHECK_OK(furrow_graph_plug_info(graph, "probe.mode", &plug));
  CHECK(plug.choice_count == 2 && !plug.has_minimum);
  CHECK_OK(furrow_node_type_find("cProbe", &info));
  for (i = 0; i < info.plug_count; ++i) {
    FurrowPlugInfo p = {0};
    CHECK_OK(furrow_node_type_plug("cProbe", i, &p));
    if (p.name && strcmp(p.name, "mode") == 0) {
      const char* choice = NULL;
      CHECK_OK(furrow_node_type_plug_choice("cProbe", i, 1, &choice));
      CHECK(choice && strcmp(choice, "square") == 0);
      EXPECT_ERROR(furrow_node_type_plug_choice("cProbe", i, 2, &choice), FURROW_ERROR_INVALID_ARGUMENT, "mode", NULL);
    }
  }
  CHECK_OK(furrow_graph_plug_info(graph, "probe.pointsOut", &plug));
  CHECK(plug.direction == FURROW_OUTPUT && plug.type == FURROW_TYPE_VEC3_ARRAY && plug.type_name &&
        strcmp(plug.type_name, "vec3[]") == 0);

  /* Nodes of a graph, in the order they were added. */
  CHECK_OK(furrow_graph_add_node(graph, "meshSource", "hand"));
  CHECK_OK(furrow_graph_add_node(graph, "cProbe", "second"));
  CHECK_OK(furrow_graph_node_count(graph, &count));
  CHECK(count == 3);
  CHECK_OK(furrow_graph_node_name(graph, 1, &text));
  CHECK(text && strcmp(text, "hand") == 0);
  CHECK_OK(furrow_graph_node_name(graph, 2, &text));
  CHECK(text && strcmp(text, "second") == 0);
  EXPECT_ERROR(furrow_graph_node_name(graph, 3, &text), FURROW_ERROR_INVALID_ARGUMENT, "3", NULL);
  CHECK_OK(furrow_graph_node_type(graph, "hand", &text));
  CHECK(text && strcmp(text, "meshSource") == 0);
  CHECK_OK(furrow_graph_remove_node(graph, "hand"));
  CHECK_OK(furrow_graph_node_count(graph, &count));
  CHECK(count == 2);
  furrow_graph_destroy(graph);
  furrow_graph_destroy(NULL); /* allowed */
}

/* ----- threads: separate graphs on separate threads; per-thread error messages ------------ */
static void* thread_body(void* argument) {
  const double scale = *(const double*)argument;
  FurrowGraph* graph = NULL;
  double y = 0;
  int i;
  char node[32];
  if (furrow_graph_create(&graph) != FURROW_OK) return (void*)1;
  for (i = 0; i < 200; ++i) {
    snprintf(node, sizeof node, "p%d", i);
    if (furrow_graph_add_node(graph, "cProbe", node) != FURROW_OK) return (void*)1;
    if (i > 0) {
      char from[40], to[40];
      snprintf(from, sizeof from, "p%d.y", i - 1);
      snprintf(to, sizeof to, "p%d.x", i);
      if (furrow_graph_connect(graph, from, to) != FURROW_OK) return (void*)1;
    }
  }
  if (furrow_graph_set_double(graph, "p0.x", scale) != FURROW_OK) return (void*)1;
  if (furrow_graph_get_double(graph, "p10.y", &y) != FURROW_OK || y != scale * 2048.0) return (void*)1;
  /* this thread's error does not leak into the other thread's message */
  if (furrow_graph_get_double(graph, "missing.y", &y) != FURROW_ERROR_UNKNOWN_NODE) return (void*)1;
  if (!strstr(furrow_last_error(), "missing")) return (void*)1;
  furrow_graph_destroy(graph);
  return NULL;
}

void test_threads(void) {
  pthread_t threads[2];
  double scales[2] = {1.0, 0.5};
  void* results[2] = {(void*)1, (void*)1};
  int i;
  CHECK_OK(furrow_load_plugin(plugin_path)); /* before the threads start */
  for (i = 0; i < 2; ++i) CHECK(pthread_create(&threads[i], NULL, thread_body, &scales[i]) == 0);
  for (i = 0; i < 2; ++i) CHECK(pthread_join(threads[i], &results[i]) == 0);
  CHECK(results[0] == NULL && results[1] == NULL);
  CHECK(strcmp(furrow_last_error(), "") == 0); /* the main thread saw no error */
}

int main(int argc, char** argv) {
  const char* section = argc > 1 ? argv[1] : "";
  plugin_path = argc > 2 ? argv[2] : "";
  if (strcmp(section, "types") == 0) test_types();
  else if (strcmp(section, "values") == 0) test_values();
  else if (strcmp(section, "errors") == 0) test_errors();
  else if (strcmp(section, "mesh") == 0) test_mesh();
  else if (strcmp(section, "rig") == 0) test_rig();
  else if (strcmp(section, "threads") == 0) test_threads();
  else {
    fprintf(stderr, "usage: %s types|values|errors|mesh|rig|threads PLUGIN\n", argv[0]);
    return 2;
  }
  if (failures) fprintf(stderr, "%s: %d check(s) failed\n", section, failures);
  return failures ? 1 : 0;
}
