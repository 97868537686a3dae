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
// Optional: a kernel may also offer staged overloads k.orient2d(a, b, c, AdaptiveStage&) etc.
// (AdaptiveKernel does) that report which stage settled the call; Counting<K> detects them and
// counts per stage (counting_kernel.h). Algorithms never need them.
//
// The triangulation needs exactly the three planar predicates (is_planar_kernel_v). Everything
// else it computes -- squared distances, pseudo-angles, hash buckets -- is a floating-point hint
// that only ranks or proposes; every decision goes through these predicates. A kernel that is
// exact (AdaptiveKernel, ExactKernel, CgalKernel with an exact-predicates kernel) makes every
// decision exact; FloatKernel does not, and exists to show the difference.
#pragma once

#include <type_traits>
#include <utility>

#include "types.h"

namespace sweepcircle {
namespace detail {

template <class K, class = void>
struct has_planar_predicates : std::false_type {};

template <class K>
struct has_planar_predicates<
    K, std::void_t<decltype(static_cast<Sign>(std::declval<const K&>().orient2d(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>()))),
                   decltype(static_cast<Sign>(std::declval<const K&>().incircle(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>(), std::declval<const Point2&>()))),
                   decltype(static_cast<Sign>(std::declval<const K&>().compare_distance(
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

/// K provides what a planar algorithm (the triangulation) needs.
template <class K>
inline constexpr bool is_planar_kernel_v =
    detail::has_planar_predicates<K>::value && std::is_default_constructible_v<K> &&
    std::is_copy_constructible_v<K>;

/// K provides every predicate of the library.
template <class K>
inline constexpr bool is_kernel_v = is_planar_kernel_v<K> && detail::has_spatial_predicates<K>::value;

}  // namespace sweepcircle
