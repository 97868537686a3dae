// SPDX-License-Identifier: MIT
// sweepcircle: the out-of-line stages of AdaptiveKernel, run after the stage-A filter failed.
//
// Every predicate first tries the exact fixed-width integer stage when the call's coordinates
// have close exponents (integer_stage.h): it is exact and cheap, and settles most
// near-degenerate calls. Otherwise the expansion stages (expansion_stages.h; Shewchuk 1997,
// Section 4.3): orient2d, incircle and orient3d run B, C, D; insphere runs B and, when the
// differences are exact, its exact value; compare_distance goes straight to the exact expansion
// (it is cheap). The expansion stages are exact only while nothing overflows or underflows; they
// run only when safe_exponent_range() proves that, otherwise (and for insphere with inexact
// differences) the big-number stage, ExactKernel<>, evaluates the same formula in fixed-width
// integers on the doubles scaled to a common grid (exact_number.h): allocation-free, so every
// stage is noexcept.
//
// One description (formulas.h): every stage -- A (stage_a.h), the integer stage, B, C, D and the
// big-number stage -- is formulas.h's tree, or its point-level function, on a number type of its
// own; what a stage adds is only its exit test and its bound (error_bounds.h).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "../error_bounds.h"
#include "../exact_kernel.h"
#include "../expansion.h"
#include "../types.h"
#include "expansion_stages.h"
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

// ---- the ladder of each predicate ----------------------------------------------------------------

SWEEPCIRCLE_NOINLINE inline Sign orient2d_adapt(const Point2& a, const Point2& b, const Point2& c,
                                                double permanent, AdaptiveStage* stage) noexcept {
  return integer_then_expansion(
      stage, [&](Sign& s) { return orient2d_integer(a, b, c, s); },
      [&] { return safe_exponent_range<2>({a.x, a.y, b.x, b.y, c.x, c.y}); },
      [&] { return orient2d_expansion(a, b, c, permanent); },
      [&] { return ExactKernel<>::orient2d(a, b, c); });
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

/// The stages after insphere's cheap filter: the tight filter (Shewchuk's permanent), the integer
/// stage, then B in the safe exponent range, otherwise or when B leaves the sign open, the
/// big-number stage.
SWEEPCIRCLE_NOINLINE inline Sign insphere_adapt(const Point3& a, const Point3& b, const Point3& c,
                                                const Point3& d, const Point3& e,
                                                AdaptiveStage* stage) noexcept {
  const Filter f = insphere_permanent_filter(a, b, c, d, e);
  if (f.certain()) {
    report(stage, AdaptiveStage::filter);
    return f.det > 0 ? Sign::positive : Sign::negative;
  }
  Sign fixed;
  if (insphere_integer(a, b, c, d, e, fixed)) {
    report(stage, AdaptiveStage::expansion);
    return fixed;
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
