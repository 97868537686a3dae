// SPDX-License-Identifier: MIT
// sweepcircle_bench_verify: how long the exact verifier takes beside the triangulation it checks.
//
//   sweepcircle_bench_verify [--quick] [--sizes 1e5,1e6] [--reps 5] [--families a,b]
//
// For every family and size: triangulate() and verify() of its result, alternating, each the
// median of --reps runs (CPU time), and the ratio verify / triangulate (issue 14 asks for at
// most 1 at 1M points). The result must verify (exit 1 otherwise). No peer is needed: the
// ratio is against our own triangulation, measured in the same run.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

namespace {

namespace ps = sweepcircle::point_sets;

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) try {
  std::vector<std::string> families = {"uniform", "gaussian", "clusters", "grid", "boundary", "square_outline",
                                       "duplicates"};
  std::vector<std::size_t> sizes = {100000, 1000000};
  int reps = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick") sizes = {2000, 20000}, reps = 1;
    else if (a == "--sizes") {
      sizes.clear();
      for (const std::string& s : split(value())) sizes.push_back(static_cast<std::size_t>(std::stod(s)));
    } else if (a == "--reps") reps = std::max(1, std::stoi(value()));
    else if (a == "--families") families = split(value());
    else throw std::invalid_argument("unknown argument '" + a + "' (see the header of bench_verify.cpp)");
  }

  std::printf("| set | n | triangulate ns/pt | verify ns/pt | verify / triangulate |\n|---|--:|--:|--:|--:|\n");
  int status = 0;
  for (const std::string& name : families) {
    for (std::size_t n : sizes) {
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
