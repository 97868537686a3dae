// SPDX-License-Identifier: MIT
// sweepcircle_bench_refinement -- quality meshing (triangulate_constrained, then refine) beside
// CGAL's refine_Delaunay_mesh_2 and, when given its executable, Shewchuk's Triangle (-p -q -a),
// on the same domain and bounds, for a target number of triangles (issue 11, point 5).
//
//   sweepcircle_bench_refinement [--input plate|FILE.poly] [--triangles T] [--angles 20,30]
//                                [--reps R] [--triangle PATH] [--no-cgal] [--quick]
//
// Inputs: `plate` (the default) is the 2 x 1 plate of point_sets' PSLG family with 50 circular
// holes (2,000 boundary vertices, no interior point); FILE.poly any Triangle .poly (e.g.
// ../shared/fixtures/cdt-poly/Constrained_Sweden.poly), read as Triangle's -p reads it (exterior
// and hole seeds eaten). The area bound is A = 1.55 * (domain area) / T: refined meshes average
// about 0.65 A per triangle, so about T triangles come out; the angle bounds are the --angles.
// Ours: triangulate_constrained (DomainRule::remove_exterior, the holes) then refine
// (min_angle_degrees, max_area = A), CPU time of both. CGAL: Constrained_Delaunay_triangulation_2
// <Epick> with mesh vertex and face bases, the points inserted by range then the segments, then
// refine_Delaunay_mesh_2 with Delaunay_mesh_size_criteria_2(b = sin^2(angle), S), seeds marking
// the domain (one per connected piece of our unrefined domain): CGAL bounds edge lengths, not
// areas, so S = sqrt(4 A / sqrt 3) (the edge of an equilateral triangle of area A) and its
// triangle count is printed beside ours. Triangle: the .poly is written to a temporary folder
// and `PATH -p -q<angle> -a<A> -NEPB` run on it (no output files); its own timer lines
// (Delaunay + Segment + Hole + Quality milliseconds, wall clock) are its time, so file reading
// is not counted against it. Triangle is not part of this project (its licence forbids
// commercial use): build it yourself in a scratch folder and pass --triangle.
// "per triangle": CGAL's time per triangle over ours (CGAL's edge bound makes more triangles).
// Rep 0 of ours is checked: verify_constrained and check_quality must pass (exit 1 otherwise).
// Output: a markdown table on stdout (one row per input and angle), progress on stderr.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>
#include <sweepcircle/pslg_sets.h>
#include <sweepcircle/refinement.h>

namespace {

using namespace sweepcircle;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CgalCdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CgalCdt>;

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<double> split_numbers(const std::string& s) {
  std::vector<double> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(std::stod(item));
  return out;
}

/// The domain as a .poly holds it (io::PolyFile: the one description Triangle reads too).
io::PolyFile load(const std::string& input) {
  if (input != "plate") return io::read_poly(input);
  const point_sets::Pslg g = point_sets::generate_pslg(point_sets::PslgFamily::plate, 4000, 1);
  io::PolyFile f;
  // The plate's outline and holes only: the interior points the generator adds are left out.
  std::vector<std::uint32_t> renumber(g.points.size(), 0xffffffffu);
  for (const auto& [a, b] : g.segments)
    for (std::uint32_t v : {a, b})
      if (renumber[v] == 0xffffffffu) renumber[v] = static_cast<std::uint32_t>(f.points.size()), f.points.push_back(g.points[v]);
  for (const auto& [a, b] : g.segments) f.segments.push_back({renumber[a], renumber[b], 0});
  f.holes = g.holes;
  return f;
}

struct Domain {
  io::PolyFile poly;
  std::vector<Segment> segments;
  ConstrainedOptions options;
  double area = 0;
  std::vector<Point2> seeds;  // one point inside each connected piece (for CGAL)
};

Domain prepare(const std::string& input) {
  Domain d;
  d.poly = load(input);
  for (const io::PolySegment& s : d.poly.segments) d.segments.push_back({s.a, s.b});
  d.options.domain = DomainRule::remove_exterior;
  d.options.holes = d.poly.holes;
  const ConstrainedTriangulation r =
      triangulate_constrained(d.poly.points.data(), d.poly.points.size(), d.segments.data(), d.segments.size(), d.options);
  std::vector<unsigned char> seen(r.triangle_count(), 0);
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    const Point2 &a = r.vertices[r.triangles[3 * t]], &b = r.vertices[r.triangles[3 * t + 1]], &c = r.vertices[r.triangles[3 * t + 2]];
    d.area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    if (seen[t]) continue;
    d.seeds.push_back({(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3});
    std::vector<std::size_t> stack = {t};
    seen[t] = 1;
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      for (std::size_t e = 3 * u; e < 3 * u + 3; ++e) {
        const std::uint32_t h = r.halfedges[e];
        if (h == ConstrainedTriangulation::none || r.segment_of[e] != ConstrainedTriangulation::none || seen[h / 3]) continue;
        seen[h / 3] = 1;
        stack.push_back(h / 3);
      }
    }
  }
  return d;
}

struct Run {
  double seconds = std::nan("");
  std::size_t triangles = 0;
  double min_angle = std::nan("");
};

Run ours(const Domain& d, double angle, double area, bool check, std::string& problem) {
  RefineOptions q;
  q.min_angle_degrees = angle;
  q.max_area = area;
  const double c0 = cpu_seconds();
  ConstrainedTriangulation r =
      triangulate_constrained(d.poly.points.data(), d.poly.points.size(), d.segments.data(), d.segments.size(), d.options);
  const RefineStats st = refine(r, d.segments.data(), d.segments.size(), d.options, q);
  Run run{cpu_seconds() - c0, r.triangle_count(), st.min_angle};
  if (check) {
    const ConstrainedVerifyReport v = verify_constrained(r, d.segments.data(), d.segments.size(), d.options);
    if (!v.ok()) problem += "verify_constrained: " + v.summary().substr(0, 400);
    const std::string quality = check_quality(r, d.options, q, st);
    if (!quality.empty()) problem += "check_quality: " + quality.substr(0, 400);
  }
  return run;
}

Run cgal(const Domain& d, double angle, double area) {
  const double pi = 3.14159265358979323846, s = std::sin(angle * pi / 180);
  const double edge = std::sqrt(4 * area / std::sqrt(3.0));
  std::vector<K::Point_2> points;
  for (const Point2& p : d.poly.points) points.emplace_back(p.x, p.y);
  std::vector<K::Point_2> seeds;
  for (const Point2& p : d.seeds) seeds.emplace_back(p.x, p.y);
  const double c0 = cpu_seconds();
  CgalCdt cdt;
  std::vector<CgalCdt::Vertex_handle> handle;
  handle.reserve(points.size());
  for (const K::Point_2& p : points) handle.push_back(cdt.insert(p, handle.empty() ? CgalCdt::Face_handle() : handle.back()->face()));
  for (const Segment& seg : d.segments) cdt.insert_constraint(handle[seg.a], handle[seg.b]);
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(s * s, edge), true);
  Run run{cpu_seconds() - c0, 0, 180};
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) ++run.triangles;
  return run;
}

/// Triangle's own timing of its meshing phases, from its (non -Q) output.
Run triangle(const std::string& exe, const Domain& d, double angle, double area, std::string& problem) {
  char dir_template[] = "/tmp/sweepcircle_bench_refinement_XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (!dir) throw std::runtime_error("cannot create a temporary folder");
  const std::string poly = std::string(dir) + "/domain.poly", log = std::string(dir) + "/triangle.out";
  {
    io::AtomicFile file(poly);
    io::write_poly(file.sink(), d.poly);
    file.commit();
  }
  // Triangle reads a switch's number as digits and a point only (no exponent).
  char q[64], a[400];
  std::snprintf(q, sizeof q, "-q%.6f", angle);
  std::snprintf(a, sizeof a, "-a%.340f", area);
  std::fflush(stdout);  // else the child's freopen flushes the parent's buffered lines again
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (!std::freopen(log.c_str(), "w", stdout)) _exit(127);
    execl(exe.c_str(), exe.c_str(), "-p", q, a, "-NEPB", poly.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Run run;
  std::ifstream in(log);
  double ms = 0;
  int phases = 0;
  for (std::string line; std::getline(in, line);) {
    for (const char* phase : {"Delaunay milliseconds:", "Segment milliseconds:", "Hole milliseconds:", "Quality milliseconds:"})
      if (line.rfind(phase, 0) == 0) ms += std::stod(line.substr(std::string(phase).size())), ++phases;
    if (line.rfind("  Mesh triangles:", 0) == 0) run.triangles = std::stoul(line.substr(17));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || phases < 2)
    problem += "triangle (" + exe + ") failed or printed no timings; ";
  else
    run.seconds = ms / 1000;
  std::remove(poly.c_str());
  std::remove(log.c_str());
  rmdir(dir);
  return run;
}

}  // namespace

int main(int argc, char** argv) try {
  std::vector<std::string> inputs = {"plate"};
  std::vector<double> angles = {20, 30};
  double target = 1e6;
  int reps = 3;
  std::string triangle_exe;
  bool with_cgal = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--input") inputs = {value()};
    else if (arg == "--triangles") target = std::stod(value());
    else if (arg == "--angles") angles = split_numbers(value());
    else if (arg == "--reps") reps = std::max(1, std::stoi(value()));
    else if (arg == "--triangle") triangle_exe = value();
    else if (arg == "--no-cgal") with_cgal = false;
    else if (arg == "--quick") target = 2e4, reps = 1;
    else throw std::invalid_argument("unknown argument '" + arg + "' (see the header of bench_refinement.cpp)");
  }
  int status = 0;
  std::printf("| input | min angle | area bound | sweepcircle s | triangles | CGAL s | CGAL triangles | CGAL / sweepcircle | per triangle | Triangle s | Triangle triangles | Triangle / sweepcircle |\n");
  std::printf("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
  for (const std::string& input : inputs) {
    const Domain d = prepare(input);
    const double area = 1.55 * d.area / target;
    for (const double angle : angles) {
      std::vector<double> t_ours, t_cgal, t_tri;
      Run o, c, t;
      std::string problem;
      for (int r = 0; r < reps; ++r) {  // each rep runs each mesher once, in turn
        o = ours(d, angle, area, r == 0, problem);
        t_ours.push_back(o.seconds);
        if (with_cgal) c = cgal(d, angle, area), t_cgal.push_back(c.seconds);
        if (!triangle_exe.empty()) t = triangle(triangle_exe, d, angle, area, problem), t_tri.push_back(t.seconds);
        std::fprintf(stderr, "%s %g deg rep %d: ours %.3f s (%zu)%s%s\n", input.c_str(), angle, r, o.seconds, o.triangles,
                     with_cgal ? (", CGAL " + std::to_string(c.seconds) + " s (" + std::to_string(c.triangles) + ")").c_str() : "",
                     triangle_exe.empty() ? "" : (", Triangle " + std::to_string(t.seconds) + " s (" + std::to_string(t.triangles) + ")").c_str());
      }
      if (!problem.empty()) {
        std::fprintf(stderr, "%s %g deg: %s\n", input.c_str(), angle, problem.c_str());
        status = 1;
      }
      const double mo = median(t_ours), mc = median(t_cgal), mt = median(t_tri);
      const std::string name = input.substr(input.find_last_of('/') + 1);
      const double per_triangle = (mc / double(c.triangles)) / (mo / double(o.triangles));
      std::printf("| %s | %g | %.3g | %.3f | %zu | %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(), angle, area, mo, o.triangles,
                  with_cgal ? std::to_string(mc).substr(0, 6).c_str() : "—", with_cgal ? std::to_string(c.triangles).c_str() : "—",
                  with_cgal ? std::to_string(mc / mo).substr(0, 4).c_str() : "—",
                  with_cgal ? std::to_string(per_triangle).substr(0, 4).c_str() : "—",
                  t_tri.empty() ? "—" : std::to_string(mt).substr(0, 6).c_str(), t_tri.empty() ? "—" : std::to_string(t.triangles).c_str(),
                  t_tri.empty() ? "—" : std::to_string(mt / mo).substr(0, 4).c_str());
      std::fflush(stdout);
    }
  }
  return status;
} catch (const std::exception& e) {
  std::fprintf(stderr, "sweepcircle_bench_refinement: %s\n", e.what());
  return 2;
}
