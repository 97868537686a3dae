// SPDX-License-Identifier: MIT
// sweepcircle_paper: one measured run, executed in a fresh child process so that peak memory
// (getrusage ru_maxrss, /proc VmHWM) belongs to that configuration alone.
//
// The child generates the points (not timed), runs one triangulation with a wall clock and a CPU
// clock around the call and nothing else, then reports "key=value" pairs on one line of stdout.
#pragma once

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <sweepcircle/kernel.h>
#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include "run_spec.h"

namespace sweepcircle::bench {

namespace detail {

inline double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Whole-process peak resident set since start (kB).
inline double maxrss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss);
}

/// Resets the kernel's VmHWM to the current RSS (Linux >= 4.0) so that peak_kb() then measures
/// the peak of what follows, with the input already resident. False if not supported.
inline bool reset_peak() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return static_cast<bool>(f);
}

inline double status_kb(const char* field) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(field) + ":";
  while (std::getline(f, line))
    if (line.compare(0, prefix.size(), prefix) == 0) return std::stod(line.substr(prefix.size()));
  return -1;
}

struct Timer {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = cpu_seconds();
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  }
  double cpu() const { return cpu_seconds() - cpu0; }
};

using Out = std::map<std::string, double>;

inline std::vector<Point2> make_points(const Spec& s) {
  return point_sets::generate(point_sets::parse_family(s.family), s.n, s.seed, s.tilt);
}

inline void run_cgal(std::vector<Point2>& points, const Spec& s, Out& out) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> p;
  p.reserve(points.size());
  for (const Point2& q : points) p.emplace_back(q.x, q.y);
  std::vector<Point2>().swap(points);  // CGAL's copy replaces ours: same input footprint
  out["peak_reset"] = reset_peak();
  out["base_kb"] = status_kb("VmRSS");
  {
    const Timer timer;
    CGAL::Delaunay_triangulation_2<K> dt;
    dt.insert(p.begin(), p.end());  // range insertion: spatial sort, then insertion
    out["wall"] = timer.wall();
    out["cpu"] = timer.cpu();
    out["hwm_kb"] = status_kb("VmHWM");
    out["maxrss_kb"] = maxrss_kb();
    out["triangles"] = static_cast<double>(dt.number_of_faces());
    out["vertices"] = static_cast<double>(dt.number_of_vertices());
    if (dt.dimension() == 2) {
      std::size_t hull = 0;
      auto c = dt.incident_vertices(dt.infinite_vertex()), done = c;
      do ++hull; while (++c != done);
      out["hull"] = static_cast<double>(hull);
    }
  }  // destroyed, so the allocator can hand the same memory back
  if (s.warm) {
    const Timer timer;
    CGAL::Delaunay_triangulation_2<K> dt;
    dt.insert(p.begin(), p.end());
    out["wall_warm"] = timer.wall();
  }
}

inline BasinHeuristic parse_basin(const std::string& b) {
  if (b == "none") return BasinHeuristic::none;
  if (b == "angle") return BasinHeuristic::angle;
  if (b == "ratio") return BasinHeuristic::ratio;
  throw std::invalid_argument("unknown basin heuristic '" + b + "' (none, angle, ratio)");
}

inline void put_stats(const Stats& st, Out& out, const std::string& frontier_file) {
  out["st_sites"] = static_cast<double>(st.sites);
  out["st_incircle"] = static_cast<double>(st.incircle_tests);
  out["st_orient2d"] = static_cast<double>(st.orient2d_tests);
  out["st_flips"] = static_cast<double>(st.flips);
  out["st_legalized"] = static_cast<double>(st.legalized_triangles);
  out["st_table"] = static_cast<double>(st.table_searches);
  out["st_list"] = static_cast<double>(st.list_searches);
  out["st_walk"] = static_cast<double>(st.walk_triangles);
  out["st_basins"] = static_cast<double>(st.basins_found);
  out["st_basin_triangles"] = static_cast<double>(st.basin_triangles);
  out["st_final_triangles"] = static_cast<double>(st.finalization_triangles);
  out["st_hash"] = static_cast<double>(st.hash_size);
  out["st_incremental"] = st.algorithm_used == Algorithm::incremental ? 1 : 0;
  out["st_switched"] = static_cast<double>(st.switched_after_sites);
  out["st_sec_init"] = st.seconds_initialization;
  out["st_sec_tri"] = st.seconds_triangulation;
  out["st_sec_fin"] = st.seconds_finalization;
  out["st_frontier_samples"] = static_cast<double>(st.frontier_samples.size());
  if (!frontier_file.empty()) {
    std::ofstream f(frontier_file);
    f << "# swept_points frontier_size\n";
    for (const auto& [swept, size] : st.frontier_samples) f << swept << ' ' << size << '\n';
    if (!f) throw std::runtime_error("cannot write " + frontier_file);
  }
}

inline Algorithm parse_path(const std::string& p) {
  if (p == "automatic") return Algorithm::automatic;
  if (p == "sweep") return Algorithm::sweep;
  if (p == "incremental") return Algorithm::incremental;
  throw std::invalid_argument("unknown path '" + p + "' (automatic, sweep, incremental)");
}

template <class Kernel>
void run_sweep(std::vector<Point2>& points, const Spec& s, Out& out, Kernel& kernel) {
  Options o;
  o.algorithm = parse_path(s.path);
  o.hash_k = s.k;
  o.basin = parse_basin(s.basin);
  o.collect_stats = s.stats;
  out["peak_reset"] = reset_peak();
  out["base_kb"] = status_kb("VmRSS");
  Triangulation t;
  {
    const Timer timer;
    t = triangulate(points.data(), points.size(), o, kernel);
    out["wall"] = timer.wall();
    out["cpu"] = timer.cpu();
  }
  out["hwm_kb"] = status_kb("VmHWM");
  out["maxrss_kb"] = maxrss_kb();
  out["triangles"] = static_cast<double>(t.triangle_count());
  out["hull"] = static_cast<double>(t.hull.size());
  if (s.stats) put_stats(t.stats, out, s.frontier_file);
  if (s.warm) {
    t = Triangulation{};  // freed, so the allocator can hand the same pages back
    const Timer timer;
    t = triangulate(points.data(), points.size(), o, kernel);
    out["wall_warm"] = timer.wall();
  }
  if (s.verify) {
    const VerifyReport report = verify(points.data(), points.size(), t);
    out["valid"] = report.ok();
    out["violations"] = static_cast<double>(report.violations.size());
    if (!report.ok()) std::fprintf(stderr, "verify: %s\n", report.summary().substr(0, 2000).c_str());
  }
}

}  // namespace detail

/// The child's whole job; returns its exit status.
inline int child_main(const Spec& s) {
  alarm(s.timeout);  // a run that hangs is killed and reported, never waited for forever
  detail::Out out;
  std::string error;
  try {
    std::vector<Point2> points = detail::make_points(s);
    if (s.algo == "cgal") {
      detail::run_cgal(points, s, out);
    } else {
      if (s.algo == "adaptive") {
        AdaptiveKernel kernel;
        detail::run_sweep(points, s, out, kernel);
      } else if (s.algo == "exact") {
        ExactKernel<> kernel;
        detail::run_sweep(points, s, out, kernel);
      } else if (s.algo == "float") {
        FloatKernel kernel;
        detail::run_sweep(points, s, out, kernel);
      } else if (s.algo == "counting") {
        Counting<AdaptiveKernel> counting;
        detail::run_sweep(points, s, out, counting);
        for (int p = 0; p < predicate_count; ++p)
          out[std::string("calls_") + predicate_name(static_cast<Predicate>(p))] =
              static_cast<double>(counting.counts().calls[static_cast<std::size_t>(p)]);
      } else {
        throw std::invalid_argument("unknown algo '" + s.algo + "'");
      }
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  // One line: "result ok=1 key=value ..." (or ok=0 error=...), read by parse_result (run_spec.h).
  std::printf("result ok=%d", error.empty() ? 1 : 0);
  for (const auto& [key, value] : out) std::printf(" %s=%.17g", key.c_str(), value);
  if (!error.empty()) {
    for (char& c : error)
      if (c == '\n') c = ' ';
    std::printf(" error=%s", error.c_str());
  }
  std::printf("\n");
  return 0;
}

}  // namespace sweepcircle::bench
