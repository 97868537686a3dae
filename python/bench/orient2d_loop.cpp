// SPDX-License-Identifier: MIT
// The C++ baseline of python/bench/benchmark.py: sweepcircle::orient2d over N triples read
// from a raw float64 file (ax ay bx by cx cy per triple... stored as three (N, 2) arrays one
// after another), signs written to an int8 array, as the vectorised Python call does.
// Prints the best of REPS runs in ns per call (CPU time) and a checksum of the signs.
// Usage: sweepcircle_python_orient2d_loop FILE N REPS
#include <sweepcircle/kernel.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

namespace {
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s FILE N REPS\n", argv[0]);
    return 2;
  }
  const std::size_t n = std::strtoull(argv[2], nullptr, 10);
  const int reps = std::atoi(argv[3]);
  std::vector<sweepcircle::Point2> p(3 * n);
  std::FILE* f = std::fopen(argv[1], "rb");
  if (!f || std::fread(p.data(), sizeof(sweepcircle::Point2), p.size(), f) != p.size()) {
    std::fprintf(stderr, "%s: cannot read %zu triples\n", argv[1], n);
    return 1;
  }
  std::fclose(f);
  const sweepcircle::Point2 *a = p.data(), *b = a + n, *c = b + n;
  std::vector<std::int8_t> out(n);
  double best = 1e300;
  long checksum = 0;
  for (int r = 0; r < reps; ++r) {
    const double t0 = cpu_seconds();
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::int8_t>(sweepcircle::orient2d(a[i], b[i], c[i]));
    const double t = cpu_seconds() - t0;
    if (t < best) best = t;
    checksum = 0;
    for (std::size_t i = 0; i < n; ++i) checksum += out[i] * static_cast<long>(i % 7 + 1);
  }
  std::printf("%.3f ns/call checksum %ld\n", 1e9 * best / static_cast<double>(n), checksum);
  return 0;
}
