// SPDX-License-Identifier: MIT
// sweepcircle: the domain of a constrained triangulation: exterior and holes eaten by flood fill
// across unconstrained edges, regions tagged (included by constrained/cdt.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "../detail/insertion_order.h"

namespace sweepcircle {
namespace constrained_detail {

/// For each seed, the first triangle containing it (closed: a seed on an edge or at a vertex
/// gets the containing triangle with the smallest index), or none when it is outside every
/// triangle or not finite. Exact: orient2d only. Seeds sorted by x, each triangle tests the
/// seeds within its x-range: O(T log k) and more where many seeds share an x-range.
template <class Kernel>
void scan_for_seeds(const Kernel& kernel, const std::vector<Point2>& p, const std::vector<std::uint32_t>& tri,
                    const std::vector<Point2>& seeds, std::vector<std::uint32_t>& found) {
  std::vector<std::uint32_t> order;
  for (std::uint32_t i = 0; i < seeds.size(); ++i)
    if (found[i] == none && std::isfinite(seeds[i].x) && std::isfinite(seeds[i].y)) order.push_back(i);
  if (order.empty()) return;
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
}

inline constexpr std::uint64_t none64 = ~std::uint64_t{0};

/// locate_seeds' answer for a seed q in the closed triangle t, whose edge k has q on its line
/// when zero[k]: t itself inside; on an edge, the smaller of its two triangles; at a vertex, the
/// smallest triangle around it.
inline std::uint32_t first_containing(const std::vector<std::uint32_t>& he, std::uint32_t t, const bool zero[3]) {
  const int zeros = zero[0] + zero[1] + zero[2];
  if (zeros == 0) return t;
  if (zeros == 1) {
    const std::uint32_t e = 3 * t + (zero[0] ? 0u : zero[1] ? 1u : 2u);
    return he[e] == none ? t : std::min(t, he[e] / 3);
  }
  // Two zeros: q is the vertex where the two edges meet, the start of the later one.
  const std::uint32_t e0 = 3 * t + (!zero[0] ? 2u : !zero[1] ? 0u : 1u);  // the edge leaving it after the zero edge into it
  std::uint32_t best = t, e = e0;
  for (;;) {  // counter-clockwise around the vertex: the half-edge leaving it in the next triangle
    const std::uint32_t twin = he[prev(e)];
    if (twin == none || twin == e0) break;
    e = twin;
    best = std::min(best, e / 3);
  }
  if (he[prev(e)] == none) {  // reached the hull: the rest clockwise from the start
    for (e = e0; he[e] != none;) {
      e = next(he[e]);
      best = std::min(best, e / 3);
    }
  }
  return best;
}

/// For each seed, the first triangle containing it (closed: a seed on an edge or at a vertex
/// gets the containing triangle with the smallest index), or none when it is outside every
/// triangle or not finite. The triangles must cover a convex region (the mesh before eating:
/// the convex hull). Exact: orient2d only. Each seed is found by a walk (a remembering
/// stochastic visibility walk) from the previous seed's triangle, the seeds along a Hilbert
/// curve: about sqrt(T k) steps for k seeds spread over T triangles, where testing every
/// triangle cost O(T log k). The walks share a budget of `budget` steps (default 4 T + 64 k);
/// should they run past it, the seeds left are found by scan_for_seeds.
template <class Kernel>
std::vector<std::uint32_t> locate_seeds(const Kernel& kernel, const std::vector<Point2>& p,
                                        const std::vector<std::uint32_t>& tri, const std::vector<std::uint32_t>& he,
                                        const std::vector<Point2>& seeds, std::uint64_t budget = none64) {
  std::vector<std::uint32_t> found(seeds.size(), none);
  const std::size_t T = tri.size() / 3;
  if (seeds.empty() || T == 0) return found;
  std::vector<std::uint32_t> order;
  for (std::uint32_t i = 0; i < seeds.size(); ++i)
    if (std::isfinite(seeds[i].x) && std::isfinite(seeds[i].y)) order.push_back(i);
  {
    detail::huge_vector<std::uint64_t> keys, scratch;
    detail::hilbert_order(seeds.data(), order.data(), order.data() + order.size(), keys, scratch);
  }
  detail::SplitMix64 rng{detail::brio_seed};
  if (budget == none64) budget = 4 * std::uint64_t{T} + 64 * std::uint64_t{order.size()};
  std::uint32_t t = 0;
  for (const std::uint32_t i : order) {
    const Point2& q = seeds[i];
    std::uint32_t entered = none;
    bool zero[3] = {false, false, false}, outside = false;
    for (;;) {
      if (budget-- == 0) {
        scan_for_seeds(kernel, p, tri, seeds, found);
        return found;
      }
      const std::uint32_t first = rng.below(3);
      bool moved = false;
      for (std::uint32_t j = 0; j < 3 && !moved; ++j) {
        const std::uint32_t k = (first + j) % 3, e = 3 * t + k;
        if (e == entered) {  // q is strictly inside the edge it came through
          zero[k] = false;
          continue;
        }
        const Sign o = kernel.orient2d(p[tri[e]], p[tri[next(e)]], q);
        zero[k] = o == Sign::zero;
        if (o != Sign::negative) continue;
        if (he[e] == none) {  // beyond a hull edge of a convex region: in no triangle
          outside = true;
          break;
        }
        entered = he[e];
        t = entered / 3;
        moved = true;
      }
      if (outside || !moved) break;
    }
    if (!outside) found[i] = first_containing(he, t, zero);
  }
  return found;
}

/// Flood fill from triangle t across unconstrained edges, setting mark[] = value on every
/// triangle reached whose mark is not already `value`.
template <class Mark, class Marks>
void flood(const std::vector<std::uint32_t>& he, const std::vector<std::uint32_t>& seg, std::uint32_t t,
           Marks& mark, Mark value, std::vector<std::uint32_t>& stack) {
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

/// The number of one bits (SWAR: the baseline x86-64 has no popcnt instruction).
inline std::uint32_t popcount64(std::uint64_t x) noexcept {
  x = x - ((x >> 1) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fULL;
  return static_cast<std::uint32_t>((x * 0x0101010101010101ULL) >> 56);
}

/// Eats the triangles outside the domain and tags regions, compacting the arrays.
template <class Kernel>
void apply_domain(const Kernel& kernel, ConstrainedTriangulation& r, const ConstrainedOptions& options) {
  const std::vector<std::uint32_t>& he = r.halfedges;
  const std::vector<std::uint32_t>& seg = r.segment_of;
  const std::size_t T = r.triangles.size() / 3;
  detail::huge_vector<unsigned char> eaten(T, 0);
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
  for (std::uint32_t t : locate_seeds(kernel, r.vertices, r.triangles, he, options.holes))
    if (t != none) flood(he, seg, t, eaten, static_cast<unsigned char>(1), stack);

  // Without region seeds every region is none: written once, after the compaction, at the kept
  // size (at 1M points on a plate with holes, half the triangles go: 8 MB written for 4).
  const bool tagged = !options.regions.empty();
  if (tagged) {
    detail::reserve_huge_to_write(r.region, T);
    r.region.assign(T, none);
    std::vector<Point2> seeds;
    for (const RegionSeed& s : options.regions) seeds.push_back(s.point);
    const std::vector<std::uint32_t> at = locate_seeds(kernel, r.vertices, r.triangles, he, seeds);
    // A fill with a fresh value per seed, so a later seed overwrites an earlier one.
    for (std::uint32_t k = 0; k < at.size(); ++k)
      if (at[k] != none) flood(he, seg, at[k], r.region, k, stack);
  }

  // Compact: renumber the kept triangles, drop links to eaten ones. The new number of a kept
  // triangle is the count of kept ones before it, read from a bit set of the kept triangles
  // and a count per word of it: a fifth of a megabyte per million triangles, in cache, where
  // an array of new numbers would be read at random (and faulted in fresh).
  const std::size_t words = (T + 63) / 64;
  std::vector<std::uint64_t> kept_bits(words, 0);
  std::vector<std::uint32_t> kept_before(words + 1, 0);
  for (std::size_t t = 0; t < T; ++t)
    if (!eaten[t]) kept_bits[t / 64] |= std::uint64_t{1} << (t % 64);
  for (std::size_t w = 0; w < words; ++w)
    kept_before[w + 1] = kept_before[w] + popcount64(kept_bits[w]);
  const std::uint32_t kept = kept_before[words];
  const auto untagged_regions = [&] {
    if (tagged) return;
    detail::reserve_huge_to_write(r.region, kept);
    r.region.assign(kept, none);
  };
  if (kept == T) return untagged_regions();
  const auto is_kept = [&](std::uint32_t t) { return (kept_bits[t / 64] >> (t % 64) & 1) != 0; };
  const auto new_id = [&](std::uint32_t t) {
    return kept_before[t / 64] + popcount64(kept_bits[t / 64] & ((std::uint64_t{1} << (t % 64)) - 1));
  };
  std::uint32_t u = 0;
  for (std::uint32_t t = 0; t < T; ++t) {
    if (!is_kept(t)) continue;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t o = r.halfedges[3 * t + k];
      r.triangles[3 * u + k] = r.triangles[3 * t + k];
      r.segment_of[3 * u + k] = r.segment_of[3 * t + k];
      r.halfedges[3 * u + k] = o == none || !is_kept(o / 3) ? none : 3 * new_id(o / 3) + o % 3;
    }
    if (tagged) r.region[u] = r.region[t];
    ++u;
  }
  r.triangles.resize(3 * kept);
  r.halfedges.resize(3 * kept);
  r.segment_of.resize(3 * kept);
  if (tagged) r.region.resize(kept);
  untagged_regions();
}

}  // namespace constrained_detail
}  // namespace sweepcircle
