// SPDX-License-Identifier: MIT
// sweepcircle: verify_constrained(), the exact verifier of a constrained Delaunay triangulation
// (included by constrained.h). Shares no code with the algorithm beyond the kernel's predicates.
//
// Layers:
//  1. The triangulation. When nothing was eaten (DomainRule::convex_hull, no holes), the result
//     must be a triangulation of the convex hull: the whole of verify() applies (indices,
//     orientation, half-edge pairing, convex boundary, 2m - b - 2 triangles, exact area, hull,
//     vertex_of) except its Delaunay test, replaced by layer 3. When triangles were eaten, the
//     local part: indices, counter-clockwise triangles, half-edges paired exactly as the
//     triangles' shared edges.
//  2. Constraints: every half-edge's segment mark names a segment it lies on (collinear, within
//     its extent), the same on both sides; every input segment (zero-length ones excepted) is a
//     chain of marked collinear edges from one end to the other (when nothing was eaten; with a
//     valid triangulation this also means no triangle crosses a segment). With crossings split
//     (added vertices), a path of marked edges from one end to the other, and every marked edge
//     at an input vertex off its segment on a simple path between the segment's ends over edges
//     marked with it or a smaller index (an edge several segments' pieces share carries the
//     smallest; by Menger's theorem, a flow of two; when triangles were eaten, between any two
//     of the ends and the domain boundary's vertices). The pieces bend at rounded crossing
//     points (and at input vertices an earlier, straight piece passed through); how far they
//     stray from the input line is not checked (see CrossingPolicy::split).
//  3. Constrained Delaunay: every unmarked interior edge is locally Delaunay (exact in-circle).
//  4. Domain: every boundary half-edge is a segment or a convex hull edge (only segments when
//     the exterior is eaten); no hole seed strictly inside a kept triangle; regions constant
//     across unconstrained edges and in range.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sweepcircle {

enum class ConstrainedViolationKind {
  triangulation,            ///< a violation found by verify() (layer 1; see the report's base)
  bad_shape,                ///< array sizes or vertex indices inconsistent
  clockwise_triangle,       ///< a triangle not strictly counter-clockwise (eaten domains)
  halfedge_mismatch,        ///< halfedges not the pairing of shared edges (eaten domains)
  bad_segment_mark,         ///< segment_of names a segment the edge does not lie on, or differs across the edge
  segment_not_covered,      ///< an input segment is not a chain of marked output edges
  not_constrained_delaunay, ///< an unconstrained edge with the opposite vertex strictly inside
  domain_boundary,          ///< a boundary half-edge that is neither a segment nor allowed hull edge
  hole_not_eaten,           ///< a hole seed strictly inside a kept triangle
  bad_region,               ///< a region index out of range, or different across an unconstrained edge
};

inline const char* violation_name(ConstrainedViolationKind kind) noexcept {
  switch (kind) {
    case ConstrainedViolationKind::triangulation: return "triangulation";
    case ConstrainedViolationKind::bad_shape: return "bad_shape";
    case ConstrainedViolationKind::clockwise_triangle: return "clockwise_triangle";
    case ConstrainedViolationKind::halfedge_mismatch: return "halfedge_mismatch";
    case ConstrainedViolationKind::bad_segment_mark: return "bad_segment_mark";
    case ConstrainedViolationKind::segment_not_covered: return "segment_not_covered";
    case ConstrainedViolationKind::not_constrained_delaunay: return "not_constrained_delaunay";
    case ConstrainedViolationKind::domain_boundary: return "domain_boundary";
    case ConstrainedViolationKind::hole_not_eaten: return "hole_not_eaten";
    case ConstrainedViolationKind::bad_region: return "bad_region";
  }
  return "unknown";
}

struct ConstrainedViolation {
  ConstrainedViolationKind kind;
  std::string message;
};

struct ConstrainedVerifyReport {
  static constexpr std::size_t max_reported = 20;  ///< details stored per kind
  /// Layer 1 when nothing was eaten: verify()'s report (its not_delaunay entries dropped).
  VerifyReport triangulation;
  std::vector<ConstrainedViolation> violations;  ///< at most max_reported per kind
  std::vector<std::size_t> counts = std::vector<std::size_t>(10, 0);  ///< per kind, all found

  bool ok() const noexcept { return violations.empty(); }
  std::size_t count(ConstrainedViolationKind kind) const noexcept {
    return counts[static_cast<std::size_t>(kind)];
  }
  /// One line per violation ("ok\n" when none).
  std::string summary() const {
    if (ok()) return "ok\n";
    std::string s;
    for (const ConstrainedViolation& v : violations) s += std::string(violation_name(v.kind)) + ": " + v.message + "\n";
    return s;
  }
  void add(ConstrainedViolationKind kind, const std::string& message) {
    if (counts[static_cast<std::size_t>(kind)]++ < max_reported) violations.push_back({kind, message});
  }
};

namespace constrained_verify_detail {

constexpr std::uint32_t none = Triangulation::none;
inline std::size_t next(std::size_t e) { return Triangulation::next(static_cast<std::uint32_t>(e)); }  // (E < 2^32)
inline std::string num(std::size_t v) { return std::to_string(v); }

/// Whether c, on the line through a and b, lies on the closed segment a-b (exact comparisons).
inline bool between(const Point2& a, const Point2& b, const Point2& c) {
  const bool up = lexicographically_less(a, b);
  const Point2& lo = up ? a : b;
  const Point2& hi = up ? b : a;
  return !lexicographically_less(c, lo) && !lexicographically_less(hi, c);
}

/// Whether the edge u-w lies on a simple path between two of the distinct vertices `ends`, over
/// the edges keep(e) accepts (e a half-edge in the adjacency `start`/`adj` of vertices). By
/// Menger's theorem, iff two vertex-disjoint paths without u-w join `ends` to {u, w}: a
/// unit-capacity flow of two (vertices split into in and out, two breadth-first augmentations),
/// over the part of the graph reachable from `ends`.
template <class Keep>
bool on_simple_path(const std::vector<std::uint32_t>& ends, std::uint32_t u, std::uint32_t w,
                    const std::vector<std::uint32_t>& start, const std::vector<std::uint32_t>& adj,
                    const std::vector<std::uint32_t>& tri, std::vector<std::uint32_t>& local_id, Keep keep) {
  const auto other = [&](std::uint32_t e, std::uint32_t x) { return tri[e] == x ? tri[next(e)] : tri[e]; };
  const auto usable = [&](std::uint32_t e, std::uint32_t x) {
    const std::uint32_t y = other(e, x);
    return keep(e) && !((x == u && y == w) || (x == w && y == u));
  };
  // Local numbering of the vertices reachable from `ends` (local_id: none for every vertex on
  // entry, restored on return).
  std::vector<std::uint32_t> vertices;
  for (const std::uint32_t x : ends)
    if (local_id[x] == none) {
      local_id[x] = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(x);
    }
  const std::size_t sources = vertices.size();
  for (std::size_t k = 0; k < vertices.size(); ++k)
    for (std::uint32_t j = start[vertices[k]]; j < start[vertices[k] + 1]; ++j) {
      if (!usable(adj[j], vertices[k])) continue;
      const std::uint32_t y = other(adj[j], vertices[k]);
      if (local_id[y] == none) {
        local_id[y] = static_cast<std::uint32_t>(vertices.size());
        vertices.push_back(y);
      }
    }
  struct Restore {
    std::vector<std::uint32_t>& ids;
    const std::vector<std::uint32_t>& vertices;
    ~Restore() {
      for (const std::uint32_t x : vertices) ids[x] = none;
    }
  } restore{local_id, vertices};
  const auto local = [&](std::uint32_t x) { return local_id[x]; };
  if (local(u) == none && local(w) == none) return false;
  struct Arc { std::uint32_t to, cap, rev; };
  const std::uint32_t K = static_cast<std::uint32_t>(vertices.size()), S = 2 * K, T = 2 * K + 1;
  std::vector<std::vector<Arc>> g(2 * K + 2);
  const auto arc = [&](std::uint32_t x, std::uint32_t y) {
    g[x].push_back({y, 1, static_cast<std::uint32_t>(g[y].size())});
    g[y].push_back({x, 0, static_cast<std::uint32_t>(g[x].size() - 1)});
  };
  for (std::uint32_t k = 0; k < K; ++k) {
    arc(2 * k, 2 * k + 1);  // in -> out: each vertex on one path at most
    for (std::uint32_t j = start[vertices[k]]; j < start[vertices[k] + 1]; ++j)
      if (usable(adj[j], vertices[k])) arc(2 * k + 1, 2 * local(other(adj[j], vertices[k])));
  }
  for (std::uint32_t k = 0; k < sources; ++k) arc(S, 2 * k);
  for (const std::uint32_t x : {u, w})
    if (local(x) != none) arc(2 * local(x) + 1, T);
  int flow = 0;
  for (; flow < 2; ++flow) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> via(g.size(), {none, none});  // (node, arc)
    std::vector<std::uint32_t> queue = {S};
    via[S] = {S, none};
    for (std::size_t k = 0; k < queue.size() && via[T].first == none; ++k)
      for (std::uint32_t i = 0; i < g[queue[k]].size(); ++i) {
        const Arc& c = g[queue[k]][i];
        if (c.cap == 0 || via[c.to].first != none) continue;
        via[c.to] = {queue[k], i};
        queue.push_back(c.to);
      }
    if (via[T].first == none) break;
    for (std::uint32_t x = T; x != S; x = via[x].first) {
      Arc& c = g[via[x].first][via[x].second];
      --c.cap;
      ++g[x][c.rev].cap;
    }
  }
  return flow == 2;
}

}  // namespace constrained_verify_detail

/// Checks, exactly, that r is the constrained Delaunay triangulation of r.vertices and
/// segments[0..m) with options' domain (see the layers above).
inline ConstrainedVerifyReport verify_constrained(const ConstrainedTriangulation& r, const Segment* segments,
                                                  std::size_t m, const ConstrainedOptions& options = {}) {
  using namespace constrained_verify_detail;
  using K = ConstrainedViolationKind;
  ConstrainedVerifyReport report;
  const std::vector<Point2>& p = r.vertices;
  const std::vector<std::uint32_t>& tri = r.triangles;
  const std::vector<std::uint32_t>& he = r.halfedges;
  const std::vector<std::uint32_t>& seg = r.segment_of;
  const std::size_t N = p.size(), T = tri.size() / 3, E = 3 * T;
  const std::size_t n = r.vertex_of.size();

  // Shape: everything below indexes by these.
  if (tri.size() % 3 != 0 || he.size() != E || seg.size() != E || r.region.size() != T || n > N) {
    report.add(K::bad_shape, "array sizes: " + num(tri.size()) + " triangle entries, " + num(he.size()) + " halfedges, " +
                                 num(seg.size()) + " segment marks, " + num(r.region.size()) + " regions, " +
                                 num(n) + " input points of " + num(N) + " vertices");
    return report;
  }
  for (std::size_t e = 0; e < E; ++e) {
    if (tri[e] >= N || (he[e] != none && he[e] >= E) || (seg[e] != none && seg[e] >= m)) {
      report.add(K::bad_shape, "half-edge " + num(e) + " names a vertex, twin or segment out of range");
      return report;
    }
  }
  for (std::size_t s = 0; s < m; ++s) {
    if (segments[s].a >= n || segments[s].b >= n) {
      report.add(K::bad_shape, "segment " + num(s) + " names a point index >= n = " + num(n));
      return report;
    }
  }

  // Layer 1.
  const bool eaten = options.domain != DomainRule::convex_hull || !options.holes.empty();
  if (!eaten) {
    Triangulation t;
    t.triangles = tri;
    t.halfedges = he;
    t.hull = r.hull;
    t.vertex_of = r.vertex_of;
    t.vertex_of.resize(N);
    for (std::size_t i = n; i < N; ++i) t.vertex_of[i] = static_cast<std::uint32_t>(i);
    VerifyReport base = verify(p.data(), N, t);
    for (const Violation& v : base.violations)
      if (v.kind != ViolationKind::not_delaunay) report.triangulation.violations.push_back(v);
    report.triangulation.counts = base.counts;
    if (report.triangulation.counts.size() > static_cast<std::size_t>(ViolationKind::not_delaunay))
      report.triangulation.counts[static_cast<std::size_t>(ViolationKind::not_delaunay)] = 0;
    for (const Violation& v : report.triangulation.violations) report.add(K::triangulation, v.message);
    if (!report.triangulation.ok()) return report;
  } else {
    for (std::size_t t = 0; t < T; ++t) {
      if (orient2d(p[tri[3 * t]], p[tri[3 * t + 1]], p[tri[3 * t + 2]]) != Sign::positive)
        report.add(K::clockwise_triangle, "triangle " + num(t) + " is not counter-clockwise");
    }
    // Shared edges by sorting (min, max) vertex keys: at most two half-edges each, opposite, and
    // then exactly each other's twins; a lone half-edge has none.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(E);
    for (std::size_t e = 0; e < E; ++e) {
      const std::uint64_t u = tri[e], w = tri[next(e)];
      keys[e] = {std::min(u, w) << 32 | std::max(u, w), static_cast<std::uint32_t>(e)};
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t k = 0; k < E;) {
      std::size_t end = k + 1;
      while (end < E && keys[end].first == keys[k].first) ++end;
      const std::uint32_t e = keys[k].second;
      const bool ok = end - k == 1 ? he[e] == none
                                   : end - k == 2 && he[e] == keys[k + 1].second && he[keys[k + 1].second] == e &&
                                         tri[e] != tri[keys[k + 1].second];
      if (!ok) report.add(K::halfedge_mismatch, "the edge of half-edge " + num(e) + " is used by " + num(end - k) +
                                                    " half-edges or not paired as its triangles share it");
      k = end;
    }
    if (!report.ok()) return report;
  }

  // Layer 2: marks. With crossings split (vertices added), the pieces through a rounded
  // crossing point are off the segment's line, and an input vertex exactly on such a piece
  // splits it: an edge at an input vertex off its segment is then checked by the coverage
  // below (it must lie on the path of marked edges found for a segment).
  const bool split = N > n;
  std::vector<std::uint32_t> deferred;
  for (std::size_t e = 0; e < E; ++e) {
    const std::uint32_t s = seg[e];
    if (he[e] != none && seg[he[e]] != s) {
      report.add(K::bad_segment_mark, "half-edge " + num(e) + " and its twin carry different segments");
      continue;
    }
    if (s == none) continue;
    const Point2 &a = p[segments[s].a], &b = p[segments[s].b];
    // A vertex the algorithm added (a rounded crossing point) need not be on the segment.
    const auto on = [&](std::uint32_t v) {
      return v >= n || (orient2d(a, b, p[v]) == Sign::zero && between(a, b, p[v]));
    };
    if (!on(tri[e]) || !on(tri[next(e)])) {
      if (split && T > 0) {
        deferred.push_back(static_cast<std::uint32_t>(e));
        continue;
      }
      report.add(K::bad_segment_mark, "half-edge " + num(e) + " (" + num(tri[e]) + ", " + num(tri[next(e)]) +
                                          ") does not lie on segment " + num(s));
    }
  }
  // Coverage: from one end, step along an edge to a vertex of the segment strictly nearer the other.
  // (When triangles were eaten, only the deferred marks: a segment's chain may be cut by eaten
  // regions, so coverage is not checked, but a deferred mark must still be on a simple path
  // between its segment's ends over the edges left.)
  if (T > 0 && (!eaten || !deferred.empty())) {
    std::vector<std::uint32_t> start(N + 1, 0), adj;
    for (std::size_t e = 0; e < E; ++e) {
      ++start[tri[e] + 1];
      if (he[e] == none) ++start[tri[next(e)] + 1];
    }
    for (std::size_t i = 0; i < N; ++i) start[i + 1] += start[i];
    adj.resize(start[N]);
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t e = 0; e < E; ++e) {
        adj[fill[tri[e]]++] = static_cast<std::uint32_t>(e);
        if (he[e] == none) adj[fill[tri[next(e)]]++] = static_cast<std::uint32_t>(e);
      }
    }
    std::vector<std::uint32_t> stamp(split ? N : 0, none), cost(split ? N : 0), via(split ? N : 0), deque;
    std::vector<bool> on_path(split ? E : 0, false);
    for (std::size_t s = 0; s < (eaten ? 0 : m); ++s) {
      const std::uint32_t a = r.vertex_of[segments[s].a], b = r.vertex_of[segments[s].b];
      if (a == b) continue;
      if (split) {
        // Crossings were split: a path of edges marked s or a smaller index (an edge shared by
        // several segments' pieces carries the smallest), the one with the fewest edges marked
        // with another segment (0-1 breadth-first search). Larger indices are not followed: a
        // later segment over the same ends (a duplicate, or pieces of near-concurrent ones)
        // may bend through other split points, and a path along it could bypass s's own pieces.
        stamp[a] = static_cast<std::uint32_t>(s), cost[a] = 0, via[a] = none;
        deque.assign(1, a);
        for (std::size_t head = 0; head < deque.size();) {  // a deque in a vector: front part below head
          const std::uint32_t u = deque[head++];
          if (u == b) break;
          for (std::uint32_t j = start[u]; j < start[u + 1]; ++j) {
            const std::uint32_t e = adj[j], w = tri[e] == u ? tri[next(e)] : tri[e];
            if (seg[e] == none || seg[e] > s) continue;
            const std::uint32_t c = cost[u] + (seg[e] == s ? 0 : 1);
            if (stamp[w] == s && cost[w] <= c) continue;
            stamp[w] = static_cast<std::uint32_t>(s), cost[w] = c, via[w] = e;
            if (seg[e] == s && head > 0) deque[--head] = w;  // cost 0: next
            else if (seg[e] == s) deque.insert(deque.begin(), w);
            else deque.push_back(w);
          }
        }
        if (stamp[b] != s) {
          report.add(K::segment_not_covered, "segment " + num(s) + " (" + num(a) + ", " + num(b) +
                                                 "): no path of marked edges joins its ends");
          continue;
        }
        std::size_t steps = 0;
        for (std::uint32_t w = b; w != a && steps < N; ++steps) {
          const std::uint32_t e = via[w];
          if (seg[e] == s) {  // only s's own marks: an edge marked s must lie on s's pieces
            on_path[e] = true;
            if (he[e] != none) on_path[he[e]] = true;
          }
          w = tri[e] == w ? tri[next(e)] : tri[e];
        }
        continue;
      }
      std::uint32_t u = a;
      while (u != b) {
        std::uint32_t step = none;
        for (std::uint32_t k = start[u]; k < start[u + 1] && step == none; ++k) {
          const std::uint32_t e = adj[k], w = tri[e] == u ? tri[next(e)] : tri[e];
          if (seg[e] != none && orient2d(p[a], p[b], p[w]) == Sign::zero && between(p[u], p[b], p[w]) && w != u)
            step = w;
        }
        if (step == none) {
          report.add(K::segment_not_covered, "segment " + num(s) + " (" + num(a) + ", " + num(b) +
                                                 "): no marked edge continues it from vertex " + num(u));
          break;
        }
        u = step;
      }
    }
    // A marked edge at an input vertex off its segment s: on the path found for s, or (the
    // path found has the fewest foreign marks, s's own pieces may take more) on some
    // simple path between s's ends over edges marked s or smaller, the ones s's pieces can lie
    // on. When triangles were eaten, s's chain may be cut where it crossed an eaten region
    // (the cut is at a vertex on the domain's boundary): between any two of s's ends and the
    // boundary's vertices.
    std::vector<std::uint32_t> local_id(deferred.empty() ? 0 : N, none), boundary;
    if (eaten && !deferred.empty()) {
      std::vector<bool> on_boundary(N, false);
      for (std::size_t e = 0; e < E; ++e)
        if (he[e] == none) on_boundary[tri[e]] = on_boundary[tri[next(e)]] = true;
      for (std::uint32_t v = 0; v < N; ++v)
        if (on_boundary[v]) boundary.push_back(v);
    }
    std::vector<std::uint32_t> ends;
    // An edge and its twin are both deferred (the twin first, at a smaller index): one search.
    std::vector<char> accepted(deferred.empty() ? 0 : E, 0);
    const auto off_every_path = [&](std::uint32_t e) {
      report.add(K::bad_segment_mark, "half-edge " + num(e) + " (" + num(tri[e]) + ", " + num(tri[next(e)]) +
                                          ") does not lie on segment " + num(seg[e]) + " nor on the path of its pieces");
    };
    for (std::uint32_t e : deferred) {
      if (on_path[e]) continue;
      if (he[e] != none && he[e] < e) {
        if (!accepted[he[e]]) off_every_path(e);
        continue;
      }
      ends.assign({r.vertex_of[segments[seg[e]].a], r.vertex_of[segments[seg[e]].b]});
      ends.insert(ends.end(), boundary.begin(), boundary.end());
      accepted[e] = on_simple_path(ends, tri[e], tri[next(e)], start, adj, tri, local_id,
                                   [&](std::uint32_t f) { return seg[f] != none && seg[f] <= seg[e]; });
      if (!accepted[e]) off_every_path(e);
    }
  }

  // Layer 3.
  for (std::size_t e = 0; e < E; ++e) {
    const std::uint32_t t = he[e];
    if (t == none || t < e || seg[e] != none) continue;
    const std::uint32_t a = tri[e], b = tri[next(e)], c = tri[next(next(e))], d = tri[next(next(t))];
    if (incircle(p[a], p[b], p[c], p[d]) == Sign::positive)
      report.add(K::not_constrained_delaunay, "edge (" + num(a) + ", " + num(b) + "): vertex " + num(d) +
                                                  " is inside the circle through " + num(a) + ", " + num(b) +
                                                  ", " + num(c));
  }

  // Layer 4.
  {
    std::vector<std::uint64_t> hull_edges;
    const std::vector<std::uint32_t>& h = r.hull;
    if (options.domain == DomainRule::convex_hull)
      for (std::size_t i = 0; i < h.size(); ++i) hull_edges.push_back(std::uint64_t(h[i]) << 32 | h[(i + 1) % h.size()]);
    std::sort(hull_edges.begin(), hull_edges.end());
    for (std::size_t e = 0; e < E; ++e) {
      if (he[e] != none || seg[e] != none) continue;
      const std::uint64_t key = std::uint64_t(tri[e]) << 32 | tri[next(e)];
      if (!std::binary_search(hull_edges.begin(), hull_edges.end(), key))
        report.add(K::domain_boundary, "boundary half-edge " + num(e) + " (" + num(tri[e]) + ", " +
                                           num(tri[next(e)]) + ") is neither a segment nor a hull edge");
    }
  }
  if (!options.holes.empty()) {
    // Each hole seed strictly inside a kept triangle is reported once, with the first such
    // triangle. Seeds sorted by x: a triangle tests only those in its bounding box (a plate
    // with 10^4 holes would otherwise cost 10^4 passes over the triangles).
    std::vector<std::uint32_t> by_x(options.holes.size());
    for (std::uint32_t k = 0; k < by_x.size(); ++k) by_x[k] = k;
    std::sort(by_x.begin(), by_x.end(), [&](std::uint32_t i, std::uint32_t j) {
      return options.holes[i].x < options.holes[j].x || (options.holes[i].x == options.holes[j].x && i < j);
    });
    std::vector<std::uint32_t> first_kept(options.holes.size(), none);
    for (std::size_t t = 0; t < T; ++t) {
      const Point2 &a = p[tri[3 * t]], &b = p[tri[3 * t + 1]], &c = p[tri[3 * t + 2]];
      const double x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
      const double y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
      auto i = std::lower_bound(by_x.begin(), by_x.end(), x0,
                                [&](std::uint32_t k, double x) { return options.holes[k].x < x; });
      for (; i != by_x.end() && options.holes[*i].x <= x1; ++i) {
        const Point2& q = options.holes[*i];
        if (first_kept[*i] != none || q.y < y0 || q.y > y1) continue;
        if (orient2d(a, b, q) == Sign::positive && orient2d(b, c, q) == Sign::positive &&
            orient2d(c, a, q) == Sign::positive)
          first_kept[*i] = static_cast<std::uint32_t>(t);
      }
    }
    for (std::size_t k = 0; k < first_kept.size(); ++k)
      if (first_kept[k] != none)
        report.add(K::hole_not_eaten, "hole seed " + num(k) + " lies inside kept triangle " + num(first_kept[k]));
  }
  for (std::size_t t = 0; t < T; ++t) {
    if (r.region[t] != none && r.region[t] >= options.regions.size())
      report.add(K::bad_region, "triangle " + num(t) + " has region " + num(r.region[t]));
  }
  for (std::size_t e = 0; e < E; ++e) {
    if (he[e] != none && seg[e] == none && r.region[e / 3] != r.region[he[e] / 3])
      report.add(K::bad_region, "triangles " + num(e / 3) + " and " + num(he[e] / 3) +
                                    " share an unconstrained edge but not their region");
  }
  return report;
}

}  // namespace sweepcircle
