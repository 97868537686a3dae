/* SPDX-License-Identifier: MIT */
/* Triangulates the same small mesh as the C++ and Fortran examples through the C API, prints
 * it and checks it with the exact verifier; then shows the error report for a NaN input. */
#include <math.h>
#include <stdio.h>

#include <sweepcircle/sweepcircle.h>

int main(void) {
  /* x, y of each point: a 3 x 3 grid, two inner points, and point 4 again (a duplicate). */
  const double xy[] = {0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1, 0, 2, 1, 2, 2, 2,
                       0.5, 0.5, 1.5, 1.25, 1, 1};
  const size_t n = sizeof xy / sizeof xy[0] / 2;
  sweepcircle_triangulation t = SWEEPCIRCLE_TRIANGULATION_INIT;
  sweepcircle_error err;
  size_t i;
  int status = sweepcircle_triangulate(xy, n, NULL, &t, &err);
  if (status != SWEEPCIRCLE_OK) {
    fprintf(stderr, "triangulate failed (%s): %s\n", sweepcircle_status_string(status),
            err.message);
    return 1;
  }
  printf("%zu points, %zu triangles, %zu hull vertices\n", n, t.num_triangles, t.num_hull);
  for (i = 0; i < t.num_triangles; ++i) {
    printf("triangle %zu: %u %u %u\n", i, (unsigned)t.triangles[3 * i],
           (unsigned)t.triangles[3 * i + 1], (unsigned)t.triangles[3 * i + 2]);
  }
  printf("hull:");
  for (i = 0; i < t.num_hull; ++i) printf(" %u", (unsigned)t.hull[i]);
  printf("\n");
  for (i = 0; i < n; ++i) {
    if (t.vertex_of[i] != i) printf("point %zu merged into %u\n", i, (unsigned)t.vertex_of[i]);
  }
  status = sweepcircle_verify_triangulation(xy, n, &t, &err);
  sweepcircle_triangulation_free(&t);
  if (status != SWEEPCIRCLE_OK) {
    fprintf(stderr, "verify failed: %s\n", err.message);
    return 1;
  }
  printf("verify: ok\n");

  { /* Bad input is reported, not crashed on: status, the point's index, a message. */
    const double bad[] = {0, 0, 1, 0, NAN, 1};
    status = sweepcircle_triangulate(bad, 3, NULL, &t, &err);
    fprintf(stderr, "NaN input: status %d (%s), point %zu: %s\n", status,
            sweepcircle_status_string(status), err.index, err.message);
    sweepcircle_triangulation_free(&t); /* safe after a failure too */
    if (status != SWEEPCIRCLE_NON_FINITE_INPUT || err.index != 2) return 1;
  }
  return 0;
}
