// SPDX-License-Identifier: MIT
// sweepcircle: the triangle mesh as flat arrays (delaunator's layout) and Lawson's edge flips.
//
//   tri[e]   the vertex half-edge e starts at; triangle t owns half-edges 3t, 3t+1, 3t+2,
//            counter-clockwise, and half-edge e runs from tri[e] to tri[next(e)]
//   half[e]  the opposite half-edge, or none where e has no triangle on its other side (the
//            frontier during the sweep, the convex hull at the end)
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "../triangulation_types.h"
#include "huge_pages.h"

namespace sweepcircle {
namespace detail {

// The vocabulary of the public arrays (triangulation_types.h), under the sweep's names.
inline constexpr std::uint32_t none = Triangulation::none;
constexpr std::uint32_t next_halfedge(std::uint32_t e) noexcept { return Triangulation::next(e); }
constexpr std::uint32_t prev_halfedge(std::uint32_t e) noexcept { return Triangulation::prev(e); }

struct Mesh {
  std::vector<std::uint32_t> tri;
  std::vector<std::uint32_t> half;
  /// How far into the reserved arrays the pages are mapped (populate_pages): add_triangle maps
  /// the next 256 KiB of each when it gets there, so their pages are not faulted one by one,
  /// and none is mapped long before it is written (the peak stays what the triangles need).
  std::size_t mapped_to = 0;

  std::uint32_t triangle_count() const noexcept { return static_cast<std::uint32_t>(tri.size() / 3); }

  void link(std::uint32_t e, std::uint32_t twin) noexcept {
    half[e] = twin;
    if (twin != none) half[twin] = e;
  }

  /// Appends the counter-clockwise triangle (a, b, c); ab, bc, ca are the twins of its half-edges
  /// a->b, b->c, c->a (or none). Returns its first half-edge (a->b).
  std::uint32_t add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t ab,
                             std::uint32_t bc, std::uint32_t ca) {
    const auto e = static_cast<std::uint32_t>(tri.size());
    if (e + 3 > mapped_to) map_ahead();
    tri.push_back(a);
    tri.push_back(b);
    tri.push_back(c);
    half.push_back(none);
    half.push_back(none);
    half.push_back(none);
    link(e, ab);
    link(e + 1, bc);
    link(e + 2, ca);
    return e;
  }

  void map_ahead() noexcept {
    constexpr std::size_t stretch = std::size_t{1} << 16;  // entries: 256 KiB of each array
    const std::size_t from = tri.size(), to = std::min(tri.capacity(), half.capacity());
    mapped_to = from + stretch;
    if (to <= from) return;  // not reserved: push_back's growth maps as it goes
    const std::size_t count = std::min(stretch, to - from);
    populate_pages(tri.data() + from, count * sizeof(std::uint32_t));
    populate_pages(half.data() + from, count * sizeof(std::uint32_t));
  }

  /// Lawson's legalization with an explicit stack of suspect half-edges: pops each, and flips it
  /// when should_flip(P, Q, C, D) says D is inside the circle of its triangle (P, Q, C). Every
  /// flip makes the four outer edges of the quadrilateral suspect again. With a consistent
  /// predicate (exact, with the canonical tie-break) this ends with every edge locally Delaunay.
  /// `spend(1)` is called per flip (a work bound for inexact kernels); `boundary_moved(v, e)`
  /// when the boundary half-edge starting at vertex v now has the id e.
  //
  /*
     Flip of half-edge a (P->Q) and its twin b (Q->P):

                 C                               C
               /   \                           / | \
           a2 /     \ a1                    b /  |  \ a1
             /  T1   \                       /   |   \
            P ---a--> Q         ==>         P  b2|a2  Q
            P <--b--- Q                      \   |   /
             \  T2   /                     b1 \  |  / a
           b1 \     / b2                       \ | /
               \   /                             D
                 D

      T1 = (P, Q, C) becomes (D, Q, C): a = D->Q, a1 = Q->C, a2 = C->D
      T2 = (Q, P, D) becomes (C, P, D): b = C->P, b1 = P->D, b2 = D->C
  */
  ///
  /// With Apex, every half-edge on the stack is opposite one new vertex C (Lawson's point
  /// insertion): after a flip only the two edges opposite C are suspect (a and b1), as the edges
  /// at the new vertex are locally Delaunay by Lawson's insertion lemma.
  template <bool Apex, class ShouldFlip, class Spend, class BoundaryMoved>
  void legalize(std::vector<std::uint32_t>& stack, ShouldFlip&& should_flip, Spend&& spend,
                BoundaryMoved&& boundary_moved) {
    while (!stack.empty()) {
      const std::uint32_t a = stack.back();
      stack.pop_back();
      const std::uint32_t b = half[a];
      if (b == none) continue;
      const std::uint32_t a1 = next_halfedge(a), a2 = prev_halfedge(a);
      const std::uint32_t b1 = next_halfedge(b), b2 = prev_halfedge(b);
      const std::uint32_t p = tri[a], q = tri[a1], c = tri[a2], d = tri[b2];
      if (!should_flip(p, q, c, d)) continue;
      spend(1);
      tri[a] = d;
      tri[b] = c;
      const std::uint32_t hb2 = half[b2], ha2 = half[a2];
      link(a, hb2);
      link(b, ha2);
      link(a2, b2);
      if (hb2 == none) boundary_moved(d, a);
      if (ha2 == none) boundary_moved(c, b);
      stack.push_back(a);
      stack.push_back(b1);
      if (!Apex) {
        stack.push_back(a1);
        stack.push_back(b);
      }
    }
  }
};

}  // namespace detail
}  // namespace sweepcircle
