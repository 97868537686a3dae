// SPDX-License-Identifier: MIT
// sweepcircle_bench_constrained -- triangulate_constrained against CGAL's
// Constrained_Delaunay_triangulation_2<Epick, Exact_predicates_tag> (points by range insertion,
// then insert_constraints, its fastest path) and, when built with SWEEPCIRCLE_CDT_INCLUDE_DIR,
// artem-ogre/CDT's Triangulation<double> (insertVertices, insertEdges, then eraseSuperTriangle
// or eraseOuterTrianglesAndHoles) on the same input, in one process. CPU seconds, median of
// --reps runs (each rep runs ours and CGAL once, in turn, on the same input; then CDT's reps).
//
//   sweepcircle_bench_constrained [--input map|contours|plate|crossings] [-n POINTS] [-m SEGMENTS]
//                                 [--seed S] [--reps R] [--no-cgal] [--no-cdt]
//                                 [--cdt-intersections notallowed|dontcheck] [--even-odd] [--verify]
//
// Inputs:
//   map       n uniform points; the segments are m edges of the Delaunay triangulation of a
//             random subset of them (long segments crossing many triangles)
//   contours  closed polylines: m/100 circles of 100 vertices on a grid, the rest uniform points
//   plate     contours inside a square outline; exterior and the circles' insides eaten
//   crossings n uniform points, m segments between random pairs of them: about a quarter of
//             the pairs cross. Ours splits them (CrossingPolicy::split), CGAL's Exact_predicates_tag
//             inserts its (inexactly constructed) intersection points; CDT is not run. The
//             vertex counts differ (ours adds one vertex per crossing, CGAL's may merge)
//
// Eating (plate): ours removes the exterior and floods from a hole seed at each circle's centre;
// CDT's eraseOuterTrianglesAndHoles removes the exterior and every region at even nesting depth
// of the constraint boundaries (no seeds); CGAL keeps every triangle of the convex hull (its face
// count is not comparable there). On these inputs both eating rules remove the same triangles.
// --even-odd: ours eats by DomainRule::even_odd without hole seeds instead, CDT's rule.
// CDT's vertex order is VertexInsertionOrder::Auto (its default: k-d tree BFS bulk load);
// IntersectingConstraintEdges is NotAllowed by default (its default: crossings are detected and
// rejected, as ours does) or DontCheck (trusts the input) with --cdt-intersections dontcheck.
// Memory: peak resident set during each library's call above the resident set just before it
// (VmHWM after a reset through /proc/self/clear_refs, after malloc_trim), in bytes per point.
// Checks (rep 0): --verify runs verify_constrained on ours; CDT's triangles are compared with ours
// as sets of vertex triples. A different count is an error (exit 4); different triangles with the
// same count are reported with, for each side, the unconstrained edges failing the exact in-circle
// test and those exactly cocircular (ties, where both choices are constrained Delaunay).
// The last line is a row for bench/results/constrained_cdt.md.
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <exception>
#include <fstream>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <sweepcircle/adaptive_kernel.h>
#include <sweepcircle/constrained.h>

#ifdef SWEEPCIRCLE_HAVE_CGAL
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif
#ifdef SWEEPCIRCLE_HAVE_ARTEM_CDT
#include <CDT.h>
#endif

namespace {

using sweepcircle::Point2;
using sweepcircle::Segment;

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec) + double(u.ru_utime.tv_usec) * 1e-6 + double(u.ru_stime.tv_sec) +
         double(u.ru_stime.tv_usec) * 1e-6;
}

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

// The process's resident set (VmRSS) or its peak since the last reset (VmHWM), in MiB; -1 when
// /proc is not there.
double proc_status_mib(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::size_t k = std::strlen(key);
  while (std::getline(f, line))
    if (line.compare(0, k, key) == 0 && line.size() > k && line[k] == ':')
      return std::strtod(line.c_str() + k + 1, nullptr) / 1024.0;
  return -1;
}

// Starts a measurement of the peak resident set of one call: hands freed heap back to the
// system, resets VmHWM to the current VmRSS and returns that baseline (MiB).
double begin_peak() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
  return proc_status_mib("VmRSS");
}

// Bytes per point the resident set rose above `baseline` during the call; -1 without /proc.
double peak_bytes_per_point(double baseline, std::size_t n) {
  const double hwm = proc_status_mib("VmHWM");
  if (hwm < 0 || baseline < 0) return -1;
  return (hwm - baseline) * 1048576.0 / double(n);
}

// printf onto the end of `out`.
__attribute__((format(printf, 2, 3))) void appendf(std::string& out, const char* format, ...) {
  char b[512];
  va_list a;
  va_start(a, format);
  std::vsnprintf(b, sizeof b, format, a);
  va_end(a);
  out += b;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : (v[h - 1] + v[h]) / 2;
}

#ifdef SWEEPCIRCLE_HAVE_ARTEM_CDT
// Triangles as sorted vertex triples, sorted: two triangulations of the same points are the same
// when these are equal.
using Tri = std::array<std::uint32_t, 3>;
std::vector<Tri> canonical(std::vector<Tri> t) {
  for (Tri& x : t) std::sort(x.begin(), x.end());
  std::sort(t.begin(), t.end());
  return t;
}

// Number of triangles of `a` not in `b` (both canonical).
std::size_t missing(const std::vector<Tri>& a, const std::vector<Tri>& b) {
  std::size_t common = 0;
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i] < b[j]) ++i;
    else if (b[j] < a[i]) ++j;
    else { ++common; ++i; ++j; }
  }
  return a.size() - common;
}

// When the two triangulations differ: which is not constrained Delaunay? Counts the interior
// edges that are on no segment and fail the exact in-circle test (the fourth point strictly
// inside), and those with the four points exactly cocircular (a tie either choice satisfies).
struct DelaunayCheck {
  std::size_t violations = 0, ties = 0;
};
DelaunayCheck check_delaunay(const std::vector<Point2>& pts, std::vector<Tri> tris,
                             const std::vector<Segment>& segments) {
  using K = sweepcircle::AdaptiveKernel;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> fixed;
  fixed.reserve(segments.size());
  for (const Segment& s : segments) fixed.emplace_back(std::min(s.a, s.b), std::max(s.a, s.b));
  std::sort(fixed.begin(), fixed.end());
  // (edge's smaller end, larger end, opposite vertex, triangle)
  std::vector<std::array<std::uint32_t, 4>> sides;
  sides.reserve(3 * tris.size());
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    Tri& x = tris[t];
    if (K::orient2d(pts[x[0]], pts[x[1]], pts[x[2]]) == sweepcircle::Sign::negative) std::swap(x[1], x[2]);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = x[k], b = x[(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), x[(k + 2) % 3], t});
    }
  }
  std::sort(sides.begin(), sides.end());
  DelaunayCheck r;
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) {
    if (sides[i][0] != sides[i + 1][0] || sides[i][1] != sides[i + 1][1]) continue;
    if (std::binary_search(fixed.begin(), fixed.end(), std::make_pair(sides[i][0], sides[i][1]))) continue;
    const Tri& x = tris[sides[i][3]];
    const sweepcircle::Sign in = K::incircle(pts[x[0]], pts[x[1]], pts[x[2]], pts[sides[i + 1][2]]);
    if (in == sweepcircle::Sign::positive) ++r.violations;
    else if (in == sweepcircle::Sign::zero) ++r.ties;
  }
  return r;
}
#endif

struct Input {
  std::vector<Point2> points;
  std::vector<Segment> segments;
  std::vector<Point2> holes;
  bool eat = false;
};

Input make_map(std::size_t n, std::size_t m, std::mt19937_64& rng) {
  Input in;
  std::uniform_real_distribution<double> u(0, 1);
  in.points.resize(n);
  for (Point2& p : in.points) p = {u(rng), u(rng)};
  // A Delaunay triangulation of k points has about 3k edges.
  const std::size_t k = std::min(n, m / 2 + 3);
  std::vector<std::uint32_t> pick(n);
  for (std::uint32_t i = 0; i < n; ++i) pick[i] = i;
  std::shuffle(pick.begin(), pick.end(), rng);
  pick.resize(k);
  std::vector<Point2> sub(k);
  for (std::size_t i = 0; i < k; ++i) sub[i] = in.points[pick[i]];
  const sweepcircle::Triangulation t = sweepcircle::triangulate(sub.data(), sub.size());
  for (std::uint32_t e = 0; e < t.halfedges.size(); ++e)
    if (t.halfedges[e] == sweepcircle::Triangulation::none || t.halfedges[e] > e)
      in.segments.push_back({pick[t.triangles[e]], pick[t.triangles[sweepcircle::Triangulation::next(e)]]});
  std::shuffle(in.segments.begin(), in.segments.end(), rng);
  if (in.segments.size() > m) in.segments.resize(m);
  return in;
}

Input make_contours(std::size_t n, std::size_t m, bool plate, std::mt19937_64& rng) {
  Input in;
  const std::size_t per = 100, circles = std::max<std::size_t>(1, m / per);
  const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(double(circles))));
  const double cell = 1.0 / double(side), radius = 0.4 * cell;
  const double pi = std::acos(-1.0);
  for (std::size_t c = 0; c < circles; ++c) {
    const double cx = (double(c % side) + 0.5) * cell, cy = (double(c / side) + 0.5) * cell;
    const std::uint32_t first = static_cast<std::uint32_t>(in.points.size());
    for (std::size_t k = 0; k < per; ++k) {
      const double a = 2 * pi * double(k) / double(per);
      in.points.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
      in.segments.push_back({first + static_cast<std::uint32_t>(k), first + static_cast<std::uint32_t>((k + 1) % per)});
    }
    in.holes.push_back({cx, cy});
  }
  if (plate) {
    const std::uint32_t f = static_cast<std::uint32_t>(in.points.size());
    in.points.insert(in.points.end(), {{-0.01, -0.01}, {1.01, -0.01}, {1.01, 1.01}, {-0.01, 1.01}});
    for (std::uint32_t k = 0; k < 4; ++k) in.segments.push_back({f + k, f + (k + 1) % 4});
    in.eat = true;
  }
  std::uniform_real_distribution<double> u(0, 1);
  while (in.points.size() < n) in.points.push_back({u(rng), u(rng)});
  return in;
}

Input make_crossings(std::size_t n, std::size_t m, std::mt19937_64& rng) {
  Input in;
  std::uniform_real_distribution<double> u(0, 1);
  in.points.resize(std::max<std::size_t>(n, 2));
  for (Point2& p : in.points) p = {u(rng), u(rng)};
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(in.points.size() - 1));
  while (in.segments.size() < m) {
    const std::uint32_t a = pick(rng), b = pick(rng);
    if (a != b) in.segments.push_back({a, b});
  }
  return in;
}

}  // namespace

int main(int argc, char** argv) {
  std::string input = "map", cdt_intersections = "notallowed";
  std::size_t n = 1000000, m = 100000;
  std::uint64_t seed = 1;
  int reps = 1;
  bool cgal = true, cdt = true, verify = false, even_odd = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&] {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); std::exit(2); }
      return std::string(argv[++i]);
    };
    if (a == "--input") input = value();
    else if (a == "-n") n = static_cast<std::size_t>(std::stod(value()));
    else if (a == "-m") m = static_cast<std::size_t>(std::stod(value()));
    else if (a == "--seed") seed = std::stoull(value());
    else if (a == "--reps") reps = std::max(1, std::stoi(value()));
    else if (a == "--no-cgal") cgal = false;
    else if (a == "--no-cdt") cdt = false;
    else if (a == "--cdt-intersections") cdt_intersections = value();
    else if (a == "--verify") verify = true;
    else if (a == "--even-odd") even_odd = true;
    else { std::fprintf(stderr, "unknown argument %s\n", a.c_str()); return 2; }
  }
  if (cdt_intersections != "notallowed" && cdt_intersections != "dontcheck") {
    std::fprintf(stderr, "--cdt-intersections takes notallowed or dontcheck\n");
    return 2;
  }
  std::mt19937_64 rng(seed);
  Input in;
  if (input == "map") in = make_map(n, m, rng);
  else if (input == "contours" || input == "plate") in = make_contours(n, m, input == "plate", rng);
  else if (input == "crossings") in = make_crossings(n, m, rng), cdt = false;
  else { std::fprintf(stderr, "unknown input %s\n", input.c_str()); return 2; }
  const std::size_t np = in.points.size();
  std::printf("input %s: %zu points, %zu segments\n", input.c_str(), np, in.segments.size());

  sweepcircle::ConstrainedOptions options;
  if (input == "crossings") options.crossings = sweepcircle::CrossingPolicy::split;
  if (in.eat && even_odd) {
    options.domain = sweepcircle::DomainRule::even_odd;
  } else if (in.eat) {
    options.domain = sweepcircle::DomainRule::remove_exterior;
    options.holes = in.holes;
  }
  int status = 0;
  std::vector<double> t_ours, t_plain, t_cgal, t_cdt, t_cdt_vertices, t_cdt_edges;
  double b_ours = -1, b_cgal = -1, b_cdt = -1;
  std::size_t ours_triangles = 0, cgal_faces = 0, cdt_triangles = 0;
#ifdef SWEEPCIRCLE_HAVE_ARTEM_CDT
  std::vector<Tri> ours_tris;  // canonical, rep 0, for the comparison with CDT
  std::vector<Tri> ours_raw;   // as returned, rep 0, checked when the two differ
#endif
#ifdef SWEEPCIRCLE_HAVE_CGAL
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Default, CGAL::Exact_predicates_tag>;
  std::vector<K::Point_2> cgal_pts;
  std::vector<std::pair<std::size_t, std::size_t>> cgal_idx;
  if (cgal) {
    cgal_pts.reserve(np);
    for (const Point2& p : in.points) cgal_pts.emplace_back(p.x, p.y);
    for (const Segment& s : in.segments) cgal_idx.emplace_back(s.a, s.b);
  }
#else
  (void)cgal;
#endif
#ifndef SWEEPCIRCLE_HAVE_ARTEM_CDT
  (void)cdt;
#endif

  for (int rep = 0; rep < reps; ++rep) {
    std::printf("rep %d:", rep);
    std::string detail;  // rep 0's counts, memory and checks, printed after the rep's times
    {
      // Ours first, so the process's ru_maxrss at rep 0 is ours (plus the input).
      const double mem0 = peak_mib();
      const double base = begin_peak();
      double t0 = cpu_seconds();
      sweepcircle::ConstrainedTriangulation r = sweepcircle::triangulate_constrained(
          in.points.data(), np, in.segments.data(), in.segments.size(), options);
      t_ours.push_back(cpu_seconds() - t0);
      const double during = peak_bytes_per_point(base, np);
      const double mem1 = peak_mib();
      ours_triangles = r.triangle_count();
      t0 = cpu_seconds();
      const std::size_t plain = sweepcircle::triangulate(in.points.data(), np).triangle_count();
      t_plain.push_back(cpu_seconds() - t0);
      std::printf(" sweepcircle %.3f s (triangulate alone %.3f s)", t_ours.back(), t_plain.back());
      if (rep == 0) {
        b_ours = during;
        appendf(detail, "sweepcircle: %zu triangles, %zu vertices (triangulate alone %zu triangles), peak %.1f MiB "
                    "(%.1f before: the input), %.0f bytes/point above the input; %.0f bytes/point during the call\n",
                    r.triangle_count(), r.vertices.size(), plain, mem1, mem0, (mem1 - mem0) * 1048576.0 / double(np),
                    during);
        if (verify) {
          const auto v = sweepcircle::verify_constrained(r, in.segments.data(), in.segments.size(), options);
          detail += "verify_constrained: " + v.summary();
          if (!v.ok()) {
            std::printf("\n%s", detail.c_str());
            return 3;
          }
        }
#ifdef SWEEPCIRCLE_HAVE_ARTEM_CDT
        if (cdt) {
          ours_tris.resize(r.triangle_count());
          for (std::size_t t = 0; t < ours_tris.size(); ++t)
            ours_tris[t] = {r.triangles[3 * t], r.triangles[3 * t + 1], r.triangles[3 * t + 2]};
          ours_raw = ours_tris;
          ours_tris = canonical(std::move(ours_tris));
        }
#endif
      }
    }
#ifdef SWEEPCIRCLE_HAVE_CGAL
    if (cgal) {
      const double base = begin_peak();
      const double t0 = cpu_seconds();
      Cdt dt;
      dt.insert_constraints(cgal_pts.begin(), cgal_pts.end(), cgal_idx.begin(), cgal_idx.end());
      t_cgal.push_back(cpu_seconds() - t0);
      cgal_faces = static_cast<std::size_t>(dt.number_of_faces());
      if (rep == 0) {
        b_cgal = peak_bytes_per_point(base, np);
        appendf(detail, "CGAL: %zu faces, %zu vertices, %.0f bytes/point during the call\n", cgal_faces,
                static_cast<std::size_t>(dt.number_of_vertices()), b_cgal);
      }
      std::printf(", CGAL %.3f s", t_cgal.back());
    }
#endif
    std::printf("\n%s", detail.c_str());
  }
#ifdef SWEEPCIRCLE_HAVE_ARTEM_CDT
  // CDT's repetitions come after all of ours and CGAL's: its allocator leaves pages resident
  // that malloc_trim does not hand back, and CGAL's allocations then fault less (plate 1e6/1e6:
  // 41,000 faults and 0.22 s of system time in CGAL's call without CDT before it, 20,000 and
  // 0.09 s after two of CDT's), so CGAL's time would depend on whether CDT ran.
  for (int rep = 0; cdt && rep < reps; ++rep) {
    std::printf("CDT rep %d:", rep);
    std::string detail;
    {
      const auto strategy = cdt_intersections == "dontcheck" ? CDT::IntersectingConstraintEdges::DontCheck
                                                             : CDT::IntersectingConstraintEdges::NotAllowed;
      const double base = begin_peak();
      const double t0 = cpu_seconds();
      try {
        CDT::Triangulation<double> c(CDT::VertexInsertionOrder::Auto, strategy, 0.0);
        c.insertVertices(
            in.points.begin(), in.points.end(), [](const Point2& p) { return p.x; },
            [](const Point2& p) { return p.y; });
        const double t1 = cpu_seconds();
        c.insertEdges(
            in.segments.begin(), in.segments.end(), [](const Segment& s) { return CDT::VertInd(s.a); },
            [](const Segment& s) { return CDT::VertInd(s.b); });
        const double t2 = cpu_seconds();
        if (in.eat) c.eraseOuterTrianglesAndHoles();
        else c.eraseSuperTriangle();
        t_cdt.push_back(cpu_seconds() - t0);
        t_cdt_vertices.push_back(t1 - t0);
        t_cdt_edges.push_back(t2 - t1);
        const double during = peak_bytes_per_point(base, np);
        cdt_triangles = c.triangles.size();
        std::printf(" CDT %.3f s (insertVertices %.3f, insertEdges %.3f, erase %.3f)", t_cdt.back(), t1 - t0,
                    t2 - t1, t_cdt.back() - (t2 - t0));
        if (rep == 0) {
          b_cdt = during;
          // After either erase the vertex indices are the input's (the super-triangle's 3 are gone).
          std::vector<Tri> theirs(c.triangles.size());
          for (std::size_t t = 0; t < theirs.size(); ++t)
            theirs[t] = {c.triangles[t].vertices[0], c.triangles[t].vertices[1], c.triangles[t].vertices[2]};
          std::vector<Tri> theirs_raw = theirs;
          theirs = canonical(std::move(theirs));
          const std::size_t only_ours = missing(ours_tris, theirs), only_cdt = missing(theirs, ours_tris);
          appendf(detail, "CDT: %zu triangles, %zu vertices, %.0f bytes/point during the call; ", theirs.size(),
                  c.vertices.size(), during);
          if (theirs.size() == ours_triangles && only_ours == 0)
            detail += "the same triangles as sweepcircle\n";
          else {
            const DelaunayCheck co = check_delaunay(in.points, ours_raw, in.segments);
            const DelaunayCheck cc = check_delaunay(in.points, theirs_raw, in.segments);
            appendf(detail,
                    "DIFFERS from sweepcircle: %zu triangles vs %zu, %zu only in ours, %zu only in CDT's; "
                    "unconstrained edges failing the exact in-circle test: %zu in ours, %zu in CDT's "
                    "(exactly cocircular: %zu, %zu)\n",
                    theirs.size(), ours_triangles, only_ours, only_cdt, co.violations, cc.violations, co.ties,
                    cc.ties);
          }
          if (theirs.size() != ours_triangles) status = 4;
          ours_tris = {};
          ours_raw = {};
        }
      } catch (const std::exception& e) {
        appendf(detail, "CDT failed: %s\n", e.what());
        cdt = false;
        status = 4;
      }
    }
    std::printf("\n%s", detail.c_str());
  }
#endif

  const double mo = median(t_ours);
  std::printf("sweepcircle: %.3f s median of %d (triangulate alone %.3f s), %zu triangles\n", mo, reps,
              median(t_plain), ours_triangles);
  if (!t_cdt.empty())
    std::printf("CDT: %.3f s (insertVertices %.3f s, insertEdges %.3f s), %zu triangles\nCDT / sweepcircle: %.2f\n",
                median(t_cdt), median(t_cdt_vertices), median(t_cdt_edges), cdt_triangles, median(t_cdt) / mo);
  if (!t_cgal.empty())
    std::printf("CGAL: %.3f s, %zu faces%s\nCGAL / sweepcircle: %.2f\n", median(t_cgal), cgal_faces,
                in.eat ? " (the whole convex hull: nothing eaten)" : "", median(t_cgal) / mo);
  // One line for a results table: input, points, segments, CPU seconds (ours, CDT, CGAL), the ratios
  // CDT / ours and CGAL / ours, bytes per point during the call (ours, CDT, CGAL).
  const auto f = [](bool have, const char* format, double v) {
    char b[32] = "-";
    if (have) std::snprintf(b, sizeof b, format, v);
    return std::string(b);
  };
  const bool c1 = !t_cdt.empty(), c2 = !t_cgal.empty();
  std::printf("| %s | %zu | %zu | %.3f | %s | %s | %s | %s | %s | %s | %s |\n", input.c_str(), np, in.segments.size(),
              mo, f(c1, "%.3f", median(t_cdt)).c_str(), f(c2, "%.3f", median(t_cgal)).c_str(),
              f(c1, "%.2f", median(t_cdt) / mo).c_str(), f(c2, "%.2f", median(t_cgal) / mo).c_str(),
              f(b_ours >= 0, "%.0f", b_ours).c_str(), f(c1 && b_cdt >= 0, "%.0f", b_cdt).c_str(),
              f(c2 && b_cgal >= 0, "%.0f", b_cgal).c_str());
  return status;
}
