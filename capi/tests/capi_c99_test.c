/* SPDX-License-Identifier: MIT */
/* The C API from strict C99 (-std=c99 -Wall -Wextra -Wpedantic -Werror): the header compiles as
 * C, the library links into a C program, and the basic contract holds. Exit status 0 = pass. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <sweepcircle/sweepcircle.h>

static int failures = 0;
#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                              \
    }                                                                          \
  } while (0)

int main(void) {
  /* A unit square and its centre: 4 triangles, hull of 4. */
  const double square[] = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5};
  sweepcircle_triangulation t = SWEEPCIRCLE_TRIANGULATION_INIT;
  sweepcircle_error err;
  int status = sweepcircle_triangulate(square, 5, NULL, &t, &err);
  CHECK(status == SWEEPCIRCLE_OK);
  status = sweepcircle_triangulate(square, 5, NULL, &t, &err); /* refill: frees the first */
  CHECK(status == SWEEPCIRCLE_OK);
  CHECK(err.status == SWEEPCIRCLE_OK && err.message[0] == '\0');
  CHECK(t.num_points == 5 && t.num_triangles == 4 && t.num_hull == 4);
  CHECK(sweepcircle_verify_triangulation(square, 5, &t, &err) == SWEEPCIRCLE_OK);
  CHECK(sweepcircle_verify(square, 5, t.triangles, t.num_triangles, t.halfedges, NULL) ==
        SWEEPCIRCLE_OK);
  {
    sweepcircle_options options;
    sweepcircle_stats stats;
    sweepcircle_options_default(&options);
    options.collect_stats = 1;
    CHECK(sweepcircle_triangulate(square, 5, &options, &t, &err) == SWEEPCIRCLE_OK);
    CHECK(sweepcircle_triangulation_stats(&t, &stats, &err) == SWEEPCIRCLE_OK);
    CHECK(stats.sites == 5 && stats.incircle_tests > 0);
  }
  sweepcircle_triangulation_free(&t);
  CHECK(t.triangles == NULL && t.num_triangles == 0);
  sweepcircle_triangulation_free(&t); /* idempotent */

  {
    const double bad[] = {0, 0, 1, 0, 0, 1, 2, INFINITY};
    status = sweepcircle_triangulate(bad, 4, NULL, &t, &err);
    CHECK(status == SWEEPCIRCLE_NON_FINITE_INPUT);
    CHECK(err.status == status && err.index == 3);
    CHECK(strstr(err.message, "point 3") != NULL);
    CHECK(t.triangles == NULL && t.num_triangles == 0);
  }
  CHECK(sweepcircle_triangulate(NULL, 3, NULL, &t, &err) == SWEEPCIRCLE_INVALID_ARGUMENT);
  CHECK(sweepcircle_triangulate(square, 5, NULL, NULL, NULL) == SWEEPCIRCLE_INVALID_ARGUMENT);
  CHECK(strcmp(sweepcircle_status_string(SWEEPCIRCLE_OK), "ok") == 0);
  CHECK(strlen(sweepcircle_version()) > 0);

  if (failures == 0) printf("capi_c99_test: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
