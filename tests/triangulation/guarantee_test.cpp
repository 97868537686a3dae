// SPDX-License-Identifier: MIT
// Tests of the guarantee and of the inputs that used to defeat the sweep (issues 16 and 17):
//  * the three algorithms (automatic, sweep, incremental) give the same triangles on every
//    family, on random subsets and on permutations;
//  * deterministic work counts (not times): on the outline families and the pole-less families
//    at 1e5 points the work per site stays under the guarantee's bound;
//  * the pole never steps onto an infinity (points near +-DBL_MAX), and sets near DBL_MAX and
//    in the subnormal range triangulate exactly (ExactKernel<> is the oracle);
//  * Stats says which path ran and why.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <sweepcircle/detail/insertion_order.h>
#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>

#include "sanitizer_scale.h"

namespace {

using sweepcircle::Algorithm;
using sweepcircle::Options;
using sweepcircle::Point2;
using sweepcircle::Triangulation;
using sweepcircle::point_sets::Family;
using sweepcircle_test::scaled;

using Triangles = std::set<std::array<std::uint32_t, 3>>;

// Triangles as index triples rotated to their smallest index first.
Triangles index_triangles(const Triangulation& t) {
  Triangles s;
  for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3) {
    std::array<std::uint32_t, 3> a = {t.triangles[i], t.triangles[i + 1], t.triangles[i + 2]};
    std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
    s.insert(a);
  }
  return s;
}

template <class Kernel = sweepcircle::AdaptiveKernel>
Triangulation checked(const std::vector<Point2>& p, Algorithm algorithm, bool stats = false) {
  Options o;
  o.algorithm = algorithm;
  o.collect_stats = stats;
  Triangulation t = sweepcircle::triangulate<Kernel>(p.data(), p.size(), o);
  const sweepcircle::VerifyReport r = sweepcircle::verify(p.data(), p.size(), t);
  EXPECT_TRUE(r.ok()) << r.summary();
  return t;
}

/// The work the guarantee's budget counts, per site: predicate evaluations and search steps.
double work_per_site(const sweepcircle::Stats& s) {
  const double work = double(s.incircle_tests + s.orient2d_tests + s.table_searches + s.walk_steps);
  return work / double(std::max<std::size_t>(s.sites, 1));
}

double log2_ceil(std::size_t n) { return std::ceil(std::log2(double(n))); }

const std::vector<Family> outline_families = {
    Family::boundary,   Family::square_outline, Family::two_squares, Family::rectangle_outline,
    Family::circles,    Family::footprints,     Family::contours};
const std::vector<Family> poleless_families = {Family::nearly_collinear, Family::ulp_lattice,
                                               Family::subnormal_lattice, Family::far_point};

// ---- the three algorithms agree -----------------------------------------------------------

class EveryFamily : public ::testing::TestWithParam<Family> {};

TEST_P(EveryFamily, AutomaticSweepAndIncrementalGiveTheSameTriangles) {
  const auto p = sweepcircle::point_sets::generate(GetParam(), scaled(6000), 3);
  const Triangles a = index_triangles(checked(p, Algorithm::automatic));
  EXPECT_EQ(index_triangles(checked(p, Algorithm::sweep)), a);
  EXPECT_EQ(index_triangles(checked(p, Algorithm::incremental)), a);
}

TEST_P(EveryFamily, RandomSubsetsAndPermutationsAgreeAcrossAlgorithms) {
  const auto all = sweepcircle::point_sets::generate(GetParam(), scaled(4000), 8);
  std::mt19937_64 rng(17);
  for (int round = 0; round < 3; ++round) {
    std::vector<Point2> p;
    for (const Point2& q : all)
      if (rng() % 3 != 0) p.push_back(q);
    sweepcircle::point_sets::shuffle(p, rng);
    const Triangles a = index_triangles(checked(p, Algorithm::incremental));
    EXPECT_EQ(index_triangles(checked(p, Algorithm::sweep)), a);
    EXPECT_EQ(index_triangles(checked(p, Algorithm::automatic)), a);
  }
}

std::string family_param_name(const ::testing::TestParamInfo<Family>& info) {
  return sweepcircle::point_sets::family_name(info.param);
}

INSTANTIATE_TEST_SUITE_P(All, EveryFamily, ::testing::ValuesIn([] {
                           std::vector<Family> f;
                           for (const auto& [family, name] : sweepcircle::point_sets::family_names()) f.push_back(family);
                           return f;
                         }()),
                         family_param_name);

// ---- work counts: the bound holds on the inputs that defeat the sweep ----------------------

// At 1e5 sites the budget allows c1 * ceil(log2 n) + c0 / n per site to the sweep; the
// incremental insertion that takes over costs a few dozen per site. Three times the sweep's
// share bounds both: an input whose work grows with n (as the outline families' did, up to
// thousands per site) fails this at once.
double allowed_work_per_site(std::size_t n) {
  return 3.0 * double(sweepcircle::detail::WorkBound::c1) * log2_ceil(n) + 64;
}

class HardFamily : public ::testing::TestWithParam<Family> {};

TEST_P(HardFamily, WorkPerSiteStaysUnderTheGuaranteesBoundAt1e5) {
  const std::size_t n = 100000;
  const auto p = sweepcircle::point_sets::generate(GetParam(), n, 1);
  const Triangulation t = checked(p, Algorithm::automatic, true);
  const sweepcircle::Stats& s = t.stats;
  EXPECT_LE(work_per_site(s), allowed_work_per_site(n))
      << "in-circle " << s.incircle_tests << ", orient " << s.orient2d_tests << ", table "
      << s.table_searches << ", walk " << s.walk_steps << ", sites " << s.sites << ", path "
      << static_cast<int>(s.algorithm_used) << " " << s.switch_reason;
  EXPECT_LE(double(s.flips) / double(s.sites), 2 * log2_ceil(n)) << s.switch_reason;
}

TEST_P(HardFamily, IncrementalAloneDoesConstantWorkPerSite) {
  // BRIO with a Hilbert order: flips per site are constant in expectation on every input.
  const auto p = sweepcircle::point_sets::generate(GetParam(), 100000, 2);
  const Triangulation t = checked(p, Algorithm::incremental, true);
  EXPECT_EQ(t.stats.algorithm_used, Algorithm::incremental);
  EXPECT_LE(double(t.stats.flips) / double(t.stats.sites), 6.0);
  EXPECT_LE(work_per_site(t.stats), allowed_work_per_site(100000));
}

// A square outline beside a small far rectangle whose sides continue the square's (the fuzz
// target work_bound's find): a bounding box 360 times wider than high. Hilbert cells stretched
// to that box made curve neighbours far apart across the square's fans, and the walk cost
// grew to 340 units per site; square cells keep it flat, near 35.
std::vector<Point2> square_beside_far_rectangle(std::size_t m) {
  std::vector<Point2> p;
  const auto outline = [&p](std::size_t k, double x0, double w, double h) {
    for (std::size_t i = 0; i < k; ++i) {
      double t = 2 * (w + h) * double(i) / double(k);
      if (t < w) p.push_back({x0 + t, 0});
      else if ((t -= w) < h) p.push_back({x0 + w, t});
      else if ((t -= h) < w) p.push_back({x0 + w - t, h});
      else p.push_back({x0, h - (t - w)});
    }
  };
  outline(24, 336, 25.2, 1);
  outline(m, 0, 1, 1);
  return p;
}

TEST(IncrementalOrder, WorkPerSiteStaysFlatOnAThinBoundingBox) {
  double previous = 0;
  for (std::size_t m : {4000, 64000}) {  // not scaled: cheap, and the ratio needs sizes apart
    const Triangulation t = checked(square_beside_far_rectangle(m), Algorithm::incremental, true);
    const double w = work_per_site(t.stats);
    EXPECT_LE(w, 64.0) << m << " sites, walk " << t.stats.walk_steps;
    if (previous > 0) {
      EXPECT_LE(w, 1.25 * previous) << m << " sites";
    }
    previous = w;
  }
}

// The table-driven hilbert_index is a Hilbert curve: the 2^16 cells of the first and of the last
// 256 x 256 block (the corners where the curve starts and ends) take the first and the last 2^16
// positions, each once, and consecutive positions are neighbouring cells.
TEST(IncrementalOrder, HilbertIndexWalksThroughNeighbouringCells) {
  using sweepcircle::detail::hilbert_index;
  for (const std::uint32_t x0 : {0u, 65536u - 256u}) {
    const std::uint32_t base = x0 == 0 ? 0u : 0xffffffffu - 0xffffu;
    std::vector<std::array<std::uint32_t, 2>> cell_at(65536, {0xffffffffu, 0xffffffffu});
    for (std::uint32_t x = x0; x < x0 + 256; ++x)
      for (std::uint32_t y = 0; y < 256; ++y) {
        const std::uint32_t d = hilbert_index(x, y) - base;
        ASSERT_LT(d, 65536u) << x << ", " << y;
        ASSERT_EQ(cell_at[d][0], 0xffffffffu) << "position " << d << " twice";
        cell_at[d] = {x, y};
      }
    for (std::uint32_t d = 0; d + 1 < 65536; ++d) {
      const auto [x, y] = cell_at[d];
      const auto [u, w] = cell_at[d + 1];
      ASSERT_EQ((x > u ? x - u : u - x) + (y > w ? y - w : w - y), 1u) << "positions " << d << ", " << d + 1;
    }
  }
  EXPECT_EQ(hilbert_index(0, 0), 0u);
  EXPECT_EQ(hilbert_index(65535, 0), 0xffffffffu);
}

INSTANTIATE_TEST_SUITE_P(Outlines, HardFamily, ::testing::ValuesIn(outline_families), family_param_name);
INSTANTIATE_TEST_SUITE_P(PoleLess, HardFamily, ::testing::ValuesIn(poleless_families), family_param_name);

// ---- the first triangle ------------------------------------------------------------------------

// The clusters family often has its bounding-box centre in a void between clusters, so the
// first triangle around it reaches across to other clusters. Swept from there, the sites nearer
// than its corners fell under the frontier's first edges and were deferred (seed 3 at 1e5: a
// quarter of them, 10.9 walk steps per site; seed 2 at 1e6 tripped the budget after 8,995 sites).
// The seeds then come from the point nearest the centre instead: the paper's families are swept
// with nothing deferred.
TEST(FirstTriangle, ClustersAroundAVoidAreSweptWithoutDeferredSites) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {  // not scaled: the effect needs the clusters' size
    const auto p = sweepcircle::point_sets::generate(Family::clusters, 100000, seed);
    const Triangulation t = checked(p, Algorithm::automatic, true);
    EXPECT_EQ(t.stats.algorithm_used, Algorithm::sweep) << "seed " << seed << ": " << t.stats.switch_reason;
    EXPECT_LE(double(t.stats.deferred_sites), 0.001 * double(t.stats.sites)) << "seed " << seed;
    EXPECT_LE(double(t.stats.incircle_tests) / double(t.stats.sites), 5.0) << "seed " << seed;
  }
}

// ---- which path ran, and why ----------------------------------------------------------------

TEST(Guarantee, StatsSayWhichPathRanAndWhy) {
  const auto uniform = sweepcircle::point_sets::generate(Family::uniform, 20000, 1);
  const Triangulation a = checked(uniform, Algorithm::automatic, true);
  EXPECT_EQ(a.stats.algorithm_used, Algorithm::sweep);
  EXPECT_EQ(a.stats.switched_after_sites, 0u);
  EXPECT_TRUE(a.stats.switch_reason.empty()) << a.stats.switch_reason;

  const Triangulation i = checked(uniform, Algorithm::incremental, true);
  EXPECT_EQ(i.stats.algorithm_used, Algorithm::incremental);
  EXPECT_GT(i.stats.walk_steps, 0u);

  // An elongated outline's sweep order costs work per site growing with n: the budget trips.
  const auto outline = sweepcircle::point_sets::generate(Family::rectangle_outline, 100000, 1);
  const Triangulation o = checked(outline, Algorithm::automatic, true);
  EXPECT_EQ(o.stats.algorithm_used, Algorithm::incremental);
  EXPECT_GT(o.stats.switched_after_sites, 0u);
  EXPECT_LT(o.stats.switched_after_sites, outline.size());
  EXPECT_NE(o.stats.switch_reason.find("budget"), std::string::npos) << o.stats.switch_reason;

  // The paper's algorithm alone never switches while it has a pole.
  const Triangulation s = checked(sweepcircle::point_sets::generate(Family::rectangle_outline, 20000, 1),
                                  Algorithm::sweep, true);
  EXPECT_EQ(s.stats.algorithm_used, Algorithm::sweep);
  EXPECT_EQ(s.stats.switched_after_sites, 0u);

  // A lattice at its coordinates' ulp has no double inside any small triangle: no pole.
  const Triangulation l = checked(sweepcircle::point_sets::generate(Family::ulp_lattice, 2000, 1),
                                  Algorithm::automatic, true);
  EXPECT_EQ(l.stats.algorithm_used, Algorithm::incremental);
  EXPECT_NE(l.stats.switch_reason.find("pole"), std::string::npos) << l.stats.switch_reason;
}

// Points on the outlines of circles (CAD holes, contour lines) cascade flips through every circle
// the sweep cuts, from the first sites on. Only the searches of the nearly empty hash table (its
// steps, and the list steps after it gave up) draw on the first sites' allowance (WorkBound), so
// the sweep leaves such an order early: after 779 sites at 1e5 (2,594 when the whole allowance
// covered any work).
TEST(Guarantee, AnOrderExpensiveFromTheStartIsLeftEarly) {
  const auto p = sweepcircle::point_sets::generate(Family::circles, 100000, 1);
  const Triangulation t = checked(p, Algorithm::automatic, true);
  EXPECT_EQ(t.stats.algorithm_used, Algorithm::incremental);
  EXPECT_GT(t.stats.switched_after_sites, 0u);
  EXPECT_LE(t.stats.switched_after_sites, 1200u) << t.stats.switch_reason;
}

// With c1 = 3 the budget let the sweep spend about four times the incremental insertion's work
// before it gave up: the boundary family at 1e4 swept all its sites, ran out while finishing
// and started over; a 1:8 rectangle's outline at 1e5 was left after 88,576 sites. With c1 = 2
// (and the list steps after a failed table search drawing on the table's allowance, so the
// paper's distributions still never trip it) both are left within a few thousand sites.
TEST(Guarantee, OutlineOrdersCostlierThanTheFallbackAreLeftEarly) {
  const struct {
    Family family;
    std::size_t n, leave_within;
  } cases[] = {{Family::boundary, 10000, 2500}, {Family::rectangle_outline, 100000, 4000}};
  for (const auto& c : cases) {
    const auto p = sweepcircle::point_sets::generate(c.family, c.n, 1);
    const Triangulation t = checked(p, Algorithm::automatic, true);
    SCOPED_TRACE(sweepcircle::point_sets::family_name(c.family));
    EXPECT_EQ(t.stats.algorithm_used, Algorithm::incremental);
    EXPECT_GT(t.stats.switched_after_sites, 0u);
    EXPECT_LE(t.stats.switched_after_sites, c.leave_within) << t.stats.switch_reason;
  }
  for (Family f : {Family::uniform, Family::gaussian, Family::clusters}) {
    const auto p = sweepcircle::point_sets::generate(f, 100000, 1);
    EXPECT_EQ(checked(p, Algorithm::automatic, true).stats.algorithm_used, Algorithm::sweep)
        << sweepcircle::point_sets::family_name(f);
  }
}

TEST(Guarantee, OutlineWithThePoleInsideIsSweptWithConstantWorkPerSite) {
  // The pole is the bounding-box centre inside a first triangle around it (the paper's pole):
  // a square outline, swept from its centre, costs about one flip per site at every size.
  for (std::size_t n : {10000, 100000}) {
    const auto p = sweepcircle::point_sets::generate(Family::square_outline, n, 1);
    const Triangulation t = checked(p, Algorithm::automatic, true);
    EXPECT_EQ(t.stats.algorithm_used, Algorithm::sweep) << n;
    EXPECT_LE(double(t.stats.flips) / double(t.stats.sites), 1.0) << n;
    EXPECT_LE(double(t.stats.incircle_tests) / double(t.stats.sites), 3.0) << n;
  }
}

// ---- the pole near infinity; extreme scales --------------------------------------------------

std::vector<Point2> dbl_max_four() {
  return {{0x1.ffffffffffffep+1023, 0},
          {0x1.fffffffffffffp+1023, 0x1.0000000000001p+1000},
          {0x1.ffffffffffffep+1023, 0x1p+1022},
          {0x1.fffffffffffb6p+1023, -0x1.2000000000001p+1006}};
}

TEST(PoleNearInfinity, FourPointsNearDblMaxAndTheirMirrorsAreTriangulatedExactly) {
  // The pole search once stepped by nextafter onto +inf, passed it to orient2d, and the sweep
  // then threw "no frontier sector holds a site".
  std::vector<std::vector<Point2>> cases;
  const auto base = dbl_max_four();
  cases.push_back(base);
  std::vector<Point2> mx, swapped, both;
  for (const Point2& q : base) {
    mx.push_back({-q.x, q.y});
    swapped.push_back({q.y, q.x});
    both.push_back({-q.y, -q.x});
  }
  cases.push_back(mx);
  cases.push_back(swapped);
  cases.push_back(both);
  for (const auto& p : cases) {
    for (Algorithm a : {Algorithm::automatic, Algorithm::sweep, Algorithm::incremental}) {
      const Triangulation t = checked(p, a);
      const Triangulation e = checked<sweepcircle::ExactKernel<>>(p, Algorithm::incremental);
      EXPECT_EQ(t.triangle_count(), 2u);
      EXPECT_EQ(index_triangles(t), index_triangles(e));
    }
  }
}

// Random point sets in a corner near DBL_MAX (all signs), or in the subnormal range: valid,
// and the same triangles as ExactKernel<> gives.
RC_GTEST_PROP(ExtremeScales, NearDblMaxAndSubnormalSetsMatchTheExactKernel, ()) {
  const bool huge = *rc::gen::arbitrary<bool>();
  const int sx = *rc::gen::element(-1, 1), sy = *rc::gen::element(-1, 1);
  const auto n = *rc::gen::inRange<std::size_t>(3, 40);
  std::vector<Point2> p;
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = *rc::gen::inRange<std::uint64_t>(0, 1u << 20), b = *rc::gen::inRange<std::uint64_t>(0, 1u << 20);
    if (huge) {
      // Within 2^20 ulps of +-DBL_MAX (ulp 2^971).
      const double big = 0x1.fffffffffffffp+1023;
      p.push_back({sx * (big - std::ldexp(double(a), 971)), sy * (big - std::ldexp(double(b), 971))});
    } else {
      p.push_back({sx * std::ldexp(double(a), -1074), sy * std::ldexp(double(b), -1074)});
    }
  }
  for (Algorithm a : {Algorithm::automatic, Algorithm::incremental}) {
    Options o;
    o.algorithm = a;
    const Triangulation t = sweepcircle::triangulate(p.data(), p.size(), o);
    const sweepcircle::VerifyReport r = sweepcircle::verify(p.data(), p.size(), t);
    RC_ASSERT(r.ok());
    const Triangulation e = sweepcircle::triangulate<sweepcircle::ExactKernel<>>(p.data(), p.size(), o);
    RC_ASSERT(index_triangles(t) == index_triangles(e));
  }
}

}  // namespace
