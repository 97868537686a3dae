// SPDX-License-Identifier: MIT
// How fast the .node reader is against bare std::from_chars over the same bytes (CPU seconds).
// Build: cmake --build BUILD --target sweepcircle_io_read_bench
// Run:   BUILD/bench/io/sweepcircle_io_read_bench [N] [FILE]   (writes FILE, default /tmp/sweepcircle-read-bench.node)
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include <sys/resource.h>

#include <sweepcircle/io/input.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/point_sets.h>

namespace {
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace sweepcircle;
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 10000000;
  const std::string path = argc > 2 ? argv[2] : "/tmp/sweepcircle-read-bench.node";
  {
    const auto points = point_sets::generate(point_sets::Family::uniform, n, 1);
    io::AtomicFile f(path);
    io::write_node(f.sink(), points.data(), points.size(), 0);
    f.commit();
  }
  double t0 = cpu_seconds();
  const io::PointSet p = io::read_points(path, io::PointFormat::node);
  const double read = cpu_seconds() - t0;

  io::FileBytes bytes(path);  // baseline: every number of the file through from_chars, no checks
  const std::string_view v = bytes.view();
  t0 = cpu_seconds();
  const char* q = v.data();
  const char* end = q + v.size();
  double sum = 0;
  std::size_t numbers = 0;
  while (q < end) {
    while (q < end && (*q == ' ' || *q == '\n')) ++q;
    if (q >= end) break;
    double d = 0;
    q = std::from_chars(q, end, d).ptr;
    sum += d;
    ++numbers;
  }
  const double bare = cpu_seconds() - t0;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%zu points, %zu bytes: read_points %.3f s CPU (%.0f MB/s); bare from_chars over the %zu "
              "numbers %.3f s; peak RSS %ld MB (checksum %g)\n",
              p.points.size(), v.size(), read, double(v.size()) / read / 1e6, numbers, bare,
              ru.ru_maxrss / 1024, sum);
  return 0;
}
