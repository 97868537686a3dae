// SPDX-License-Identifier: MIT
// The allocation-free exact stage: FixedInteger arithmetic against Boost's cpp_int, the width
// bound of exact_integer at the extremes of the exponent range, and ExactKernel<> (and
// AdaptiveKernel, whose last stage it is) against the rational oracle on calls that mix
// subnormal and near-DBL_MAX coordinates.
#include <gtest/gtest.h>

#include <cfloat>
#include <vector>

#include "kernel_test_support.h"

namespace {

using namespace kt;
namespace bmp = boost::multiprecision;
using Big = bmp::number<bmp::cpp_int_backend<>, bmp::et_off>;  // formulas.h: no expression templates

template <int L>
Big to_big(const sc::FixedInteger<L>& v) {
  Big r = 0;
  for (int i = v.size() - 1; i >= 0; --i) r = (r << 64) + Big(v.limb(i));
  return v.sign() < 0 ? Big(-r) : r;
}

TEST(FixedInteger, ArithmeticMatchesCppInt) {
  using F = sc::FixedInteger<40>;
  Rng rng(11);
  auto draw = [&](F& f, Big& b) {
    // m 2^s with sparse and dense shapes: the sum or difference of two such values.
    auto one = [&](F& g, Big& c) {
      const auto m = static_cast<std::int64_t>(rng() >> (rng() % 64)) * ((rng() & 1) ? 1 : -1);
      const unsigned s = static_cast<unsigned>(rng() % 600);
      g = F(m, s);
      c = Big(m) << s;
    };
    F g, h;
    Big c, d;
    one(g, c);
    one(h, d);
    switch (rng() % 3) {
      case 0: f = g, b = c; break;
      case 1: f = g + h, b = c + d; break;
      default: f = g - h, b = c - d; break;
    }
  };
  for (int i = 0; i < cases(20000); ++i) {
    F x, y;
    Big bx, by;
    draw(x, bx);
    draw(y, by);
    ASSERT_EQ(to_big(x), bx) << i;
    ASSERT_EQ(to_big(x + y), bx + by) << i;
    ASSERT_EQ(to_big(x - y), bx - by) << i;
    ASSERT_EQ(to_big(y - x), by - bx) << i;
    ASSERT_EQ(to_big(x * y), bx * by) << i;
    ASSERT_EQ(to_big(x - x), Big(0)) << i;
    ASSERT_EQ((x - x).sign(), 0) << i;
    ASSERT_EQ((x - x).size(), 0) << i;
    ASSERT_EQ(x.sign(), bx.sign()) << i;
    // Normalised: the top limb in use is nonzero.
    const F p = x * y;
    ASSERT_TRUE(p.size() == 0 || p.limb(p.size() - 1) != 0) << i;
  }
}

// The widest values any call can produce: coordinates at both ends of the exponent range.
const double extremes[] = {DBL_MAX, -DBL_MAX, DBL_TRUE_MIN, -DBL_TRUE_MIN, 0.0, DBL_MIN,
                           -0x1.fffffffffffffp+1023 / 3};

// The exact values of the determinants in exact_integer equal cpp_int's (no truncation), and
// need at most the limbs the bound gives.
TEST(ExactInteger, WidthBoundHoldsAtTheExtremes) {
  Rng rng(12);
  auto pick = [&] { return extremes[rng() % (sizeof extremes / sizeof extremes[0])]; };
  for (int i = 0; i < cases(300); ++i) {
    std::array<double, 15> v;
    for (double& x : v) x = pick();
    v[rng() % 15] = DBL_MAX;  // every call spans the whole range
    v[rng() % 15] = -DBL_TRUE_MIN;
    {
      using F = sc::exact_integer<4, 12>;
      const auto f = sc::detail::exact_values<F, 8>({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
      const auto b = sc::detail::exact_values<Big, 8>({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
      const F d = sc::formula::incircle(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]);
      ASSERT_EQ(to_big(d), sc::formula::incircle(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]));
      constexpr int bound = sc::exact_integer_bits<4, 12>;
      ASSERT_LT(d.size() == 0 ? 0 : static_cast<int>(msb(Big(abs(to_big(d))))), bound);
    }
    {
      using F = sc::exact_integer<5, 72>;
      const auto f = sc::detail::exact_values<F, 15>(v);
      const auto b = sc::detail::exact_values<Big, 15>(v);
      const F d = sc::formula::insphere(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9],
                                        f[10], f[11], f[12], f[13], f[14]);
      ASSERT_EQ(to_big(d), sc::formula::insphere(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7],
                                                 b[8], b[9], b[10], b[11], b[12], b[13], b[14]));
    }
    {
      using F = sc::exact_integer<3, 6>;
      const auto f = sc::detail::exact_values<F, 12>(
          {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]});
      const auto b = sc::detail::exact_values<Big, 12>(
          {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]});
      ASSERT_EQ(to_big(sc::formula::orient3d(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8],
                                             f[9], f[10], f[11])),
                sc::formula::orient3d(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9],
                                      b[10], b[11]));
    }
    {
      using F2 = sc::exact_integer<2, 2>;
      using F4 = sc::exact_integer<2, 4>;
      const std::array<double, 6> w{v[0], v[1], v[2], v[3], v[4], v[5]};
      const auto f = sc::detail::exact_values<F2, 6>(w);
      const auto g = sc::detail::exact_values<F4, 6>(w);
      const auto b = sc::detail::exact_values<Big, 6>(w);
      ASSERT_EQ(to_big(sc::formula::orient2d(f[0], f[1], f[2], f[3], f[4], f[5])),
                sc::formula::orient2d(b[0], b[1], b[2], b[3], b[4], b[5]));
      ASSERT_EQ(to_big(sc::formula::compare_distance(g[0], g[1], g[2], g[3], g[4], g[5])),
                sc::formula::compare_distance(b[0], b[1], b[2], b[3], b[4], b[5]));
    }
  }
}

TEST(ExactInteger, DecompositionIsExactAndDefinedOnEveryBitPattern) {
  Rng rng(13);
  for (int i = 0; i < cases(20000); ++i) {
    const double v = i < 4 ? std::array<double, 4>{HUGE_VAL, -HUGE_VAL, NAN, -0.0}[i] : raw_double(rng);
    const sc::detail::DecomposedDouble d = sc::detail::decompose(v);
    ASSERT_LE(sc::detail::lowest_exponent, d.exponent) << show(v);
    if (std::isfinite(v)) {
      ASSERT_EQ(std::ldexp(static_cast<double>(d.mantissa), d.exponent), v) << show(v);
      ASSERT_TRUE(d.mantissa == 0 || (d.mantissa & 1) != 0) << show(v);  // no trailing zeros
    }
    const int top = d.mantissa == 0 ? 0 : d.exponent + 64 - __builtin_clzll(std::llabs(d.mantissa));
    ASSERT_LE(top, sc::detail::exponent_top) << show(v);
  }
}

// A coordinate of one of the families that reach the big-number stage.
double extreme_coordinate(Rng& rng) {
  switch (rng() % 6) {
    case 0: return from_bits(rng() & 0x800fffffffffffffULL);                       // subnormal
    case 1: return from_bits((rng() & 0x800fffffffffffffULL) | (0x7feULL << 52));  // near max
    case 2: return ((rng() & 1) ? 1 : -1) * ulps(DBL_MAX, -static_cast<int>(rng() % 3));  // (finite)
    case 3: return ((rng() & 1) ? 1 : -1) * DBL_TRUE_MIN * static_cast<double>(rng() % 5);
    case 4: return std::ldexp(1.0 + static_cast<double>(rng() % 8), static_cast<int>(rng() % 2000) - 1000);
    default: return raw_double(rng);
  }
}

// Each call mixes the smallest and the largest magnitudes. The oracle: GMP's rationals, or
// without GMP Boost's arbitrary-size cpp_int on the same scaling (cpp_rational takes ms per call
// here; the scaling itself is checked against cpp_int above).
#if SWEEPCIRCLE_HAVE_GMP
using ExtremeOracle = Oracle;
#else
using ExtremeOracle = sc::ExactKernel<sc::DefaultExactInteger>;
#endif
TEST(ExactInteger, AgreesWithTheOracleOnMixedExtremeExponents) {
  Rng rng(14);
  for (int i = 0; i < cases(1000); ++i) {
    std::array<sc::Point2, 4> p;
    for (auto& q : p) q = {extreme_coordinate(rng), extreme_coordinate(rng)};
    p[i % 4].x = (i & 4) ? DBL_TRUE_MIN : -DBL_MAX;
    ASSERT_TRUE((agrees_planar<sc::ExactKernel<>, ExtremeOracle>(sc::ExactKernel<>{}, p))) << "case " << i;
    ASSERT_TRUE((agrees_planar<sc::AdaptiveKernel, ExtremeOracle>(sc::AdaptiveKernel{}, p))) << "case " << i;
    std::array<sc::Point3, 5> s;
    for (auto& q : s) q = {extreme_coordinate(rng), extreme_coordinate(rng), extreme_coordinate(rng)};
    s[i % 5].z = (i & 8) ? -DBL_TRUE_MIN : DBL_MAX;
    ASSERT_TRUE((agrees_spatial<sc::ExactKernel<>, ExtremeOracle>(sc::ExactKernel<>{}, s))) << "case " << i;
    ASSERT_TRUE((agrees_spatial<sc::AdaptiveKernel, ExtremeOracle>(sc::AdaptiveKernel{}, s))) << "case " << i;
  }
}

// Exactly degenerate configurations whose coordinates span the whole range: the corners of a
// 2^a by 2^b rectangle (cocircular) or box (cospherical, four corners of a face coplanar),
// points on a line through the origin, equidistant points.
TEST(ExactInteger, ExactlyDegenerateAcrossTheWholeRangeIsZero) {
  const int exps[] = {1023, 1000, 512, 0, -512, -1000, -1022, -1050, -1074};
  for (int ea : exps)
    for (int eb : exps)
      for (int ec : {1023, 0, -1074}) {
        const double a = std::ldexp(1.0, ea), b = std::ldexp(1.0, eb), c = std::ldexp(1.0, ec);
        const sc::Point2 r[] = {{0, 0}, {a, 0}, {a, b}, {0, b}};
        for (int k = 0; k < 4; ++k) {
          const sc::Point2 &w = r[k], &x = r[(k + 1) % 4], &y = r[(k + 2) % 4], &z = r[(k + 3) % 4];
          ASSERT_EQ(sc::ExactKernel<>::incircle(w, x, y, z), sc::Sign::zero) << ea << " " << eb;
          ASSERT_EQ(sc::AdaptiveKernel::incircle(w, x, y, z), sc::Sign::zero) << ea << " " << eb;
          ASSERT_EQ(sc::ExactKernel<>::orient2d(w, x, y), Oracle::orient2d(w, x, y));
        }
        const sc::Point2 o{0, 0}, line1{a, b}, line2{-a, -b}, far{2 * (a / 2), 2 * (b / 2)};
        ASSERT_EQ(sc::ExactKernel<>::orient2d(o, line1, line2), sc::Sign::zero);
        ASSERT_EQ(sc::AdaptiveKernel::orient2d(o, line1, line2), sc::Sign::zero);
        ASSERT_EQ(sc::ExactKernel<>::compare_distance(o, line1, line2), sc::Sign::zero);
        ASSERT_EQ(sc::AdaptiveKernel::compare_distance(o, {b, a}, line2), sc::Sign::zero);
        ASSERT_EQ(sc::ExactKernel<>::compare_distance(o, far, line2), Oracle::compare_distance(o, far, line2));
        const sc::Point3 box[] = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0},
                                  {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
        ASSERT_EQ(sc::ExactKernel<>::orient3d(box[0], box[1], box[2], box[3]), sc::Sign::zero);
        ASSERT_EQ(sc::AdaptiveKernel::orient3d(box[4], box[5], box[6], box[7]), sc::Sign::zero);
        ASSERT_EQ(sc::ExactKernel<>::insphere(box[0], box[1], box[3], box[4], box[6]), sc::Sign::zero);
        ASSERT_EQ(sc::AdaptiveKernel::insphere(box[0], box[1], box[3], box[4], box[6]), sc::Sign::zero);
        ASSERT_EQ(sc::ExactKernel<>::orient3d(box[0], box[1], box[3], box[6]),
                  Oracle::orient3d(box[0], box[1], box[3], box[6]));
      }
}

// Issue 16's out-of-memory case (the allocation-failure side is kernel_oom_test).
TEST(ExactInteger, IssueSixteenIncircleNearTheTopOfTheRange) {
  const sc::Point2 a{1e300, 0}, b{0, 1e300}, c{-1e300, 0}, d{1, -1e300};
  sc::AdaptiveStage stage{};
  const sc::Sign s = sc::AdaptiveKernel::incircle(a, b, c, d, stage);
  EXPECT_EQ(stage, sc::AdaptiveStage::big_number);
  EXPECT_EQ(s, Oracle::incircle(a, b, c, d));
  EXPECT_EQ(sc::ExactKernel<>::incircle(a, b, c, d), s);
}

#ifdef NDEBUG
// Outside the contract but defined (debug builds assert instead, finite_assert_test): the exact
// stage reads an infinity as its bit pattern, the number 2^1024, and nothing is undefined
// behaviour (the sanitizer build runs this with float-cast-overflow checks).
TEST(ExactInteger, NonFiniteCoordinatesAreDefinedBehaviourInReleaseBuilds) {
  const double inf = HUGE_VAL, nan = std::numeric_limits<double>::quiet_NaN();
  const sc::Point2 o{0, 0}, up{0, 1}, far{inf, 0}, low{DBL_TRUE_MIN, -inf};
  EXPECT_EQ(sc::ExactKernel<>::orient2d(o, far, up), sc::Sign::positive);
  EXPECT_EQ(sc::ExactKernel<>::orient2d(o, up, far), sc::Sign::negative);
  EXPECT_EQ(sc::ExactKernel<>::compare_distance(o, far, {DBL_MAX, 0}), sc::Sign::positive);
  EXPECT_EQ(sc::ExactKernel<>::incircle({-inf, 0}, {0, -inf}, {inf, 0}, {0, inf}), sc::Sign::zero);
  for (double v : {inf, -inf, nan}) {
    const sc::Point2 p{v, 1}, q{DBL_TRUE_MIN, v};
    const sc::Point3 P{v, 0, 1}, Q{1, DBL_MAX, v};
    // Some sign, the same every time.
    EXPECT_EQ(sc::AdaptiveKernel::orient2d(o, p, low), sc::AdaptiveKernel::orient2d(o, p, low));
    EXPECT_EQ(sc::AdaptiveKernel::incircle(o, p, q, up), sc::AdaptiveKernel::incircle(o, p, q, up));
    EXPECT_EQ(sc::AdaptiveKernel::compare_distance(q, p, o), sc::AdaptiveKernel::compare_distance(q, p, o));
    EXPECT_EQ(sc::AdaptiveKernel::orient3d(P, Q, {0, 0, 0}, {1, 1, 1}),
              sc::AdaptiveKernel::orient3d(P, Q, {0, 0, 0}, {1, 1, 1}));
    EXPECT_EQ(sc::AdaptiveKernel::insphere(P, Q, {0, 0, 0}, {1, 1, 1}, {0, 1, 0}),
              sc::ExactKernel<>::insphere(P, Q, {0, 0, 0}, {1, 1, 1}, {0, 1, 0}));
  }
}
#endif

static_assert(noexcept(sc::ExactKernel<>::insphere({}, {}, {}, {}, {})),
              "the default exact kernel cannot throw: it does not allocate");
static_assert(!noexcept(sc::ExactKernel<sc::DefaultExactRational>::orient2d({}, {}, {})),
              "rational kernels allocate");

// nearest_double: the integer-only rounding of n 2^k / d against the rational oracle (the
// nearest of the converted value and its neighbours, by exact rational distances; ties to the
// lower double), on quotients from subnormal to near DBL_MAX, with halfway cases.
TEST(ExactInteger, NearestDoubleOfAQuotientMatchesTheRationalOracle) {
  using Q = sc::DefaultExactRational;
  using Z = sc::DefaultExactInteger;
  Rng rng(20261220);
  const auto oracle = [](const Q& r) {
    double best = r.convert_to<double>();
    Q err = abs(r - sc::detail::exact_rational<Q>(best));
    for (const double c : {std::nextafter(best, -HUGE_VAL), std::nextafter(best, HUGE_VAL)}) {
      if (!std::isfinite(c)) continue;
      const Q e = abs(r - sc::detail::exact_rational<Q>(c));
      if (e < err || (e == err && c < best)) best = c, err = e;
    }
    return best;
  };
  std::size_t halfway = 0;
  for (int i = 0; i < 20000; ++i) {
    Z n = Z(rng() >> (rng() % 64)), d = Z((rng() >> (rng() % 63)) | 1);
    n <<= static_cast<unsigned>(rng() % 300);
    d <<= static_cast<unsigned>(rng() % 300);
    if (i % 5 == 0) {  // exactly halfway between two doubles: (2m + 1) / 2 ulps
      n = Z((rng() >> 11) | (std::uint64_t{1} << 52)) * 2 + 1;
      d = 2;
      ++halfway;
    }
    if (rng() % 2) n = -n;
    if (rng() % 3 == 0) d = -d;
    const int nbits = n == 0 ? 0 : int(bmp::msb(abs(n))), dbits = int(bmp::msb(abs(d)));
    // k such that the quotient's exponent lands anywhere from below the subnormals to 2^1020.
    const int k = int(rng() % 2100) - 1100 - (nbits - dbits);
    Q r = d < 0 ? Q{Z(-n), Z(-d)} : Q{n, d};  // (cpp_rational wants a positive denominator)
    r = k >= 0 ? Q(r * Q(Z(1) << k)) : Q(r / Q(Z(1) << -k));
    const double expected = oracle(r), got = sc::detail::nearest_double(n, d, k);
    ASSERT_EQ(got, expected) << std::hexfloat << got << " " << expected << " n " << n << " d " << d << " k " << k;
    ASSERT_EQ(std::signbit(got), expected == 0 ? std::signbit(got) : std::signbit(expected));
  }
  EXPECT_GT(halfway, 1000u);
}

}  // namespace
