// SPDX-License-Identifier: MIT
// sweepcircle: the value types every kernel and algorithm shares.
#pragma once

#include "fp_environment.h"

#include <cassert>
#include <cmath>

namespace sweepcircle {

/// The three-valued answer of every predicate.
enum class Sign : int { negative = -1, zero = 0, positive = 1 };

constexpr Sign operator-(Sign s) noexcept { return static_cast<Sign>(-static_cast<int>(s)); }

/// Sign of a double (for signs of exactly computed values); -0.0 is zero.
constexpr Sign sign_of(double v) noexcept {
  return v > 0 ? Sign::positive : (v < 0 ? Sign::negative : Sign::zero);
}

struct Point2 {
  double x, y;
};

struct Point3 {
  double x, y, z;
};

constexpr bool operator==(const Point2& a, const Point2& b) noexcept { return a.x == b.x && a.y == b.y; }
constexpr bool operator!=(const Point2& a, const Point2& b) noexcept { return !(a == b); }
constexpr bool operator==(const Point3& a, const Point3& b) noexcept {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
constexpr bool operator!=(const Point3& a, const Point3& b) noexcept { return !(a == b); }

namespace detail {

/// v moved by k ulps, towards +inf for k > 0 (towards -inf for k < 0); it stays finite or
/// becomes an infinity. (The tests', benchmarks' and fuzzers' perturbations, and refinement's
/// candidate points.)
inline double ulps_away(double v, int k) noexcept {
  for (; k > 0; --k) v = std::nextafter(v, HUGE_VAL);
  for (; k < 0; ++k) v = std::nextafter(v, -HUGE_VAL);
  return v;
}

inline bool finite(const Point2& p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y); }
inline bool finite(const Point3& p) noexcept {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// The predicates' precondition, checked at their entry points in debug builds (NDEBUG not
/// defined): every coordinate finite. Release builds return an unspecified sign instead.
template <class... P>
inline void assert_finite([[maybe_unused]] const P&... p) noexcept {
  assert((finite(p) && ...) &&
         "sweepcircle: predicate called with a NaN or infinite coordinate (outside its contract)");
}

}  // namespace detail

/// Lexicographic order on (x, then y); exact, it compares doubles.
constexpr bool lexicographically_less(const Point2& a, const Point2& b) noexcept {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

}  // namespace sweepcircle
