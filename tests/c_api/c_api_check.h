/* Checks shared by the C API test's sections (C99). */
#ifndef FURROW_C_API_CHECK_H
#define FURROW_C_API_CHECK_H
#include "furrow/c/furrow.h"

#include <stdio.h>
#include <string.h>

extern int failures;            /* checks failed so far */
extern const char* plugin_path; /* the probe plugin (cProbe, cFail node types) */

#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                              \
    }                                                                          \
  } while (0)

#define CHECK_OK(call)                                                                                                  \
  do {                                                                                                                  \
    FurrowStatus s_ = (call);                                                                                           \
    if (s_ != FURROW_OK) {                                                                                              \
      fprintf(stderr, "%s:%d: %s -> %s: %s\n", __FILE__, __LINE__, #call, furrow_status_name(s_), furrow_last_error()); \
      ++failures;                                                                                                       \
    }                                                                                                                   \
  } while (0)

/* The call must fail with `want`, and the message must contain both needles (NULL = any). */
void expect_error(FurrowStatus got, FurrowStatus want, const char* needle1, const char* needle2, const char* call, int line);
#define EXPECT_ERROR(call, want, n1, n2) expect_error((call), (want), (n1), (n2), #call, __LINE__)

/* A new graph with the probe plugin loaded and one cProbe node called "probe". */
FurrowGraph* probe_graph(void);

void test_types(void);
void test_values(void);
void test_errors(void);
void test_mesh(void);
void test_rig(void);
void test_threads(void);

#endif
