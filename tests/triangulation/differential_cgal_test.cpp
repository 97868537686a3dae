// SPDX-License-Identifier: MIT
// Differential test: triangulate() gives exactly the triangles of CGAL's
// Delaunay_triangulation_2<Epick> (compared as sets of coordinate triples) on every family,
// degenerate ones included -- both break cocircular ties by the same symbolic perturbation --
// and on every shuffled order of the input; every result also passes the exact verifier.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <sweepcircle/triangulation.h>

#include "cgal_delaunay.h"
#include "family_cases.h"
#include "sanitizer_scale.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Triangulation;
using sweepcircle_test::coordinate_triangles;
using sweepcircle_test::FamilyCase;

// triangulate(), verified; the CGAL triangles as coordinates.
::testing::AssertionResult same_as_cgal(const std::vector<Point2>& p) {
  const Triangulation t = sweepcircle::triangulate(p.data(), p.size());
  const sweepcircle::VerifyReport r = sweepcircle::verify(p.data(), p.size(), t);
  if (!r.ok()) return ::testing::AssertionFailure() << "verify:\n" << r.summary();
  const auto ours = coordinate_triangles(p, t.triangles);
  const auto cgal = coordinate_triangles(p, sweepcircle_test::cgal_delaunay(p));
  if (ours != cgal)
    return ::testing::AssertionFailure() << ours.size() << " triangles, CGAL " << cgal.size() << "; "
                                         << sweepcircle_test::missing_from(ours, cgal) << " of ours not in CGAL's, "
                                         << sweepcircle_test::missing_from(cgal, ours) << " of CGAL's not in ours";
  return ::testing::AssertionSuccess();
}

class DifferentialCgal : public ::testing::TestWithParam<FamilyCase> {};

TEST_P(DifferentialCgal, SameTrianglesAsCgal) { EXPECT_TRUE(same_as_cgal(GetParam().points)); }

TEST_P(DifferentialCgal, SameTrianglesForShuffledInput) {
  for (std::uint64_t seed : {2, 3}) {
    SCOPED_TRACE(seed);
    EXPECT_TRUE(same_as_cgal(sweepcircle_test::shuffled(GetParam().points, seed)));
  }
}

std::string case_name(const ::testing::TestParamInfo<FamilyCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Small, DifferentialCgal,
                         ::testing::ValuesIn(sweepcircle_test::family_cases(sweepcircle_test::scaled(2000), 1)),
                         case_name);
INSTANTIATE_TEST_SUITE_P(Large, DifferentialCgal,
                         ::testing::ValuesIn(sweepcircle_test::family_cases(sweepcircle_test::scaled(20000), 2)),
                         case_name);

TEST(DifferentialCgalSizes, EveryFamilyFromThreeToFiftyPoints) {
  // Small sets exercise the initial triangle, the pole and the finalization most.
  for (std::size_t n = 3; n <= 50; n += sweepcircle_test::under_sanitizer ? 7 : 1)
    for (const FamilyCase& c : sweepcircle_test::family_cases(n, n)) {
      SCOPED_TRACE(c.name + " n=" + std::to_string(n));
      EXPECT_TRUE(same_as_cgal(c.points));
    }
}

// Random sets on a small integer lattice: duplicates, collinear runs and cocircular quadruples
// everywhere; the perturbation decides most edges.
RC_GTEST_PROP(DifferentialCgalProperty, SmallLatticeSetsMatchCgal, ()) {
  const int side = *rc::gen::inRange(1, 12);
  const auto coords = *rc::gen::container<std::vector<std::pair<int, int>>>(
      rc::gen::pair(rc::gen::inRange(0, side), rc::gen::inRange(0, side)));
  std::vector<Point2> p;
  for (const auto& [x, y] : coords) p.push_back({double(x), double(y)});
  const auto r = same_as_cgal(p);
  if (!r) RC_FAIL(r.message());
}

// Points on one circle of integer points (x^2 + y^2 = 65^2 has 36 of them) plus random lattice
// points: many exactly cocircular configurations.
RC_GTEST_PROP(DifferentialCgalProperty, CocircularSubsetsMatchCgal, ()) {
  static const std::vector<Point2> circle = [] {
    std::vector<Point2> c;
    for (int x = -65; x <= 65; ++x)
      for (int y = -65; y <= 65; ++y)
        if (x * x + y * y == 65 * 65) c.push_back({double(x), double(y)});
    return c;
  }();
  const auto picks = *rc::gen::container<std::vector<std::size_t>>(rc::gen::inRange<std::size_t>(0, circle.size()));
  const auto extra = *rc::gen::container<std::vector<std::pair<int, int>>>(
      rc::gen::pair(rc::gen::inRange(-70, 71), rc::gen::inRange(-70, 71)));
  std::vector<Point2> p;
  for (std::size_t i : picks) p.push_back(circle[i]);
  for (std::size_t k = 0; k < extra.size() && k < 4; ++k) p.push_back({double(extra[k].first), double(extra[k].second)});
  const auto r = same_as_cgal(p);
  if (!r) RC_FAIL(r.message());
}

}  // namespace
