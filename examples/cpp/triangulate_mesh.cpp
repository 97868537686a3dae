// SPDX-License-Identifier: MIT
// Triangulates a small mesh (a 3 x 3 grid -- cocircular on purpose -- two inner points and one
// duplicate), prints it and checks it with the exact verifier.
#include <cstdio>
#include <vector>

#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

int main() {
  const std::vector<sweepcircle::Point2> points = {
      {0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2},  // the grid
      {0.5, 0.5}, {1.5, 1.25},                                                 // inner points
      {1, 1}};                                                                 // point 4 again
  try {
    const sweepcircle::Triangulation t = sweepcircle::triangulate(points.data(), points.size());
    std::printf("%zu points, %zu triangles, %zu hull vertices\n", points.size(), t.triangle_count(),
                t.hull.size());
    for (std::size_t i = 0; i < t.triangle_count(); ++i) {
      std::printf("triangle %zu: %u %u %u\n", i, t.triangles[3 * i], t.triangles[3 * i + 1],
                  t.triangles[3 * i + 2]);
    }
    std::printf("hull:");
    for (std::uint32_t v : t.hull) std::printf(" %u", v);
    std::printf("\n");
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (t.vertex_of[i] != i) std::printf("point %zu merged into %u\n", i, t.vertex_of[i]);
    }
    const sweepcircle::VerifyReport report = sweepcircle::verify(points.data(), points.size(), t);
    if (!report.ok()) {
      std::fprintf(stderr, "verify failed:\n%s", report.summary().c_str());
      return 1;
    }
    std::printf("verify: ok\n");
  } catch (const sweepcircle::InvalidInputError& e) {
    std::fprintf(stderr, "bad input (point %zu): %s\n", e.index(), e.what());
    return 1;
  }
  return 0;
}
