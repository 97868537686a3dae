// SPDX-License-Identifier: MIT
// sweepcircle: exact incremental insertion into a convex Delaunay triangulation -- locate by a
// walk, split the triangle or edge holding the site (or fan it to the visible hull edges),
// restore the Delaunay property by Lawson flips. Used for the sites the sweep defers and, in BRIO
// order, as the algorithm with the guarantee (triangulate_incrementally).
//
// The walk is a remembering stochastic visibility walk (Devillers, Pion & Teillaud 2002): from
// the current triangle it crosses an edge that has the site strictly on its far side, never the
// edge it came through, testing the edges from a pseudo-random first one. It ends on every
// triangulation, Delaunay or not (so also with inexact kernels, where SafetyBound caps it).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "context.h"
#include "insertion_order.h"

namespace sweepcircle {
namespace detail {

template <class Kernel, bool kStats>
class IncrementalInsertion {
 public:
  explicit IncrementalInsertion(Context<Kernel, kStats>& c) : c_(c) {}

  /// A triangle at the last inserted site: where the next walk starts.
  std::uint32_t last_triangle() const noexcept { return last_; }

  /// Inserts site v, locating it by a walk from triangle `start`. The mesh must be a convex
  /// triangulation whose boundary is c.frontier (the hull).
  void insert(std::uint32_t v, std::uint32_t start) {
    auto& mesh = c_.mesh;
    std::uint32_t t = start < mesh.triangle_count() ? start : 0;
    std::uint32_t entered = none;
    Sign side[3] = {Sign::zero, Sign::zero, Sign::zero};  // orient(edge k of t, v), last step
    for (;;) {
      c_.safety.spend(1);
      ++c_.work;
      c_.stats.count(&Stats::walk_steps);
      const std::uint32_t first = rng_.below(3);
      bool moved = false;
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t k = (first + i) % 3, e = 3 * t + k;
        if (e == entered) {
          // v is strictly on this side: its twin had v strictly beyond. An inexact kernel's
          // orient of the reversed edge may disagree: test it again then.
          side[k] = Context<Kernel, kStats>::exact ? Sign::positive : c_.orient(mesh.tri[e], mesh.tri[next_halfedge(e)], v);
          continue;
        }
        side[k] = c_.orient(mesh.tri[e], mesh.tri[next_halfedge(e)], v);
        if (side[k] == Sign::negative) {
          if (mesh.half[e] == none) {
            insert_outside(v, e);
            return;
          }
          entered = mesh.half[e];
          t = entered / 3;
          moved = true;
          break;
        }
      }
      if (!moved) break;
    }
    // v is in the closed triangle t: inside, or on one edge (two zeros: a duplicate, which the
    // merge has removed, or an inconsistent inexact kernel).
    int zeros = 0;
    std::uint32_t on_edge = none;
    for (std::uint32_t k = 0; k < 3; ++k) {
      if (side[k] == Sign::negative) throw_inconsistent();
      if (side[k] == Sign::zero) ++zeros, on_edge = 3 * t + k;
    }
    if (zeros >= 2) {
      if constexpr (Context<Kernel, kStats>::exact) throw std::logic_error("sweepcircle: a merged duplicate reached insertion");
      throw_inconsistent();
    }
    if (zeros == 1)
      split_edge(v, on_edge);
    else
      split_triangle(v, t);
    c_.template legalize<true>();
  }

 private:
  // Each split stacks only the edges opposite v: the edges at v are Delaunay by Lawson's
  // insertion lemma, and legalize<true> keeps the stack opposite v after every flip.

  /// v strictly inside triangle t = (a, b, c): t becomes (a, b, v), plus (b, c, v), (c, a, v).
  void split_triangle(std::uint32_t v, std::uint32_t t) {
    auto& mesh = c_.mesh;
    const std::uint32_t e0 = 3 * t, e1 = e0 + 1, e2 = e0 + 2;
    const std::uint32_t b = mesh.tri[e1], c = mesh.tri[e2];
    const std::uint32_t h1 = mesh.half[e1], h2 = mesh.half[e2];
    mesh.tri[e2] = v;
    const std::uint32_t t1 = mesh.add_triangle(b, c, v, h1, none, e1);
    const std::uint32_t t2 = mesh.add_triangle(c, mesh.tri[e0], v, h2, e2, t1 + 1);
    if (h1 == none) c_.frontier.edge_moved(b, t1);
    if (h2 == none) c_.frontier.edge_moved(c, t2);
    for (std::uint32_t e : {e0, t1, t2}) c_.stack.push_back(e);
    c_.stats.count(&Stats::legalized_triangles, 3);
    last_ = t;
  }

  /// v on half-edge e = a->b of triangle (a, b, c); its twin f = b->a of (b, a, d), if any.
  void split_edge(std::uint32_t v, std::uint32_t e) {
    auto& mesh = c_.mesh;
    const std::uint32_t e1 = next_halfedge(e), e2 = prev_halfedge(e);
    const std::uint32_t a = mesh.tri[e], b = mesh.tri[e1], c = mesh.tri[e2];
    const std::uint32_t f = mesh.half[e], h2 = mesh.half[e2];
    mesh.tri[e] = v;  // (a, b, c) becomes (v, b, c)
    if (f == none) {  // on the hull: one triangle becomes two, v joins the hull
      const std::uint32_t ta = mesh.add_triangle(a, v, c, none, e2, h2);
      mesh.half[e] = none;
      if (h2 == none) c_.frontier.edge_moved(c, ta + 2);
      c_.frontier.attach(a, v, b, ta, e);
      for (std::uint32_t x : {e1, ta + 2}) c_.stack.push_back(x);
      c_.stats.count(&Stats::legalized_triangles, 2);
    } else {
      const std::uint32_t f1 = next_halfedge(f), f2 = prev_halfedge(f);
      const std::uint32_t d = mesh.tri[f2], hf2 = mesh.half[f2];
      mesh.tri[f] = v;  // (b, a, d) becomes (v, a, d)
      const std::uint32_t ta = mesh.add_triangle(a, v, c, f, e2, h2);
      const std::uint32_t tb = mesh.add_triangle(b, v, d, e, f2, hf2);
      if (h2 == none) c_.frontier.edge_moved(c, ta + 2);
      if (hf2 == none) c_.frontier.edge_moved(d, tb + 2);
      for (std::uint32_t x : {e1, ta + 2, f1, tb + 2}) c_.stack.push_back(x);
      c_.stats.count(&Stats::legalized_triangles, 4);
    }
    last_ = e / 3;
  }

  /// v is outside the convex hull, beyond hull half-edge e: fans v to every hull edge that has v
  /// strictly on its outer side (a contiguous chain), then legalizes. The fan edges v -> x are
  /// checked too (not only the old hull edges): the stack then holds edges not opposite v, so
  /// the general legalization runs.
  void insert_outside(std::uint32_t v, std::uint32_t e) {
    auto& mesh = c_.mesh;
    auto& hull = c_.frontier;
    std::uint32_t l = mesh.tri[e], r = mesh.tri[next_halfedge(e)];
    for (std::uint32_t i = 0; i < hull.size && c_.orient(hull.prev(l), l, v) == Sign::negative; ++i) l = hull.prev(l);
    for (std::uint32_t i = 0; i < hull.size && c_.orient(r, hull.next(r), v) == Sign::negative; ++i) r = hull.next(r);
    if (l == r) throw_inconsistent();
    std::uint32_t x = l, shared = none, first = none;
    while (x != r) {
      const std::uint32_t y = hull.next(x);
      const std::uint32_t t = mesh.add_triangle(x, v, y, shared, none, hull.edge(x));
      if (first == none) first = t;
      if (shared != none) c_.stack.push_back(shared);  // the fan edge v -> x
      shared = t + 1;
      c_.stack.push_back(t + 2);
      c_.stats.count(&Stats::legalized_triangles);
      if (x != l) hull.detach(x, t + 2);  // edge(prev(x)) is set right by attach below
      x = y;
    }
    hull.attach(l, v, r, first, shared);
    last_ = first / 3;
    c_.legalize();
  }

  Context<Kernel, kStats>& c_;
  std::uint32_t last_ = 0;
  SplitMix64 rng_{brio_seed};  // the walk's first edge: only speed depends on it
};

/// Renumbers the sites first..m-1 in BRIO order (c.pts and `orig`, the map to input indices,
/// permuted alike), so that consecutive insertions touch neighbouring memory.
template <class Kernel, bool kStats, class Orig>
void renumber_in_brio_order(Context<Kernel, kStats>& c, std::uint32_t first, std::uint32_t m, Orig& orig) {
  const huge_vector<std::uint32_t> order = brio_order(c.pts.data(), first, m);
  huge_vector<Point2> pts;
  pts.reserve(m);
  Orig renumbered;
  renumbered.reserve(m);
  for (std::uint32_t v = 0; v < first; ++v) pts.push_back(c.pts[v]), renumbered.push_back(orig[v]);
  for (std::uint32_t v : order) pts.push_back(c.pts[v]), renumbered.push_back(orig[v]);
  c.pts.swap(pts);
  orig.swap(renumbered);
}

/// Inserts the sites first..m-1, in BRIO order, into the convex Delaunay triangulation of the
/// sites before them that the mesh holds.
template <class Kernel, bool kStats, class Orig>
void insert_incrementally(Context<Kernel, kStats>& c, std::uint32_t first, std::uint32_t m, Orig& orig) {
  renumber_in_brio_order(c, first, m, orig);
  IncrementalInsertion<Kernel, kStats> insertion(c);
  std::uint32_t start = 0;
  for (std::uint32_t v = first; v < m; ++v) {
    insertion.insert(v, start);
    start = insertion.last_triangle();
  }
}

/// The Delaunay triangulation of c.pts[0..m) by randomised incremental insertion in BRIO order,
/// starting from the counter-clockwise triangle (0, 1, 2). Replaces whatever the mesh held.
template <class Kernel, bool kStats, class Orig>
void triangulate_incrementally(Context<Kernel, kStats>& c, std::uint32_t m, Orig& orig) {
  c.clear_mesh();
  reserve_huge(c.mesh.tri, 6 * std::size_t{m});
  reserve_huge(c.mesh.half, 6 * std::size_t{m});
  c.frontier.init(m, 1, c.mesh.tri);
  c.frontier.init_triangle(0, 1, 2, c.mesh.add_triangle(0, 1, 2, none, none, none));
  insert_incrementally(c, 3, m, orig);
}

}  // namespace detail
}  // namespace sweepcircle
