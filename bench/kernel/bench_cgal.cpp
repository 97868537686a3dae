// SPDX-License-Identifier: MIT
// CGAL Epick's predicates (CGAL::orientation, CGAL::side_of_oriented_circle, ...) on the same
// inputs as bench_predicates.cpp, points converted to Epick's point types once, up front.
// Its own translation unit: CGAL compiles with -frounding-math, which must not affect ours.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <string>

#include "bench_inputs.h"

namespace {

using namespace bench_kernel;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = Epick::Point_2;
using P3 = Epick::Point_3;

std::vector<P2> to_cgal(const std::vector<sc::Point2>& p) {
  std::vector<P2> out;
  out.reserve(p.size());
  for (const auto& q : p) out.emplace_back(q.x, q.y);
  return out;
}
std::vector<P3> to_cgal(const std::vector<sc::Point3>& p) {
  std::vector<P3> out;
  out.reserve(p.size());
  for (const auto& q : p) out.emplace_back(q.x, q.y, q.z);
  return out;
}

template <class F>
void register_planar(const char* pred, const std::vector<Family>& families, F f) {
  for (const Family& fam : families)
    benchmark::RegisterBenchmark((std::string(pred) + "/" + fam.name + "/cgal_epick").c_str(),
                                 [fam, f](benchmark::State& s) {
                                   const Workload& w = fam.get();
                                   const std::vector<P2> pts = to_cgal(w.points);
                                   run_planar(s, pts, w.index, f);
                                 });
}

const bool registered = [] {
  register_planar("orient2d", orient2d_families(),
                  [](const P2& a, const P2& b, const P2& c, const P2&) {
                    return static_cast<int>(CGAL::orientation(a, b, c));
                  });
  register_planar("incircle", incircle_families(),
                  [](const P2& a, const P2& b, const P2& c, const P2& d) {
                    return static_cast<int>(CGAL::side_of_oriented_circle(a, b, c, d));
                  });
  register_planar("compare_distance", compare_distance_families(),
                  [](const P2& a, const P2& b, const P2& c, const P2&) {
                    return static_cast<int>(CGAL::compare_distance_to_point(a, b, c));
                  });
  for (const Family& fam : orient3d_families())
    benchmark::RegisterBenchmark((std::string("orient3d/") + fam.name + "/cgal_epick").c_str(),
                                 [fam](benchmark::State& s) {
                                   const std::vector<P3> pts = to_cgal(fam.get().points3);
                                   run_spatial(s, pts, [](const P3& a, const P3& b, const P3& c,
                                                          const P3& d, const P3&) {
                                     return static_cast<int>(CGAL::orientation(a, b, c, d));
                                   });
                                 });
  for (const Family& fam : insphere_families())
    benchmark::RegisterBenchmark((std::string("insphere/") + fam.name + "/cgal_epick").c_str(),
                                 [fam](benchmark::State& s) {
                                   const std::vector<P3> pts = to_cgal(fam.get().points3);
                                   run_spatial(s, pts, [](const P3& a, const P3& b, const P3& c,
                                                          const P3& d, const P3& e) {
                                     return static_cast<int>(
                                         CGAL::side_of_oriented_sphere(a, b, c, d, e));
                                   });
                                 });
  return true;
}();

}  // namespace
