/* Values: every kind round-trips through set/get, outputs echo, JSON forms agree. */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include <math.h>
#include <stdlib.h>
#include "c_api_check.h"

void test_values(void) {
  FurrowGraph* graph = probe_graph();
  FurrowGraph* copy = NULL;
  int flag = 0;
  int64_t count = 0;
  double x = 0, v[16], m[16], t[3];
  const char* text = NULL;
  const double* doubles = NULL;
  const double* doubles_again = NULL;
  const int64_t* ints = NULL;
  size_t n = 0, i;
  static const double weights[] = {0.125, -3.5, 1e-300};
  static const int64_t ids[] = {-1, 0, 9007199254740993LL};
  static const double points[] = {1, 2, 3, 4, 5, 6};
  static const char* joint_names[] = {"wrist", "index-finger-phalanx-proximal"};
  static const double quats[] = {0, 0, 0, 1, 0.5, 0.5, 0.5, 0.5};
  static const double translations[] = {0, 0.1, 0.2, 1, 2, 3};
  char* saved = NULL;

  /* Defaults read through inputs. */
  CHECK_OK(furrow_graph_get_int(graph, "probe.count", &count));
  CHECK(count == 3);
  CHECK_OK(furrow_graph_get_double(graph, "probe.x", &x));
  CHECK(x == 1.5);

  CHECK_OK(furrow_graph_set_bool(graph, "probe.flag", 1));
  CHECK_OK(furrow_graph_get_bool(graph, "probe.flagOut", &flag));
  CHECK(flag == 1);
  CHECK_OK(furrow_graph_set_int(graph, "probe.count", -42));
  CHECK_OK(furrow_graph_get_int(graph, "probe.countOut", &count));
  CHECK(count == -42);
  CHECK_OK(furrow_graph_set_double(graph, "probe.x", 0.1));
  CHECK_OK(furrow_graph_get_double(graph, "probe.xOut", &x));
  CHECK(x == 0.1);
  CHECK_OK(furrow_graph_get_double(graph, "probe.y", &x));
  CHECK(x == 0.2);
  CHECK_OK(furrow_graph_set_int(graph, "probe.x", 7)); /* ints are accepted by double plugs */
  CHECK_OK(furrow_graph_get_double(graph, "probe.x", &x));
  CHECK(x == 7.0);
  CHECK_OK(furrow_graph_set_string(graph, "probe.label", "h\xc3\xa9llo world"));
  CHECK_OK(furrow_graph_get_string(graph, "probe.labelOut", &text));
  CHECK(text && strcmp(text, "h\xc3\xa9llo world") == 0);

  v[0] = 0.5;
  v[1] = -0.25;
  CHECK_OK(furrow_graph_set_vec2(graph, "probe.uv", v));
  memset(v, 0, sizeof v);
  CHECK_OK(furrow_graph_get_vec2(graph, "probe.uvOut", v));
  CHECK(v[0] == 0.5 && v[1] == -0.25);
  v[0] = 1;
  v[1] = 2;
  v[2] = 3.25;
  CHECK_OK(furrow_graph_set_vec3(graph, "probe.point", v));
  memset(v, 0, sizeof v);
  CHECK_OK(furrow_graph_get_vec3(graph, "probe.pointOut", v));
  CHECK(v[0] == 1 && v[1] == 2 && v[2] == 3.25);
  v[0] = 0.1;
  v[1] = 0.2;
  v[2] = 0.3;
  v[3] = 0.4;
  CHECK_OK(furrow_graph_set_vec4(graph, "probe.color", v));
  memset(v, 0, sizeof v);
  CHECK_OK(furrow_graph_get_vec4(graph, "probe.colorOut", v));
  CHECK(v[0] == 0.1 && v[1] == 0.2 && v[2] == 0.3 && v[3] == 0.4);

  /* Quaternions are x y z w, as in rig files. */
  v[0] = 0.5;
  v[1] = -0.5;
  v[2] = 0.5;
  v[3] = 0.5;
  CHECK_OK(furrow_graph_set_quat(graph, "probe.orientation", v));
  memset(v, 0, sizeof v);
  CHECK_OK(furrow_graph_get_quat(graph, "probe.orientationOut", v));
  CHECK(v[0] == 0.5 && v[1] == -0.5 && v[2] == 0.5 && v[3] == 0.5);
  CHECK_OK(furrow_graph_get_json(graph, "probe.orientation", &text));
  CHECK(text && strcmp(text, "[0.5,-0.5,0.5,0.5]") == 0);

  /* Matrices are row-major, the rows of the rig file's JSON form. */
  for (i = 0; i < 16; ++i) m[i] = (double)i;
  CHECK_OK(furrow_graph_set_mat4(graph, "probe.transform", m));
  memset(v, 0, sizeof v);
  CHECK_OK(furrow_graph_get_mat4(graph, "probe.transformOut", v));
  CHECK(memcmp(v, m, sizeof m) == 0);
  CHECK_OK(furrow_graph_get_json(graph, "probe.transform", &text));
  CHECK(text && strncmp(text, "[[0.0,1.0,2.0,3.0],[4.0,5.0,6.0,7.0]", 36) == 0);

  /* Arrays: copied in, handed out without a copy (two reads of the cache, one pointer). */
  CHECK_OK(furrow_graph_set_double_array(graph, "probe.weights", weights, 3));
  CHECK_OK(furrow_graph_get_double_array(graph, "probe.weightsOut", &doubles, &n));
  CHECK(n == 3 && doubles && memcmp(doubles, weights, sizeof weights) == 0);
  CHECK_OK(furrow_graph_get_double_array(graph, "probe.weightsOut", &doubles_again, &n));
  CHECK(doubles_again == doubles);
  CHECK_OK(furrow_graph_set_double_array(graph, "probe.weights", NULL, 0));
  CHECK_OK(furrow_graph_get_double_array(graph, "probe.weights", &doubles, &n));
  CHECK(n == 0);
  CHECK_OK(furrow_graph_set_int_array(graph, "probe.ids", ids, 3));
  CHECK_OK(furrow_graph_get_int_array(graph, "probe.idsOut", &ints, &n));
  CHECK(n == 3 && ints && ints[0] == -1 && ints[2] == 9007199254740993LL);
  CHECK_OK(furrow_graph_set_vec3_array(graph, "probe.points", points, 2));
  CHECK_OK(furrow_graph_get_vec3_array(graph, "probe.pointsOut", &doubles, &n));
  CHECK(n == 2 && doubles && memcmp(doubles, points, sizeof points) == 0);
  CHECK_OK(furrow_graph_get_string_array_count(graph, "probe.names", &n));
  CHECK(n == 2);
  CHECK_OK(furrow_graph_get_string_array_item(graph, "probe.names", 1, &text));
  CHECK(text && strcmp(text, "linear") == 0);
  EXPECT_ERROR(furrow_graph_get_string_array_item(graph, "probe.names", 2, &text), FURROW_ERROR_INVALID_ARGUMENT, "probe.names",
               NULL);

  /* JSON: json plugs take records; other plugs their rig-file form. */
  CHECK_OK(furrow_graph_set_json(graph, "probe.record", "{\"b\": [1, 2], \"a\": \"x\"}"));
  CHECK_OK(furrow_graph_get_json(graph, "probe.recordOut", &text));
  CHECK(text && strcmp(text, "{\"a\":\"x\",\"b\":[1,2]}") == 0);
  CHECK_OK(furrow_graph_set_json(graph, "probe.point", "[4, 5, 6]"));
  CHECK_OK(furrow_graph_get_vec3(graph, "probe.point", v));
  CHECK(v[0] == 4 && v[1] == 5 && v[2] == 6);
  CHECK_OK(furrow_graph_set_json(graph, "probe.mode", "\"square\""));
  CHECK_OK(furrow_graph_get_string(graph, "probe.modeOut", &text));
  CHECK(text && strcmp(text, "square") == 0);

  /* A pose: joints with rotations and optional translations. */
  CHECK_OK(furrow_graph_set_pose(graph, "probe", 2, joint_names, quats, translations));
  CHECK_OK(furrow_graph_get_json(graph, "probe.jointsOut", &text));
  CHECK(text && strcmp(text,
                       "{\"index-finger-phalanx-proximal\":{\"rotation\":[0.5,0.5,0.5,0.5],"
                       "\"translation\":[1.0,2.0,3.0]},\"wrist\":{\"rotation\":[0.0,0.0,0.0,1.0],"
                       "\"translation\":[0.0,0.1,0.2]}}") == 0);
  CHECK_OK(furrow_graph_set_pose(graph, "probe", 1, joint_names, quats, NULL));
  CHECK_OK(furrow_graph_get_json(graph, "probe.joints", &text));
  CHECK(text && strcmp(text, "{\"wrist\":{\"rotation\":[0.0,0.0,0.0,1.0]}}") == 0);
  {
    const char* twice[] = {"wrist", "wrist"};
    double bad[8] = {0, 0, 0, 1, 0, 0, 0, 1};
    EXPECT_ERROR(furrow_graph_set_pose(graph, "probe", 2, twice, quats, NULL), FURROW_ERROR_INVALID_ARGUMENT, "wrist", "twice");
    bad[4] = NAN;
    EXPECT_ERROR(furrow_graph_set_pose(graph, "probe", 2, joint_names, bad, NULL), FURROW_ERROR_INVALID_VALUE,
                 "index-finger-phalanx-proximal", "non-finite");
    /* the refused poses changed nothing */
    CHECK_OK(furrow_graph_get_json(graph, "probe.joints", &text));
    CHECK(text && strcmp(text, "{\"wrist\":{\"rotation\":[0.0,0.0,0.0,1.0]}}") == 0);
  }

  /* Context: time-dependent outputs follow it. */
  CHECK_OK(furrow_graph_set_context(graph, 12.0 / 24.0, 12.0, 24.0));
  CHECK_OK(furrow_graph_get_double(graph, "probe.frame", &x));
  CHECK(x == 12.0);
  CHECK_OK(furrow_graph_get_context(graph, &t[0], &t[1], &t[2]));
  CHECK(t[0] == 0.5 && t[1] == 12.0 && t[2] == 24.0);

  /* Connections. */
  CHECK_OK(furrow_graph_add_node(graph, "cProbe", "next"));
  CHECK_OK(furrow_graph_connect(graph, "probe.y", "next.x"));
  CHECK_OK(furrow_graph_source_of(graph, "next.x", &text));
  CHECK(text && strcmp(text, "probe.y") == 0);
  CHECK_OK(furrow_graph_get_double(graph, "next.y", &x));
  CHECK(x == 28.0); /* probe.x = 7 -> probe.y = 14 -> next.y = 28 */
  CHECK_OK(furrow_graph_disconnect(graph, "next.x"));
  CHECK_OK(furrow_graph_source_of(graph, "next.x", &text));
  CHECK(text && strcmp(text, "") == 0);
  CHECK_OK(furrow_graph_reset_value(graph, "probe.x"));
  CHECK_OK(furrow_graph_get_double(graph, "probe.x", &x));
  CHECK(x == 1.5);

  /* Save -> load -> save gives the same text. */
  CHECK_OK(furrow_graph_save_rig_text(graph, &text));
  saved = text ? strdup(text) : NULL;
  CHECK(saved && strstr(saved, "\"cProbe\""));
  CHECK_OK(furrow_graph_load_rig_text(saved, "saved.json", NULL, &copy));
  if (copy) {
    CHECK_OK(furrow_graph_save_rig_text(copy, &text));
    CHECK(text && saved && strcmp(text, saved) == 0);
    CHECK_OK(furrow_graph_get_int(copy, "probe.count", &count));
    CHECK(count == -42);
  }
  furrow_graph_destroy(copy);
  copy = NULL;
  CHECK_OK(furrow_graph_save_rig(graph, "c_api_saved_rig.json"));
  CHECK_OK(furrow_graph_load_rig("c_api_saved_rig.json", &copy));
  if (copy) {
    CHECK_OK(furrow_graph_save_rig_text(copy, &text));
    CHECK(text && saved && strcmp(text, saved) == 0);
  }
  free(saved);
  furrow_graph_destroy(copy);
  furrow_graph_destroy(graph);
}
