// SPDX-License-Identifier: MIT
// sweepcircle: AdaptiveKernel, the default: exact signs at nearly the cost of a double determinant.
//
// Each predicate runs Shewchuk's ladder (1997):
//   stage A  the determinant in double with a proven error bound (error_bounds.h), derived from
//            the predicate's one tree in formulas.h (predicates/stage_a.h); returns when the
//            sign is certain -- nearly every call on ordinary input; inline;
//   stage B+ out of line (predicates/adaptive_stages.h): fixed-width integers when the call's
//            coordinates share a short common grid (integer_stage.h), floating-point
//            expansions B to D for inputs in the safe exponent range (expansion_stages.h), and
//            wide fixed-width integers (ExactKernel<>, no heap) for inputs whose intermediate
//            values could overflow or underflow; each of them formulas.h's tree on its own
//            number type.
// The result is the exact sign for every finite double input. NaN and infinite coordinates are
// outside the contract: debug builds (NDEBUG not defined) stop at an assertion at every entry
// point; release builds return an unspecified sign, with no undefined behaviour. The
// triangulation's entry points, which take user data, reject them with InvalidInputError.
//
// Every predicate also has a staged overload, e.g. orient2d(a, b, c, stage), that reports in
// `stage` which rung settled the call (Counting uses it). Both overloads share one body; in the
// plain one the reporting is a null pointer test that the compiler removes.
#pragma once

#include "predicates/adaptive_stages.h"
#include "predicates/stage_a.h"
#include "types.h"

namespace sweepcircle {

struct AdaptiveKernel {
  static constexpr const char* name = "adaptive";
  static constexpr bool is_exact = true;

  static Sign orient2d(const Point2& a, const Point2& b, const Point2& c) noexcept {
    return orient2d_impl(a, b, c, nullptr);
  }
  static Sign orient2d(const Point2& a, const Point2& b, const Point2& c,
                       AdaptiveStage& stage) noexcept {
    return orient2d_impl(a, b, c, &stage);
  }
  static Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) noexcept {
    return incircle_impl(a, b, c, d, nullptr);
  }
  static Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                       AdaptiveStage& stage) noexcept {
    return incircle_impl(a, b, c, d, &stage);
  }
  static Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) noexcept {
    return orient3d_impl(a, b, c, d, nullptr);
  }
  static Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                       AdaptiveStage& stage) noexcept {
    return orient3d_impl(a, b, c, d, &stage);
  }
  static Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                       const Point3& e) noexcept {
    return insphere_impl(a, b, c, d, e, nullptr);
  }
  static Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                       const Point3& e, AdaptiveStage& stage) noexcept {
    return insphere_impl(a, b, c, d, e, &stage);
  }
  static Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) noexcept {
    return compare_distance_impl(o, p, q, nullptr);
  }
  static Sign compare_distance(const Point2& o, const Point2& p, const Point2& q,
                               AdaptiveStage& stage) noexcept {
    return compare_distance_impl(o, p, q, &stage);
  }

 private:
  static Sign filtered(const detail::Filter& f, AdaptiveStage* stage) noexcept {
    detail::report(stage, AdaptiveStage::filter);
    return f.det > 0 ? Sign::positive : Sign::negative;
  }

  static Sign orient2d_impl(const Point2& a, const Point2& b, const Point2& c,
                            AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c);
    const detail::Filter f = detail::orient2d_filter(a, b, c);
    if (f.certain()) return filtered(f, stage);
    return detail::orient2d_adapt(a, b, c, f.permanent, stage);
  }

  static Sign incircle_impl(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                            AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c, d);
    const detail::Filter f = detail::incircle_filter(a, b, c, d);
    if (f.certain()) return filtered(f, stage);
    return detail::incircle_adapt(a, b, c, d, f.permanent, stage);
  }

  static Sign orient3d_impl(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                            AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c, d);
    const detail::Filter f = detail::orient3d_filter(a, b, c, d);
    if (f.certain()) return filtered(f, stage);
    return detail::orient3d_adapt(a, b, c, d, f.permanent, stage);
  }

  static Sign insphere_impl(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                            const Point3& e, AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c, d, e);
    const detail::Filter f = detail::insphere_filter(a, b, c, d, e);
    if (f.certain()) return filtered(f, stage);
    return detail::insphere_adapt(a, b, c, d, e, stage);
  }

  static Sign compare_distance_impl(const Point2& o, const Point2& p, const Point2& q,
                                    AdaptiveStage* stage) noexcept {
    detail::assert_finite(o, p, q);
    const detail::Filter f = detail::compare_distance_filter(o, p, q);
    if (f.certain()) return filtered(f, stage);
    return detail::compare_distance_adapt(o, p, q, stage);
  }
};

}  // namespace sweepcircle
