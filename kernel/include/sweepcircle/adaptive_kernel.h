// SPDX-License-Identifier: MIT
// sweepcircle: AdaptiveKernel, the default: exact signs at nearly the cost of a double determinant.
//
// Each predicate runs Shewchuk's ladder (1997):
//   stage A  the determinant in double with a proven error bound (error_bounds.h); returns when
//            the sign is certain -- nearly every call on ordinary input; inline;
//   stage B+ out of line (predicates/adaptive_stages.h): floating-point expansions for inputs in
//            the safe exponent range, and wide fixed-width integers (ExactKernel<>, no heap) for
//            inputs whose intermediate values could overflow or underflow.
// The result is the exact sign for every finite double input. NaN and infinite coordinates are
// outside the contract: debug builds (NDEBUG not defined) stop at an assertion at every entry
// point; release builds return an unspecified sign, with no undefined behaviour. The
// triangulation's entry points, which take user data, reject them with InvalidInputError.
//
// Every predicate also has a staged overload, e.g. orient2d(a, b, c, stage), that reports in
// `stage` which rung settled the call (Counting uses it). Both overloads share one body; in the
// plain one the reporting is a null pointer test that the compiler removes.
#pragma once

#include <cassert>
#include <cmath>

#include "error_bounds.h"
#include "predicates/adaptive_stages.h"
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
  static Sign filtered(double det, double bound, AdaptiveStage* stage) noexcept {
    detail::report(stage, AdaptiveStage::filter);
    return det > bound ? Sign::positive : Sign::negative;
  }

  static Sign orient2d_impl(const Point2& a, const Point2& b, const Point2& c,
                            AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c);
    const double detleft = (a.x - c.x) * (b.y - c.y);
    const double detright = (a.y - c.y) * (b.x - c.x);
    const double det = detleft - detright;
    const double bound = error_bounds::orient2d_a * (std::fabs(detleft) + std::fabs(detright)) +
                         error_bounds::underflow_unit;
    if (std::fabs(det) > bound) return filtered(det, bound, stage);
    return detail::orient2d_adapt(a, b, c, stage);
  }

  static Sign incircle_impl(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                            AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c, d);
    const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
    const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
    const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    const double cdxady = cdx * ady, adxcdy = adx * cdy;
    const double adxbdy = adx * bdy, bdxady = bdx * ady;
    const double alift = adx * adx + ady * ady;
    const double blift = bdx * bdx + bdy * bdy;
    const double clift = cdx * cdx + cdy * cdy;
    const double det =
        alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                             (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                             (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
    // An underflowed minor is multiplied by a lift, an underflowed lift by a minor bounded by the
    // lifts' sum: the allowance scales with (1 + sum of lifts).
    const double bound = error_bounds::incircle_a * permanent +
                         error_bounds::underflow_unit * (1.0 + alift + blift + clift);
    if (std::fabs(det) > bound) return filtered(det, bound, stage);
    return detail::incircle_adapt(a, b, c, d, stage);
  }

  static Sign orient3d_impl(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                            AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c, d);
    const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
    const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
    const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
    const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    const double cdxady = cdx * ady, adxcdy = adx * cdy;
    const double adxbdy = adx * bdy, bdxady = bdx * ady;
    const double det =
        adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    const double az = std::fabs(adz), bz = std::fabs(bdz), cz = std::fabs(cdz);
    const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * az +
                             (std::fabs(cdxady) + std::fabs(adxcdy)) * bz +
                             (std::fabs(adxbdy) + std::fabs(bdxady)) * cz;
    const double bound = error_bounds::orient3d_a * permanent +
                         error_bounds::underflow_unit * (1.0 + az + bz + cz);
    if (std::fabs(det) > bound) return filtered(det, bound, stage);
    return detail::orient3d_adapt(a, b, c, d, stage);
  }

  static Sign insphere_impl(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                            const Point3& e, AdaptiveStage* stage) noexcept {
    detail::assert_finite(a, b, c, d, e);
    return detail::insphere_filtered(a, b, c, d, e, stage);
  }

  static Sign compare_distance_impl(const Point2& o, const Point2& p, const Point2& q,
                                    AdaptiveStage* stage) noexcept {
    detail::assert_finite(o, p, q);
    const double pox = p.x - o.x, poy = p.y - o.y, qox = q.x - o.x, qoy = q.y - o.y;
    const double s1 = pox * pox + poy * poy;
    const double s2 = qox * qox + qoy * qoy;
    const double det = s1 - s2;
    const double bound =
        error_bounds::compare_distance_a * (s1 + s2) + error_bounds::underflow_unit;
    if (std::fabs(det) > bound) return filtered(det, bound, stage);
    return detail::compare_distance_adapt(o, p, q, stage);
  }
};

}  // namespace sweepcircle
