// SPDX-License-Identifier: MIT
// sweepcircle: triangulate_constrained(), segment insertion into the flat arrays of a Delaunay
// triangulation (included by constrained.h).
//
// Invariants kept by ConstrainedMesh between segment insertions:
//  * triangles/halfedges are a valid triangulation of the convex hull (the sweep's output, with
//    cavities re-triangulated in place: a cavity of k crossed triangles gets exactly k new ones,
//    written into the same slots);
//  * every unconstrained edge is locally Delaunay under the perturbed in-circle test, so the
//    result is the unique (perturbed) constrained Delaunay triangulation whatever the order;
//  * out_edge[v] is a half-edge leaving v for every vertex of a triangle.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sweepcircle {
namespace constrained_detail {

constexpr std::uint32_t none = Triangulation::none;
inline std::uint32_t next(std::uint32_t e) { return Triangulation::next(e); }
inline std::uint32_t prev(std::uint32_t e) { return Triangulation::prev(e); }

}  // namespace constrained_detail
}  // namespace sweepcircle

#include "../detail/huge_pages.h"
#include "domain.h"

namespace sweepcircle {
namespace constrained_detail {

/// Sorts the insertion order's entries (locality key << 32 | segment index, made in index order)
/// as std::sort would: a stable radix sort on the key's two 16-bit halves, as the keys are
/// below 2^32 (half-edge numbers); a million random keys: 24 ms against std::sort's 64 ms.
inline void sort_insertion_order(std::vector<std::uint64_t>& order) {
  if (order.size() < 4096) return std::sort(order.begin(), order.end());
  std::vector<std::uint64_t> scratch(order.size());
  for (const int shift : {32, 48}) {
    std::vector<std::uint32_t> start(std::size_t{1} << 16, 0);
    for (const std::uint64_t k : order) ++start[(k >> shift) & 0xffff];
    if (start[(order[0] >> shift) & 0xffff] == order.size()) continue;  // one digit: in order
    std::uint32_t sum = 0;
    for (std::uint32_t& c : start) sum += std::exchange(c, sum);
    for (const std::uint64_t k : order) scratch[start[(k >> shift) & 0xffff]++] = k;
    order.swap(scratch);
  }
}

/// Whether c, known to be on the line through a and b (c != a), lies on the ray from a through b:
/// exact, by comparing coordinates (the lexicographic order is monotone along a line).
inline bool on_ray(const Point2& a, const Point2& b, const Point2& c) {
  return lexicographically_less(a, b) == lexicographically_less(a, c);
}

template <class Kernel>
class ConstrainedMesh {
 public:
  /// segment_of: one entry per half-edge, none or the segment already marked on it.
  ConstrainedMesh(const Kernel& kernel, bool canonical, CrossingPolicy policy, std::size_t added_limit,
                  std::vector<Point2>& points,
                  std::vector<std::uint32_t>& triangles, std::vector<std::uint32_t>& halfedges,
                  std::vector<std::uint32_t>& segment_of)
      : kernel_(kernel), canonical_(canonical), p_(points), tri_(triangles), he_(halfedges),
        seg_(segment_of) {
    policy_ = policy;
    input_count_ = static_cast<std::uint32_t>(points.size());
    added_limit_ = added_limit;
    if (seg_.size() != tri_.size()) throw std::logic_error("ConstrainedMesh: segment_of needs one entry per half-edge");
    out_edge_.assign(p_.size(), none);
    for (std::uint32_t e = 0; e < tri_.size(); ++e) out_edge_[tri_[e]] = e;
  }

  /// A half-edge leaving v: its number follows the sweep's order, so it is a cheap spatial key.
  std::uint32_t locality_key(std::uint32_t v) const { return out_edge_[v]; }

  /// Constrains the straight segment a-b (distinct vertices of the mesh) as input segment s.
  void insert(std::uint32_t a, std::uint32_t b, std::uint32_t s, const Segment* segments) {
    // Rotations around a vertex cost its degree: start from the end with the smaller fan (a
    // centre joined to every point of a ring would otherwise be rotated around for each spoke).
    if (a != b && smaller_fan_at(b, a)) std::swap(a, b);
    // The common case first (outlines, meshes' boundaries): a-b is already an edge. Vertex
    // numbers only, no predicate.
    if (a != b) {
      const std::uint32_t e = find_edge(a, b);
      if (e != none) {
        mark(e, s);
        return;
      }
    }
    while (a != b) {
      // Around a: an edge along the segment (continue from its far end), or the triangle whose
      // wedge at a contains the direction to b (the walk starts there).
      // (Both edges a -> p and q -> a of each triangle are looked at: at a hull vertex the last
      // edge of the fan has no half-edge leaving a.)
      std::uint32_t along = none, far = none, wedge = none;
      for_each_out(a, [&](std::uint32_t e) {
        const std::uint32_t p = tri_[next(e)], q = tri_[prev(e)];
        const Sign op = orient(a, b, p), oq = orient(a, b, q);
        if (op == Sign::zero && on_ray(p_[a], p_[b], p_[p])) { along = e; far = p; return true; }
        if (oq == Sign::zero && on_ray(p_[a], p_[b], p_[q])) { along = prev(e); far = q; return true; }
        if (op == Sign::negative && oq == Sign::positive) { wedge = e; return true; }
        return false;
      });
      if (along != none) {
        if (far != b && seg_[along] != s && passes_through(far, s)) runs_back(s, far);
        mark(along, s);
        a = far;
        continue;
      }
      if (wedge == none) throw std::logic_error("triangulate_constrained: no triangle around a vertex faces the segment");
      const std::uint32_t v = cut(a, b, wedge, s, segments);
      if (v != b && pieces_at(v, s) > 1) runs_back(s, v);
      a = v;
    }
  }

 private:
  Sign orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return kernel_.orient2d(p_[a], p_[b], p_[c]);
  }
  /// In-circle of d against counter-clockwise a, b, c, ties broken as triangulate() breaks them.
  Sign in_circle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const Sign s = kernel_.incircle(p_[a], p_[b], p_[c], p_[d]);
    if (s != Sign::zero || !canonical_) return s;
    return detail::perturbed_incircle(kernel_, p_[a], p_[b], p_[c], p_[d]);
  }

  /// Whether v has at most k half-edges around it (as for_each_out counts them).
  bool degree_at_most(std::uint32_t v, std::uint32_t k) const {
    std::uint32_t count = 0;
    bool more = false;
    for_each_out(v, [&](std::uint32_t) { return more = ++count > k; });
    return !more;
  }
  /// Whether u's fan is smaller than w's: both measured in doubling steps (8, 16, ...), so at a
  /// cost of O(the smaller degree); false when both fit in the same step.
  bool smaller_fan_at(std::uint32_t u, std::uint32_t w) const {
    for (std::uint32_t k = 8;; k *= 2) {
      const bool u_small = degree_at_most(u, k), w_small = degree_at_most(w, k);
      if (u_small || w_small) return u_small && !w_small;
    }
  }

  /// Calls f(e) for each half-edge e leaving v until f returns true.
  template <class F>
  void for_each_out(std::uint32_t v, F&& f) const {
    const std::uint32_t start = out_edge_[v];
    std::uint32_t e = start;
    do {  // counter-clockwise: the edge after a -> b around a is the twin of c -> a
      if (f(e)) return;
      e = he_[prev(e)];
    } while (e != none && e != start);
    if (e == start) return;
    for (e = he_[start]; e != none;) {  // hit the hull: the rest clockwise from the start
      e = next(e);
      if (f(e)) return;
      e = he_[e];
    }
  }

  void mark(std::uint32_t e, std::uint32_t s) {
    seg_[e] = std::min(seg_[e], s);
    if (he_[e] != none) seg_[he_[e]] = seg_[e];
  }

  /// Splitting crossing segments s and t failed: a SegmentError naming both (and `point`).
  [[noreturn]] static void split_failure(std::uint32_t s, std::uint32_t t, const char* problem,
                                         std::size_t point = SegmentError::none) {
    const std::uint32_t lo = std::min(s, t), hi = std::max(s, t);
    std::string what = "triangulate_constrained: segments " + std::to_string(lo) + " and " + std::to_string(hi) +
                       ": " + problem;
    if (point != SegmentError::none) what += " (point " + std::to_string(point) + ")";
    throw SegmentError(what, lo, hi, problem, point);
  }

  [[noreturn]] void crossing(std::uint32_t s, std::uint32_t t, const Segment* segments) const {
    const std::uint32_t lo = std::min(s, t), hi = std::max(s, t);
    const auto text = [&](std::uint32_t k) {
      return "segment " + std::to_string(k) + " (" + std::to_string(segments[k].a) + ", " +
             std::to_string(segments[k].b) + ")";
    };
    throw SegmentCrossingError(text(lo) + " crosses " + text(hi), lo, hi);
  }

  /// Walks from vertex a towards b starting in the triangle of half-edge `first` (a -> p, with
  /// p right of a-b and the third vertex q left of it), removes the triangles the segment
  /// crosses up to the first vertex v on it (b or a vertex on its interior), re-triangulates the
  /// two cavity polygons and constrains a-v. Returns v.
  std::uint32_t cut(std::uint32_t a, std::uint32_t b, std::uint32_t first, std::uint32_t s,
                    const Segment* segments) {
    // The cavity's boundary as two chains from a: left_[j] - left_[j+1] is the edge of the
    // cavity half-edge left_in_[j] (and the same on the right).
    left_.assign({a, tri_[prev(first)]});
    right_.assign({a, tri_[next(first)]});
    left_in_.assign({prev(first)});
    right_in_.assign({first});
    slots_.assign({first / 3});
    crossed_.clear();
    // A vertex met twice on one side: all its triangles are crossed, it lies inside the cavity,
    // whose side is then no simple polygon (a slit along an uncrossed edge): flips instead.
    if (seen_.size() < p_.size()) seen_.resize(p_.size(), 0);
    if (++generation_ == 0) {
      std::fill(seen_.begin(), seen_.end(), 0u);
      generation_ = 1;
    }
    seen_[left_[1]] = seen_[right_[1]] = generation_;
    bool slit = false;
    std::uint32_t h = next(first);  // the crossed edge, from its right to its left vertex
    std::uint32_t v;
    for (;;) {
      if (seg_[h] != none) {
        if (policy_ == CrossingPolicy::reject) crossing(s, seg_[h], segments);
        return split_at(a, b, h, s, segments);
      }
      crossed_.push_back({tri_[h], tri_[next(h)]});
      const std::uint32_t t = he_[h];
      slots_.push_back(t / 3);
      v = tri_[prev(t)];
      const Sign o = v == b ? Sign::zero : orient(a, b, v);
      if (o != Sign::zero) {
        slit |= seen_[v] == generation_;
        seen_[v] = generation_;
      }
      if (o != Sign::negative) {
        left_.push_back(v);
        left_in_.push_back(prev(t));
      }
      if (o != Sign::positive) {
        right_.push_back(v);
        right_in_.push_back(next(t));
      }
      if (o == Sign::zero) break;
      h = o == Sign::positive ? next(t) : prev(t);
    }
    if (slit) {
      flip_in(a, v, s);
      return v;
    }
    // Polygon W, counter-clockwise W[0] -> W[last] -> W[last-1] -> ... -> W[0]: the left chain
    // as it is, the right chain reversed (from v back to a).
    std::reverse(right_.begin(), right_.end());
    std::reverse(right_in_.begin(), right_in_.end());
    // The outer twins and marks of the boundary edges, read before any slot is rewritten.
    outer_of(left_in_, left_out_, left_seg_);
    outer_of(right_in_, right_out_, right_seg_);
    const std::uint32_t top_left = fill(left_, left_out_, left_seg_);
    const std::uint32_t top_right = fill(right_, right_out_, right_seg_);
    link(top_left, top_right);
    seg_[top_left] = seg_[top_right] = s;
    return v;
  }

  /// The half-edge u -> w (both ends of an interior edge, or u -> w on the hull).
  std::uint32_t find_edge(std::uint32_t u, std::uint32_t w) const {
    std::uint32_t found = none;
    for_each_out(u, [&](std::uint32_t e) {
      if (tri_[next(e)] == w) found = e;
      else if (tri_[prev(e)] == w && he_[prev(e)] != none) found = he_[prev(e)];
      return found != none;
    });
    return found;
  }

  //        c                      c
  //       / \                    /|\.
  //   e2 /   \ e1            e1 / | \ f2
  //     /  e  \                /  |  \.
  //    a ----- b      ->      a  e|f  b
  //     \  f  /                \  |  /
  //   f1 \   / f2            e2 \ | / f1
  //       \ /                    \|/
  //        d                      d
  /// Replaces the edge a-b of half-edge e by c-d (the quadrilateral must be strictly convex).
  void flip(std::uint32_t e) {
    const std::uint32_t f = he_[e];
    const std::uint32_t e1 = next(e), e2 = prev(e), f1 = next(f), f2 = prev(f);
    const std::uint32_t a = tri_[e], b = tri_[e1], c = tri_[e2], d = tri_[f2];
    const std::uint32_t te1 = he_[e1], te2 = he_[e2], tf1 = he_[f1], tf2 = he_[f2];
    const std::uint32_t se1 = seg_[e1], se2 = seg_[e2], sf1 = seg_[f1], sf2 = seg_[f2];
    tri_[e] = d; tri_[e1] = c; tri_[e2] = a;  // (d, c, a): e = d -> c, e1 = c -> a, e2 = a -> d
    tri_[f] = c; tri_[f1] = d; tri_[f2] = b;  // (c, d, b): f = c -> d, f1 = d -> b, f2 = b -> c
    link(e, f);
    link(e1, te2); seg_[e1] = se2;
    link(e2, tf1); seg_[e2] = sf1;
    link(f1, tf2); seg_[f1] = sf2;
    link(f2, te1); seg_[f2] = se1;
    seg_[e] = seg_[f] = none;
    out_edge_[a] = e2; out_edge_[b] = f2; out_edge_[c] = e1; out_edge_[d] = f1;
  }

  /// Constrains a-v by flips (Sloan 1993): each crossed edge whose quadrilateral is convex is
  /// flipped, until none crosses a-v; then the new edges are flipped back to constrained
  /// Delaunay. For cavities cut() cannot fill; every step is an exact predicate.
  void flip_in(std::uint32_t a, std::uint32_t v, std::uint32_t s) {
    std::deque<std::pair<std::uint32_t, std::uint32_t>> queue(crossed_.begin(), crossed_.end());
    fresh_.clear();
    while (!queue.empty()) {
      const auto [u, w] = queue.front();
      queue.pop_front();
      const std::uint32_t e = find_edge(u, w);
      const std::uint32_t c = tri_[prev(e)], d = tri_[prev(he_[e])];
      const Sign cu = orient(c, d, u), cw = orient(c, d, w);
      if (cu == Sign::zero || cw == Sign::zero || cu == cw) {  // not convex: later
        queue.push_back({u, w});
        continue;
      }
      flip(e);
      const Sign oc = orient(a, v, c), od = orient(a, v, d);
      if (oc != Sign::zero && od != Sign::zero && oc != od) queue.push_back({c, d});
      else fresh_.push_back({c, d});
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (auto& [u, w] : fresh_) {
        if ((u == a && w == v) || (u == v && w == a)) continue;
        const std::uint32_t e = find_edge(u, w);
        const std::uint32_t c = tri_[prev(e)], d = tri_[prev(he_[e])];
        if (in_circle(u, w, c, d) == Sign::positive) {
          flip(e);
          u = c;
          w = d;
          changed = true;
        }
      }
    }
    const std::uint32_t e = find_edge(a, v);
    if (e == none) throw std::logic_error("triangulate_constrained: segment edge missing after flips");
    seg_[e] = none;
    mark(e, s);
  }

  /// CrossingPolicy::split: segment s (a -> b) crosses the constrained edge of half-edge h
  /// (segment t). The crossing point of the lines a-b and p-q is computed exactly, rounded to
  /// the nearest double X and inserted as a vertex (or an existing vertex at X is used); p-q
  /// is re-constrained as p-X-q and a-X constrained for s; every piece goes through the same
  /// exact insertion, so any further crossing the rounding causes is found and split too.
  std::uint32_t split_at(std::uint32_t a, std::uint32_t b, std::uint32_t h, std::uint32_t s, const Segment* segments) {
    const std::uint32_t t = seg_[h], p = tri_[h], q = tri_[next(h)];
    if (p_.size() >= added_limit_) {
      split_failure(s, t, "splitting them where they cross does not settle (vertex limit reached)");
    }
    if (++split_depth_ > max_split_depth) {
      split_failure(s, t, "splitting them where they cross does not settle (rounded crossing points keep creating crossings)");
    }
    const Point2 x = rounded_crossing(p_[a], p_[b], p_[p], p_[q]);
    // Near-concurrent segments: an end c of either piece that an earlier split made, within a
    // rounding error (four ulps of the larger coordinate of c and X) of the other piece's line
    // and beside that piece, is taken as the crossing instead of X: the other piece then bends
    // at c by at most that error. Otherwise each rounding would make a new crossing a rounding
    // error off the lines, and nearly parallel pieces cross again arbitrarily far along them:
    // the crossings crept outwards by factors of ~1.25-1.6 for thousands of splits.
    // A candidate the bent segment already passes through is not taken: the bend would make it
    // pass c twice (a loop, or a spur run there and back), and the loop's edges would keep its
    // mark though it no longer runs there (they may be another segment's pieces).
    std::uint32_t v = none;
    {
      double best = HUGE_VAL;
      for (const std::uint32_t c : {a, b, p, q}) {
        if (c < input_count_) continue;
        const bool on_s = c == a || c == b;
        if (!within_rounding_of(p_[c], on_s ? p_[p] : p_[a], on_s ? p_[q] : p_[b], snap_distance(p_[c], x))) continue;
        if (passes_through(c, on_s ? t : s)) continue;
        const double d = std::max(std::fabs(p_[c].x - x.x), std::fabs(p_[c].y - x.y));
        if (d < best) {
          best = d;
          v = c;
        }
      }
    }
    seg_[h] = none;
    if (he_[h] != none) seg_[he_[h]] = none;
    if (v == none) {
      v = insert_vertex(x, h, s, t);
      // X rounded onto a vertex one of the two already passes through (elsewhere on its chain).
      if ((v != p && v != q && passes_through(v, t)) || (v != a && passes_through(v, s)))
        split_failure(s, t, "their crossing point rounds onto a vertex one of them already passes through");
    }
    // p-q, no longer constrained, may not be Delaunay: flip it (and what follows) back.
    if (v != p && v != q) {
      const std::uint32_t e = find_edge(p, q);
      if (e != none) {
        legalize_.assign(1, e);
        lawson();
      }
    }
    if (v != p && v != q) {
      insert(p, v, t, segments);
      insert(v, q, t, segments);
    } else {  // X rounded onto an end of p-q: the edge keeps its constraint
      insert(p, q, t, segments);
    }
    if (v != a) insert(a, v, s, segments);
    --split_depth_;
    return v;
  }

  /// Under CrossingPolicy::split a piece of s (between rounded crossing points, bent by up to a
  /// rounding error) reached vertex v, which s already passes through elsewhere on its chain:
  /// s would pass v twice (a spur run there and back, or a loop), and the edges between the two
  /// visits would keep its mark though it no longer runs there. A SegmentError naming s (and v
  /// when it is an input point); cutting the loop out is left for later (an edge keeps one mark,
  /// the smallest segment on it, so the loop's edges cannot tell which of them s alone owns).
  [[noreturn]] void runs_back(std::uint32_t s, std::uint32_t v) const {
    const char* problem = "its pieces between rounded crossing points would pass one vertex twice";
    const std::size_t point = v < input_count_ ? v : SegmentError::none;
    std::string what = "triangulate_constrained: segment " + std::to_string(s) + ": " + problem;
    if (point != SegmentError::none) what += " (point " + std::to_string(point) + ")";
    throw SegmentError(what, s, SegmentError::none, problem, point);
  }

  /// How many edges at v carry segment s's mark (at most one unless s passes v twice; edges that
  /// a smaller segment shares carry that one's mark and are not counted).
  int pieces_at(std::uint32_t v, std::uint32_t s) const {
    int count = 0;
    for_each_out(v, [&](std::uint32_t e) {
      count += seg_[e] == s;
      if (he_[prev(e)] == none) count += seg_[prev(e)] == s;  // the hull edge ending at v
      return false;
    });
    return count;
  }

  /// Whether segment s has a piece at vertex v (an edge at v marked s: s is the smallest
  /// segment on it, so one of s's pieces).
  bool passes_through(std::uint32_t v, std::uint32_t s) const {
    bool found = false;
    for_each_out(v, [&](std::uint32_t e) {
      found = seg_[e] == s || seg_[prev(e)] == s;
      return found;
    });
    return found;
  }

  /// Whether c is within `tolerance` of the line u-w and strictly beside the segment u-w (its
  /// projection between u and w), exactly: in integers after scaling every value by the
  /// smallest power of two among them (each comparison is between terms of one degree).
  static bool within_rounding_of(const Point2& c, const Point2& u, const Point2& w, double tolerance) {
    if (clearly_farther_than(c, u, w, tolerance)) return false;  // most candidates: no integers
    using Z = DefaultExactInteger;
    const auto v = detail::exact_values<Z, 7>({u.x, u.y, w.x, w.y, c.x, c.y, tolerance});
    const Z dx = v[2] - v[0], dy = v[3] - v[1], cx = v[4] - v[0], cy = v[5] - v[1];
    const Z along = dx * cx + dy * cy, length2 = dx * dx + dy * dy;
    if (along <= 0 || along >= length2) return false;
    const Z cross = dx * cy - dy * cx;
    return cross * cross <= v[6] * v[6] * length2;  // distance^2 = cross^2 / length^2
  }

  /// A filter for within_rounding_of: true only when c is certainly farther than `tolerance`
  /// from the line u-w. In doubles, each result bounded by its rounding error (every operation
  /// within 2^-53 relatively while nothing underflows: smaller or non-finite values fall back).
  static bool clearly_farther_than(const Point2& c, const Point2& u, const Point2& w, double tolerance) {
    constexpr double eps = 0x1p-53, tiny = 0x1p-960;  // tiny: far above the subnormals
    const double dx = w.x - u.x, dy = w.y - u.y, cx = c.x - u.x, cy = c.y - u.y;  // each within eps
    const double p1 = dx * cy, p2 = dy * cx, sx = dx * dx, sy = dy * dy;
    const auto safe = [&](double product, double f, double g) {  // no underflow, no overflow
      return product == 0 ? f == 0 || g == 0 : std::isfinite(product) && std::fabs(product) >= tiny;
    };
    if (!safe(p1, dx, cy) || !safe(p2, dy, cx) || !safe(sx, dx, dx) || !safe(sy, dy, dy)) return false;
    // |fl(cross) - cross| <= about 4 eps (|p1| + |p2|); |fl(length) - length| <= about 3 eps length.
    const double cross = std::fabs(p1 - p2), error = 8 * eps * (std::fabs(p1) + std::fabs(p2));
    const double reach = tolerance * std::sqrt(sx + sy) * (1 + 64 * eps);
    if (!std::isfinite(reach) || !(reach >= tiny) || !std::isfinite(cross)) return false;
    return cross - error > reach;
  }

  /// Four ulps of the largest coordinate (in magnitude) of u and x: how far rounding may move
  /// a crossing point near them, with room for u's own rounding when an earlier split made it.
  static double snap_distance(const Point2& u, const Point2& x) {
    const double largest = std::max({std::fabs(u.x), std::fabs(u.y), std::fabs(x.x), std::fabs(x.y)});
    const double above = std::nextafter(largest, HUGE_VAL);
    return 4 * (std::isfinite(above) ? above - largest : largest - std::nextafter(largest, 0.0));
  }

  /// The crossing point of the lines a-b and p-q (known to cross properly), exactly, each
  /// coordinate rounded to the nearest double (ties to the lower). In integers (the eight
  /// coordinates scaled to integers by 2^-e): the point is a + t (b - a), t = oa / (oa - ob),
  /// so each coordinate is (a (oa - ob) + oa (b - a)) / (oa - ob) 2^e. No rationals: their gcds
  /// were most of the constrained fuzz target's time without GMP.
  static Point2 rounded_crossing(const Point2& a, const Point2& b, const Point2& p, const Point2& q) {
    using Z = DefaultExactInteger;
    int e = 0;
    const auto v = detail::exact_values<Z, 8>({a.x, a.y, b.x, b.y, p.x, p.y, q.x, q.y}, &e);
    const Z &ax = v[0], &ay = v[1], &bx = v[2], &by = v[3], &px = v[4], &py = v[5];
    const Z dx = v[6] - px, dy = v[7] - py;
    const Z oa = dx * (ay - py) - dy * (ax - px), ob = dx * (by - py) - dy * (bx - px);
    const Z d = oa - ob;
    return {detail::nearest_double(Z(ax * d + oa * (bx - ax)), d, e),
            detail::nearest_double(Z(ay * d + oa * (by - ay)), d, e)};
  }

  /// Inserts a vertex at x, searched for from the triangles of half-edge h; returns its index
  /// (an existing vertex when one is at x). Lawson flips restore constrained Delaunay.
  std::uint32_t insert_vertex(const Point2& x, std::uint32_t h, std::uint32_t s, std::uint32_t t) {
    // Breadth-first search outwards for a triangle containing x (closed); x is within rounding
    // of the edge, so the first triangle or two nearly always hold it.
    std::vector<std::uint32_t>& queue = search_;
    queue.assign(1, h / 3);
    if (he_[h] != none) queue.push_back(he_[h] / 3);
    std::uint32_t found = none;
    int zero_edge = -1;
    for (std::size_t k = 0; k < queue.size() && found == none; ++k) {
      const std::uint32_t tr = queue[k];
      int zeros = 0, negative = 0, last_zero = -1;
      for (int j = 0; j < 3; ++j) {
        const Sign o = kernel_.orient2d(p_[tri_[3 * tr + j]], p_[tri_[3 * tr + (j + 1) % 3]], x);
        if (o == Sign::negative) ++negative;
        if (o == Sign::zero) { ++zeros; last_zero = j; }
      }
      if (negative == 0) {
        for (int j = 0; j < 3; ++j) {
          const std::uint32_t c = tri_[3 * tr + j];
          if (p_[c] != x) continue;
          // An input point off the segments: constraining through it would bend input
          // segments at an input point; refused rather than guessed.
          if (c < input_count_)
            split_failure(s, t, "their crossing point rounds to an input point off both", c);
          return c;
        }
        found = tr;
        zero_edge = zeros == 1 ? last_zero : -1;
        break;
      }
      for (std::uint32_t e = 3 * tr; e < 3 * tr + 3; ++e) {
        const std::uint32_t o = he_[e];
        if (o == none || std::find(queue.begin(), queue.end(), o / 3) != queue.end()) continue;
        queue.push_back(o / 3);
      }
    }
    if (found == none) {
      split_failure(s, t, "their rounded crossing point lies outside the triangulation");
    }
    const std::uint32_t v = static_cast<std::uint32_t>(p_.size());
    p_.push_back(x);
    out_edge_.push_back(none);
    legalize_.clear();
    if (zero_edge >= 0) split_edge(3 * found + static_cast<std::uint32_t>(zero_edge), v);
    else split_triangle(found, v);
    lawson();
    return v;
  }

  /// Lawson's flips from the edges on legalize_ until every unconstrained edge they reach is
  /// locally Delaunay (each flip queues the four outer edges of its quadrilateral).
  void lawson() {
    while (!legalize_.empty()) {
      const std::uint32_t e = legalize_.back();
      legalize_.pop_back();
      const std::uint32_t f = he_[e];
      if (f == none || seg_[e] != none) continue;
      if (in_circle(tri_[e], tri_[next(e)], tri_[prev(e)], tri_[prev(f)]) != Sign::positive) continue;
      flip(e);
      legalize_.insert(legalize_.end(), {next(e), prev(e), next(f), prev(f)});
    }
  }

  std::uint32_t new_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const std::uint32_t e = static_cast<std::uint32_t>(tri_.size());
    tri_.insert(tri_.end(), {a, b, c});
    he_.insert(he_.end(), {none, none, none});
    seg_.insert(seg_.end(), {none, none, none});
    return e;
  }

  // (a, b, c) -> (a, b, v), (b, c, v), (c, a, v).
  void split_triangle(std::uint32_t t, std::uint32_t v) {
    const std::uint32_t e0 = 3 * t, e1 = e0 + 1, e2 = e0 + 2;
    const std::uint32_t a = tri_[e0], b = tri_[e1], c = tri_[e2];
    const std::uint32_t te1 = he_[e1], te2 = he_[e2], se1 = seg_[e1], se2 = seg_[e2];
    const std::uint32_t g = new_triangle(b, c, v), k = new_triangle(c, a, v);
    tri_[e2] = v;
    link(g, te1); seg_[g] = se1;
    link(k, te2); seg_[k] = se2;
    link(e1, g + 2);
    link(g + 1, k + 2);
    link(k + 1, e2);
    seg_[e1] = seg_[e2] = none;
    out_edge_[a] = e0; out_edge_[b] = g; out_edge_[c] = k; out_edge_[v] = e2;
    legalize_.insert(legalize_.end(), {e0, g, k});
  }

  // v on the edge of e (a -> b, triangle (a, b, c); twin b -> a in (b, a, d)):
  // (a, v, c), (v, b, c) and (b, v, d), (v, a, d).
  void split_edge(std::uint32_t e, std::uint32_t v) {
    const std::uint32_t e1 = next(e), e2 = prev(e), f = he_[e];
    const std::uint32_t a = tri_[e], b = tri_[e1], c = tri_[e2], mark_ab = seg_[e];
    const std::uint32_t te1 = he_[e1], se1 = seg_[e1];
    const std::uint32_t g = new_triangle(v, b, c);
    tri_[e1] = v;  // (a, v, c): e = a -> v, e1 = v -> c, e2 = c -> a
    link(g + 1, te1); seg_[g + 1] = se1;
    link(e1, g + 2);
    seg_[e1] = none;
    seg_[g] = mark_ab;
    out_edge_[a] = e; out_edge_[b] = g + 1; out_edge_[c] = e2; out_edge_[v] = e1;
    legalize_.insert(legalize_.end(), {e2, g + 1});
    if (f == none) {
      he_[e] = none;
      he_[g] = none;
      return;
    }
    const std::uint32_t f1 = next(f), f2 = prev(f), d = tri_[f2];
    const std::uint32_t tf1 = he_[f1], sf1 = seg_[f1];
    const std::uint32_t k = new_triangle(v, a, d);
    tri_[f1] = v;  // (b, v, d): f = b -> v, f1 = v -> d, f2 = d -> b
    link(k + 1, tf1); seg_[k + 1] = sf1;
    link(f1, k + 2);
    seg_[f1] = none;
    seg_[k] = mark_ab;
    link(e, k);   // a -> v with v -> a
    link(f, g);   // b -> v with v -> b
    out_edge_[d] = f2;
    legalize_.insert(legalize_.end(), {f2, k + 1});
  }

  void outer_of(const std::vector<std::uint32_t>& inner, std::vector<std::uint32_t>& outer,
                std::vector<std::uint32_t>& marks) const {
    outer.resize(inner.size());
    marks.resize(inner.size());
    for (std::size_t j = 0; j < inner.size(); ++j) {
      outer[j] = he_[inner[j]];
      marks[j] = seg_[inner[j]];
    }
  }

  void link(std::uint32_t e, std::uint32_t f) {
    he_[e] = f;
    if (f != none) he_[f] = e;
  }

  //            W[c]
  //           /    \         the triangle (W[lo], W[hi], W[c]): half-edges base lo -> hi,
  //       e2 /      \ e1     e1 = hi -> c (polygon c..hi left to fill), e2 = c -> lo (lo..c)
  //         /        \.
  //     W[lo] -------- W[hi]
  //              e0
  /// Re-triangulates the cavity polygon W (see cut) into the free slots; returns the half-edge
  /// W[0] -> W[last]. Each sub-polygon's apex is its most Delaunay vertex (no other chain vertex
  /// inside its circle): that triangle is constrained Delaunay (Anglada 1997).
  std::uint32_t fill(const std::vector<std::uint32_t>& W, const std::vector<std::uint32_t>& outer,
                     const std::vector<std::uint32_t>& outer_seg) {
    std::uint32_t top = none;
    stack_.clear();
    stack_.push_back({0, static_cast<std::uint32_t>(W.size() - 1), none});
    while (!stack_.empty()) {
      const Task task = stack_.back();
      stack_.pop_back();
      if (task.hi == task.lo + 1) {  // a boundary edge of the cavity: join its outer triangle
        link(task.parent, outer[task.lo]);
        seg_[task.parent] = outer_seg[task.lo];
        continue;
      }
      std::uint32_t c = task.lo + 1;
      for (std::uint32_t i = task.lo + 2; i < task.hi; ++i)
        if (in_circle(W[task.lo], W[task.hi], W[c], W[i]) == Sign::positive) c = i;
      const std::uint32_t e0 = 3 * slots_.back();
      slots_.pop_back();
      tri_[e0] = W[task.lo];
      tri_[e0 + 1] = W[task.hi];
      tri_[e0 + 2] = W[c];
      seg_[e0] = seg_[e0 + 1] = seg_[e0 + 2] = none;
      out_edge_[W[task.lo]] = e0;
      out_edge_[W[task.hi]] = e0 + 1;
      out_edge_[W[c]] = e0 + 2;
      if (task.parent == none) {
        top = e0;
        he_[e0] = none;
      } else {
        link(e0, task.parent);
      }
      stack_.push_back({c, task.hi, e0 + 1});
      stack_.push_back({task.lo, c, e0 + 2});
    }
    return top;
  }

  struct Task {
    std::uint32_t lo, hi, parent;
  };

  const Kernel& kernel_;
  bool canonical_;
  std::vector<Point2>& p_;
  std::vector<std::uint32_t>& tri_;
  std::vector<std::uint32_t>& he_;
  std::vector<std::uint32_t>& seg_;
  std::vector<std::uint32_t> out_edge_;
  // Scratch of cut() and fill(), kept to avoid reallocation per segment.
  std::vector<std::uint32_t> left_, right_, left_in_, right_in_, slots_;
  std::vector<std::uint32_t> left_out_, right_out_, left_seg_, right_seg_;
  std::vector<Task> stack_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> crossed_, fresh_;
  std::vector<std::uint32_t> seen_, legalize_, search_;
  std::uint32_t generation_ = 0;
  CrossingPolicy policy_ = CrossingPolicy::reject;
  std::size_t added_limit_ = 0;  // vertices split may add before giving up
  static constexpr int max_split_depth = 200;  // nested splits (each one a recursion)
  int split_depth_ = 0;
  std::uint32_t input_count_ = 0;  // vertices below this are input points (never snapped to)
};

/// Constrains every segment that is already an edge of the triangulation -- outlines, the
/// boundaries of meshes: most segments of most inputs -- in one pass over the edges, the
/// segments listed by their smaller end; vertex numbers only, no predicate. The same marks as
/// ConstrainedMesh::insert would make (each edge gets the least index of the segments on it),
/// without a walk around each segment's end or a sort of the segments. Returns the segments
/// left to insert (ends distinct, not an edge), in index order.
inline std::vector<std::uint32_t> mark_segments_on_edges(const std::vector<std::uint32_t>& tri,
                                                         const std::vector<std::uint32_t>& he,
                                                         std::vector<std::uint32_t>& seg,
                                                         const std::vector<std::uint32_t>& vertex_of,
                                                         const Segment* segments, std::size_t m,
                                                         std::size_t vertex_count) {
  // first[v] .. first[v + 1]: the (larger end, index) of the segments whose smaller end is v.
  detail::huge_vector<std::uint32_t> first(vertex_count + 2, 0);
  for (std::size_t s = 0; s < m; ++s) {
    const std::uint32_t a = vertex_of[segments[s].a], b = vertex_of[segments[s].b];
    if (a != b) ++first[std::min(a, b) + 2];
  }
  for (std::size_t v = 2; v < first.size(); ++v) first[v] += first[v - 1];
  detail::huge_vector<std::pair<std::uint32_t, std::uint32_t>> ends(first.back());
  for (std::size_t s = 0; s < m; ++s) {
    const std::uint32_t a = vertex_of[segments[s].a], b = vertex_of[segments[s].b];
    if (a != b) ends[first[std::min(a, b) + 1]++] = {std::max(a, b), static_cast<std::uint32_t>(s)};
  }
  // Now first[v + 1] is where v's list ends and first[v] where it starts. Each list sorted (by
  // larger end, then index): an edge is found by a binary search, so a vertex that ends many
  // segments (a star: a centre joined to every point of a ring) costs O(log) per edge, not the
  // length of its list for each edge around it.
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (first[v + 1] - first[v] > 1) std::sort(ends.begin() + first[v], ends.begin() + first[v + 1]);
  detail::huge_vector<unsigned char> on_edge(m, 0);
  for (std::uint32_t e = 0; e < tri.size(); ++e) {
    const std::uint32_t twin = he[e];
    if (twin != none && twin < e) continue;  // each edge once
    const std::uint32_t u = tri[e], w = tri[next(e)];
    const std::uint32_t lo = std::min(u, w), hi = std::max(u, w);
    const auto begin = ends.begin() + first[lo], end = ends.begin() + first[lo + 1];
    auto k = end - begin > 8 ? std::lower_bound(begin, end, std::make_pair(hi, std::uint32_t{0})) : begin;
    while (k != end && k->first < hi) ++k;
    if (k == end || k->first != hi) continue;
    const std::uint32_t least = k->second;  // the least index on the edge: the first of its run
    for (; k != end && k->first == hi; ++k) on_edge[k->second] = 1;
    seg[e] = std::min(seg[e], least);
    if (twin != none) seg[twin] = seg[e];
  }
  std::vector<std::uint32_t> left;
  for (std::size_t s = 0; s < m; ++s)
    if (!on_edge[s] && vertex_of[segments[s].a] != vertex_of[segments[s].b])
      left.push_back(static_cast<std::uint32_t>(s));
  return left;
}

}  // namespace constrained_detail

/// The constrained Delaunay triangulation of points[0..n) and segments[0..m) (see constrained.h).
template <class Kernel>
ConstrainedTriangulation triangulate_constrained(const Point2* points, std::size_t n,
                                                 const Segment* segments, std::size_t m,
                                                 const ConstrainedOptions& options, Kernel& kernel) {
  static_assert(is_triangulation_kernel_v<Kernel>,
                "triangulate_constrained: Kernel must provide orient2d and incircle (see kernel_concept.h)");
  // segment_of holds 32-bit segment indices, none = 2^32 - 1 (and the insertion order packs an
  // index into 32 bits): more segments could not be named.
  constexpr std::size_t max_segments = Triangulation::none;
  if (m > max_segments)
    throw SegmentError("triangulate_constrained: " + std::to_string(m) + " segments, more than the " +
                           std::to_string(max_segments) + " that 32-bit segment indices can name",
                       SegmentError::none, SegmentError::none, "too many segments");
  for (std::size_t s = 0; s < m; ++s) {
    if (segments[s].a >= n || segments[s].b >= n) {
      throw SegmentError("segment " + std::to_string(s) + " (" + std::to_string(segments[s].a) + ", " +
                             std::to_string(segments[s].b) + ") names a point index >= n = " + std::to_string(n),
                         s, SegmentError::none, "names a point that does not exist");
    }
  }
  Triangulation t = triangulate(points, n, options.delaunay, kernel);
  ConstrainedTriangulation r;
  detail::reserve_huge_to_write(r.vertices, n);  // after the sweep, so its peak memory is not raised
  r.vertices.assign(points, points + n);
  r.triangles = std::move(t.triangles);
  r.halfedges = std::move(t.halfedges);
  r.hull = std::move(t.hull);
  r.vertex_of = std::move(t.vertex_of);
  r.stats = std::move(t.stats);
  detail::reserve_huge_to_write(r.segment_of, r.triangles.size());
  r.segment_of.assign(r.triangles.size(), Triangulation::none);
  // With no triangles (fewer than three distinct points, or all collinear) every segment lies on
  // the line, between hull points: nothing to insert.
  if (!r.triangles.empty()) {
    // Under reject the result does not depend on the order (it is canonical): the segments that
    // are edges already are marked in one pass, and the others go in an order near the sweep's,
    // from their end met first, so the walks stay in cache. Under split every segment goes in
    // the given order (the result depends on it).
    const bool reject = options.crossings == CrossingPolicy::reject;
    std::vector<std::uint32_t> left;
    if (reject)
      left = constrained_detail::mark_segments_on_edges(r.triangles, r.halfedges, r.segment_of, r.vertex_of,
                                                        segments, m, r.vertices.size());
    if (!reject || !left.empty()) {
      // Splits add at most one vertex per pair of crossing segments in exact arithmetic; the
      // limit only stops a cascade of rounding-induced crossings that would not settle.
      const std::size_t limit = n + 8 * (m + 1) * (m < 65536 ? m + 1 : 65536) + 1024;
      constrained_detail::ConstrainedMesh<Kernel> mesh(kernel, options.delaunay.canonical, options.crossings, limit,
                                                       r.vertices, r.triangles, r.halfedges, r.segment_of);
      const std::size_t listed = reject ? left.size() : m;
      std::vector<std::uint64_t> order;
      detail::reserve_huge_to_write(order, listed);
      order.resize(listed);
      std::size_t count = 0;
      for (std::size_t k = 0; k < listed; ++k) {
        const std::size_t s = reject ? left[k] : k;
        const std::uint32_t a = r.vertex_of[segments[s].a], b = r.vertex_of[segments[s].b];
        if (a == b) continue;
        const std::uint64_t key = reject ? std::min(mesh.locality_key(a), mesh.locality_key(b)) : 0;
        order[count++] = key << 32 | s;
      }
      order.resize(count);
      if (reject) {
        constrained_detail::sort_insertion_order(order);
      } else {
        // A segment over the same two ends as an earlier one is that segment (overlaps merge).
        // Under split it must not be inserted again: the earlier one's pieces bend at rounded
        // crossing points, and a second straight walk between the ends would lay a second
        // chain beside them.
        std::vector<std::uint64_t> ends(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) {
          const std::uint32_t s = static_cast<std::uint32_t>(order[k]);
          const std::uint32_t a = r.vertex_of[segments[s].a], b = r.vertex_of[segments[s].b];
          ends[k] = std::uint64_t{std::min(a, b)} << 32 | std::max(a, b);
        }
        std::vector<std::uint32_t> by_ends(order.size());
        for (std::uint32_t k = 0; k < by_ends.size(); ++k) by_ends[k] = k;
        std::stable_sort(by_ends.begin(), by_ends.end(), [&](std::uint32_t i, std::uint32_t j) { return ends[i] < ends[j]; });
        std::vector<bool> repeated(order.size(), false);
        for (std::size_t k = 1; k < by_ends.size(); ++k)
          repeated[by_ends[k]] = ends[by_ends[k]] == ends[by_ends[k - 1]];
        std::size_t kept = 0;
        for (std::size_t k = 0; k < order.size(); ++k)
          if (!repeated[k]) order[kept++] = order[k];
        order.resize(kept);
      }
      for (const std::uint64_t k : order) {
        const std::uint32_t s = static_cast<std::uint32_t>(k);
        std::uint32_t a = r.vertex_of[segments[s].a], b = r.vertex_of[segments[s].b];
        if (mesh.locality_key(b) < mesh.locality_key(a)) std::swap(a, b);
        mesh.insert(a, b, s, segments);
      }
    }
  }
  if (r.vertices.size() > n && !r.hull.empty()) {
    // A split on a hull edge added a hull vertex: the hull again from the boundary half-edges
    // (counter-clockwise, as the triangles are), from the same first vertex.
    std::vector<std::uint32_t> boundary_from(r.vertices.size(), Triangulation::none);
    for (std::uint32_t e = 0; e < r.halfedges.size(); ++e)
      if (r.halfedges[e] == Triangulation::none) boundary_from[r.triangles[e]] = e;
    const std::uint32_t first = r.hull[0];
    r.hull.clear();
    std::uint32_t v = first;
    do {
      r.hull.push_back(v);
      v = r.triangles[Triangulation::next(boundary_from[v])];
    } while (v != first && r.hull.size() <= r.vertices.size());
  }
  constrained_detail::apply_domain(kernel, r, options);
  return r;
}

/// The same with a default-constructed Kernel.
template <class Kernel = AdaptiveKernel>
ConstrainedTriangulation triangulate_constrained(const Point2* points, std::size_t n,
                                                 const Segment* segments, std::size_t m,
                                                 const ConstrainedOptions& options = {}) {
  Kernel kernel{};
  return triangulate_constrained(points, n, segments, m, options, kernel);
}

}  // namespace sweepcircle
