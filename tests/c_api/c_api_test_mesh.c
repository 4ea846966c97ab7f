/* Meshes: a meshSource on a generated OBJ grid, zero-copy views; the sample hand rig at two frames. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <unistd.h>
#include "c_api_check.h"

enum { NX = 5, NY = 4 };

static void write_grid(const char* path) {
  FILE* file = fopen(path, "w");
  int i, j;
  CHECK(file != NULL);
  if (!file) return;
  for (j = 0; j < NY; ++j)
    for (i = 0; i < NX; ++i) fprintf(file, "v %d %d 0\n", i, j);
  for (j = 0; j < NY; ++j)
    for (i = 0; i < NX; ++i) fprintf(file, "vt %.17g %.17g\n", i / (double)(NX - 1), j / (double)(NY - 1));
  for (j = 0; j + 1 < NY; ++j)
    for (i = 0; i + 1 < NX; ++i) {
      const int a = j * NX + i + 1, b = a + 1, c = a + NX + 1, d = a + NX; /* 1-based, CCW seen from +z */
      fprintf(file, "f %d/%d %d/%d %d/%d\nf %d/%d %d/%d %d/%d\n", a, a, b, b, c, c, a, a, c, c, d, d);
    }
  fclose(file);
}

static void check_mesh_view(const FurrowMeshView* view) {
  int32_t t, k;
  double area = 0;
  CHECK(view->vertex_count == NX * NY);
  CHECK(view->triangle_count == 2 * (NX - 1) * (NY - 1));
  CHECK(view->positions && view->normals && view->uvs && view->triangles);
  if (!view->positions || !view->normals || !view->uvs || !view->triangles) return;
  for (k = 0; k < view->vertex_count; ++k) {
    const double* p = view->positions + 3 * k;
    const double* n = view->normals + 3 * k;
    const double* uv = view->uvs + 2 * k;
    CHECK(p[2] == 0.0);
    /* each vertex keeps its own UV, converted to glTF's convention (v flipped) */
    CHECK(fabs(uv[0] - p[0] / (NX - 1)) < 1e-12 && fabs(uv[1] - (1.0 - p[1] / (NY - 1))) < 1e-12);
    CHECK(fabs(n[0]) < 1e-12 && fabs(n[1]) < 1e-12 && fabs(n[2] - 1.0) < 1e-12);
  }
  for (t = 0; t < view->triangle_count; ++t) {
    const int32_t* tri = view->triangles + 3 * t;
    const double *a, *b, *c;
    double cross;
    CHECK(tri[0] >= 0 && tri[0] < view->vertex_count && tri[1] >= 0 && tri[1] < view->vertex_count && tri[2] >= 0 &&
          tri[2] < view->vertex_count);
    if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0 || tri[0] >= view->vertex_count || tri[1] >= view->vertex_count ||
        tri[2] >= view->vertex_count)
      continue;
    a = view->positions + 3 * tri[0];
    b = view->positions + 3 * tri[1];
    c = view->positions + 3 * tri[2];
    cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    CHECK(cross > 0); /* windings kept: counter-clockwise from +z */
    area += 0.5 * cross;
  }
  CHECK(fabs(area - (NX - 1) * (NY - 1)) < 1e-12);
}

void test_mesh(void) {
  FurrowGraph* graph = NULL;
  FurrowGraph* other = NULL;
  FurrowObject *mesh = NULL, *again = NULL, *kept = NULL, *empty = (FurrowObject*)0x1;
  FurrowMeshView view = {0}, view_again = {0}, view_kept = {0};
  char path[4096];
  size_t warnings = 0;

  CHECK(getcwd(path, sizeof path - 32) != NULL);
  strcat(path, "/c_api_grid.obj");
  write_grid(path);
  CHECK_OK(furrow_graph_create(&graph));
  CHECK_OK(furrow_graph_add_node(graph, "meshSource", "grid"));
  CHECK_OK(furrow_graph_set_string(graph, "grid.file", path));
  CHECK_OK(furrow_graph_get_object(graph, "grid.mesh", &mesh));
  CHECK(mesh && strcmp(furrow_object_type_name(mesh), "Mesh") == 0);
  CHECK(mesh && strstr(furrow_object_summary(mesh), "20"));
  CHECK_OK(furrow_graph_node_warning_count(graph, "grid", &warnings));
  CHECK(warnings >= 1); /* the OBJ has no normals: computed, with a warning */
  CHECK_OK(furrow_object_mesh_view(mesh, &view));
  check_mesh_view(&view);

  /* No copies: a second read, and a retained handle, see the same arrays. */
  CHECK_OK(furrow_graph_get_object(graph, "grid.mesh", &again));
  CHECK_OK(furrow_object_mesh_view(again, &view_again));
  CHECK(view_again.positions == view.positions && view_again.triangles == view.triangles);
  kept = furrow_object_retain(mesh);
  CHECK_OK(furrow_object_mesh_view(kept, &view_kept));
  CHECK(view_kept.positions == view.positions);

  /* An object moves into another graph by reference. */
  CHECK_OK(furrow_graph_create(&other));
  CHECK_OK(furrow_graph_add_node(other, "merge", "merge"));
  CHECK_OK(furrow_graph_get_object(other, "merge.mesh", &empty));
  CHECK(empty == NULL); /* an unconnected object input holds none */
  CHECK_OK(furrow_graph_set_object(other, "merge.mesh", mesh));
  CHECK_OK(furrow_graph_get_object(other, "merge.mesh", &empty));
  if (empty) {
    FurrowMeshView moved = {0};
    CHECK_OK(furrow_object_mesh_view(empty, &moved));
    CHECK(moved.positions == view.positions);
  }
  furrow_object_release(empty);
  {
    const char* text = NULL;
    /* a host-set object has no rig-file form */
    EXPECT_ERROR(furrow_graph_save_rig_text(other, &text), FURROW_ERROR_INVALID_VALUE, "merge", NULL);
  }
  furrow_graph_destroy(other);

  /* Objects outlive edits and the graph itself. */
  CHECK_OK(furrow_graph_set_string(graph, "grid.file", ""));
  furrow_graph_destroy(graph);
  check_mesh_view(&view_kept);
  furrow_object_release(mesh);
  furrow_object_release(again);
  check_mesh_view(&view_kept); /* still held by `kept` */
  furrow_object_release(kept);
  furrow_object_release(NULL);
}

/* ----- rig: the sample hand rig, evaluated at two frames ----------------------------------- */
static int has_node(FurrowGraph* graph, const char* name) {
  size_t count = 0, i;
  const char* node = NULL;
  CHECK_OK(furrow_graph_node_count(graph, &count));
  for (i = 0; i < count; ++i) {
    CHECK_OK(furrow_graph_node_name(graph, i, &node));
    if (node && strcmp(node, name) == 0) return 1;
  }
  return 0;
}

void test_rig(void) {
  const char* source = getenv("FURROW_SOURCE_DIR");
  char rig[4096], asset[4096];
  FurrowGraph* graph = NULL;
  FurrowObject *merged = NULL, *first = NULL, *second = NULL;
  FurrowMeshView merged_view = {0}, first_view = {0}, second_view = {0};
  FILE* probe;
  int32_t k;
  double moved = 0;
  static const char* joints[] = {"index-finger-phalanx-proximal"};
  static const double bent[] = {0.5, 0, 0, 0.8660254037844386}; /* 60 degrees about x */

  if (!source) {
    printf("SKIP rig: FURROW_SOURCE_DIR is not set\n");
    return;
  }
  snprintf(asset, sizeof asset, "%s/samples/assets/left.glb", source);
  snprintf(rig, sizeof rig, "%s/samples/hand_rig.json", source);
  probe = fopen(asset, "rb");
  if (!probe) {
    printf("SKIP rig: %s is missing (samples/fetch_sample.sh)\n", asset);
    return;
  }
  fclose(probe);
  CHECK_OK(furrow_graph_load_rig(rig, &graph));
  if (!graph) return;
  if (!has_node(graph, "skin")) {
    printf("SKIP rig: %s has no node named 'skin' yet\n", rig);
    furrow_graph_destroy(graph);
    return;
  }
  CHECK_OK(furrow_graph_get_object(graph, "merge.merged", &merged));
  CHECK(merged != NULL);
  if (merged) CHECK_OK(furrow_object_mesh_view(merged, &merged_view));

  CHECK_OK(furrow_graph_set_context(graph, 0.0, 0.0, 24.0));
  CHECK_OK(furrow_graph_get_object(graph, "skin.mesh", &first));
  CHECK(first && strcmp(furrow_object_type_name(first), "PosedMesh") == 0);
  CHECK_OK(furrow_graph_set_context(graph, 1.0 / 24.0, 1.0, 24.0));
  CHECK_OK(furrow_graph_set_pose(graph, "pose", 1, joints, bent, NULL));
  CHECK_OK(furrow_graph_get_object(graph, "skin.mesh", &second));
  if (merged && first && second) {
    CHECK_OK(furrow_object_mesh_view(first, &first_view));
    CHECK_OK(furrow_object_mesh_view(second, &second_view));
    /* topology is fixed by the merge and shared, not copied, by every posed mesh */
    CHECK(first_view.vertex_count == merged_view.vertex_count);
    CHECK(second_view.vertex_count == merged_view.vertex_count);
    CHECK(first_view.triangles == merged_view.triangles && second_view.triangles == merged_view.triangles);
    CHECK(second_view.positions != first_view.positions);
    for (k = 0; k < 3 * first_view.vertex_count; ++k) {
      CHECK(isfinite(second_view.positions[k]));
      moved = fmax(moved, fabs(second_view.positions[k] - first_view.positions[k]));
    }
    CHECK(moved > 1e-4); /* bending a finger by 60 degrees moves it by more than 0.1 mm */
    printf("rig: %d vertices, %d triangles; bending the index finger moved vertices by up to %g m\n", merged_view.vertex_count,
           merged_view.triangle_count, moved);
  }
  furrow_object_release(merged);
  furrow_object_release(first);
  furrow_object_release(second);
  furrow_graph_destroy(graph);
}
