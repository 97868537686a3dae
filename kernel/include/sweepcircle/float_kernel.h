// SPDX-License-Identifier: MIT
// sweepcircle: FloatKernel, the plain double determinants with no filter.
//
// The non-robust baseline: fast, and wrong on nearly degenerate input (its signs can be wrong,
// or zero where the exact value is not). Kept to show what robustness costs and what goes wrong
// without it; never the default.
#pragma once

#include "predicates/formulas.h"
#include "types.h"

namespace sweepcircle {

struct FloatKernel {
  static constexpr const char* name = "float";
  static constexpr bool is_exact = false;  // the point of it

  static Sign orient2d(const Point2& a, const Point2& b, const Point2& c) noexcept {
    return sign_of(formula::orient2d(a.x, a.y, b.x, b.y, c.x, c.y));
  }
  static Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) noexcept {
    return sign_of(formula::incircle(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y));
  }
  static Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) noexcept {
    return sign_of(
        formula::orient3d(a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z));
  }
  static Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                       const Point3& e) noexcept {
    return sign_of(formula::insphere(a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z,
                                     e.x, e.y, e.z));
  }
  static Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) noexcept {
    return sign_of(formula::compare_distance(o.x, o.y, p.x, p.y, q.x, q.y));
  }
};

}  // namespace sweepcircle
