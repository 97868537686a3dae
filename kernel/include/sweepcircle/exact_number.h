// sweepcircle: the exact number types, chosen in one place, and exact conversion from double.
//
// With GMP (SWEEPCIRCLE_HAVE_GMP=1, set by the CMake target when libgmp is found) the defaults are
// Boost.Multiprecision's GMP backends; without it, Boost's own cpp_int / cpp_rational.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <boost/multiprecision/cpp_int.hpp>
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

namespace detail {

/// A finite double as mantissa * 2^exponent with an integer mantissa of at most 53 bits.
struct DecomposedDouble {
  std::int64_t mantissa;
  int exponent;
};

inline DecomposedDouble decompose(double v) noexcept {
  if (v == 0) return {0, 0};
  int e = 0;
  const double m = std::frexp(v, &e);  // v = m * 2^e, 0.5 <= |m| < 1, exact
  // m * 2^53 is an integer (exact scaling by a power of two).
  return {static_cast<std::int64_t>(std::ldexp(m, 53)), e - 53};
}

template <class Number>
constexpr bool is_integer_number() {
  return boost::multiprecision::number_category<Number>::value ==
         boost::multiprecision::number_kind_integer;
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
template <class Number, std::size_t N>
std::array<Number, N> exact_values(const std::array<double, N>& values) {
  std::array<Number, N> out;
  if constexpr (is_integer_number<Number>()) {
    std::array<DecomposedDouble, N> parts;
    int emin = std::numeric_limits<int>::max();
    for (std::size_t i = 0; i < N; ++i) {
      parts[i] = decompose(values[i]);
      if (parts[i].mantissa != 0 && parts[i].exponent < emin) emin = parts[i].exponent;
    }
    for (std::size_t i = 0; i < N; ++i) {
      out[i] = Number(parts[i].mantissa);
      if (parts[i].mantissa != 0) out[i] <<= (parts[i].exponent - emin);
    }
  } else {
    for (std::size_t i = 0; i < N; ++i) out[i] = exact_rational<Number>(values[i]);
  }
  return out;
}

template <class Number>
int exact_sign(const Number& v) {
  return v.sign();
}

}  // namespace detail
}  // namespace sweepcircle
