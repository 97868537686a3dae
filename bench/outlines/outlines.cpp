// SPDX-License-Identifier: MIT
// sweepcircle_bench_outlines: the inputs that defeat a sweep's order -- outline data (CAD/FEM/GIS
// boundaries) and the sets without a usable pole -- beside CGAL, in one process.
//
//   sweepcircle_bench_outlines [--quick] [--sizes 1e4,1e5,1e6] [--reps 3] [--families a,b] [--out FILE]
//
// For every family and size: sweepcircle::triangulate (Algorithm::automatic, the default) and
// CGAL's Delaunay_triangulation_2<Epick> range insertion on the same points, alternating, each
// the median of --reps runs (CPU time); the result is verified exactly once and its triangle
// count compared with CGAL's. Work counts (in-circle tests, flips, predicate calls and search
// steps per site) come from one run with statistics, and say which path ran. Writes a markdown
// table (stdout, or --out) and FILE.dat (family, n, ns/pt ours, ns/pt CGAL, work per site) for
// plots. Exit 1 when a result does not verify or its count differs from CGAL's.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>

#include "in_process.h"

namespace {

namespace ps = sweepcircle::point_sets;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

using sweepcircle_bench::cpu_seconds;
using sweepcircle_bench::median;

const char* path_name(sweepcircle::Algorithm a) {
  return a == sweepcircle::Algorithm::sweep ? "sweep" : "incremental";
}

}  // namespace

int main(int argc, char** argv) try {
  sweepcircle_bench::Runs runs{{"square_outline", "two_squares", "rectangle_outline", "circles", "footprints",
                                 "contours", "boundary", "nearly_collinear", "ulp_lattice", "subnormal_lattice",
                                 "far_point", "uniform", "gaussian", "clusters"},
                                {10000, 100000, 1000000},
                                3};
  std::string out_file;
  sweepcircle_bench::parse_runs(argc, argv, runs, "outlines.cpp", [&](const std::string& a, auto&& value) {
    if (a != "--out") return false;
    out_file = value();
    return true;
  });
  const int reps = runs.reps;

  std::ostringstream md, dat;
  md << "| set | n | sweepcircle ns/pt | CGAL ns/pt | CGAL / sweepcircle | in-circle / site | flips / site | work / site | path |\n"
     << "|---|--:|--:|--:|--:|--:|--:|--:|---|\n";
  dat << "# family n ours_ns_per_point cgal_ns_per_point work_per_site incircle_per_site flips_per_site\n";
  int status = 0;
  for (const std::string& name : runs.families) {
    for (std::size_t n : runs.sizes) {
      const auto points = ps::generate(ps::parse_family(name), n, 1);
      std::vector<K::Point_2> cgal_points;
      cgal_points.reserve(n);
      for (const auto& p : points) cgal_points.emplace_back(p.x, p.y);

      sweepcircle::Options counted;
      counted.collect_stats = true;
      const sweepcircle::Triangulation t = sweepcircle::triangulate(points.data(), n, counted);
      const sweepcircle::VerifyReport report = sweepcircle::verify(points.data(), n, t);
      std::size_t cgal_faces = 0;
      std::vector<double> ours, theirs;
      for (int r = 0; r < reps; ++r) {
        double c0 = cpu_seconds();
        { const sweepcircle::Triangulation u = sweepcircle::triangulate(points.data(), n); }
        ours.push_back(cpu_seconds() - c0);
        c0 = cpu_seconds();
        {
          CGAL::Delaunay_triangulation_2<K> dt(cgal_points.begin(), cgal_points.end());
          cgal_faces = dt.number_of_faces();
          theirs.push_back(cpu_seconds() - c0);
        }
      }
      if (!report.ok() || cgal_faces != t.triangle_count()) {
        std::fprintf(stderr, "%s n=%zu: %s (triangles %zu, CGAL %zu)\n", name.c_str(), n,
                     report.ok() ? "count differs" : report.summary().substr(0, 400).c_str(),
                     t.triangle_count(), cgal_faces);
        status = 1;
      }
      const auto& s = t.stats;
      const double sites = double(std::max<std::size_t>(s.sites, 1));
      const double work = double(s.incircle_tests + s.orient2d_tests + s.table_searches + s.walk_steps) / sites;
      const double a = median(ours) / double(n) * 1e9, b = median(theirs) / double(n) * 1e9;
      std::string path = path_name(s.algorithm_used);
      if (s.switched_after_sites) path += " after " + std::to_string(s.switched_after_sites) + " swept";
      else if (!s.switch_reason.empty()) path += " (" + s.switch_reason + ")";
      char line[512];
      std::snprintf(line, sizeof line, "| %s | %zu | %.0f | %.0f | %.2f | %.2f | %.2f | %.1f | %s |\n", name.c_str(), n,
                    a, b, b / a, double(s.incircle_tests) / sites, double(s.flips) / sites, work, path.c_str());
      md << line;
      std::fputs(line, stderr);
      dat << name << ' ' << n << ' ' << a << ' ' << b << ' ' << work << ' ' << double(s.incircle_tests) / sites
          << ' ' << double(s.flips) / sites << '\n';
    }
    dat << "\n\n";  // gnuplot index per family
  }
  if (out_file.empty()) {
    std::fputs(md.str().c_str(), stdout);
  } else {
    std::ofstream(out_file + ".md") << md.str();
    std::ofstream(out_file + ".dat") << dat.str();
  }
  return status;
} catch (const std::exception& e) {
  std::fprintf(stderr, "sweepcircle_bench_outlines: %s\n", e.what());
  return 2;
}
