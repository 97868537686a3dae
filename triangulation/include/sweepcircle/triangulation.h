// SPDX-License-Identifier: MIT
// sweepcircle: the Delaunay triangulation. Umbrella header.
//
//   triangulate<Kernel>(points, n[, options][, kernel])   detail/delaunay.h (the driver),
//                                                         detail/sweep_circle.h (the sweep),
//                                                         detail/incremental.h (the fallback)
//   Options, Stats, Triangulation, InvalidInputError        triangulation_types.h
//   verify(points, n, triangulation)                        verify.h (the exact verifier)
//
// The result is the Delaunay triangulation of the distinct input points, exact for every finite
// double input when the kernel is exact (the default AdaptiveKernel, ExactKernel, CgalKernel
// over Epick or Epeck); with Options::canonical (the default) cocircular ties are broken by a
// symbolic perturbation that depends on coordinates only, so every input order gives the same
// triangles, the same as CGAL's Delaunay_triangulation_2.
//
// Defined results for every input:
//  * NaN or infinite coordinate: InvalidInputError naming the first such index; more than
//    715,827,882 points (the 32-bit half-edge ids): InvalidInputError with index() == n.
//  * Exact duplicates are merged: vertex_of[i] is the smallest index with the same coordinates,
//    and triangles and hull use only such indices.
//  * Fewer than three distinct points, or all collinear: no triangles; hull holds the distinct
//    points in lexicographic (x, then y) order, which is their order along the line.
//  * Otherwise: triangles counter-clockwise, halfedges with Triangulation::none on the hull, hull
//    counter-clockwise with every point on a hull edge as a vertex.
//  * With an inexact kernel (FloatKernel; see is_exact_kernel) the work is bounded and
//    std::runtime_error is thrown when the kernel's answers contradict each other.
#pragma once

#include <cstddef>
#include <type_traits>

#include <sweepcircle/kernel.h>

#include "detail/delaunay.h"
#include "triangulation_types.h"
#include "verify.h"

namespace sweepcircle {

/// Triangulates points[0..n) with `kernel` (whose state, e.g. Counting's counts, is kept).
template <class Kernel>
Triangulation triangulate(const Point2* points, std::size_t n, const Options& options, Kernel& kernel) {
  static_assert(is_triangulation_kernel_v<Kernel>,
                "triangulate: Kernel must provide orient2d and incircle (see kernel_concept.h)");
  if (options.collect_stats)
    return detail::Delaunay<Kernel, true>(points, n, options, kernel).run();
  return detail::Delaunay<Kernel, false>(points, n, options, kernel).run();
}

namespace detail {
template <class K>
struct is_counting : std::false_type {};
template <class K>
struct is_counting<Counting<K>> : std::true_type {};
}  // namespace detail

/// Triangulates points[0..n) with a default-constructed Kernel.
template <class Kernel = AdaptiveKernel>
Triangulation triangulate(const Point2* points, std::size_t n, const Options& options = {}) {
  // A Counting kernel made here would take its counts with it: pass one by reference instead.
  static_assert(!detail::is_counting<Kernel>::value,
                "triangulate<Counting<K>>(points, n) would discard the counts: declare "
                "Counting<K> counter; and call triangulate(points, n, options, counter)");
  Kernel kernel{};
  return triangulate(points, n, options, kernel);
}

}  // namespace sweepcircle
