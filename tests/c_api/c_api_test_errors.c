/* Errors: codes, messages naming the culprit, and a graph that stays usable. */
#include <math.h>
#include "c_api_check.h"

static void check_still_usable(FurrowGraph* graph) {
  double y = 0;
  CHECK_OK(furrow_graph_set_double(graph, "first.x", 3.0));
  CHECK_OK(furrow_graph_get_double(graph, "first.y", &y));
  CHECK(y == 6.0);
  CHECK(strcmp(furrow_last_error(), "") == 0); /* a success clears the message */
}

void test_errors(void) {
  FurrowGraph* graph = probe_graph();
  FurrowGraph* none = (FurrowGraph*)0x1;
  const char* text = NULL;
  double v[3] = {1, 2, 3}, x = 0;
  size_t n = 0;
  FILE* file = NULL;

  CHECK_OK(furrow_graph_add_node(graph, "cProbe", "first"));
  CHECK_OK(furrow_graph_add_node(graph, "cProbe", "second"));

  EXPECT_ERROR(furrow_graph_add_node(graph, "noSuchType", "mystery"), FURROW_ERROR_UNKNOWN_NODE_TYPE, "noSuchType", "mystery");
  check_still_usable(graph);
  EXPECT_ERROR(furrow_graph_add_node(graph, "cProbe", "first"), FURROW_ERROR_INVALID_EDIT, "first", NULL);
  EXPECT_ERROR(furrow_graph_add_node(graph, "cProbe", "bad name"), FURROW_ERROR_INVALID_EDIT, "bad name", NULL);
  EXPECT_ERROR(furrow_graph_set_vec3(graph, "first.x", v), FURROW_ERROR_WRONG_TYPE, "first.x", "double");
  EXPECT_ERROR(furrow_graph_get_vec3(graph, "first.y", v), FURROW_ERROR_WRONG_TYPE, "first.y", "vec3");
  EXPECT_ERROR(furrow_graph_set_double(graph, "first.count", 1.5), FURROW_ERROR_WRONG_TYPE, "first.count", "int");
  EXPECT_ERROR(furrow_graph_set_double(graph, "first.nope", 1.0), FURROW_ERROR_UNKNOWN_PLUG, "first", "nope");
  EXPECT_ERROR(furrow_graph_get_double(graph, "ghost.x", &x), FURROW_ERROR_UNKNOWN_NODE, "ghost", NULL);
  EXPECT_ERROR(furrow_graph_get_double(graph, "firstx", &x), FURROW_ERROR_INVALID_ARGUMENT, "firstx", NULL);
  EXPECT_ERROR(furrow_graph_set_double(graph, "first.unit", 1.5), FURROW_ERROR_INVALID_VALUE, "unit", NULL);
  EXPECT_ERROR(furrow_graph_set_double(graph, "first.x", NAN), FURROW_ERROR_INVALID_VALUE, "x", NULL);
  EXPECT_ERROR(furrow_graph_set_string(graph, "first.mode", "cubic"), FURROW_ERROR_INVALID_VALUE, "cubic", NULL);
  EXPECT_ERROR(furrow_graph_set_int(graph, "first.label", 1), FURROW_ERROR_WRONG_TYPE, "first.label", "string");
  EXPECT_ERROR(furrow_graph_set_double(graph, "first.xOut", 1.0), FURROW_ERROR_INVALID_VALUE, "first.xOut", "output");
  EXPECT_ERROR(furrow_graph_set_json(graph, "first.record", "{\"a\": [1, 2}"), FURROW_ERROR_INVALID_VALUE, "first.record",
               "malformed JSON");
  EXPECT_ERROR(furrow_graph_set_json(graph, "first.point", "[1, 2]"), FURROW_ERROR_INVALID_VALUE, NULL, NULL);
  EXPECT_ERROR(furrow_graph_set_context(graph, 0, 0, 0), FURROW_ERROR_INVALID_VALUE, "fps", NULL);
  EXPECT_ERROR(furrow_graph_set_double(NULL, "first.x", 1.0), FURROW_ERROR_INVALID_ARGUMENT, "graph", NULL);
  EXPECT_ERROR(furrow_graph_set_double(graph, NULL, 1.0), FURROW_ERROR_INVALID_ARGUMENT, "plug", NULL);
  EXPECT_ERROR(furrow_graph_set_pose(graph, "first", 0, NULL, NULL, NULL), FURROW_OK, NULL, NULL);
  EXPECT_ERROR(furrow_graph_set_pose(graph, "ghost", 0, NULL, NULL, NULL), FURROW_ERROR_UNKNOWN_NODE, "ghost", NULL);
  check_still_usable(graph);

  /* Connections: a cycle is refused with its members named; so is a second source. */
  CHECK_OK(furrow_graph_connect(graph, "first.y", "second.x"));
  EXPECT_ERROR(furrow_graph_connect(graph, "second.y", "first.x"), FURROW_ERROR_INVALID_EDIT, "first", "second");
  EXPECT_ERROR(furrow_graph_connect(graph, "probe.y", "second.x"), FURROW_ERROR_INVALID_EDIT, "second", "first.y");
  EXPECT_ERROR(furrow_graph_connect(graph, "probe.label", "second.point"), FURROW_ERROR_INVALID_EDIT, NULL, NULL);
  EXPECT_ERROR(furrow_graph_connect(graph, "probe.y", "second.missing"), FURROW_ERROR_UNKNOWN_PLUG, "missing", NULL);
  EXPECT_ERROR(furrow_graph_set_double(graph, "second.x", 1.0), FURROW_ERROR_INVALID_VALUE, "second", "connected");
  check_still_usable(graph);
  CHECK_OK(furrow_graph_get_double(graph, "second.y", &x));
  CHECK(x == 12.0);

  /* A failing compute: COMPUTE naming the node, the node's error, recovery after an edit. */
  CHECK_OK(furrow_graph_add_node(graph, "cFail", "breaker"));
  EXPECT_ERROR(furrow_graph_evaluate(graph, "breaker.out"), FURROW_ERROR_COMPUTE, "breaker", "asked to fail");
  EXPECT_ERROR(furrow_graph_get_double(graph, "breaker.out", &x), FURROW_ERROR_COMPUTE, "breaker", NULL);
  CHECK_OK(furrow_graph_node_error(graph, "breaker", &text));
  CHECK(text && strstr(text, "asked to fail"));
  check_still_usable(graph);
  CHECK_OK(furrow_graph_set_bool(graph, "breaker.fail", 0));
  CHECK_OK(furrow_graph_get_double(graph, "breaker.out", &x));
  CHECK(x == 1.0);
  CHECK_OK(furrow_graph_node_error(graph, "breaker", &text));
  CHECK(text && strcmp(text, "") == 0);
  CHECK_OK(furrow_graph_node_warning_count(graph, "breaker", &n));
  CHECK(n == 1);
  CHECK_OK(furrow_graph_node_warning(graph, "breaker", 0, &text));
  CHECK(text && strcmp(text, "computed while not failing") == 0);
  EXPECT_ERROR(furrow_graph_node_warning(graph, "breaker", 1, &text), FURROW_ERROR_INVALID_ARGUMENT, "breaker", NULL);

  /* Objects: a non-mesh object has no view. */
  {
    FurrowObject* token = NULL;
    FurrowMeshView view = {0};
    CHECK_OK(furrow_graph_get_object(graph, "probe.token", &token));
    CHECK(token && strcmp(furrow_object_type_name(token), "Token") == 0);
    EXPECT_ERROR(furrow_object_mesh_view(token, &view), FURROW_ERROR_NOT_A_MESH, "Token", NULL);
    EXPECT_ERROR(furrow_graph_get_object(graph, "probe.x", &token), FURROW_ERROR_WRONG_TYPE, "probe.x", NULL);
    EXPECT_ERROR(furrow_graph_set_object(graph, "probe.x", token), FURROW_ERROR_WRONG_TYPE, "probe.x", NULL);
    EXPECT_ERROR(furrow_object_mesh_view(NULL, &view), FURROW_ERROR_INVALID_ARGUMENT, "object", NULL);
    furrow_object_release(token);
  }

  /* Rig files: missing, malformed, with a bad node; nothing is half-loaded. */
  EXPECT_ERROR(furrow_graph_load_rig("no/such/rig.json", &none), FURROW_ERROR_FILE, "no/such/rig.json", NULL);
  CHECK(none == (FurrowGraph*)0x1); /* out-parameters untouched on failure */
  file = fopen("c_api_malformed_rig.json", "w");
  CHECK(file != NULL);
  if (file) {
    fputs("{\"format\": 1,\n \"nodes\": [\n", file);
    fclose(file);
  }
  EXPECT_ERROR(furrow_graph_load_rig("c_api_malformed_rig.json", &none), FURROW_ERROR_RIG_LOAD, "c_api_malformed_rig.json", NULL);
  EXPECT_ERROR(furrow_graph_load_rig_text("{\"format\": 1, \"nodes\": [{\"type\": \"noSuchType\", "
                                          "\"typeVersion\": 1, \"name\": \"n\"}], \"connections\": []}",
                                          "inline.json", NULL, &none),
               FURROW_ERROR_RIG_LOAD, "inline.json", "noSuchType");
  CHECK(none == (FurrowGraph*)0x1);
  EXPECT_ERROR(furrow_graph_save_rig(graph, "no/such/folder/rig.json"), FURROW_ERROR_FILE, "no/such/folder", NULL);
  EXPECT_ERROR(furrow_load_plugin("no/such/plugin.so"), FURROW_ERROR_PLUGIN, "no/such/plugin.so", NULL);
  check_still_usable(graph);
  furrow_graph_destroy(graph);
}
