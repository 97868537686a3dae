// SPDX-License-Identifier: MIT
// sweepcircle: the domain of a constrained triangulation: exterior and holes eaten by flood fill
// across unconstrained edges, regions tagged (included by constrained/cdt.h).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace sweepcircle {
namespace constrained_detail {

/// For each seed, a triangle containing it (closed: a seed on an edge gets one of its two
/// triangles, the one with the smaller index), or none when it is outside every triangle.
/// Exact: orient2d only. Seeds sorted by x, each triangle tests the seeds within its x-range.
template <class Kernel>
std::vector<std::uint32_t> locate_seeds(const Kernel& kernel, const std::vector<Point2>& p,
                                        const std::vector<std::uint32_t>& tri,
                                        const std::vector<Point2>& seeds) {
  std::vector<std::uint32_t> found(seeds.size(), none);
  if (seeds.empty()) return found;
  std::vector<std::uint32_t> order(seeds.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return seeds[a].x < seeds[b].x; });
  const std::size_t T = tri.size() / 3;
  for (std::uint32_t t = 0; t < T; ++t) {
    const Point2 &a = p[tri[3 * t]], &b = p[tri[3 * t + 1]], &c = p[tri[3 * t + 2]];
    const double lo = std::min({a.x, b.x, c.x}), hi = std::max({a.x, b.x, c.x});
    auto it = std::lower_bound(order.begin(), order.end(), lo,
                               [&](std::uint32_t i, double x) { return seeds[i].x < x; });
    for (; it != order.end() && seeds[*it].x <= hi; ++it) {
      const Point2& q = seeds[*it];
      if (found[*it] != none) continue;
      if (kernel.orient2d(a, b, q) != Sign::negative && kernel.orient2d(b, c, q) != Sign::negative &&
          kernel.orient2d(c, a, q) != Sign::negative)
        found[*it] = t;
    }
  }
  return found;
}

/// Flood fill from triangle t across unconstrained edges, setting mark[] = value on every
/// triangle reached whose mark is not already `value`.
template <class Mark>
void flood(const std::vector<std::uint32_t>& he, const std::vector<std::uint32_t>& seg, std::uint32_t t,
           std::vector<Mark>& mark, Mark value, std::vector<std::uint32_t>& stack) {
  if (mark[t] == value) return;
  mark[t] = value;
  stack.assign(1, t);
  while (!stack.empty()) {
    const std::uint32_t u = stack.back();
    stack.pop_back();
    for (std::uint32_t e = 3 * u; e < 3 * u + 3; ++e) {
      const std::uint32_t o = he[e];
      if (o == none || seg[e] != none || mark[o / 3] == value) continue;
      mark[o / 3] = value;
      stack.push_back(o / 3);
    }
  }
}

/// Eats the triangles outside the domain and tags regions, compacting the arrays.
template <class Kernel>
void apply_domain(const Kernel& kernel, ConstrainedTriangulation& r, const ConstrainedOptions& options) {
  const std::vector<std::uint32_t>& he = r.halfedges;
  const std::vector<std::uint32_t>& seg = r.segment_of;
  const std::size_t T = r.triangles.size() / 3;
  std::vector<unsigned char> eaten(T, 0);
  std::vector<std::uint32_t> stack;
  if (options.domain == DomainRule::remove_exterior) {
    for (std::uint32_t e = 0; e < 3 * T; ++e)
      if (he[e] == none && seg[e] == none) flood(he, seg, e / 3, eaten, static_cast<unsigned char>(1), stack);
  } else if (options.domain == DomainRule::even_odd) {
    // Depth by a 0-1 breadth-first search: crossing a segment costs 1, any other edge 0; a
    // triangle on the hull starts at 0 over an unconstrained hull edge, 1 over a segment.
    std::vector<std::uint32_t> depth(T, none);
    std::deque<std::uint32_t> queue;
    for (std::uint32_t e = 0; e < 3 * T; ++e) {
      if (he[e] != none) continue;
      const std::uint32_t d = seg[e] == none ? 0 : 1, t = e / 3;
      if (d < depth[t]) {
        depth[t] = d;
        if (d == 0) queue.push_front(t); else queue.push_back(t);
      }
    }
    while (!queue.empty()) {
      const std::uint32_t u = queue.front();
      queue.pop_front();
      for (std::uint32_t e = 3 * u; e < 3 * u + 3; ++e) {
        const std::uint32_t o = he[e];
        if (o == none) continue;
        const std::uint32_t w = seg[e] == none ? 0 : 1, d = depth[u] + w;
        if (d < depth[o / 3]) {
          depth[o / 3] = d;
          if (w == 0) queue.push_front(o / 3); else queue.push_back(o / 3);
        }
      }
    }
    for (std::size_t t = 0; t < T; ++t) eaten[t] = depth[t] % 2 == 0;
  }
  for (std::uint32_t t : locate_seeds(kernel, r.vertices, r.triangles, options.holes))
    if (t != none) flood(he, seg, t, eaten, static_cast<unsigned char>(1), stack);

  r.region.assign(T, none);
  {
    std::vector<Point2> seeds;
    for (const RegionSeed& s : options.regions) seeds.push_back(s.point);
    const std::vector<std::uint32_t> at = locate_seeds(kernel, r.vertices, r.triangles, seeds);
    // A fill with a fresh value per seed, so a later seed overwrites an earlier one.
    for (std::uint32_t k = 0; k < at.size(); ++k)
      if (at[k] != none) flood(he, seg, at[k], r.region, k, stack);
  }

  // Compact: renumber the kept triangles, drop links to eaten ones.
  std::vector<std::uint32_t> new_id(T, none);
  std::uint32_t kept = 0;
  for (std::size_t t = 0; t < T; ++t)
    if (!eaten[t]) new_id[t] = kept++;
  if (kept == T) return;
  for (std::size_t t = 0; t < T; ++t) {
    const std::uint32_t u = new_id[t];
    if (u == none) continue;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t o = r.halfedges[3 * t + k];
      r.triangles[3 * u + k] = r.triangles[3 * t + k];
      r.segment_of[3 * u + k] = r.segment_of[3 * t + k];
      r.halfedges[3 * u + k] = o == none || new_id[o / 3] == none ? none : 3 * new_id[o / 3] + o % 3;
    }
    r.region[u] = r.region[t];
  }
  r.triangles.resize(3 * kept);
  r.halfedges.resize(3 * kept);
  r.segment_of.resize(3 * kept);
  r.region.resize(kept);
}

}  // namespace constrained_detail
}  // namespace sweepcircle
