// SPDX-License-Identifier: MIT
// sweepcircle: the out-of-line stages of AdaptiveKernel, run after the stage-A filter failed.
//
// For orient2d, incircle, orient3d and compare_distance, an exact fixed-width integer evaluation
// comes first when the call's coordinates have close exponents (integer_stage.h): it is exact and
// cheap, and settles most near-degenerate calls. Otherwise, or for the other predicates, the
// ladder (Shewchuk 1997, Section 4.3), each rung ending in the same exit test:
//   B  the exact determinant of the rounded differences as an expansion, estimated, with bound B;
//      exact outright when every difference was exact (all tails zero);
//   C  plus the first-order correction from the differences' tails, in double, with bound C;
//   D  the whole determinant as an exact expansion (differences as two-component expansions).
// orient2d, incircle and orient3d run B, C, D; insphere runs B and, when the differences are
// exact, its exact value; compare_distance goes straight to the exact expansion (it is cheap).
// The expansion stages are exact only while nothing overflows or underflows; they run only when
// safe_exponent_range() proves that, otherwise (and for insphere with inexact differences) the
// big-number stage, ExactKernel<>, evaluates the same formula in fixed-width integers on the
// doubles scaled to a common grid (exact_number.h): allocation-free, so every stage is noexcept.
//
// One description (formulas.h): stage A (stage_a.h), the integer stage of orient2d and
// compare_distance and the big-number stage are instantiations of formulas.h's trees. The
// expansion stages below and the integer incircle/orient3d are still written out, following
// the same trees term by term, because their number types grow with every product
// (Expansion<N> * Expansion<M> is an Expansion<2NM>; int64 -> __int128 -> 256 bits) while a
// tree has one node type: instantiated on the widest type (an expansion sized for the whole
// determinant, 256-bit integers at every node) they would cost several times the sized code.
// Stage C is the first-order part of the tree in the differences' tails; its bounds
// (error_bounds.h) are Shewchuk's for his order of evaluation, so it keeps that order.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "../error_bounds.h"
#include "../exact_kernel.h"
#include "../expansion.h"
#include "../types.h"
#include "integer_stage.h"
#include "stage_a.h"

namespace sweepcircle {

/// Which stage of the adaptive ladder settled a call (reported to Counting).
/// filter: stage A; expansion: the exact fixed-width stages (integers or floating-point
/// expansions, B to D); big_number: ExactKernel<>'s wide fixed-width integers, outside the safe
/// exponent range.
enum class AdaptiveStage : int { filter = 0, expansion = 1, big_number = 2 };
inline constexpr int adaptive_stage_count = 3;

inline const char* adaptive_stage_name(AdaptiveStage s) noexcept {
  switch (s) {
    case AdaptiveStage::filter: return "filter";
    case AdaptiveStage::expansion: return "expansion";
    case AdaptiveStage::big_number: return "big_number";
  }
  return "?";
}

namespace detail {

/// Biased binary exponent field of a double (0 for zero and subnormals, 2047 for inf/NaN).
inline int exponent_field(double v) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return static_cast<int>((bits >> 52) & 0x7ff);
}

/// The exponent window [lo, hi] (unbiased; a double with exponent e lies in [2^e, 2^(e+1))) in
/// which the expansion stages of a degree-`Degree` predicate are exact.
///  Underflow: a value with exponent >= lo is a multiple of 2^(lo-52), and so are differences
///   and their tails; products of Degree such factors, every expansion component (two_sum and
///   two_product of multiples of 2^k give multiples of 2^k) and every rounded value of stage C
///   are multiples of g = 2^(Degree (lo-52)), hence 0 or >= g. We want g >= 2^(-1022+128): then
///   every nonzero intermediate is normal, even the bounds (constants >= 2^-110) times the
///   permanent, so the relative error bounds and the error-free transformations hold.
///  Overflow: |differences| < 2^(hi+2); the determinant's terms, their sums and the permanent
///   stay below 2^(Degree (hi+2) + 8) (at most 72 terms, insphere); Dekker's split multiplies by
///   2^27 + 1 < 2^28; all of it must stay below 2^1023.
template <int Degree>
struct exponent_window {
  static constexpr int lo = 52 - (1022 - 128) / Degree;
  static constexpr int hi = (1023 - 8 - 28) / Degree - 2;
  static_assert(Degree * (lo - 52) >= -1022 + 128, "underflow margin");
  static_assert(Degree * (hi + 2) + 8 + 28 <= 1023, "overflow margin");
};

/// True when every value is zero or has a binary exponent in exponent_window<Degree>.
template <int Degree>
bool safe_exponent_range(std::initializer_list<double> values) noexcept {
  // Biased field bounds; zero (field 0) is fine, so test v != 0 separately.
  constexpr int lo = exponent_window<Degree>::lo + 1023;
  constexpr int hi = exponent_window<Degree>::hi + 1023;
  // Branch-free: unsigned (e - lo) <= hi - lo tests both ends.
  unsigned bad = 0;
  for (double v : values) {
    const unsigned e = static_cast<unsigned>(exponent_field(v));
    bad |= static_cast<unsigned>(e - lo > static_cast<unsigned>(hi - lo)) &
           static_cast<unsigned>(v != 0);
  }
  return bad == 0;
}

inline void report(AdaptiveStage* stage, AdaptiveStage s) noexcept {
  if (stage) *stage = s;
}

/// The ladder after stage A of a predicate with an integer stage: the integers when the
/// exponents are close enough (`integer` returns false otherwise), else the expansion stages
/// when `safe` (the safe exponent range), else the big-number stage.
template <class Integer, class Safe, class Expansions, class BigNumber>
inline Sign integer_then_expansion(AdaptiveStage* stage, Integer integer, Safe safe,
                                   Expansions expansions, BigNumber big_number) noexcept {
  Sign fixed;
  if (integer(fixed)) {
    report(stage, AdaptiveStage::expansion);
    return fixed;
  }
  if (!safe()) {
    report(stage, AdaptiveStage::big_number);
    return big_number();
  }
  report(stage, AdaptiveStage::expansion);
  return expansions();
}

/// The certain-sign exit test every stage ends with.
inline bool decided(double det, double bound) noexcept { return det >= bound || -det >= bound; }

/// Sign of an expansion without zero elimination: its largest nonzero component.
inline Sign top_sign(const double* e, int n) noexcept {
  for (int i = n - 1; i >= 0; --i)
    if (e[i] != 0) return sign_of(e[i]);
  return Sign::zero;
}

template <int N>
Sign exact_sign(const expansion::Expansion<N>& e) noexcept {
  return sign_of(e.most_significant());
}

/// A 2x2 minor x1*y2 - x2*y1 of rounded values as a 4-component expansion (stage B).
inline expansion::Expansion<4> minor2(double x1, double y2, double x2, double y1) noexcept {
  expansion::Expansion<4> m;
  double l1, l0, r1, r0;
  expansion::two_product(x1, y2, l1, l0);
  expansion::two_product(x2, y1, r1, r0);
  expansion::two_two_diff(l1, l0, r1, r0, m.c);
  m.size = 4;
  return m;
}

// ---- orient2d ------------------------------------------------------------------------------------

/// Stages B, C, D of orient2d; requires safe_exponent_range<2> of the coordinates. `permanent`
/// is stage A's (orient2d_filter).
inline Sign orient2d_expansion(const Point2& a, const Point2& b, const Point2& c,
                               double permanent) noexcept {
  using namespace expansion;
  const double acx = a.x - c.x, bcx = b.x - c.x, acy = a.y - c.y, bcy = b.y - c.y;

  // Stage B
  double l1, l0, r1, r0, B[4];
  two_product(acx, bcy, l1, l0);
  two_product(acy, bcx, r1, r0);
  two_two_diff(l1, l0, r1, r0, B);
  double det = ((B[0] + B[1]) + B[2]) + B[3];
  double bound = error_bounds::orient2d_b * permanent;
  if (decided(det, bound)) return sign_of(det);
  const double acxt = two_diff_tail(a.x, c.x, acx), bcxt = two_diff_tail(b.x, c.x, bcx);
  const double acyt = two_diff_tail(a.y, c.y, acy), bcyt = two_diff_tail(b.y, c.y, bcy);
  if (acxt == 0 && acyt == 0 && bcxt == 0 && bcyt == 0) return top_sign(B, 4);

  // Stage C
  bound = error_bounds::orient2d_c * permanent + error_bounds::result * std::fabs(det);
  det += (acx * bcyt + bcy * acxt) - (acy * bcxt + bcx * acyt);
  if (decided(det, bound)) return sign_of(det);

  // Stage D: B plus the three tail products, exactly.
  double u[4], s1, s0, t1, t0;
  double C1[8], C2[12], D[16];
  two_product(acxt, bcy, s1, s0);
  two_product(acyt, bcx, t1, t0);
  two_two_diff(s1, s0, t1, t0, u);
  const int c1 = raw::sum(4, B, 4, u, C1);
  two_product(acx, bcyt, s1, s0);
  two_product(acy, bcxt, t1, t0);
  two_two_diff(s1, s0, t1, t0, u);
  const int c2 = raw::sum(c1, C1, 4, u, C2);
  two_product(acxt, bcyt, s1, s0);
  two_product(acyt, bcxt, t1, t0);
  two_two_diff(s1, s0, t1, t0, u);
  const int dl = raw::sum(c2, C2, 4, u, D);
  return sign_of(D[dl - 1]);
}

SWEEPCIRCLE_NOINLINE inline Sign orient2d_adapt(const Point2& a, const Point2& b, const Point2& c,
                                                double permanent, AdaptiveStage* stage) noexcept {
  return integer_then_expansion(
      stage, [&](Sign& s) { return orient2d_integer(a, b, c, s); },
      [&] { return safe_exponent_range<2>({a.x, a.y, b.x, b.y, c.x, c.y}); },
      [&] { return orient2d_expansion(a, b, c, permanent); },
      [&] { return ExactKernel<>::orient2d(a, b, c); });
}

// ---- incircle ------------------------------------------------------------------------------------

/// Stage D of incircle: the determinant of the exact differences, as one expansion.
SWEEPCIRCLE_NOINLINE inline Sign incircle_expansion_exact(const Point2& a, const Point2& b,
                                                          const Point2& c,
                                                          const Point2& d) noexcept {
  using namespace expansion;
  const auto adx = difference(a.x, d.x), bdx = difference(b.x, d.x), cdx = difference(c.x, d.x);
  const auto ady = difference(a.y, d.y), bdy = difference(b.y, d.y), cdy = difference(c.y, d.y);
  const auto alift = adx * adx + ady * ady;
  const auto blift = bdx * bdx + bdy * bdy;
  const auto clift = cdx * cdx + cdy * cdy;
  const auto bc = bdx * cdy - cdx * bdy;
  const auto ca = cdx * ady - adx * cdy;
  const auto ab = adx * bdy - bdx * ady;
  return exact_sign((alift * bc + blift * ca) + clift * ab);
}

/// Stages B, C, D of incircle; requires safe_exponent_range<4> of the coordinates. `permanent`
/// is stage A's (incircle_filter).
inline Sign incircle_expansion(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                               double permanent) noexcept {
  using namespace expansion;
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;

  // Stage B
  const auto bc = minor2(bdx, cdy, cdx, bdy);
  const auto ca = minor2(cdx, ady, adx, cdy);
  const auto ab = minor2(adx, bdy, bdx, ady);
  const auto adet = (bc * adx) * adx + (bc * ady) * ady;
  const auto bdet = (ca * bdx) * bdx + (ca * bdy) * bdy;
  const auto cdet = (ab * cdx) * cdx + (ab * cdy) * cdy;
  const auto fin = (adet + bdet) + cdet;
  double det = fin.estimate();
  double bound = error_bounds::incircle_b * permanent;
  if (decided(det, bound)) return sign_of(det);
  const double adxt = two_diff_tail(a.x, d.x, adx), bdxt = two_diff_tail(b.x, d.x, bdx);
  const double cdxt = two_diff_tail(c.x, d.x, cdx), adyt = two_diff_tail(a.y, d.y, ady);
  const double bdyt = two_diff_tail(b.y, d.y, bdy), cdyt = two_diff_tail(c.y, d.y, cdy);
  if (adxt == 0 && bdxt == 0 && cdxt == 0 && adyt == 0 && bdyt == 0 && cdyt == 0)
    return exact_sign(fin);

  // Stage C: first-order terms in the tails.
  bound = error_bounds::incircle_c * permanent + error_bounds::result * std::fabs(det);
  det += ((adx * adx + ady * ady) * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
          2.0 * (adx * adxt + ady * adyt) * (bdx * cdy - bdy * cdx)) +
         ((bdx * bdx + bdy * bdy) * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
          2.0 * (bdx * bdxt + bdy * bdyt) * (cdx * ady - cdy * adx)) +
         ((cdx * cdx + cdy * cdy) * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
          2.0 * (cdx * cdxt + cdy * cdyt) * (adx * bdy - ady * bdx));
  if (decided(det, bound)) return sign_of(det);

  // Stage D
  return incircle_expansion_exact(a, b, c, d);
}

SWEEPCIRCLE_NOINLINE inline Sign incircle_adapt(const Point2& a, const Point2& b, const Point2& c,
                                                const Point2& d, double permanent,
                                                AdaptiveStage* stage) noexcept {
  return integer_then_expansion(
      stage, [&](Sign& s) { return incircle_integer(a, b, c, d, s); },
      [&] { return safe_exponent_range<4>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y}); },
      [&] { return incircle_expansion(a, b, c, d, permanent); },
      [&] { return ExactKernel<>::incircle(a, b, c, d); });
}

// ---- orient3d ------------------------------------------------------------------------------------

SWEEPCIRCLE_NOINLINE inline Sign orient3d_expansion_exact(const Point3& a, const Point3& b,
                                                          const Point3& c,
                                                          const Point3& d) noexcept {
  using namespace expansion;
  const auto adx = difference(a.x, d.x), bdx = difference(b.x, d.x), cdx = difference(c.x, d.x);
  const auto ady = difference(a.y, d.y), bdy = difference(b.y, d.y), cdy = difference(c.y, d.y);
  const auto adz = difference(a.z, d.z), bdz = difference(b.z, d.z), cdz = difference(c.z, d.z);
  const auto bc = bdx * cdy - cdx * bdy;
  const auto ca = cdx * ady - adx * cdy;
  const auto ab = adx * bdy - bdx * ady;
  return exact_sign((bc * adz + ca * bdz) + ab * cdz);
}

/// Stages B, C, D of orient3d; requires safe_exponent_range<3> of the coordinates. `permanent`
/// is stage A's (orient3d_filter).
inline Sign orient3d_expansion(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                               double permanent) noexcept {
  using namespace expansion;
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;

  // Stage B
  const auto bc = minor2(bdx, cdy, cdx, bdy);
  const auto ca = minor2(cdx, ady, adx, cdy);
  const auto ab = minor2(adx, bdy, bdx, ady);
  const auto fin = (bc * adz + ca * bdz) + ab * cdz;
  double det = fin.estimate();
  double bound = error_bounds::orient3d_b * permanent;
  if (decided(det, bound)) return sign_of(det);
  const double adxt = two_diff_tail(a.x, d.x, adx), bdxt = two_diff_tail(b.x, d.x, bdx);
  const double cdxt = two_diff_tail(c.x, d.x, cdx), adyt = two_diff_tail(a.y, d.y, ady);
  const double bdyt = two_diff_tail(b.y, d.y, bdy), cdyt = two_diff_tail(c.y, d.y, cdy);
  const double adzt = two_diff_tail(a.z, d.z, adz), bdzt = two_diff_tail(b.z, d.z, bdz);
  const double cdzt = two_diff_tail(c.z, d.z, cdz);
  if (adxt == 0 && bdxt == 0 && cdxt == 0 && adyt == 0 && bdyt == 0 && cdyt == 0 && adzt == 0 &&
      bdzt == 0 && cdzt == 0)
    return exact_sign(fin);

  // Stage C
  bound = error_bounds::orient3d_c * permanent + error_bounds::result * std::fabs(det);
  det += (adz * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
          adzt * (bdx * cdy - bdy * cdx)) +
         (bdz * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
          bdzt * (cdx * ady - cdy * adx)) +
         (cdz * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
          cdzt * (adx * bdy - ady * bdx));
  if (decided(det, bound)) return sign_of(det);

  // Stage D
  return orient3d_expansion_exact(a, b, c, d);
}

SWEEPCIRCLE_NOINLINE inline Sign orient3d_adapt(const Point3& a, const Point3& b, const Point3& c,
                                                const Point3& d, double permanent,
                                                AdaptiveStage* stage) noexcept {
  return integer_then_expansion(
      stage, [&](Sign& s) { return orient3d_integer(a, b, c, d, s); },
      [&] {
        return safe_exponent_range<3>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
      },
      [&] { return orient3d_expansion(a, b, c, d, permanent); },
      [&] { return ExactKernel<>::orient3d(a, b, c, d); });
}

// ---- insphere ------------------------------------------------------------------------------------

/// Stage B of insphere (its exact value when the differences are exact); `permanent` is the
/// filter's. Returns false when neither decides, leaving `out` unset.
inline bool insphere_stage_b(const Point3& a, const Point3& b, const Point3& c,
                                                  const Point3& d, const Point3& e,
                                                  double permanent, Sign& out) noexcept {
  using namespace expansion;
  const double aex = a.x - e.x, bex = b.x - e.x, cex = c.x - e.x, dex = d.x - e.x;
  const double aey = a.y - e.y, bey = b.y - e.y, cey = c.y - e.y, dey = d.y - e.y;
  const double aez = a.z - e.z, bez = b.z - e.z, cez = c.z - e.z, dez = d.z - e.z;
  const auto ab = minor2(aex, bey, bex, aey);
  const auto bc = minor2(bex, cey, cex, bey);
  const auto cd = minor2(cex, dey, dex, cey);
  const auto da = minor2(dex, aey, aex, dey);
  const auto ac = minor2(aex, cey, cex, aey);
  const auto bd = minor2(bex, dey, dex, bey);
  const auto abc = (bc * aez - ac * bez) + ab * cez;
  const auto bcd = (cd * bez - bd * cez) + bc * dez;
  const auto cda = (da * cez + ac * dez) + cd * aez;
  const auto dab = (ab * dez + bd * aez) + da * bez;
  auto lift = [](double x, double y, double z) {
    return (product(x, x) + product(y, y)) + product(z, z);
  };
  const auto alift = lift(aex, aey, aez), blift = lift(bex, bey, bez);
  const auto clift = lift(cex, cey, cez), dlift = lift(dex, dey, dez);
  const auto fin = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
  const double det = fin.estimate();
  if (decided(det, error_bounds::insphere_b * permanent)) {
    out = sign_of(det);
    return true;
  }
  const double tails[12] = {
      two_diff_tail(a.x, e.x, aex), two_diff_tail(b.x, e.x, bex), two_diff_tail(c.x, e.x, cex),
      two_diff_tail(d.x, e.x, dex), two_diff_tail(a.y, e.y, aey), two_diff_tail(b.y, e.y, bey),
      two_diff_tail(c.y, e.y, cey), two_diff_tail(d.y, e.y, dey), two_diff_tail(a.z, e.z, aez),
      two_diff_tail(b.z, e.z, bez), two_diff_tail(c.z, e.z, cez), two_diff_tail(d.z, e.z, dez)};
  for (double t : tails)
    if (t != 0) return false;
  out = exact_sign(fin);
  return true;
}

/// The stages after insphere's cheap filter: the tight filter (Shewchuk's permanent), then B in
/// the safe exponent range, otherwise or when B leaves the sign open, the big-number stage.
SWEEPCIRCLE_NOINLINE inline Sign insphere_adapt(const Point3& a, const Point3& b, const Point3& c,
                                                const Point3& d, const Point3& e,
                                                AdaptiveStage* stage) noexcept {
  const Filter f = insphere_permanent_filter(a, b, c, d, e);
  if (f.certain()) {
    report(stage, AdaptiveStage::filter);
    return f.det > 0 ? Sign::positive : Sign::negative;
  }
  if (safe_exponent_range<5>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z, e.x, e.y,
                              e.z})) {
    Sign s;
    if (insphere_stage_b(a, b, c, d, e, f.permanent, s)) {
      report(stage, AdaptiveStage::expansion);
      return s;
    }
  }
  report(stage, AdaptiveStage::big_number);
  return ExactKernel<>::insphere(a, b, c, d, e);
}

// ---- compare_distance ----------------------------------------------------------------------------

/// compare_distance as one exact expansion; requires safe_exponent_range<2>.
inline Sign compare_distance_expansion(const Point2& o, const Point2& p, const Point2& q) noexcept {
  using namespace expansion;
  const auto pox = difference(p.x, o.x), poy = difference(p.y, o.y);
  const auto qox = difference(q.x, o.x), qoy = difference(q.y, o.y);
  return exact_sign((pox * pox + poy * poy) - (qox * qox + qoy * qoy));
}

SWEEPCIRCLE_NOINLINE inline Sign compare_distance_adapt(const Point2& o, const Point2& p,
                                                        const Point2& q,
                                                        AdaptiveStage* stage) noexcept {
  return integer_then_expansion(
      stage, [&](Sign& s) { return compare_distance_integer(o, p, q, s); },
      [&] { return safe_exponent_range<2>({o.x, o.y, p.x, p.y, q.x, q.y}); },
      [&] { return compare_distance_expansion(o, p, q); },
      [&] { return ExactKernel<>::compare_distance(o, p, q); });
}

}  // namespace detail
}  // namespace sweepcircle
