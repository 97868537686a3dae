// SPDX-License-Identifier: MIT
// sweepcircle_bench_verify: how long the exact verifier takes beside the triangulation it checks.
//
//   sweepcircle_bench_verify [--quick] [--sizes 1e5,1e6] [--reps 5] [--families a,b]
//
// For every family and size: triangulate() and verify() of its result, alternating, each the
// median of --reps runs (CPU time), and the ratio verify / triangulate (issue 14 asks for at
// most 1 at 1M points). The result must verify (exit 1 otherwise). No peer is needed: the
// ratio is against our own triangulation, measured in the same run.
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include "in_process.h"

namespace {

namespace ps = sweepcircle::point_sets;

using sweepcircle_bench::cpu_seconds;
using sweepcircle_bench::median;

}  // namespace

int main(int argc, char** argv) try {
  sweepcircle_bench::Runs runs{{"uniform", "gaussian", "clusters", "grid", "boundary", "square_outline", "duplicates"},
                                {100000, 1000000},
                                5};
  sweepcircle_bench::parse_runs(argc, argv, runs, "bench_verify.cpp", [](const std::string&, auto&&) { return false; });
  const int reps = runs.reps;

  std::printf("| set | n | triangulate ns/pt | verify ns/pt | verify / triangulate |\n|---|--:|--:|--:|--:|\n");
  int status = 0;
  for (const std::string& name : runs.families) {
    for (std::size_t n : runs.sizes) {
      const auto points = ps::generate(ps::parse_family(name), n, 1);
      std::vector<double> build, check;
      for (int r = 0; r < reps; ++r) {
        double c0 = cpu_seconds();
        const sweepcircle::Triangulation t = sweepcircle::triangulate(points.data(), n);
        build.push_back(cpu_seconds() - c0);
        c0 = cpu_seconds();
        const sweepcircle::VerifyReport report = sweepcircle::verify(points.data(), n, t);
        check.push_back(cpu_seconds() - c0);
        if (!report.ok()) {
          std::fprintf(stderr, "%s n=%zu: %s", name.c_str(), n, report.summary().substr(0, 400).c_str());
          status = 1;
        }
      }
      const double a = median(build) / double(n) * 1e9, b = median(check) / double(n) * 1e9;
      std::printf("| %s | %zu | %.0f | %.0f | %.2f |\n", name.c_str(), n, a, b, b / a);
      std::fflush(stdout);
    }
  }
  return status;
} catch (const std::exception& e) {
  std::fprintf(stderr, "sweepcircle_bench_verify: %s\n", e.what());
  return 2;
}
