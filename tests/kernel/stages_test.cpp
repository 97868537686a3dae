// SPDX-License-Identifier: MIT
// The adaptive ladder: every stage of every predicate is reached (asserted through Counting), the
// expansion arithmetic is exact, and safe_exponent_range's window is what its proof needs.
#include <gtest/gtest.h>

#include <type_traits>
#include <utility>

#include <boost/multiprecision/cpp_int.hpp>
#include <sweepcircle/expansion.h>

#include "kernel_test_support.h"

namespace {

namespace bmp = boost::multiprecision;
using namespace kt;
using sc::AdaptiveStage;
using sc::Predicate;
using Rational = sc::DefaultExactRational;

template <int N>
Rational value(const sc::expansion::Expansion<N>& e) {
  Rational s = 0;
  for (int i = 0; i < e.size; ++i) s += sc::detail::exact_rational<Rational>(e.c[i]);
  return s;
}
Rational exact(double v) { return sc::detail::exact_rational<Rational>(v); }

/// 1 when the first difference of p (p[0] - p[4]) is inexact.
int acx_nonzero(const double* p) { return sc::detail::first_order(p[0], p[4]).tail != 0; }

/// A double with a random exponent in [-range, range]; the default keeps degree-4 products (and
/// their roundoff) far from overflow and underflow.
double moderate(Rng& rng, int range = 100) {
  const double m = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  return std::ldexp(m, std::uniform_int_distribution<int>(-range, range)(rng));
}

TEST(Expansion, ErrorFreeTransformationsAreExact) {
  namespace ex = sc::expansion;
  Rng rng(21);
  for (int i = 0; i < cases(20000); ++i) {
    const double a = moderate(rng, 400), b = moderate(rng, 400);
    double x, y;
    ex::two_sum(a, b, x, y);
    ASSERT_EQ(exact(x) + exact(y), exact(a) + exact(b));
    ASSERT_EQ(x, a + b);
    ex::two_diff(a, b, x, y);
    ASSERT_EQ(exact(x) + exact(y), exact(a) - exact(b));
    ASSERT_EQ(y, ex::two_diff_tail(a, b, x));
    ex::two_product(a, b, x, y);
    ASSERT_EQ(exact(x) + exact(y), exact(a) * exact(b));
    ASSERT_EQ(x, a * b);
  }
}

TEST(Expansion, SumScaleProductAndCompressAreExactAndNonoverlapping) {
  namespace ex = sc::expansion;
  Rng rng(22);
  for (int i = 0; i < cases(3000); ++i) {
    // Expansions built from sums of a few products (values with cancellation).
    auto build = [&] {
      ex::Expansion<2> p = ex::product(moderate(rng), moderate(rng));
      auto q = ex::product(p.most_significant(), -1.0) + ex::difference(moderate(rng), moderate(rng));
      return p + q;  // Expansion<6>
    };
    const auto e = build(), f = build();
    const double b = moderate(rng);
    const auto s = e + f;
    const auto d = e - f;
    const auto m = e * f;
    const auto k = e * b;
    ASSERT_EQ(value(s), value(e) + value(f));
    ASSERT_EQ(value(d), value(e) - value(f));
    ASSERT_EQ(value(m), value(e) * value(f));
    ASSERT_EQ(value(k), value(e) * exact(b));
    // Zero elimination: no zero component unless the value is zero; increasing magnitudes;
    // the sign is the largest component's.
    for (int j = 0; j + 1 < m.size; ++j) {
      ASSERT_NE(m.c[j], 0.0);
      ASSERT_LT(std::fabs(m.c[j]), std::fabs(m.c[j + 1]));
    }
    ASSERT_EQ(static_cast<int>(sc::detail::exact_sign(m)), value(m).sign());
  }
}

TEST(SafeExponentRange, WindowsMatchTheirDerivation) {
  using sc::detail::exponent_window;
  // Smallest grid 2^(d (lo - 52)) stays >= 2^-894 and the largest magnitude below 2^1023.
  EXPECT_EQ(exponent_window<2>::lo, -395);
  EXPECT_EQ(exponent_window<4>::lo, -171);
  EXPECT_EQ(exponent_window<5>::lo, -126);
  EXPECT_LE(5 * (exponent_window<5>::hi + 2) + 36, 1023);
  EXPECT_TRUE(sc::detail::safe_exponent_range<4>({0.0, -0.0, 1.0, 0x1p-171, -0x1p244}));
  EXPECT_FALSE(sc::detail::safe_exponent_range<4>({0x1p-172}));
  EXPECT_FALSE(sc::detail::safe_exponent_range<4>({0x1p245}));
  EXPECT_FALSE(sc::detail::safe_exponent_range<2>({std::numeric_limits<double>::denorm_min()}));
  EXPECT_FALSE(sc::detail::safe_exponent_range<2>({std::numeric_limits<double>::max()}));
}

// ---- every stage of every predicate is reached, and right ---------------------------------------

struct StageCase {
  std::array<sc::Point3, 5> p;  // planar predicates use x, y
  AdaptiveStage want;
};

sc::Point2 xy(const sc::Point3& p) { return {p.x, p.y}; }

/// Runs every predicate on the case through Counting<AdaptiveKernel>, checks against the oracle.
void run(sc::Counting<sc::AdaptiveKernel>& k, const std::array<sc::Point3, 5>& p) {
  const sc::Point2 a = xy(p[0]), b = xy(p[1]), c = xy(p[2]), d = xy(p[3]);
  ASSERT_EQ(k.orient2d(a, b, c), Oracle::orient2d(a, b, c)) << show(p);
  ASSERT_EQ(k.incircle(a, b, c, d), Oracle::incircle(a, b, c, d)) << show(p);
  ASSERT_EQ(k.compare_distance(a, b, c), Oracle::compare_distance(a, b, c)) << show(p);
  ASSERT_EQ(k.orient3d(p[0], p[1], p[2], p[3]), Oracle::orient3d(p[0], p[1], p[2], p[3])) << show(p);
  ASSERT_EQ(k.insphere(p[0], p[1], p[2], p[3], p[4]), Oracle::insphere(p[0], p[1], p[2], p[3], p[4]))
      << show(p);
}

std::array<sc::Point3, 5> scaled(std::array<sc::Point3, 5> p, double s) {
  for (auto& q : p) q = {q.x * s, q.y * s, q.z * s};
  return p;
}

TEST(StageCoverage, EveryStageOfEveryPredicateIsReached) {
  sc::Counting<sc::AdaptiveKernel> k;
  Rng rng(23);
  // Filter: random points.
  for (int i = 0; i < 50; ++i) {
    std::array<sc::Point3, 5> p;
    std::uniform_real_distribution<double> u(0, 1);
    for (auto& q : p) q = {u(rng), u(rng), u(rng)};
    run(k, p);
  }
  // Expansion: exactly degenerate integer points (collinear in x, y; coplanar; cocircular in the
  // first four, cospherical), and exactly degenerate points whose differences are inexact
  // (on y = x and z = x with coordinates of mixed magnitude), which get past stage C.
  const std::array<sc::Point3, 5> degenerate{
      {{3, 0, 0}, {0, 3, 0}, {-3, 0, 0}, {0, -3, 0}, {0, 0, 3}}};
  const std::array<sc::Point3, 5> collinear{{{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}, {7, 7, 7}}};
  const std::array<sc::Point3, 5> equidistant{{{1, 1, 0}, {4, 5, 0}, {6, 1, 0}, {1, 6, 0}, {5, 4, 0}}};
  run(k, degenerate);
  run(k, collinear);
  run(k, equidistant);
  for (int i = 0; i < 200; ++i) {
    std::array<sc::Point3, 5> p;
    for (auto& q : p) {
      const double x = moderate(rng) * 1e-100 + std::uniform_real_distribution<double>(-1, 1)(rng);
      const double y = std::uniform_real_distribution<double>(-1, 1)(rng);
      q = {x, (i % 2) ? x : y, x};
    }
    run(k, p);
  }
  // Big numbers: the same degenerate shapes scaled out of the safe windows (subnormal, huge).
  run(k, scaled(degenerate, 0x1p-1070));
  run(k, scaled(collinear, 0x1p-1070));
  run(k, scaled(degenerate, 0x1p1000));
  run(k, scaled(collinear, 0x1p1000));
  // ... and mixing subnormal with huge full-mantissa values, so that not even the integer stage
  // (which takes integers and close exponents of any size) applies.
  const double t = 0x1p-1074 * 0xfffffffffffff, h = (1 + 0x1p-52) * 0x1p1000;
  run(k, {{{t, t, t}, {h, h, h}, {-h, -h, -h}, {t, -h, h}, {h, t, -h}}});
  ASSERT_FALSE(HasFatalFailure());

  const auto& n = k.counts();
  for (Predicate p : {Predicate::orient2d, Predicate::incircle, Predicate::compare_distance,
                      Predicate::orient3d, Predicate::insphere}) {
    std::uint64_t total = 0;
    for (AdaptiveStage s : {AdaptiveStage::filter, AdaptiveStage::expansion, AdaptiveStage::big_number}) {
      EXPECT_GT(n.stage(p, s), 0u) << sc::predicate_name(p) << " never settled by "
                                   << sc::adaptive_stage_name(s);
      total += n.stage(p, s);
    }
    EXPECT_EQ(total, n[p]) << sc::predicate_name(p);
  }
}

TEST(StageCoverage, StagedOverloadsAgreeWithPlainOnes) {
  Rng rng(24);
  for (int i = 0; i < cases(500); ++i) {
    const auto p = near_circle(rng, i % 3);
    AdaptiveStage s;
    ASSERT_EQ(sc::AdaptiveKernel::incircle(p[0], p[1], p[2], p[3], s),
              sc::AdaptiveKernel::incircle(p[0], p[1], p[2], p[3]));
    ASSERT_EQ(sc::AdaptiveKernel::orient2d(p[0], p[1], p[2], s),
              sc::AdaptiveKernel::orient2d(p[0], p[1], p[2]));
  }
}

TEST(StageCoverage, CountingOverANonStagedKernelCountsCallsOnly) {
  sc::Counting<sc::FloatKernel> k;
  k.orient2d({0, 0}, {1, 0}, {0, 1});
  EXPECT_EQ(k.counts()[Predicate::orient2d], 1u);
  EXPECT_EQ(k.counts().stage(Predicate::orient2d, AdaptiveStage::filter), 0u);
}

// ---- each exact path on its own, against the oracle --------------------------------------------

/// Runs the integer stage (when it applies) and the expansion ladder (when in the safe range) of
/// every planar predicate on the four points, bypassing the filter.
void check_paths(const std::array<sc::Point2, 4>& p, int& integer_hits, int& expansion_hits) {
  namespace d = sc::detail;
  const auto& [a, b, c, e] = p;
  sc::Sign s;
  if (d::orient2d_integer(a, b, c, s)) {
    ++integer_hits;
    ASSERT_EQ(s, Oracle::orient2d(a, b, c)) << "integer orient2d " << show(p);
  }
  if (d::incircle_integer(a, b, c, e, s)) {
    ++integer_hits;
    ASSERT_EQ(s, Oracle::incircle(a, b, c, e)) << "integer incircle " << show(p);
  }
  if (d::compare_distance_integer(a, b, c, s)) {
    ++integer_hits;
    ASSERT_EQ(s, Oracle::compare_distance(a, b, c)) << "integer compare_distance " << show(p);
  }
  if (d::safe_exponent_range<2>({a.x, a.y, b.x, b.y, c.x, c.y})) {
    ++expansion_hits;
    ASSERT_EQ(d::orient2d_expansion(a, b, c, d::orient2d_filter(a, b, c).permanent),
              Oracle::orient2d(a, b, c))
        << "orient2d B-D " << show(p);
    ASSERT_EQ(d::compare_distance_expansion(a, b, c), Oracle::compare_distance(a, b, c))
        << "compare_distance expansion " << show(p);
    ASSERT_EQ(d::orient2d_expansion_exact(a, b, c), Oracle::orient2d(a, b, c))
        << "orient2d D " << show(p);
  }
  if (d::safe_exponent_range<4>({a.x, a.y, b.x, b.y, c.x, c.y, e.x, e.y})) {
    ASSERT_EQ(d::incircle_expansion(a, b, c, e, d::incircle_filter(a, b, c, e).permanent),
              Oracle::incircle(a, b, c, e))
        << "incircle B-D " << show(p);
    ASSERT_EQ(d::incircle_expansion_exact(a, b, c, e), Oracle::incircle(a, b, c, e))
        << "incircle D " << show(p);
  }
}

void check_paths3(const std::array<sc::Point3, 5>& p, int& integer_hits) {
  namespace d = sc::detail;
  const auto& [a, b, c, e, f] = p;
  sc::Sign s;
  if (d::orient3d_integer(a, b, c, e, s)) {
    ++integer_hits;
    ASSERT_EQ(s, Oracle::orient3d(a, b, c, e)) << "integer orient3d " << show(p);
  }
  if (d::insphere_integer(a, b, c, e, f, s)) {
    ++integer_hits;
    ASSERT_EQ(s, Oracle::insphere(a, b, c, e, f)) << "integer insphere " << show(p);
  }
  if (d::safe_exponent_range<5>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, e.x, e.y, e.z, f.x,
                                 f.y, f.z}) &&
      d::insphere_stage_b(a, b, c, e, f, d::insphere_permanent_filter(a, b, c, e, f).permanent,
                          s)) {
    ASSERT_EQ(s, Oracle::insphere(a, b, c, e, f)) << "insphere B " << show(p);
  }
  if (d::safe_exponent_range<3>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, e.x, e.y, e.z})) {
    ASSERT_EQ(d::orient3d_expansion(a, b, c, e, d::orient3d_filter(a, b, c, e).permanent),
              Oracle::orient3d(a, b, c, e))
        << "orient3d B-D " << show(p);
    ASSERT_EQ(d::orient3d_expansion_exact(a, b, c, e), Oracle::orient3d(a, b, c, e))
        << "orient3d D " << show(p);
  }
}

TEST(ExactPaths, IntegerAndExpansionStagesAgreeWithOracleOnTheirOwn) {
  Rng rng(25);
  int integer_hits = 0, expansion_hits = 0, integer_hits3 = 0;
  for (int i = 0; i < cases(1500); ++i) {
    const int spread = i % 4;
    check_paths(near_line<4>(rng, spread), integer_hits, expansion_hits);
    check_paths(near_circle(rng, spread), integer_hits, expansion_hits);
    // exactly degenerate, inexact differences (mixed magnitudes)
    std::array<sc::Point2, 4> diag;
    for (auto& q : diag) {
      const double x = moderate(rng) * 1e-20 + std::uniform_real_distribution<double>(-1, 1)(rng);
      q = {x, x};
    }
    check_paths(diag, integer_hits, expansion_hits);
    // raw coordinates near each other in exponent, any scale (integer stage's edge cases)
    const int e = std::uniform_int_distribution<int>(-1000, 1000)(rng);
    std::array<sc::Point2, 4> close;
    for (auto& q : close)
      q = {std::ldexp(std::uniform_real_distribution<double>(-2, 2)(rng), e),
           std::ldexp(std::uniform_real_distribution<double>(-2, 2)(rng), e + (i % 11))};
    check_paths(close, integer_hits, expansion_hits);
    check_paths3(near_plane(rng, spread), integer_hits3);
    // exactly cospherical small integers, scaled anywhere (insphere's integer stage)
    std::array<sc::Point3, 5> ball;
    const sc::Point3 lattice[] = {{3, 4, 12}, {-12, 3, 4}, {4, -12, 3}, {0, 0, -13}, {5, 0, 12},
                                  {-3, -4, 12}, {12, 0, -5}};
    const int k = std::uniform_int_distribution<int>(-1000, 1000)(rng);
    for (auto& q : ball) {
      const sc::Point3 l = lattice[std::uniform_int_distribution<int>(0, 6)(rng)];
      q = {std::ldexp(l.x, k), std::ldexp(l.y, k), std::ldexp(l.z, k)};
    }
    ball[4].z = std::ldexp(lattice[i % 7].z + (i % 3) - 1.0, k);  // on, inside or outside
    check_paths3(ball, integer_hits3);
    std::array<sc::Point3, 5> flat;
    for (auto& q : flat) {
      const double x = moderate(rng) * 1e-20 + std::uniform_real_distribution<double>(-1, 1)(rng);
      q = {x, std::uniform_real_distribution<double>(-1, 1)(rng), x};
    }
    check_paths3(flat, integer_hits3);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(integer_hits3, 100);
  EXPECT_GT(integer_hits, 100);
  EXPECT_GT(expansion_hits, 100);
}

TEST(ExactPaths, IntegerStageWindowEdges) {
  namespace d = sc::detail;
  sc::Sign s;
  // 1 + 2^-52 is a multiple of 2^-52; 1023.5 < 2^10: the integers need 62 bits.
  const double one = 1.0 + 0x1p-52, top = 1023.5, over = 1024.5;
  EXPECT_TRUE(d::orient2d_integer({one, top}, {top, one}, {-top, 0.0}, s));
  EXPECT_EQ(s, Oracle::orient2d({one, top}, {top, one}, {-top, 0.0}));
  EXPECT_FALSE(d::orient2d_integer({one, over}, {1.0, 1.0}, {0.0, 0.0}, s));  // 63 bits
  EXPECT_FALSE(d::incircle_integer({one, top}, {top, one}, {-top, 0.0}, {0.0, 1.0}, s));  // > 61
  // Integers pass whatever their spread of exponents; so do subnormals of close exponents.
  EXPECT_TRUE(d::orient2d_integer({1.0, 0x1p60}, {3.0, 5.0}, {-0x1p61, 7.0}, s));
  EXPECT_EQ(s, Oracle::orient2d({1.0, 0x1p60}, {3.0, 5.0}, {-0x1p61, 7.0}));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_TRUE(d::incircle_integer({tiny, 0}, {0, tiny}, {-tiny, 0}, {0, 3 * tiny}, s));
  EXPECT_EQ(s, Oracle::incircle({tiny, 0}, {0, tiny}, {-tiny, 0}, {0, 3 * tiny}));
  EXPECT_FALSE(d::orient2d_integer({std::numeric_limits<double>::denorm_min(), 0.0}, {1 + 0x1p-52, 1}, {2, 2}, s));
  EXPECT_TRUE(d::orient2d_integer({0.0, -0.0}, {0.0, 0.0}, {-0.0, 0.0}, s));
  EXPECT_EQ(s, sc::Sign::zero);
  // Near DBL_MAX the integers are exact where doubles overflow.
  const double m = std::numeric_limits<double>::max();
  const sc::Point2 a{m, m}, b{-m, std::nextafter(m, 0.0)}, c{std::nextafter(-m, 0.0), -m},
      e{std::nextafter(m, 0.0), -m};
  ASSERT_TRUE(d::orient2d_integer(a, b, c, s));
  EXPECT_EQ(s, Oracle::orient2d(a, b, c));
  ASSERT_TRUE(d::incircle_integer(a, b, c, e, s));
  EXPECT_EQ(s, Oracle::incircle(a, b, c, e));
  ASSERT_TRUE(d::compare_distance_integer(a, b, c, s));
  EXPECT_EQ(s, Oracle::compare_distance(a, b, c));
}

/// to_common_grid's two ways (a scaling by a power of two; the bits of each value): the same
/// answer, and the same integers up to one power of two, at every scale -- the ends of the
/// scaling's range of exponents (2^-963 and 2^Bits) included, with zeros, subnormals, integers.
template <int Bits, int N>
void expect_same_grid(const double (&v)[N], int i, int& accepted, int& rejected) {
  namespace d = sc::detail;
  std::int64_t scaled[N], bits[N];
  int span_s, span_b;
  const bool s = d::to_common_grid_by_scaling<Bits>(v, scaled, span_s),
             b = d::to_common_grid_by_bits<Bits>(v, bits, span_b);
  ASSERT_EQ(s, b) << "case " << i << ", " << N << " values, " << Bits << " bits";
  if (!s) return void(++rejected);
  ++accepted;
  int j = -1;  // scaled = bits * 2^j for one j >= 0 (the bit test's grid is the coarsest common one)
  ASSERT_TRUE(span_s == Bits || span_s == span_b) << "case " << i;  // scaled to the top, or the bit test
  for (int k = 0; k < N; ++k) {
    ASSERT_EQ(scaled[k] == 0, bits[k] == 0) << "case " << i;
    // the span bounds the bit test's integers (the narrow grids rely on it)
    if (bits[k] != 0) {
      ASSERT_LT(std::llabs(bits[k]), std::int64_t{1} << span_b) << "case " << i << " value " << k;
    }
    if (bits[k] == 0) continue;
    if (j < 0) j = __builtin_ctzll(static_cast<std::uint64_t>(scaled[k])) - __builtin_ctzll(static_cast<std::uint64_t>(bits[k]));
    ASSERT_GE(j, 0) << "case " << i;
    ASSERT_TRUE(static_cast<d::int128_t>(bits[k]) * (d::int128_t{1} << j) == static_cast<d::int128_t>(scaled[k]))
        << "case " << i << " value " << k;
  }
}

TEST(ExactPaths, CommonGridByScalingAcceptsWhatTheBitTestAccepts) {
  Rng rng(41);
  int accepted = 0, rejected = 0;
  for (int i = 0; i < cases(40000); ++i) {
    // Around a scale near one end of the scaling's range or anywhere, spreads of a few bits to
    // the whole mantissa, some values rounded to coarser grids, some zeros and subnormals.
    const int ends[] = {-1075, -963, -962, -900, 0, 52, 60, 61, 62, 63, 1000};
    const int e = i % 3 == 0 ? std::uniform_int_distribution<int>(-1074, 1023)(rng)
                             : ends[i % 11] + std::uniform_int_distribution<int>(-3, 3)(rng);
    const int spread = std::uniform_int_distribution<int>(0, 12)(rng);
    double v[8], six[6];
    for (double& x : v) {
      const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
      const double m = std::uniform_real_distribution<double>(-2, 2)(rng);
      const int shift = std::uniform_int_distribution<int>(0, 60)(rng);
      x = kind == 0   ? 0.0
          : kind == 1 ? std::numeric_limits<double>::denorm_min() * double(shift + 1)
          : kind < 5  ? std::ldexp(std::round(std::ldexp(m, 52 - shift)), e - 52 + shift)
                      : std::ldexp(m, e - std::uniform_int_distribution<int>(0, spread)(rng));
      if (!std::isfinite(x)) x = std::ldexp(m, 1000);
    }
    std::copy(v, v + 6, six);
    expect_same_grid<61>(v, i, accepted, rejected);
    expect_same_grid<62>(v, i, accepted, rejected);
    expect_same_grid<62>(six, i, accepted, rejected);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(accepted, 3000);
  EXPECT_GT(rejected, 3000);
}

/// Stage A near overflow and underflow: small-integer simplices (exactly degenerate ones among
/// them) scaled by 2^k, k across the whole range, one coordinate of a point sometimes pushed to a
/// much larger or smaller exponent. insphere's cheap filter can see an infinite determinant with
/// a finite bound near 2^200; underflowed products need the allowance below 2^-300.
TEST(StageA, ExactAtTheEdgesOfTheExponentRange) {
  Rng rng(41);
  std::uniform_int_distribution<int> small(-15, 15), coin(0, 7);
  std::vector<int> scales;
  for (int k = -1074; k <= 1020; k += 7) scales.push_back(k);
  for (int k = 185; k <= 215; ++k) scales.push_back(k);  // insphere's det overflows near 2^205
  for (int k : scales) {
    for (int trial = 0; trial < 24; ++trial) {
      auto coord = [&] {
        double v = std::ldexp(static_cast<double>(small(rng)), k);
        if (coin(rng) == 0)
          v = std::ldexp(static_cast<double>(small(rng)), k > 0 ? k - 300 : k + 300);
        return v;
      };
      std::array<sc::Point3, 5> p;
      for (auto& q : p) q = {coord(), coord(), coord()};
      const auto& [a, b, c, d, e] = p;
      const sc::Point2 a2{a.x, a.y}, b2{b.x, b.y}, c2{c.x, c.y}, d2{d.x, d.y};
      ASSERT_EQ(sc::AdaptiveKernel::insphere(a, b, c, d, e), Oracle::insphere(a, b, c, d, e))
          << show(p);
      ASSERT_EQ(sc::AdaptiveKernel::orient3d(a, b, c, d), Oracle::orient3d(a, b, c, d)) << show(p);
      ASSERT_EQ(sc::AdaptiveKernel::incircle(a2, b2, c2, d2), Oracle::incircle(a2, b2, c2, d2))
          << show(p);
      ASSERT_EQ(sc::AdaptiveKernel::orient2d(a2, b2, c2), Oracle::orient2d(a2, b2, c2)) << show(p);
      ASSERT_EQ(sc::AdaptiveKernel::compare_distance(a2, b2, c2),
                Oracle::compare_distance(a2, b2, c2)) << show(p);
    }
  }
}

/// Exactly cospherical points (lattice points of the sphere of radius 13) scaled to where
/// insphere's terms overflow while its cheap bound is still finite: every call is exactly zero,
/// and a filter that trusted an infinite determinant would return a sign.
TEST(StageA, InsphereOfCosphericalPointsNearOverflowIsZero) {
  std::vector<sc::Point3> sphere;
  for (int x = -13; x <= 13; ++x)
    for (int y = -13; y <= 13; ++y)
      for (int z = -13; z <= 13; ++z)
        if (x * x + y * y + z * z == 169) sphere.push_back({double(x), double(y), double(z)});
  Rng rng(43);
  std::uniform_int_distribution<std::size_t> pick(0, sphere.size() - 1);
  for (int k = 190; k <= 212; ++k) {
    for (int trial = 0; trial < 200; ++trial) {
      std::array<sc::Point3, 5> p;
      for (auto& q : p) {
        const sc::Point3 s = sphere[pick(rng)];
        q = {std::ldexp(s.x, k), std::ldexp(s.y, k), std::ldexp(s.z, k)};
      }
      const auto& [a, b, c, d, e] = p;
      ASSERT_EQ(sc::AdaptiveKernel::insphere(a, b, c, d, e), sc::Sign::zero) << k << " " << show(p);
    }
  }
}


// ---- stages derived from formulas.h's trees ----------------------------------------------------

/// The integer stage's widths, as the compiler derives them node by node from the trees
/// (integer_stage.h's table): a bound past a storage boundary would change these types.
namespace widths {
namespace d = sc::detail;
using L62 = d::Bounded<62>;
using L61 = d::Bounded<61>;
using L60 = d::Bounded<60>;
static_assert(std::is_same_v<decltype(sc::formula::orient2d(L62{}, L62{}, L62{}, L62{}, L62{}, L62{})),
                             d::Bounded<127>>);
static_assert(std::is_same_v<decltype(sc::formula::compare_distance(L62{}, L62{}, L62{}, L62{}, L62{},
                                                                    L62{})),
                             d::Bounded<127>>);
static_assert(std::is_same_v<decltype(sc::formula::incircle(L61{}, L61{}, L61{}, L61{}, L61{}, L61{},
                                                            L61{}, L61{})),
                             d::Bounded<252>>);
static_assert(std::is_same_v<decltype(sc::formula::orient3d(L62{}, L62{}, L62{}, L62{}, L62{}, L62{},
                                                            L62{}, L62{}, L62{}, L62{}, L62{}, L62{})),
                             d::Bounded<192>>);
static_assert(std::is_same_v<decltype(sc::formula::insphere(L60{}, L60{}, L60{}, L60{}, L60{}, L60{},
                                                            L60{}, L60{}, L60{}, L60{}, L60{}, L60{},
                                                            L60{}, L60{}, L60{})),
                             d::Bounded<312>>);
// The narrow grids keep every node within an __int128.
template <int B>
using N = d::Bounded<B>;
static_assert(std::is_same_v<decltype(sc::formula::incircle(
                                 N<d::incircle_narrow_bits>{}, N<d::incircle_narrow_bits>{},
                                 N<d::incircle_narrow_bits>{}, N<d::incircle_narrow_bits>{},
                                 N<d::incircle_narrow_bits>{}, N<d::incircle_narrow_bits>{},
                                 N<d::incircle_narrow_bits>{}, N<d::incircle_narrow_bits>{}))::storage,
                             d::int128_t>);
using O = N<d::orient3d_narrow_bits>;
static_assert(std::is_same_v<decltype(sc::formula::orient3d(O{}, O{}, O{}, O{}, O{}, O{}, O{}, O{},
                                                            O{}, O{}, O{}, O{}))::storage,
                             d::int128_t>);
using I = N<d::insphere_narrow_bits>;
static_assert(std::is_same_v<decltype(sc::formula::insphere(I{}, I{}, I{}, I{}, I{}, I{}, I{}, I{},
                                                            I{}, I{}, I{}, I{}, I{}, I{}, I{}))::storage,
                             d::int128_t>);
static_assert(std::is_same_v<d::Bounded<127>::storage, d::int128_t>);
static_assert(std::is_same_v<d::Bounded<252>::storage, d::WideInt<4>>);
static_assert(std::is_same_v<d::Bounded<312>::storage, d::WideInt<5>>);
}  // namespace widths

/// WideInt arithmetic against Boost's integers: sums, differences and products of every width
/// the trees use, signs included, at the ends of each bound.
TEST(IntegerStage, WideArithmeticIsExact) {
  namespace d = sc::detail;
  using Big = bmp::number<bmp::cpp_int_backend<>, bmp::et_off>;
  Rng rng(51);
  auto word = [&] { return std::uniform_int_distribution<std::uint64_t>()(rng); };
  auto to_big = [](const auto& w) {
    constexpr int n = sizeof(w.w) / 8;
    Big r = 0;
    for (int i = n - 1; i >= 0; --i) r = (r << 64) + Big(w.w[i]);
    if (w.w[n - 1] >> 63) r -= Big(1) << (64 * n);
    return r;
  };
  for (int i = 0; i < cases(20000); ++i) {
    // a below 2^124 (an int128 lift or minor), b below 2^186 (three words), both signs
    d::int128_t a = static_cast<d::int128_t>((static_cast<d::uint128_t>(word()) << 64 | word()) >> (4 + i % 64));
    if (i % 2) a = -a;
    d::WideInt<3> b{{word(), word(), word() >> (7 + i % 57)}};
    if (i % 3 == 0) b = d::widen<3>(d::int128_t{0}) - b;
    const Big ba = Big(a >= 0 ? static_cast<d::uint128_t>(a) : static_cast<d::uint128_t>(-a)) *
                   (a < 0 ? -1 : 1);
    const Big bb = to_big(b);
    ASSERT_EQ(to_big(d::wide_product<5>(a, b)), ba * bb) << i;
    ASSERT_EQ(to_big(d::wide_product<4>(a, a)), ba * ba) << i;
    ASSERT_EQ(to_big(d::wide_product<3>(std::int64_t(-7 - i), a)), Big(-7 - i) * ba) << i;
    const auto p = d::wide_product<5>(a, b), q = d::widen<5>(b);
    ASSERT_EQ(to_big(p + q), ba * bb + bb) << i;
    ASSERT_EQ(to_big(q - p), bb - ba * bb) << i;
    ASSERT_EQ(static_cast<int>(d::sign_of_integer(p - p)), 0);
    ASSERT_EQ(static_cast<int>(d::sign_of_integer(p)), (ba * bb).sign()) << i;
  }
}

/// Stage C is the tree on FirstOrder leaves; Shewchuk's bounds C hold for his sums, so the
/// tree's first-order part must be his, bit for bit (the sums below are predicates.c's
/// orient2dadapt, incircleadapt and orient3dadapt stage C, in their order of evaluation).
TEST(StageC, FirstOrderTreeIsShewchuksSum) {
  namespace d = sc::detail;
  Rng rng(52);
  std::uniform_real_distribution<double> u(-1, 1);
  auto coordinate = [&] { return u(rng) * (1 + 1e-9 * u(rng)) + moderate(rng) * 1e-17; };
  int compared = 0;
  for (int i = 0; i < cases(20000); ++i) {
    double p[12];
    for (double& v : p) v = coordinate();
    const auto fo = [&](int j, int k) { return d::first_order(p[j], p[k]); };
    {  // orient2d of (p0, p1), (p2, p3), (p4, p5)
      const auto acx = fo(0, 4), acy = fo(1, 5), bcx = fo(2, 4), bcy = fo(3, 5);
      const double shewchuk = (acx.value * bcy.tail + bcy.value * acx.tail) -
                              (acy.value * bcx.tail + bcx.value * acy.tail);
      ASSERT_EQ(sc::formula::orient2d_tree(acx, acy, bcx, bcy).tail, shewchuk) << i;
    }
    {  // incircle of (p0, p1) ... (p6, p7)
      const auto a = fo(0, 6), ay = fo(1, 7), b = fo(2, 6), by = fo(3, 7), c = fo(4, 6),
                 cy = fo(5, 7);
      const double adx = a.value, ady = ay.value, bdx = b.value, bdy = by.value, cdx = c.value,
                   cdy = cy.value;
      const double adxt = a.tail, adyt = ay.tail, bdxt = b.tail, bdyt = by.tail, cdxt = c.tail,
                   cdyt = cy.tail;
      const double shewchuk =
          ((adx * adx + ady * ady) * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
           2.0 * (adx * adxt + ady * adyt) * (bdx * cdy - bdy * cdx)) +
          ((bdx * bdx + bdy * bdy) * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
           2.0 * (bdx * bdxt + bdy * bdyt) * (cdx * ady - cdy * adx)) +
          ((cdx * cdx + cdy * cdy) * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
           2.0 * (cdx * cdxt + cdy * cdyt) * (adx * bdy - ady * bdx));
      ASSERT_EQ(sc::formula::incircle_tree(a, ay, b, by, c, cy).tail, shewchuk) << i;
    }
    {  // orient3d of (p0, p1, p2) ... (p9, p10, p11)
      const auto a = fo(0, 9), ay = fo(1, 10), az = fo(2, 11), b = fo(3, 9), by = fo(4, 10),
                 bz = fo(5, 11), c = fo(6, 9), cy = fo(7, 10), cz = fo(8, 11);
      const double adx = a.value, ady = ay.value, adz = az.value, bdx = b.value, bdy = by.value,
                   bdz = bz.value, cdx = c.value, cdy = cy.value, cdz = cz.value;
      const double adxt = a.tail, adyt = ay.tail, adzt = az.tail, bdxt = b.tail, bdyt = by.tail,
                   bdzt = bz.tail, cdxt = c.tail, cdyt = cy.tail, cdzt = cz.tail;
      const double shewchuk = (adz * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
                               adzt * (bdx * cdy - bdy * cdx)) +
                              (bdz * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
                               bdzt * (cdx * ady - cdy * adx)) +
                              (cdz * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
                               cdzt * (adx * bdy - ady * bdx));
      ASSERT_EQ(sc::formula::orient3d_tree(a, ay, az, b, by, bz, c, cy, cz).tail, shewchuk) << i;
    }
    compared += acx_nonzero(p);
  }
  EXPECT_GT(compared, cases(20000) / 2);  // most cases had inexact differences
}

/// insphere's integer stage: 60-bit grids pass, wider ones fall through to the later stages.
TEST(IntegerStage, InsphereWindowEdges) {
  namespace d = sc::detail;
  sc::Sign s;
  const double one = 1.0 + 0x1p-52;  // a multiple of 2^-52: 2^52 + 1 on the grid
  const sc::Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  ASSERT_TRUE(d::insphere_integer(o, x, y, z, {one, 0x1p7, 0}, s));  // 60 bits
  EXPECT_EQ(s, Oracle::insphere(o, x, y, z, {one, 0x1p7, 0}));
  EXPECT_FALSE(d::insphere_integer(o, x, y, z, {one, 0x1p8, 0}, s));  // 61 bits
  const double m = std::numeric_limits<double>::max();
  const sc::Point3 big[5] = {{m, -m, m}, {-m, m, m}, {m, m, -m}, {-m, -m, -m}, {m, m, m}};
  ASSERT_TRUE(d::insphere_integer(big[0], big[1], big[2], big[3], big[4], s));
  EXPECT_EQ(s, Oracle::insphere(big[0], big[1], big[2], big[3], big[4]));
}


/// Each integer stage at the widest integers of both of its grids, against the oracle: grids
/// spanning k bits for k around each narrow width and at the full widths, with magnitudes at the
/// top of the span (where a wrong width bookkeeping would overflow), so that the narrow
/// instantiation runs up to its limit and the wide one just past it. (The bounds are loose by a
/// bit: a narrow grid taken 2 bits too wide is caught here, 1 bit not, as the
/// geometry keeps the terms below the bound.)
TEST(IntegerStage, BothGridsAtTheirWidestIntegersAgreeWithOracle) {
  namespace d = sc::detail;
  Rng rng(53);
  int accepted = 0;
  auto coordinate = [&](int k) {  // an integer below 2^k, mostly near the top
    const double unit = k > 53 ? std::ldexp(1.0, k - 53) : 1.0;  // 53-bit mantissas
    const double top = std::ldexp(1.0, k) - unit;
    const double any = unit * std::round(std::uniform_real_distribution<double>(-1, 1)(rng) * (top / unit));
    const double choices[] = {top, -top, std::ldexp(1.0, k - 1), -std::ldexp(1.0, k - 1), 1.0, 0.0, any};
    return choices[std::uniform_int_distribution<int>(0, 6)(rng)];
  };
  std::vector<int> widths = {60, 61, 62};
  for (int narrow : {d::insphere_narrow_bits, d::incircle_narrow_bits, d::orient3d_narrow_bits})
    for (int k = narrow - 1; k <= narrow + 4; ++k) widths.push_back(k);
  for (int k : widths) {
    for (int i = 0; i < cases(400); ++i) {
      std::array<sc::Point3, 5> p;
      for (auto& q : p) q = {coordinate(k), coordinate(k), coordinate(k)};
      p[4].x = 1.0;  // the grid's unit is in every call: the span is k
      const auto& [a, b, c, e, f] = p;
      const sc::Point2 a2{a.x, a.y}, b2{b.x, b.y}, c2{c.x, c.y}, e2{f.x, f.y};
      sc::Sign s;
      if (d::orient2d_integer(a2, b2, e2, s)) {
        ++accepted;
        ASSERT_EQ(s, Oracle::orient2d(a2, b2, e2)) << k << " " << show(p);
      }
      if (d::compare_distance_integer(a2, b2, e2, s)) {
        ASSERT_EQ(s, Oracle::compare_distance(a2, b2, e2)) << k << " " << show(p);
      }
      if (d::incircle_integer(a2, b2, c2, e2, s)) {
        ++accepted;
        ASSERT_EQ(s, Oracle::incircle(a2, b2, c2, e2)) << k << " " << show(p);
      }
      if (d::orient3d_integer(a, b, c, f, s)) {
        ++accepted;
        ASSERT_EQ(s, Oracle::orient3d(a, b, c, f)) << k << " " << show(p);
      }
      if (d::insphere_integer(a, b, c, e, f, s)) {
        ++accepted;
        ASSERT_EQ(s, Oracle::insphere(a, b, c, e, f)) << k << " " << show(p);
      }
    }
  }
  EXPECT_GT(accepted, cases(400) * int(widths.size()));  // every width accepted by some predicate
}

}  // namespace
