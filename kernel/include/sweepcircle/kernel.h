// SPDX-License-Identifier: MIT
// sweepcircle: the geometry kernel. Umbrella header.
//
//   Sign, Point2, Point3                 types.h
//   the Kernel concept                   kernel_concept.h
//   AdaptiveKernel (default, exact)      adaptive_kernel.h
//   ExactKernel<Number> (oracle)         exact_kernel.h
//   FloatKernel (non-robust baseline)    float_kernel.h
//   Counting<K> (call and stage counts)  counting_kernel.h
//   expansion arithmetic                 expansion.h (two_sum, two_product, expansions)
//   each predicate's one description     predicates/formulas.h (the trees every stage evaluates)
//   the stages                           predicates/stage_a.h, integer_stage.h,
//                                        expansion_stages.h, adaptive_stages.h (the ladder)
//   CgalKernel<K> (needs CGAL)           cgal_kernel.h, include it yourself
//
// The free functions below are exact for every finite double input. NaN or infinite coordinates
// are outside the contract: debug builds (NDEBUG not defined) stop at an assertion, release
// builds return an unspecified sign (no undefined behaviour). Check user data first, as
// triangulate() does (it throws InvalidInputError naming the point).
#pragma once

#include "adaptive_kernel.h"
#include "counting_kernel.h"
#include "exact_kernel.h"
#include "float_kernel.h"
#include "kernel_concept.h"
#include "types.h"

namespace sweepcircle {

/// > 0 when a, b, c turn counter-clockwise, < 0 clockwise, 0 collinear. Exact.
inline Sign orient2d(const Point2& a, const Point2& b, const Point2& c) noexcept {
  return AdaptiveKernel::orient2d(a, b, c);
}
/// > 0 when d is inside the circle through counter-clockwise a, b, c; 0 on it. Exact.
inline Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) noexcept {
  return AdaptiveKernel::incircle(a, b, c, d);
}
/// > 0 when d lies below the plane through a, b, c (which appear counter-clockwise from above).
inline Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) noexcept {
  return AdaptiveKernel::orient3d(a, b, c, d);
}
/// > 0 when e is inside the sphere through a, b, c, d, given orient3d(a, b, c, d) > 0. Exact.
inline Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                     const Point3& e) noexcept {
  return AdaptiveKernel::insphere(a, b, c, d, e);
}
/// sign(|p - o|^2 - |q - o|^2): positive when p is farther from o than q. Exact.
inline Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) noexcept {
  return AdaptiveKernel::compare_distance(o, p, q);
}

static_assert(is_kernel_v<AdaptiveKernel>, "AdaptiveKernel must model the Kernel concept");
static_assert(is_kernel_v<FloatKernel>, "FloatKernel must model the Kernel concept");
static_assert(is_kernel_v<ExactKernel<>>, "ExactKernel must model the Kernel concept");

}  // namespace sweepcircle
