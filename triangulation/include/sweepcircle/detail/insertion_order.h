// SPDX-License-Identifier: MIT
// sweepcircle: the order of randomised incremental insertion -- a biased randomised insertion
// order (BRIO; Amenta, Choi & Rote 2003) with a Hilbert order inside each round.
//
// BRIO: each site joins a random round, the last with probability 1/2, the one before with 1/4,
// ... (rounds of doubling size), so each round is a random sample about the size of everything
// before it; that keeps the expected
// total structural change O(n) and the expected running time O(n log n) for every input, the
// expectation taken over the permutation only. Inside a round the sites follow a Hilbert curve
// so that each is located by a short walk from the previous one (Buchin 2009 analyses this
// combination). All sites are put in Hilbert order once -- keys on a 2^16 x 2^16 grid over their
// bounding box, radix-sorted; a cell holding many sites (clusters, a far point, wildly different
// scales) is ordered the same way inside its own bounding box, and past a few levels by median
// splits -- and each round takes its sites in that order: the order of a subset along a fixed
// curve is the curve's order of the subset. O(n) per level; keys, unlike median splits, keep
// the sites of an outline's side in curve order (a third of the walk steps on outlines).
//
// Deterministic: the permutation comes from a fixed-seed splitmix64, not from std's
// implementation-defined distributions, so every run on every machine gives the same order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <sweepcircle/types.h>

#include "huge_pages.h"

namespace sweepcircle {
namespace detail {

/// splitmix64 (Steele, Lea & Flood 2014): a tiny generator with a fully specified output.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, bound) (bound > 0), by Lemire's multiply-shift (bias below 2^-32 for the
  /// sizes here; only the speed of the algorithm depends on it, never the result).
  std::uint32_t below(std::uint32_t bound) noexcept {
    return static_cast<std::uint32_t>(((next() >> 32) * bound) >> 32);
  }
};

/// The fixed seed of the insertion order (any constant: the triangles never depend on it).
inline constexpr std::uint64_t brio_seed = 0x5eedc1a55eedc1a5u;

/// Ranges of at most this many sites are left in any order: so few do not matter.
inline constexpr std::ptrdiff_t hilbert_leaf = 8;

struct HilbertItem {
  double x, y;
  std::uint32_t index;
};

/// Splits [b, e) at its median along one axis (ByX), ascending when Up. Ties on the cut axis are
/// broken by the other axis: points on an axis-parallel line (the sides of outlines) would
/// otherwise be split arbitrarily, interleaved, and walked to and fro at every level.
template <bool ByX, bool Up>
HilbertItem* median_cut(HilbertItem* b, HilbertItem* e) {
  HilbertItem* m = b + (e - b) / 2;
  std::nth_element(b, m, e, [](const HilbertItem& p, const HilbertItem& q) {
    const double u = ByX ? p.x : p.y, v = ByX ? q.x : q.y;
    if (u != v) return Up ? u < v : u > v;
    const double s = ByX ? p.y : p.x, t = ByX ? q.y : q.x;
    return Up ? s < t : s > t;
  });
  return m;
}

/// Orders [begin, end) along a Hilbert curve by median splits: the range is cut at the median of
/// its first axis, each half at the median of the other axis, and the four quarters are visited
/// in the order (and with the orientations) of the curve. XFirst: the first cut is in x; UpX /
/// UpY: whether the curve runs towards larger x / y.
template <bool XFirst, bool UpX, bool UpY>
void hilbert_sort(HilbertItem* begin, HilbertItem* end) {
  if (end - begin <= hilbert_leaf) return;
  // First axis a (up when ua), second axis b (up when ub).
  constexpr bool ua = XFirst ? UpX : UpY, ub = XFirst ? UpY : UpX;
  HilbertItem* m2 = median_cut<XFirst, ua>(begin, end);
  HilbertItem* m1 = median_cut<!XFirst, ub>(begin, m2);
  HilbertItem* m3 = median_cut<!XFirst, !ub>(m2, end);
  hilbert_sort<!XFirst, UpX, UpY>(begin, m1);
  hilbert_sort<XFirst, UpX, UpY>(m1, m2);
  hilbert_sort<XFirst, UpX, UpY>(m2, m3);
  hilbert_sort<!XFirst, !UpX, !UpY>(m3, end);
}

/// The Hilbert curve as a finite-state machine. Level by level from the top bit, a cell's two
/// bits (rx, ry) pick its quadrant; the quadrant's digit along the curve is (3 * rx) ^ ry, and
/// the sub-curve inside quadrants with ry = 0 is transposed (and, when rx = 1, also reflected in
/// both axes), which changes how the lower bits are read. The state is that transform: bit 0,
/// both axes complemented; bit 1, axes swapped (the two commute).
struct HilbertStep {
  std::uint32_t digit, state;
};
constexpr HilbertStep hilbert_step(std::uint32_t state, std::uint32_t x_bit, std::uint32_t y_bit) noexcept {
  const std::uint32_t flip = state & 1u, swap = state >> 1;
  const std::uint32_t rx = (swap ? y_bit : x_bit) ^ flip, ry = (swap ? x_bit : y_bit) ^ flip;
  const std::uint32_t next = ry ? state : (state ^ rx) ^ 2u;
  return {(3 * rx) ^ ry, next};
}

/// hilbert_step applied to four levels at once: entry [state << 8 | x nibble << 4 | y nibble]
/// holds the four digits (8 bits) and the state after them (bits 8-9). 2 KiB, so one lookup per
/// four levels and no data-dependent branches.
struct HilbertTable {
  std::uint16_t entry[4 * 256];
  constexpr HilbertTable() : entry() {
    for (std::uint32_t i = 0; i < 4 * 256; ++i) {
      std::uint32_t state = i >> 8, digits = 0;
      for (std::uint32_t level = 4; level-- > 0;) {
        const HilbertStep s = hilbert_step(state, (i >> (4 + level)) & 1u, (i >> level) & 1u);
        digits = digits << 2 | s.digit;
        state = s.state;
      }
      entry[i] = static_cast<std::uint16_t>(state << 8 | digits);
    }
  }
};
inline constexpr HilbertTable hilbert_table{};

/// The cell's position along the Hilbert curve through the 2^16 x 2^16 grid (x, y < 2^16).
inline std::uint32_t hilbert_index(std::uint32_t x, std::uint32_t y) noexcept {
  std::uint32_t d = 0, state = 0;
  for (int shift = 12; shift >= 0; shift -= 4) {
    const std::uint32_t e = hilbert_table.entry[state << 8 | ((x >> shift) & 15u) << 4 | ((y >> shift) & 15u)];
    d = d << 8 | (e & 0xffu);
    state = e >> 8;
  }
  return d;
}

/// Orders the sites [begin, end) (indices into pts) along the Hilbert curve of their bounding
/// box's 2^16 grid; a cell of more than hilbert_leaf sites is ordered inside its own bounding
/// box, recursively, and below max_depth levels by median splits (hilbert_sort).
/// keys/scratch: reused buffers.
inline void hilbert_order(const Point2* pts, std::uint32_t* begin, std::uint32_t* end,
                          huge_vector<std::uint64_t>& keys, huge_vector<std::uint64_t>& scratch, int depth = 0) {
  constexpr int max_depth = 6;
  if (end - begin <= hilbert_leaf) return;
  const std::size_t n = static_cast<std::size_t>(end - begin);
  if (depth >= max_depth) {
    std::vector<HilbertItem> items;
    items.reserve(n);
    for (const std::uint32_t* v = begin; v != end; ++v) items.push_back({pts[*v].x, pts[*v].y, *v});
    hilbert_sort<true, true, true>(items.data(), items.data() + n);
    for (std::size_t i = 0; i < n; ++i) begin[i] = items[i].index;
    return;
  }
  double x0 = pts[*begin].x, x1 = x0, y0 = pts[*begin].y, y1 = y0;
  for (const std::uint32_t* v = begin; v != end; ++v) {
    const Point2& p = pts[*v];
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  // Halved coordinates: the width of any finite box is then finite. A width so small that
  // 65535 / width overflows is divided by instead (only the speed depends on these cells).
  // Square cells (one width for both axes): cells stretched to the box's aspect ratio would
  // make curve neighbours far apart along the long axis (walks across thin fans).
  const double hx = 0.5 * x0, hy = 0.5 * y0, wx = std::max(0.5 * x1 - hx, 0.5 * y1 - hy), wy = wx;
  const auto cell = [](double offset, double width) -> std::uint32_t {
    if (!(width > 0)) return 0;
    const double f = 65535.0 / width;
    const double t = std::isfinite(f) ? offset * f : offset / width * 65535.0;
    return t >= 65535.0 ? 65535u : t > 0 ? static_cast<std::uint32_t>(t) : 0u;
  };
  // Key: curve position above, position in [begin, end) below, so equal cells keep their order.
  keys.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = pts[begin[i]];
    keys[i] = std::uint64_t{hilbert_index(cell(0.5 * p.x - hx, wx), cell(0.5 * p.y - hy, wy))} << 32 | i;
  }
  if (n < 2048) {
    std::sort(keys.begin(), keys.end());
  } else {  // LSD radix sort on the curve position, three 11-bit digits: 2048 buckets stay in cache
    constexpr int digit_bits = 11;
    constexpr std::uint32_t digit_mask = (1u << digit_bits) - 1;
    std::uint32_t count[3][1u << digit_bits] = {};
    for (std::uint64_t key : keys)
      for (int k = 0; k < 3; ++k) ++count[k][(key >> (32 + digit_bits * k)) & digit_mask];
    scratch.resize(n);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t sum = 0;
      for (std::uint32_t& b : count[k]) sum += b, b = sum - b;
      const int shift = 32 + digit_bits * k;
      for (std::uint64_t key : keys) scratch[count[k][(key >> shift) & digit_mask]++] = key;
      keys.swap(scratch);
    }
  }
  scratch.assign(begin, end);
  for (std::size_t i = 0; i < n; ++i) begin[i] = static_cast<std::uint32_t>(scratch[keys[i] & 0xffffffffu]);
  // Cells of many sites, inside their own bounding boxes (the buffers are reused below).
  std::vector<std::pair<std::size_t, std::size_t>> crowded;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && keys[j] >> 32 == keys[i] >> 32) ++j;
    if (j - i > static_cast<std::size_t>(hilbert_leaf)) crowded.emplace_back(i, j);
    i = j;
  }
  for (const auto& [i, j] : crowded) hilbert_order(pts, begin + i, begin + j, keys, scratch, depth + 1);
}

/// The BRIO order of the sites first..last-1 of pts. Each site draws its round: the last with
/// probability 1/2, the one before with 1/4, and so on (the number of trailing one bits of a
/// random word, capped); the sites in Hilbert order (hilbert_order) are then dealt to their
/// rounds by a counting pass, first round first. No random-access shuffle.
inline huge_vector<std::uint32_t> brio_order(const Point2* pts, std::uint32_t first, std::uint32_t last,
                                             std::uint64_t seed = brio_seed) {
  const std::size_t count = last - first;
  int rounds = 1;  // the first round holds about 64 sites, each later one twice the one before
  while ((std::size_t{64} << (rounds - 1)) < count && rounds < 40) ++rounds;
  SplitMix64 rng{seed};
  huge_vector<std::uint8_t> round_of(count);
  std::vector<std::size_t> start(static_cast<std::size_t>(rounds) + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t bits = rng.next();
    int k = 0;  // trailing ones: k with probability 2^-(k+1)
    while ((bits & 1) && k < rounds - 1) bits >>= 1, ++k;
    const int r = rounds - 1 - k;
    round_of[i] = static_cast<std::uint8_t>(r);
    ++start[static_cast<std::size_t>(r) + 1];
  }
  for (int r = 0; r < rounds; ++r) start[static_cast<std::size_t>(r) + 1] += start[static_cast<std::size_t>(r)];
  huge_vector<std::uint32_t> curve(count);
  for (std::size_t i = 0; i < count; ++i) curve[i] = first + static_cast<std::uint32_t>(i);
  {
    huge_vector<std::uint64_t> keys, scratch;
    hilbert_order(pts, curve.data(), curve.data() + count, keys, scratch);
  }
  huge_vector<std::uint32_t> order(count);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::uint32_t v : curve) order[fill[round_of[v - first]]++] = v;
  return order;
}

}  // namespace detail
}  // namespace sweepcircle
