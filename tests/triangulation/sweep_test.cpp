// SPDX-License-Identifier: MIT
// Tests of the sweep-circle triangulation (triangulate()): hand-made cases, every point-set
// family at a few sizes, input-order independence, every kernel, every basin heuristic and
// several hash sizes. Every result is checked exactly by the public verifier (its Triangulation
// overload includes the hull and vertex_of contract).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>

#include "sanitizer_scale.h"

#if defined(SWEEPCIRCLE_HAVE_CGAL)
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <sweepcircle/cgal_kernel.h>
#endif

namespace {

using sweepcircle::BasinHeuristic;
using sweepcircle::Options;
using sweepcircle::Point2;
using sweepcircle::Triangulation;
using sweepcircle::point_sets::Family;
using sweepcircle_test::scaled;

template <class Kernel = sweepcircle::AdaptiveKernel>
Triangulation checked(const std::vector<Point2>& p, const Options& o = {}) {
  Triangulation t = sweepcircle::triangulate<Kernel>(p.data(), p.size(), o);
  const sweepcircle::VerifyReport report = sweepcircle::verify(p.data(), p.size(), t);
  EXPECT_TRUE(report.ok()) << report.summary();
  return t;
}

/// The triangles as sorted vertex triples of input indices (for order-independence checks).
std::vector<std::array<std::uint32_t, 3>> triangle_set(const Triangulation& t) {
  std::vector<std::array<std::uint32_t, 3>> s;
  for (std::size_t i = 0; i < t.triangles.size(); i += 3) {
    std::array<std::uint32_t, 3> a{t.triangles[i], t.triangles[i + 1], t.triangles[i + 2]};
    std::sort(a.begin(), a.end());
    s.push_back(a);
  }
  std::sort(s.begin(), s.end());
  return s;
}

std::vector<std::uint32_t> hull_rotated_to_min(std::vector<std::uint32_t> h) {
  std::rotate(h.begin(), std::min_element(h.begin(), h.end()), h.end());
  return h;
}

// ---- hand-made cases --------------------------------------------------------------------

TEST(SweepHand, EmptyOneTwo) {
  for (std::size_t n = 0; n <= 2; ++n) {
    std::vector<Point2> p = {{0, 0}, {1, 0}};
    p.resize(n);
    const Triangulation t = checked(p);
    EXPECT_TRUE(t.triangles.empty());
    EXPECT_EQ(t.hull.size(), n);
    EXPECT_EQ(t.vertex_of.size(), n);
  }
}

TEST(SweepHand, ThreeCollinearGiveNoTriangleAndTheLineInOrder) {
  const std::vector<Point2> p = {{2, 2}, {0, 0}, {1, 1}};
  const Triangulation t = checked(p);
  EXPECT_TRUE(t.triangles.empty());
  EXPECT_EQ(t.hull, (std::vector<std::uint32_t>{1, 2, 0}));
}

TEST(SweepHand, OneTriangleIsCounterClockwise) {
  const std::vector<Point2> p = {{0, 0}, {0, 1}, {1, 0}};
  const Triangulation t = checked(p);
  ASSERT_EQ(t.triangle_count(), 1u);
  EXPECT_EQ(sweepcircle::orient2d(p[t.triangles[0]], p[t.triangles[1]], p[t.triangles[2]]),
            sweepcircle::Sign::positive);
  EXPECT_EQ(t.halfedges, (std::vector<std::uint32_t>(3, Triangulation::none)));
  EXPECT_EQ(t.hull.size(), 3u);
}

TEST(SweepHand, SquareUsesTheCanonicalDiagonalInEveryOrder) {
  // Four cocircular points. Perturbation: the lexicographically largest point (1,1) is lifted
  // most, so the Delaunay diagonal is the one avoiding it... whichever it is, it must be the same
  // for all 24 orders.
  std::vector<Point2> p = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  const auto reference = triangle_set(checked(p));
  ASSERT_EQ(reference.size(), 2u);
  std::vector<int> perm = {0, 1, 2, 3};
  do {
    std::vector<Point2> q;
    for (int i : perm) q.push_back(p[i]);
    const Triangulation t = checked(q);
    std::vector<std::array<std::uint32_t, 3>> mapped;
    for (auto tri : triangle_set(t)) {
      for (auto& v : tri) v = static_cast<std::uint32_t>(perm[v]);
      std::sort(tri.begin(), tri.end());
      mapped.push_back(tri);
    }
    std::sort(mapped.begin(), mapped.end());
    EXPECT_EQ(mapped, reference);
  } while (std::next_permutation(perm.begin(), perm.end()));
}

TEST(SweepHand, DuplicatesAreMergedIntoTheSmallestIndex) {
  const std::vector<Point2> p = {{1, 1}, {0, 0}, {1, 1}, {2, 0}, {0, 0}, {1, 3}, {-0.0, 0}};
  const Triangulation t = checked(p);
  EXPECT_EQ(t.vertex_of, (std::vector<std::uint32_t>{0, 1, 0, 3, 1, 5, 1}));
  for (std::uint32_t v : t.triangles) EXPECT_TRUE(v == 0 || v == 1 || v == 3 || v == 5);
  EXPECT_EQ(t.triangle_count(), 3u);  // (1,1) is inside the triangle (0,0) (2,0) (1,3)
}

TEST(SweepHand, AllEqualPoints) {
  const std::vector<Point2> p(5, Point2{3, 4});
  const Triangulation t = checked(p);
  EXPECT_TRUE(t.triangles.empty());
  EXPECT_EQ(t.hull, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(t.vertex_of, (std::vector<std::uint32_t>(5, 0)));
}

TEST(SweepHand, NonFiniteInputNamesTheFirstBadIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Point2> p = {{0, 0}, {1, 0}, {0, 1}, {1, nan}, {inf, 0}};
  try {
    sweepcircle::triangulate(p.data(), p.size());
    FAIL() << "no exception";
  } catch (const sweepcircle::InvalidInputError& e) {
    EXPECT_EQ(e.index(), 3u);
    EXPECT_NE(std::string(e.what()).find("point 3"), std::string::npos);
  }
  p[3] = {1, 1};
  try {
    sweepcircle::triangulate(p.data(), p.size());
    FAIL() << "no exception";
  } catch (const sweepcircle::InvalidInputError& e) {
    EXPECT_EQ(e.index(), 4u);
  }
}

TEST(SweepHand, PointOnThePoleAndInsideTheFirstTriangleAreInserted) {
  // The seeds are the three points around the centre; the centroid of that triangle is an
  // input point too, and so are points inside it.
  std::vector<Point2> p = {{0, 0}, {3, 0}, {0, 3}, {1, 1}, {0.5, 0.5}, {1.2, 0.4}, {-10, -10}, {10, -10}, {0, 10}};
  Options o;
  o.collect_stats = true;
  const Triangulation t = checked(p, o);
  EXPECT_EQ(t.triangle_count(), 2 * 9 - 3 - 2u);
}

TEST(SweepHand, CollinearPointsOnTheHullStayHullVertices) {
  std::vector<Point2> p;
  for (int i = 0; i <= 10; ++i) p.push_back({double(i), 0});
  p.push_back({5, 3});
  const Triangulation t = checked(p);
  EXPECT_EQ(t.hull.size(), 12u);
  EXPECT_EQ(t.triangle_count(), 10u);
}

TEST(SweepHand, OneOffLinePointAmongManyCollinear) {
  std::vector<Point2> p;
  for (int i = 0; i < 200; ++i) p.push_back({3.0 * i, 7.0 * i});
  p.push_back({1, 100});
  const Triangulation t = checked(p);
  EXPECT_EQ(t.triangle_count(), 199u);
}

TEST(SweepHand, SliverFirstTriangleWithNoDoubleInsideFallsBackToIncrementalInsertion) {
  // The only non-collinear triple has the smallest subnormal as its height: no double lies
  // strictly inside it, so there is no pole; every site is inserted incrementally (BRIO).
  std::vector<Point2> p;
  for (int i = 0; i <= 50; ++i) p.push_back({double(i), 0});
  p.push_back({100, 4.9406564584124654e-324});
  for (int i = 0; i < 20; ++i) p.push_back({i * 7 + 0.5, 0});
  Options o;
  o.collect_stats = true;
  const Triangulation t = checked(p, o);
  EXPECT_EQ(t.stats.algorithm_used, sweepcircle::Algorithm::incremental);
  EXPECT_NE(t.stats.switch_reason.find("no pole"), std::string::npos) << t.stats.switch_reason;
  EXPECT_EQ(t.hull.size(), p.size());
}

// ---- families ---------------------------------------------------------------------------

struct Case {
  Family family;
  double tilt;
};

class SweepFamilies : public ::testing::TestWithParam<Case> {};

TEST_P(SweepFamilies, ValidAtSeveralSizes) {
  for (std::size_t n : {3, 4, 7, 50, 1000, 20000}) {
    if (n > 100) n = scaled(n);
    const auto p = sweepcircle::point_sets::generate(GetParam().family, n, 11, GetParam().tilt);
    SCOPED_TRACE(n);
    checked(p);
  }
}

TEST_P(SweepFamilies, ShuffledInputGivesTheSameTriangles) {
  auto p = sweepcircle::point_sets::generate(GetParam().family, scaled(3000), 5, GetParam().tilt);
  const Triangulation t = checked(p);
  // Shuffle, then map triangles back to coordinates of the original indices.
  std::vector<std::uint32_t> perm(p.size());
  for (std::uint32_t i = 0; i < perm.size(); ++i) perm[i] = i;
  std::mt19937_64 rng(99);
  sweepcircle::point_sets::shuffle(perm, rng);
  std::vector<Point2> q(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) q[i] = p[perm[i]];
  const Triangulation u = checked(q);
  // Compare by the coordinates' representative in p (vertex_of of the original input).
  auto key = [&](const std::vector<Point2>& pts, const Triangulation& tr, const std::vector<std::uint32_t>* map) {
    std::vector<std::array<std::uint32_t, 3>> s;
    for (std::size_t i = 0; i < tr.triangles.size(); i += 3) {
      std::array<std::uint32_t, 3> a;
      for (int k = 0; k < 3; ++k) {
        std::uint32_t v = tr.triangles[i + k];
        if (map) v = t.vertex_of[(*map)[v]];
        a[k] = v;
      }
      std::sort(a.begin(), a.end());
      s.push_back(a);
    }
    (void)pts;
    std::sort(s.begin(), s.end());
    return s;
  };
  EXPECT_EQ(key(p, t, nullptr), key(q, u, &perm));
  std::vector<std::uint32_t> hu;
  for (std::uint32_t v : u.hull) hu.push_back(t.vertex_of[perm[v]]);
  if (!t.triangles.empty()) {
    EXPECT_EQ(hull_rotated_to_min(t.hull), hull_rotated_to_min(hu));
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, SweepFamilies,
    ::testing::Values(Case{Family::uniform, 0}, Case{Family::gaussian, 0}, Case{Family::clusters, 0},
                      Case{Family::grid, 0}, Case{Family::grid, 10}, Case{Family::grid, 45},
                      Case{Family::grid, 89.5}, Case{Family::circle, 0}, Case{Family::cocircular, 0},
                      Case{Family::collinear, 0}, Case{Family::nearly_collinear, 0},
                      Case{Family::boundary, 0}, Case{Family::duplicates, 0}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::string(sweepcircle::point_sets::family_name(info.param.family)) + "_" +
             std::to_string(static_cast<int>(info.param.tilt * 10));
    });

TEST(SweepScales, TinyHugeAndOffsetCoordinates) {
  const auto base = sweepcircle::point_sets::generate(Family::grid, scaled(2000), 3, 30);
  const auto unif = sweepcircle::point_sets::generate(Family::uniform, scaled(2000), 3);
  for (double scale : {1e-300, 1e-160, 1e-9, 1e9, 1e150, 1e300}) {
    SCOPED_TRACE(scale);
    checked(sweepcircle::point_sets::transformed(base, scale));
    checked(sweepcircle::point_sets::transformed(unif, scale));
  }
  // Subnormal coordinates: integers times the smallest subnormal.
  checked(sweepcircle::point_sets::transformed(sweepcircle::point_sets::generate(Family::grid, 400, 3), 4.9406564584124654e-324));
  // Large offsets: 1e15 + small integers.
  checked(sweepcircle::point_sets::transformed(sweepcircle::point_sets::generate(Family::duplicates, scaled(3000), 3), 1, 1e15, -1e15));
  // Near DBL_MAX, both signs.
  std::vector<Point2> big;
  for (const Point2& q : unif) big.push_back({(q.x * 2 - 1) * 1.7e308, (q.y * 2 - 1) * 1.7e308});
  checked(big);
}

// ---- options ----------------------------------------------------------------------------

TEST(SweepOptions, EveryBasinHeuristicAndHashSizeGivesTheSameTriangulation) {
  for (Family f : {Family::uniform, Family::clusters, Family::boundary, Family::grid}) {
    const auto p = sweepcircle::point_sets::generate(f, scaled(5000), 2, f == Family::grid ? 60 : 0);
    const auto reference = triangle_set(checked(p));
    for (BasinHeuristic b : {BasinHeuristic::none, BasinHeuristic::angle, BasinHeuristic::ratio})
      for (double k : {0.0, 1.0, 10.0, 100.0, 1e6}) {
        Options o;
        o.basin = b;
        o.hash_k = k;
        EXPECT_EQ(triangle_set(checked(p, o)), reference);
      }
  }
}

TEST(SweepOptions, NonCanonicalIsStillDelaunay) {
  Options o;
  o.canonical = false;
  for (double tilt : {0.0, 45.0}) checked(sweepcircle::point_sets::generate(Family::grid, scaled(4000), 2, tilt), o);
  checked(sweepcircle::point_sets::generate(Family::cocircular, 972, 2), o);
}

TEST(SweepOptions, StatisticsAreFilled) {
  const std::size_t n = scaled(20000);
  const auto p = sweepcircle::point_sets::generate(Family::uniform, n, 4);
  Options o;
  o.collect_stats = true;
  const Triangulation t = checked(p, o);
  const sweepcircle::Stats& s = t.stats;
  EXPECT_EQ(s.sites, n);
  EXPECT_GT(s.incircle_tests, n);
  EXPECT_GT(s.orient2d_tests, n);
  EXPECT_GT(s.flips, n / 10);
  EXPECT_LT(s.flips, 3 * n);
  EXPECT_GT(s.legalized_triangles, n);
  EXPECT_GE(s.table_searches, n - 3);
  EXPECT_GE(s.list_searches, n - 3);
  EXPECT_GT(s.walk_triangles, 0u);
  EXPECT_GT(s.basins_found, 0u);
  EXPECT_GT(s.basin_triangles, 0u);
  EXPECT_GT(s.finalization_triangles, 0u);
  const double k = std::cbrt(double(n));
  EXPECT_EQ(s.hash_size, static_cast<std::size_t>(1 + std::floor(n / k)));
  EXPECT_GT(s.frontier_samples.size(), 10u);
  EXPECT_GT(s.seconds_initialization + s.seconds_triangulation + s.seconds_finalization, 0.0);
  // Every triangle is made once by the sweep, the walks, basins, finalization or deferral.
  const Triangulation plain = sweepcircle::triangulate(p.data(), p.size());
  EXPECT_EQ(plain.stats.incircle_tests, 0u);  // not collected unless asked
  EXPECT_EQ(triangle_set(plain), triangle_set(t));
}

// The paper's Table 5 (and Table 7's counts): both basin heuristics save flips against no basin
// removal, the second (ratio) saves about 4.5 % more than the first (angle), and the sweep makes
// about 4.30 in-circle tests and 0.60 flips per site. Before the shallow-basin rule
// (sweep_circle.h) the angle heuristic added 40 % more flips than no basin removal at all.
TEST(SweepOptions, BothBasinHeuristicsSaveFlipsTheSecondMoreAsInThePapersTable5) {
  const std::size_t n = 100000;
  for (Family f : {Family::uniform, Family::gaussian, Family::clusters}) {
    const auto p = sweepcircle::point_sets::generate(f, n, 1);
    auto counts = [&](BasinHeuristic b) {
      Options o;
      o.algorithm = sweepcircle::Algorithm::sweep;
      o.basin = b;
      o.collect_stats = true;
      return checked(p, o).stats;  // verified exactly, as every triangulation here
    };
    const sweepcircle::Stats none = counts(BasinHeuristic::none), angle = counts(BasinHeuristic::angle),
                             ratio = counts(BasinHeuristic::ratio);
    SCOPED_TRACE(sweepcircle::point_sets::family_name(f));
    EXPECT_LT(angle.flips, 0.75 * double(none.flips));
    EXPECT_LT(ratio.flips, 0.98 * double(angle.flips));
    EXPECT_GT(ratio.flips, 0.90 * double(angle.flips));
    EXPECT_LT(ratio.flips, 0.62 * double(n));
    EXPECT_LT(ratio.incircle_tests, 4.40 * double(n));
  }
}

// ---- kernels ----------------------------------------------------------------------------

TEST(SweepKernels, ExactAndCountingAgreeWithAdaptive) {
  for (Family f : {Family::uniform, Family::grid, Family::cocircular, Family::nearly_collinear}) {
    const auto p = sweepcircle::point_sets::generate(f, scaled(1500), 8, f == Family::grid ? 10 : 0);
    const auto reference = triangle_set(checked(p));
    EXPECT_EQ(triangle_set(checked<sweepcircle::ExactKernel<>>(p)), reference);
    sweepcircle::Counting<sweepcircle::AdaptiveKernel> counting;
    const Triangulation t = sweepcircle::triangulate(p.data(), p.size(), Options{}, counting);
    EXPECT_EQ(triangle_set(t), reference);
    EXPECT_GT(counting.counts()[sweepcircle::Predicate::incircle], 0u);
    EXPECT_GT(counting.counts()[sweepcircle::Predicate::orient2d], p.size());
  }
}

TEST(SweepKernels, StatisticsCountWhatTheKernelSees) {
  const auto p = sweepcircle::point_sets::generate(Family::gaussian, scaled(5000), 8);
  Options o;
  o.collect_stats = true;
  sweepcircle::Counting<sweepcircle::AdaptiveKernel> counting;
  const Triangulation t = sweepcircle::triangulate(p.data(), p.size(), o, counting);
  EXPECT_EQ(t.stats.orient2d_tests, counting.counts()[sweepcircle::Predicate::orient2d]);
  EXPECT_EQ(t.stats.incircle_tests, counting.counts()[sweepcircle::Predicate::incircle]);
}

#if defined(SWEEPCIRCLE_HAVE_CGAL)
TEST(SweepKernels, CgalKernels) {
  for (Family f : {Family::uniform, Family::grid, Family::circle}) {
    const auto p = sweepcircle::point_sets::generate(f, scaled(1500), 8, f == Family::grid ? 45 : 0);
    const auto reference = triangle_set(checked(p));
    EXPECT_EQ(triangle_set(checked<sweepcircle::CgalKernel<CGAL::Exact_predicates_inexact_constructions_kernel>>(p)), reference);
    EXPECT_EQ(triangle_set(checked<sweepcircle::CgalKernel<CGAL::Exact_predicates_exact_constructions_kernel>>(p)), reference);
  }
}
#endif

TEST(SweepKernels, FloatKernelRunsAndNeverHangs) {
  static_assert(!sweepcircle::is_exact_kernel<sweepcircle::FloatKernel>::value, "FloatKernel is inexact");
  static_assert(sweepcircle::is_exact_kernel<sweepcircle::Counting<sweepcircle::AdaptiveKernel>>::value, "");
  // Ordinary input: valid. Degenerate input: anything but a hang or a crash.
  const auto p = sweepcircle::point_sets::generate(Family::uniform, scaled(5000), 8);
  checked<sweepcircle::FloatKernel>(p);
  for (Family f : {Family::grid, Family::circle, Family::nearly_collinear, Family::cocircular}) {
    for (double tilt : {0.0, 10.0, 89.5}) {
      const auto q = sweepcircle::point_sets::generate(f, scaled(3000), 8, tilt);
      try {
        const Triangulation t = sweepcircle::triangulate<sweepcircle::FloatKernel>(q.data(), q.size());
        EXPECT_EQ(t.vertex_of.size(), q.size());
      } catch (const std::runtime_error&) {
        // documented outcome for an inexact kernel
      }
    }
  }
}

}  // namespace
