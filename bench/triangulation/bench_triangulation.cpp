// SPDX-License-Identifier: MIT
// sweepcircle_bench_triangulation: sweepcircle::triangulate<AdaptiveKernel> against CGAL's
// Delaunay_triangulation_2<Epick> with range insertion (which spatially sorts), on the same
// points in one run, registered in pairs so they run one after the other.
//
//   sweepcircle_bench_triangulation [--quick] [--large] [Google Benchmark flags]
//     --quick   1e3 and 1e4 points, short minimum time (smoke test for CI)
//     --large   also 4e6 points (or SWEEPCIRCLE_BENCH_LARGE=1)
//
// After the usual output it prints ns/point of both and the ratio CGAL / sweepcircle per point
// set. Before timing a set, the sweepcircle result is checked with sweepcircle::verify (when
// built with it) and its triangle count against CGAL's; a mismatch fails the benchmark and the
// program exits 1.
#include <benchmark/benchmark.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

namespace {

using sweepcircle::Point2;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<K>;
namespace ps = sweepcircle::point_sets;

struct Set {
  const char* label;
  ps::Family family;
  double tilt;
};
const Set sets[] = {
    {"uniform", ps::Family::uniform, 0},    {"gaussian", ps::Family::gaussian, 0},
    {"clusters", ps::Family::clusters, 0},  {"grid-10", ps::Family::grid, 10},
    {"grid-30", ps::Family::grid, 30},      {"grid-60", ps::Family::grid, 60},
    {"grid-89.5", ps::Family::grid, 89.5},
};

/// The points of the set being measured, in both forms; regenerated when the set changes (the
/// pair of benchmarks of one set runs back to back, so each set is generated once).
struct Current {
  std::string key;
  std::vector<Point2> points;
  std::vector<K::Point_2> cgal_points;
};
Current& current(const Set& set, std::size_t n) {
  static Current c;
  const std::string key = std::string(set.label) + "/" + std::to_string(n);
  if (c.key != key) {
    c = Current{};
    c.key = key;
    c.points = ps::generate(set.family, n, 1, set.tilt);
    c.cgal_points.reserve(n);
    for (const Point2& p : c.points) c.cgal_points.emplace_back(p.x, p.y);
  }
  return c;
}

std::map<std::string, std::size_t> cgal_triangles;  // key -> CGAL's triangle count

void bm_cgal(benchmark::State& state, Set set, std::size_t n) {
  const Current& c = current(set, n);
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto dt = std::make_unique<Delaunay>();
    dt->insert(c.cgal_points.begin(), c.cgal_points.end());
    triangles = dt->number_of_faces();
    state.PauseTiming();  // destruction is not part of triangulating
    dt.reset();
    state.ResumeTiming();
  }
  cgal_triangles[c.key] = triangles;
  state.counters["points"] = static_cast<double>(n);
  state.counters["triangles"] = static_cast<double>(triangles);
}

void bm_sweepcircle(benchmark::State& state, Set set, std::size_t n) {
  const Current& c = current(set, n);
  {  // checked once, untimed: a fast wrong answer is not a result
    const sweepcircle::Triangulation t = sweepcircle::triangulate(c.points.data(), n);
    const sweepcircle::VerifyReport report = sweepcircle::verify(c.points.data(), n, t);
    if (!report.ok()) {
      std::fprintf(stderr, "%s: %s\n", c.key.c_str(), report.summary().substr(0, 2000).c_str());
      state.SkipWithError("verify failed");
      return;
    }
    const auto it = cgal_triangles.find(c.key);
    if (it != cgal_triangles.end() && it->second != t.triangle_count()) {
      state.SkipWithError("triangle count differs from CGAL's");
      return;
    }
  }
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto t = std::make_unique<sweepcircle::Triangulation>(sweepcircle::triangulate(c.points.data(), n));
    triangles = t->triangle_count();
    state.PauseTiming();
    t.reset();
    state.ResumeTiming();
  }
  state.counters["points"] = static_cast<double>(n);
  state.counters["triangles"] = static_cast<double>(triangles);
}

/// The console output, then a table of ns/point (median over repetitions) and the ratio.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // Colours only on a terminal (a reporter passed to RunSpecifiedBenchmarks does not see
  // --benchmark_color).
  RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) {
        ++errors_;
        continue;
      }
      if (r.run_type != Run::RT_Iteration || r.iterations == 0) continue;
      const auto points = r.counters.find("points");
      if (points == r.counters.end()) continue;
      const std::string name = r.benchmark_name();  // algo/set/n[/real_time]
      const auto a = name.find('/'), b = name.find('/', a + 1), e = name.find('/', b + 1);
      const std::string algo = name.substr(0, a), key = name.substr(a + 1, e == std::string::npos ? e : e - a - 1);
      const double per = 1e9 / static_cast<double>(r.iterations) / points->second.value;
      ns_[key][algo].push_back(r.real_accumulated_time * per);
      cpu_ns_[key][algo].push_back(r.cpu_accumulated_time * per);
      if (std::find(order_.begin(), order_.end(), key) == order_.end()) order_.push_back(key);
    }
  }

  void Finalize() override {
    // Wall time is what a user waits; CPU time is less disturbed by other processes on a
    // shared machine (it still includes their cache and memory-bandwidth interference).
    std::printf("\n%-20s %12s %12s %8s   %12s %12s %8s\n", "set/n", "sweep ns/pt", "CGAL ns/pt",
                "ratio", "sweep CPU", "CGAL CPU", "ratio");
    for (const std::string& key : order_) {
      auto& m = ns_[key];
      auto& c = cpu_ns_[key];
      const double sw = median(m["sweepcircle"]), cw = median(m["cgal"]);
      const double sc = median(c["sweepcircle"]), cc = median(c["cgal"]);
      std::printf("%-20s %12.1f %12.1f %8.2f   %12.1f %12.1f %8.2f\n", key.c_str(), sw, cw, cw / sw,
                  sc, cc, cc / sc);
    }
    std::printf("(ratio: CGAL / sweepcircle; medians over repetitions)\n");
    if (errors_) std::printf("\n%d benchmark(s) failed\n", errors_);
  }

  int errors() const { return errors_; }

 private:
  static double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  }
  std::map<std::string, std::map<std::string, std::vector<double>>> ns_, cpu_ns_;
  std::vector<std::string> order_;
  int errors_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  const char* env = std::getenv("SWEEPCIRCLE_BENCH_LARGE");
  bool large = env && std::strcmp(env, "0") != 0 && *env;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {  // our flags out, Google Benchmark's in
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--large") == 0) large = true;
    else argv[kept++] = argv[i];
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

  std::vector<std::size_t> sizes = quick ? std::vector<std::size_t>{1000, 10000}
                                         : std::vector<std::size_t>{100000, 1000000};
  if (large && !quick) sizes.push_back(4000000);
  for (const Set& set : sets)
    for (std::size_t n : sizes) {
      const std::string suffix = std::string(set.label) + "/" + std::to_string(n);
      // CGAL first: its triangle count is the cross-check of the sweepcircle run that follows.
      for (auto* b : {benchmark::RegisterBenchmark(("cgal/" + suffix).c_str(), bm_cgal, set, n),
                      benchmark::RegisterBenchmark(("sweepcircle/" + suffix).c_str(), bm_sweepcircle, set, n)}) {
        b->Unit(benchmark::kMillisecond)->UseRealTime();
        if (quick) b->MinTime(0.01);
      }
    }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return reporter.errors() ? 1 : 0;
}
