// sweepcircle: ExactKernel<Number>, every predicate evaluated exactly in a Boost.Multiprecision
// number type. Slow; it is the oracle of the tests and the big-number stage of AdaptiveKernel.
//
// Number may be a rational type (mpq_rational, cpp_rational: each double converted exactly) or
// an integer type (mpz_int, cpp_int: the doubles of one call scaled to integers by a common
// power of two, see exact_values).
#pragma once

#include <array>

#include "exact_number.h"
#include "predicates/formulas.h"
#include "types.h"

namespace sweepcircle {

template <class Number = DefaultExactRational>
struct ExactKernel {
  using number_type = Number;
  static constexpr const char* name = "exact";

  static Sign orient2d(const Point2& a, const Point2& b, const Point2& c) {
    const auto v = detail::exact_values<Number, 6>({a.x, a.y, b.x, b.y, c.x, c.y});
    return sign(formula::orient2d(v[0], v[1], v[2], v[3], v[4], v[5]));
  }
  static Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
    const auto v = detail::exact_values<Number, 8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
    return sign(formula::incircle(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]));
  }
  static Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    const auto v = detail::exact_values<Number, 12>(
        {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
    return sign(formula::orient3d(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9],
                                  v[10], v[11]));
  }
  static Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                       const Point3& e) {
    const auto v = detail::exact_values<Number, 15>(
        {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z, e.x, e.y, e.z});
    return sign(formula::insphere(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9],
                                  v[10], v[11], v[12], v[13], v[14]));
  }
  static Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) {
    const auto v = detail::exact_values<Number, 6>({o.x, o.y, p.x, p.y, q.x, q.y});
    return sign(formula::compare_distance(v[0], v[1], v[2], v[3], v[4], v[5]));
  }

 private:
  template <class Expression>
  static Sign sign(const Expression& e) {
    const Number value(e);
    return static_cast<Sign>(detail::exact_sign(value));
  }
};

}  // namespace sweepcircle
