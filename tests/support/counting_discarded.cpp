// SPDX-License-Identifier: MIT
// Must not compile (ctest triangulate_counting_by_value_refused): a Counting kernel constructed
// inside triangulate() would take its counts with it (issue 15, point 5).
#include <sweepcircle/triangulation.h>

int main() {
  const sweepcircle::Point2 p[3] = {{0, 0}, {1, 0}, {0, 1}};
  return static_cast<int>(sweepcircle::triangulate<sweepcircle::Counting<sweepcircle::AdaptiveKernel>>(p, 3).triangle_count());
}
