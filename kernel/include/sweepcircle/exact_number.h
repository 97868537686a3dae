// SPDX-License-Identifier: MIT
// sweepcircle: the exact number types, chosen in one place, and exact conversion from double.
//
// The default exact evaluation (ExactKernel<>, and AdaptiveKernel's last stage) needs no big
// numbers at all: every finite double is an integer times a power of two, so the doubles of one
// call, scaled by the smallest power of two among them, are integers below 2^scaled_bits, and a
// predicate's determinant is evaluated exactly in a signed integer of fixed width sized for its
// degree (exact_integer below, a FixedInteger). No heap, no gcds, no exceptions: a bounded time
// on every input.
//
// Rationals (mpq_rational, cpp_rational) and arbitrary-size integers (mpz_int, cpp_int) remain
// available as ExactKernel<Number> for users who ask for them (the tests use mpq_rational as an
// independent oracle). With GMP (SWEEPCIRCLE_HAVE_GMP=1, set by the CMake target when libgmp is
// found) the Default* names below are Boost.Multiprecision's GMP backends; without it, Boost's
// own cpp_int / cpp_rational.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include <boost/multiprecision/cpp_int.hpp>

#include "fixed_integer.h"
#ifndef SWEEPCIRCLE_HAVE_GMP
#define SWEEPCIRCLE_HAVE_GMP 0
#endif
#if SWEEPCIRCLE_HAVE_GMP
#include <boost/multiprecision/gmp.hpp>
#endif

namespace sweepcircle {

#if SWEEPCIRCLE_HAVE_GMP
using DefaultExactRational = boost::multiprecision::mpq_rational;
using DefaultExactInteger = boost::multiprecision::mpz_int;
#else
using DefaultExactRational = boost::multiprecision::cpp_rational;
using DefaultExactInteger = boost::multiprecision::cpp_int;
#endif

/// Number with its operators returning numbers, not expression templates: formulas.h's trees
/// keep every node as the type its operation returns (formulas.h, top).
template <class Number>
struct without_expression_templates {
  using type = Number;
};
template <class Backend, boost::multiprecision::expression_template_option Option>
struct without_expression_templates<boost::multiprecision::number<Backend, Option>> {
  using type = boost::multiprecision::number<Backend, boost::multiprecision::et_off>;
};
template <class Number>
using without_expression_templates_t = typename without_expression_templates<Number>::type;

/// ExactKernel's default Number: each predicate in the fixed-width integer exact_integer sized
/// for it (no allocation; noexcept).
struct FixedWidthIntegers {};

namespace detail {

/// A double as mantissa * 2^exponent, read from its bits: mantissa < 2^53 without trailing zero
/// bits (odd, or 0 for zero), so the exponent is the lowest bit's. Infinities and NaNs, outside
/// every predicate's contract, read as the finite pattern of their bits (below 2^1025), which
/// keeps everything downstream defined.
struct DecomposedDouble {
  std::int64_t mantissa;
  int exponent;
};

inline DecomposedDouble decompose(double v) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const int field = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t m = (bits & 0x000fffffffffffffULL) | (static_cast<std::uint64_t>(field != 0) << 52);
  if (m == 0) return {0, 0};
  int exponent = (field != 0 ? field : 1) - 1075;  // subnormals share the smallest normal's grid
  const int tz = __builtin_ctzll(m);
  m >>= tz;
  exponent += tz;
  const auto magnitude = static_cast<std::int64_t>(m);
  return {(bits >> 63) ? -magnitude : magnitude, exponent};
}

/// Lowest and highest exponent of the decomposition: the smallest subnormal's bit, and the top
/// of the largest bit pattern (field 2047, read as a number: below 2^(2047 - 1075 + 53)).
inline constexpr int lowest_exponent = 1 - 1075;
inline constexpr int exponent_top = 2047 - 1075 + 53;
/// Every scaled value |v| 2^-emin is an integer below 2^scaled_bits.
inline constexpr int scaled_bits = exponent_top - lowest_exponent;

constexpr int ceil_log2(int n) { return n <= 1 ? 0 : 1 + ceil_log2((n + 1) / 2); }

}  // namespace detail

/// A signed integer wide enough to evaluate exactly, on scaled doubles, a polynomial of degree
/// `Degree` in the differences of its arguments whose expanded form has `Terms` monomials
/// (counted with multiplicity, each with coefficient +-1). Each difference is below
/// 2^(scaled_bits + 1), each monomial below 2^(Degree (scaled_bits + 1)), and every intermediate
/// value of the formula (a sub-polynomial with no more monomials) below 2^exact_integer_bits.
/// One limb more than those bits: a product's operands may use one limb more than its value.
template <int Degree, int Terms>
inline constexpr int exact_integer_bits = Degree * (detail::scaled_bits + 1) + detail::ceil_log2(Terms);

template <int Degree, int Terms>
using exact_integer = FixedInteger<(exact_integer_bits<Degree, Terms> + 63) / 64 + 1>;

namespace detail {

template <class Number>
struct is_fixed_integer : std::false_type {};
template <int Limbs>
struct is_fixed_integer<FixedInteger<Limbs>> : std::true_type {};

template <class Number>
constexpr bool is_integer_number() {
  if constexpr (is_fixed_integer<Number>::value) {
    return true;
  } else {
    return boost::multiprecision::number_category<Number>::value ==
           boost::multiprecision::number_kind_integer;
  }
}

/// Exact value of a double in a rational Number type.
template <class Number>
Number exact_rational(double v) {
  using Integer = typename boost::multiprecision::component_type<Number>::type;
  const DecomposedDouble d = decompose(v);
  Integer numerator(d.mantissa);
  if (d.exponent >= 0) return Number(numerator << d.exponent);
  Integer denominator(1);
  denominator <<= -d.exponent;
  return Number(numerator, denominator);
}

/// The doubles of one predicate call as exact Numbers. For an integer Number every value is
/// scaled by the same power of two (2^-emin, emin the smallest exponent among them), which
/// multiplies a homogeneous determinant by a positive factor and so keeps its sign.
/// With `scale`, an integer Number's exponent emin is stored there (0 when every value is 0):
/// value i is out[i] 2^emin.
template <class Number, std::size_t N>
std::array<Number, N> exact_values(const std::array<double, N>& values, int* scale = nullptr) {
  std::array<Number, N> out;
  if constexpr (is_integer_number<Number>()) {
    std::array<DecomposedDouble, N> parts;
    int emin = std::numeric_limits<int>::max();
    for (std::size_t i = 0; i < N; ++i) {
      parts[i] = decompose(values[i]);
      if (parts[i].mantissa != 0 && parts[i].exponent < emin) emin = parts[i].exponent;
    }
    if (scale != nullptr) *scale = emin == std::numeric_limits<int>::max() ? 0 : emin;
    for (std::size_t i = 0; i < N; ++i) {
      const auto shift = static_cast<unsigned>(parts[i].mantissa != 0 ? parts[i].exponent - emin : 0);
      if constexpr (is_fixed_integer<Number>::value) {
        out[i] = Number(parts[i].mantissa, shift);
      } else {
        out[i] = Number(parts[i].mantissa);
        out[i] <<= shift;
      }
    }
  } else {
    for (std::size_t i = 0; i < N; ++i) out[i] = exact_rational<Number>(values[i]);
  }
  return out;
}

/// The nearest double to n 2^k / d (d != 0; ties to the lower double), for an integer type with
/// Boost.Multiprecision's interface (cpp_int, mpz_int), with integer arithmetic only: one
/// division gives the quotient in units of the result's ulp and the remainder, which decides the
/// rounding. A zero result has the sign of n / d. The quotient must lie within the finite doubles
/// (as a point between finite points does).
template <class Integer>
double nearest_double(Integer n, Integer d, int k) {
  if (d < 0) n = -n, d = -d;
  if (n == 0) return 0.0;
  const bool negative = n < 0;
  if (negative) n = -n;
  // V = n 2^k / d lies in [2^e, 2^(e + 2)) for e = msb(n) - msb(d) + k - 1: the ulp of the
  // result is 2^u0 when floor(log2 V) = e (2^-1074 among the subnormals), twice that otherwise.
  const int e = static_cast<int>(boost::multiprecision::msb(n)) - static_cast<int>(boost::multiprecision::msb(d)) + k - 1;
  const int u0 = std::max(e - 52, -1074);
  const int shift = k - u0;
  if (shift >= 0) n <<= static_cast<unsigned>(shift);
  else d <<= static_cast<unsigned>(-shift);
  Integer q, r;  // V / 2^u0 = q + r / d, q < 2^54 (below 2^53 among the subnormals)
  boost::multiprecision::divide_qr(n, d, q, r);
  std::uint64_t units = q.template convert_to<std::uint64_t>();
  int u = u0;
  int rest;  // what is left beyond `units`, against half an ulp: -1 less, 0 exactly, 1 more
  if (units >> 53 != 0) {  // floor(log2 V) = e + 1: drop a bit, the ulp doubles
    rest = (units & 1) == 0 ? -1 : (r == 0 ? 0 : 1);
    units >>= 1;
    ++u;
  } else {
    const Integer twice = r << 1u;
    rest = twice < d ? -1 : (twice == d ? 0 : 1);
  }
  if (rest > 0 || (rest == 0 && negative)) ++units;  // a tie goes to the lower double
  const double magnitude = std::ldexp(static_cast<double>(units), u);  // exact: units <= 2^53
  return negative ? -magnitude : magnitude;
}

template <class Number>
int exact_sign(const Number& v) {
  return v.sign();
}

}  // namespace detail
}  // namespace sweepcircle
