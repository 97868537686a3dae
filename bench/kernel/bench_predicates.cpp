// SPDX-License-Identifier: MIT
// ns per call of each predicate for FloatKernel (the plain double determinant), AdaptiveKernel,
// ExactKernel<> (fixed-width integers) and ExactKernel<mpq_rational>; CGAL Epick's run in the
// same process (bench_cgal.cpp).
// Names: predicate/workload/kernel. See bench/results/kernel.md for figures and the command.
#include <string>

#include "bench_inputs.h"

namespace {

using namespace bench_kernel;

template <class K>
void register_kernel(const char* kname) {
  for (const Family& fam : orient2d_families())
    benchmark::RegisterBenchmark(
        (std::string("orient2d/") + fam.name + "/" + kname).c_str(), [fam](benchmark::State& s) {
          const Workload& w = fam.get();
          run_planar(s, w.points, w.index, [](const sc::Point2& a, const sc::Point2& b,
                                              const sc::Point2& c, const sc::Point2&) {
            return static_cast<int>(K::orient2d(a, b, c));
          });
        });
  for (const Family& fam : incircle_families())
    benchmark::RegisterBenchmark(
        (std::string("incircle/") + fam.name + "/" + kname).c_str(), [fam](benchmark::State& s) {
          const Workload& w = fam.get();
          run_planar(s, w.points, w.index,
                     [](const sc::Point2& a, const sc::Point2& b, const sc::Point2& c,
                        const sc::Point2& d) { return static_cast<int>(K::incircle(a, b, c, d)); });
        });
  for (const Family& fam : compare_distance_families())
    benchmark::RegisterBenchmark(
        (std::string("compare_distance/") + fam.name + "/" + kname).c_str(),
        [fam](benchmark::State& s) {
          const Workload& w = fam.get();
          run_planar(s, w.points, w.index, [](const sc::Point2& a, const sc::Point2& b,
                                              const sc::Point2& c, const sc::Point2&) {
            return static_cast<int>(K::compare_distance(a, b, c));
          });
        });
  for (const Family& fam : orient3d_families())
    benchmark::RegisterBenchmark(
        (std::string("orient3d/") + fam.name + "/" + kname).c_str(), [fam](benchmark::State& s) {
          run_spatial(s, fam.get().points3,
                      [](const sc::Point3& a, const sc::Point3& b, const sc::Point3& c,
                         const sc::Point3& d, const sc::Point3&) {
                        return static_cast<int>(K::orient3d(a, b, c, d));
                      });
        });
  for (const Family& fam : insphere_families())
    benchmark::RegisterBenchmark(
        (std::string("insphere/") + fam.name + "/" + kname).c_str(), [fam](benchmark::State& s) {
          run_spatial(s, fam.get().points3,
                      [](const sc::Point3& a, const sc::Point3& b, const sc::Point3& c,
                         const sc::Point3& d, const sc::Point3& e) {
                        return static_cast<int>(K::insphere(a, b, c, d, e));
                      });
        });
}

const bool registered = [] {
  register_kernel<sc::FloatKernel>("float");
  register_kernel<sc::AdaptiveKernel>("adaptive");
  register_kernel<sc::ExactKernel<>>("exact");
  register_kernel<sc::ExactKernel<sc::DefaultExactRational>>("exact_mpq");
  return true;
}();

}  // namespace
