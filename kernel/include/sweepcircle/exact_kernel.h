// SPDX-License-Identifier: MIT
// sweepcircle: ExactKernel<Number>, every predicate evaluated exactly in one number type. It is
// the big-number stage of AdaptiveKernel and, with a rational Number, an oracle for tests.
//
// Number is one of
//  - FixedWidthIntegers (the default): the doubles of one call scaled to integers by a common
//    power of two (exact_values), the determinant in the fixed-width exact_integer sized for the
//    predicate's degree (exact_number.h). Allocation-free and noexcept, a bounded time on every
//    finite input: about 1-20 us in the worst exponent mixes (bench/results/kernel.md);
//  - an integer type (mpz_int, cpp_int): the same scaling, in arbitrary-size integers;
//  - a rational type (mpq_rational, cpp_rational): each double converted exactly; slow on
//    extreme exponents (gcds of thousand-bit numbers), an independent oracle for the tests.
// Only the FixedWidthIntegers predicates are noexcept: the others allocate. Coordinates must be
// finite (a debug assertion, as in AdaptiveKernel).
#pragma once

#include <array>
#include <type_traits>

#include "exact_number.h"
#include "predicates/formulas.h"
#include "types.h"

namespace sweepcircle {

template <class Number = FixedWidthIntegers>
struct ExactKernel {
  using number_type = Number;
  static constexpr const char* name = "exact";
  static constexpr bool is_exact = true;

 private:
  static constexpr bool fixed = std::is_same_v<Number, FixedWidthIntegers>;
  // The number type of a predicate of this degree whose expanded determinant has Terms monomials
  // (formulas.h: orient2d 2, compare_distance 4, orient3d 6, incircle 12, insphere 72).
  template <int Degree, int Terms>
  using number_for =
      std::conditional_t<fixed, exact_integer<Degree, Terms>, without_expression_templates_t<Number>>;

 public:
  static Sign orient2d(const Point2& a, const Point2& b, const Point2& c) noexcept(fixed) {
    detail::assert_finite(a, b, c);
    using N = number_for<2, 2>;
    const auto v = detail::exact_values<N, 6>({a.x, a.y, b.x, b.y, c.x, c.y});
    return sign<N>(formula::orient2d(v[0], v[1], v[2], v[3], v[4], v[5]));
  }
  static Sign incircle(const Point2& a, const Point2& b, const Point2& c,
                       const Point2& d) noexcept(fixed) {
    detail::assert_finite(a, b, c, d);
    using N = number_for<4, 12>;
    const auto v = detail::exact_values<N, 8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
    return sign<N>(formula::incircle(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]));
  }
  static Sign orient3d(const Point3& a, const Point3& b, const Point3& c,
                       const Point3& d) noexcept(fixed) {
    detail::assert_finite(a, b, c, d);
    using N = number_for<3, 6>;
    const auto v = detail::exact_values<N, 12>(
        {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
    return sign<N>(formula::orient3d(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9],
                                     v[10], v[11]));
  }
  static Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                       const Point3& e) noexcept(fixed) {
    detail::assert_finite(a, b, c, d, e);
    using N = number_for<5, 72>;
    const auto v = detail::exact_values<N, 15>(
        {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z, e.x, e.y, e.z});
    return sign<N>(formula::insphere(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9],
                                     v[10], v[11], v[12], v[13], v[14]));
  }
  static Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) noexcept(fixed) {
    detail::assert_finite(o, p, q);
    using N = number_for<2, 4>;
    const auto v = detail::exact_values<N, 6>({o.x, o.y, p.x, p.y, q.x, q.y});
    return sign<N>(formula::compare_distance(v[0], v[1], v[2], v[3], v[4], v[5]));
  }

 private:
  template <class N, class Expression>
  static Sign sign(const Expression& e) {
    const N value(e);
    return static_cast<Sign>(detail::exact_sign(value));
  }
};

}  // namespace sweepcircle
