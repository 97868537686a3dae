// SPDX-License-Identifier: MIT
// sweepcircle: the Kernel concept -- what an algorithm may ask of a kernel.
//
// A Kernel is a default-constructible, copyable class K. With `k` an object of type K (the
// predicates may be static or const member functions; a kernel with state, such as Counting,
// uses members) and a, b, c, d, e points:
//
//   K::name                          const char*, a short name for reports ("adaptive", ...)
//   k.orient2d(a, b, c)   -> Sign    Point2; > 0 when a, b, c turn counter-clockwise
//   k.incircle(a, b, c, d) -> Sign   Point2; > 0 when d is inside the circle through
//                                    counter-clockwise a, b, c
//   k.compare_distance(o, p, q) -> Sign  Point2; sign(|p-o|^2 - |q-o|^2)
//   k.orient3d(a, b, c, d) -> Sign   Point3; required only of a full (3D) kernel
//   k.insphere(a, b, c, d, e) -> Sign Point3; required only of a full (3D) kernel
//
//   K::is_exact                      static constexpr bool: true when every sign is exact
//                                    (optional; absent means inexact, see is_exact_kernel)
//
// Optional: a kernel may also offer staged overloads k.orient2d(a, b, c, AdaptiveStage&) etc.
// (AdaptiveKernel does) that report which stage settled the call; Counting<K> detects them and
// counts per stage (counting_kernel.h). Algorithms never need them.
//
// The triangulations (triangulate, triangulate_constrained, refine) need exactly orient2d and
// incircle (is_triangulation_kernel_v; tests/triangulation/kernel_archetype_test.cpp proves it
// with a kernel that has nothing else). Everything else they compute -- squared distances,
// pseudo-angles, hash buckets -- is a floating-point hint that only ranks or proposes; every
// decision goes through these predicates. A kernel that is exact (AdaptiveKernel, ExactKernel,
// CgalKernel over a kernel with exact predicates) says so (K::is_exact) and makes every decision
// exact; any other is treated as inexact (the algorithms bound their work and report
// contradictions instead of trusting it), FloatKernel among them, which exists to show the
// difference.
#pragma once

#include <type_traits>
#include <utility>

#include "types.h"

namespace sweepcircle {
namespace detail {

template <class K, class = void>
struct has_triangulation_predicates : std::false_type {};

template <class K>
struct has_triangulation_predicates<
    K, std::void_t<decltype(static_cast<Sign>(std::declval<const K&>().orient2d(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>()))),
                   decltype(static_cast<Sign>(std::declval<const K&>().incircle(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>(), std::declval<const Point2&>())))>> : std::true_type {};

/// What a planar kernel has beyond the triangulation's two predicates.
template <class K, class = void>
struct has_distance_and_name : std::false_type {};

template <class K>
struct has_distance_and_name<
    K, std::void_t<decltype(static_cast<Sign>(std::declval<const K&>().compare_distance(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>()))),
                   decltype(static_cast<const char*>(K::name))>> : std::true_type {};

template <class K, class = void>
struct has_spatial_predicates : std::false_type {};

template <class K>
struct has_spatial_predicates<
    K, std::void_t<decltype(static_cast<Sign>(std::declval<const K&>().orient3d(
                       std::declval<const Point3&>(), std::declval<const Point3&>(),
                       std::declval<const Point3&>(), std::declval<const Point3&>()))),
                   decltype(static_cast<Sign>(std::declval<const K&>().insphere(
                       std::declval<const Point3&>(), std::declval<const Point3&>(),
                       std::declval<const Point3&>(), std::declval<const Point3&>(),
                       std::declval<const Point3&>())))>> : std::true_type {};

}  // namespace detail

/// Whether K's predicates are exact: true when K declares `static constexpr bool is_exact =
/// true;`, false otherwise (absent or false). Specialise it (is_exact_kernel<MyKernel> :
/// std::true_type) for an exact kernel you cannot edit. Decides whether an algorithm may trust
/// every sign: with an inexact kernel, triangulate() bounds its work and throws
/// std::runtime_error rather than loop when the kernel's answers contradict each other.
template <class K, class = void>
struct is_exact_kernel : std::false_type {};
template <class K>
struct is_exact_kernel<K, std::enable_if_t<K::is_exact>> : std::true_type {};
template <class K>
inline constexpr bool is_exact_kernel_v = is_exact_kernel<K>::value;

/// K provides what the triangulations need: orient2d and incircle (and default construction).
template <class K>
inline constexpr bool is_triangulation_kernel_v = detail::has_triangulation_predicates<K>::value &&
                                                  std::is_default_constructible_v<K> &&
                                                  std::is_copy_constructible_v<K>;

/// K provides the three planar predicates and a name (every planar kernel of the library).
template <class K>
inline constexpr bool is_planar_kernel_v = is_triangulation_kernel_v<K> && detail::has_distance_and_name<K>::value;

/// K provides every predicate of the library.
template <class K>
inline constexpr bool is_kernel_v = is_planar_kernel_v<K> && detail::has_spatial_predicates<K>::value;

}  // namespace sweepcircle
