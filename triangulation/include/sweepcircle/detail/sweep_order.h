// SPDX-License-Identifier: MIT
// sweepcircle: the sweep order -- input checks, the first triangle and the pole, a scaled frame
// for floating-point hints, distance keys from the pole, a radix sort, and the merging of exact
// duplicates (paper, Section 3.1).
//
// Nothing here decides topology but the first triangle's orientation and the pole's position
// (both exact tests): the keys only rank the sites. A site the keys put too early is found not to
// be outside the frontier by the exact tests and is inserted later (sweep_circle.h).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <sweepcircle/kernel.h>

#include <sweepcircle/triangulation_types.h>

#include "context.h"
#include "huge_pages.h"

namespace sweepcircle {
namespace detail {

/// The most points triangulate() takes: half-edge ids (up to 3 (2n - 5)) must fit in 32 bits
/// below Triangulation::none.
inline constexpr std::size_t max_points = 715827882;

/// Throws InvalidInputError for a NaN or infinite coordinate (naming the first such index) or
/// for more than max_points points.
inline void check_input(const Point2* points, std::size_t n) {
  if (n > max_points)
    throw InvalidInputError("sweepcircle::triangulate: " + std::to_string(n) +
                                " points, more than the " + std::to_string(max_points) +
                                " that 32-bit half-edge ids can address",
                            n);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      throw InvalidInputError("sweepcircle::triangulate: point " + std::to_string(i) +
                                  " has a NaN or infinite coordinate",
                              i);
}

/// Coordinates relative to an origin, scaled by powers of two so that the extent of the input
/// is about 1: squared distances, pseudo-angles and dot products then neither overflow (inputs
/// near DBL_MAX) nor underflow (subnormal inputs). Only for hints.
struct Frame {
  double pre = 1;    // 0.5 when the extent itself overflows
  double scale = 1;  // 2^k
  double ox = 0, oy = 0;  // origin * pre

  /// A frame whose unit is about the extent of the box [xmin, xmax] x [ymin, ymax].
  static Frame fit(double xmin, double ymin, double xmax, double ymax) {
    Frame f;
    double extent = std::max(xmax - xmin, ymax - ymin);
    if (!std::isfinite(extent)) {
      f.pre = 0.5;
      extent = std::max(xmax * 0.5 - xmin * 0.5, ymax * 0.5 - ymin * 0.5);
    }
    int k = extent > 0 ? -std::ilogb(extent) : 0;
    k = std::max(-1000, std::min(1000, k));
    f.scale = std::ldexp(1.0, k);
    return f;
  }
  void set_origin(const Point2& o) {
    ox = o.x * pre;
    oy = o.y * pre;
  }
  double dx(const Point2& p) const { return (p.x * pre - ox) * scale; }
  double dy(const Point2& p) const { return (p.y * pre - oy) * scale; }
  double squared_distance(const Point2& p) const {
    const double x = dx(p), y = dy(p);
    return x * x + y * y;
  }
};

/// A monotone pseudo-angle of (dx, dy) in [0, 1) (0 for the zero vector or NaN).
inline double pseudo_angle(double dx, double dy) {
  const double s = std::fabs(dx) + std::fabs(dy);
  if (!(s > 0)) return 0;
  const double q = dx / s;
  const double a = (dy > 0 ? 3 - q : 1 + q) * 0.25;
  return a >= 0 && a < 1 ? a : 0;
}

/// The bit pattern of a non-negative double orders like the double.
inline std::uint64_t key_bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

/// Sorts idx by keys (both permuted). Stable LSD radix sort on the top 44 bits (11-bit digits):
/// the lower mantissa bits are left out, as the keys are only a hint.
template <class Keys, class Indices>
void radix_sort(Keys& keys, Indices& idx) {
  const std::size_t n = keys.size();
  if (n < 512) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = {keys[i] >> 19, idx[i]};
    std::stable_sort(v.begin(), v.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < n; ++i) {
      keys[i] = v[i].first << 19;
      idx[i] = v[i].second;
    }
    return;
  }
  constexpr int bits = 11, passes = 4, low = 63 - bits * passes;  // sign bit is always 0
  constexpr std::size_t buckets = std::size_t{1} << bits;
  std::vector<std::array<std::uint32_t, buckets>> hist(passes);
  for (auto& h : hist) h.fill(0);
  for (std::size_t i = 0; i < n; ++i)
    for (int p = 0; p < passes; ++p) ++hist[p][(keys[i] >> (low + bits * p)) & (buckets - 1)];
  Keys k2;
  Indices i2;
  k2.resize(n);
  i2.resize(n);
  for (int p = 0; p < passes; ++p) {
    auto& h = hist[p];
    const int shift = low + bits * p;
    if (h[(keys[0] >> shift) & (buckets - 1)] == n) continue;  // one digit value: nothing to do
    std::uint32_t sum = 0;
    for (auto& c : h) {
      const std::uint32_t t = c;
      c = sum;
      sum += t;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t pos = h[(keys[i] >> shift) & (buckets - 1)]++;
      k2[pos] = keys[i];
      i2[pos] = idx[i];
    }
    keys.swap(k2);
    idx.swap(i2);
  }
  for (auto& k : keys) k &= ~((std::uint64_t{1} << low) - 1);  // equal keys = equal top bits
}

/// Merges exact duplicates along the sorted order: idx becomes the distinct points, each named
/// by the smallest input index with its coordinates, in key order; `duplicates` receives
/// (i, that index) for every other input i. Duplicates have equal keys, so only runs of equal
/// keys are compared.
template <class Keys, class Indices>
void merge_duplicates(const Point2* points, const Keys& keys, Indices& idx,
                             std::vector<std::pair<std::uint32_t, std::uint32_t>>& duplicates) {
  const std::size_t n = idx.size();
  std::size_t out = 0;
  // A run's points are copied beside their indices: the sort then reads them in place, not
  // through idx (runs can hold most of the input when the keys underflow).
  struct Site {
    Point2 p;
    std::uint32_t index;
  };
  std::vector<Site> run;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && keys[j] == keys[i]) ++j;
    if (j == i + 1) {
      idx[out++] = idx[i];
    } else {
      // Sort the run by (x, y, index): duplicates become adjacent, the smallest index first.
      run.clear();
      for (std::size_t k = i; k < j; ++k) run.push_back({points[idx[k]], idx[k]});
      std::sort(run.begin(), run.end(), [](const Site& a, const Site& b) {
        if (lexicographically_less(a.p, b.p)) return true;
        if (lexicographically_less(b.p, a.p)) return false;
        return a.index < b.index;
      });
      for (std::size_t r = 0; r < run.size();) {
        std::size_t s = r + 1;
        while (s < run.size() && run[s].p == run[r].p) ++s;
        for (std::size_t t = r + 1; t < s; ++t) duplicates.emplace_back(run[t].index, run[r].index);
        idx[out++] = run[r].index;
        r = s;
      }
    }
    i = j;
  }
  idx.resize(out);
}

/// The result of preparing a sweep: the distinct points are in the context (c.pts, in key order
/// after the first triangle 0, 1, 2), orig maps them back to input indices.
struct SweepOrder {
  /// Fewer than three distinct points, or all collinear: no triangles (see degenerate_hull).
  bool degenerate = false;
  /// A double strictly inside the first triangle was found (else the sweep cannot run).
  bool have_pole = false;
  /// The distance keys kept their precision: no site closer to the pole than the squared
  /// distance's exponent range can tell (points at wildly different scales).
  bool keys_reliable = true;
  Point2 pole{0, 0};
  Frame frame;  ///< origin at the pole, unit about the input's extent
  huge_vector<std::uint32_t> orig;  ///< sweep index -> input index
  std::vector<std::pair<std::uint32_t, std::uint32_t>> duplicates;  ///< (input index, its vertex)
};

/// Why the incremental insertion, not the sweep, triangulates an order under `requested`: null
/// when the sweep runs, "" when the incremental insertion was asked for, else the reason.
inline const char* incremental_reason(const SweepOrder& o, Algorithm requested) {
  if (requested == Algorithm::incremental) return "";
  if (!o.have_pole) return "no double strictly inside the first triangle (no pole)";
  if (!o.keys_reliable && requested == Algorithm::automatic)
    return "distance keys underflow (points at wildly different scales)";
  return nullptr;
}

/// A key for merging duplicates only (no sweep follows): a mix of the coordinates' bits, equal
/// for equal points (-0 and +0 alike), below 2^63 as radix_sort needs. Spreads the sites where
/// distance keys would tie in long runs (underflow, lattices) that merge_duplicates must sort.
inline std::uint64_t coordinate_hash(const Point2& p) {
  std::uint64_t z = key_bits(p.x == 0 ? 0.0 : p.x) * 0x9e3779b97f4a7c15u ^ key_bits(p.y == 0 ? 0.0 : p.y);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return (z ^ (z >> 31)) >> 1;
}

/// Chooses the first triangle and the pole, computes and sorts the keys, merges duplicates and
/// fills c.pts in sweep order. Counts its exact tests in c.
template <class Context>
class SweepOrderBuilder {
 public:
  SweepOrderBuilder(Context& c, const Point2* input, std::size_t n) : c_(c), in_(input), n_(n) {}

  SweepOrder build() {
    SweepOrder o;
    if (n_ == 0) return o.degenerate = true, o;
    double xmin = in_[0].x, xmax = xmin, ymin = in_[0].y, ymax = ymin;
    for (std::size_t i = 1; i < n_; ++i) {
      xmin = std::min(xmin, in_[i].x);
      xmax = std::max(xmax, in_[i].x);
      ymin = std::min(ymin, in_[i].y);
      ymax = std::max(ymax, in_[i].y);
    }
    // The paper's pole: the bounding-box centre C, inside a first triangle of three points near
    // it (centred_seeds). When C is not strictly inside any such triangle found (C outside
    // the hull, on an input point, ...), or its corners lie beyond many sites (C in a void
    // between clusters: the frontier's first edges reach far past the sweep circle, and every
    // site swept under them is deferred after a failed search): the point nearest C, its
    // nearest neighbour, and the point making the smallest circumcircle with them
    // (non-collinear by exact orient2d), with a pole inside that triangle -- or, when that
    // triangle has no pole, C's triangle after all.
    const Point2 centre{xmin * 0.5 + xmax * 0.5, ymin * 0.5 + ymax * 0.5};
    Frame box = Frame::fit(xmin, ymin, xmax, ymax);
    box.set_origin(centre);
    std::uint32_t s0 = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n_; ++i) {
      const double d = box.squared_distance(in_[i]);
      if (d < best) best = d, s0 = static_cast<std::uint32_t>(i);
    }
    std::uint32_t s2 = none;
    const bool centred = centred_seeds(box, centre, s0, s2);
    if (centred && !corners_beyond_many_sites(box, s0, seed1_, s2)) {
      o.pole = centre, o.have_pole = true;
    } else if (const std::uint32_t s1 = nearest_other(s0, box); s1 != none) {
      // A frame at s0 whose unit is |s1 - s0|, so that the circumradii of the candidates near
      // the seeds neither underflow nor lose precision, whatever the input's extent.
      const Point2 a = in_[s0], b = in_[s1];
      Frame local = Frame::fit(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y));
      local.set_origin(a);
      const std::uint32_t centred1 = seed1_, centred2 = s2;
      s2 = third_seed(local, s0, s1, o);
      if (centred && !o.have_pole) seed1_ = centred1, s2 = centred2, o.pole = centre, o.have_pole = true;
    }
    if (s2 == none) return o.degenerate = true, o;

    // Keys: squared distance from the pole, radix sorted; duplicates merged. When no sweep
    // follows, the order only has to bring duplicates together: coordinate hashes then.
    o.frame = Frame::fit(xmin, ymin, xmax, ymax);
    o.frame.set_origin(o.pole);
    huge_vector<std::uint32_t> order;
    {
      huge_vector<std::uint64_t> keys;
      keys.resize(n_);
      order.resize(n_);
      // A site other than the pole whose key falls below this lost its precision to underflow.
      const std::uint64_t tiny = key_bits(0x1p-1000);
      for (std::size_t i = 0; i < n_; ++i) {
        keys[i] = key_bits(o.frame.squared_distance(in_[i]));
        order[i] = static_cast<std::uint32_t>(i);
        if (keys[i] < tiny && !(in_[i] == o.pole)) o.keys_reliable = false;
      }
      if (incremental_reason(o, c_.options.algorithm) != nullptr)
        for (std::size_t i = 0; i < n_; ++i) keys[i] = coordinate_hash(in_[i]);
      radix_sort(keys, order);
      merge_duplicates(in_, keys, order, o.duplicates);
    }
    const auto m = static_cast<std::uint32_t>(order.size());

    // Sweep order: the seeds first (counter-clockwise), then the rest by distance; the points
    // are copied in this order for locality.
    std::uint32_t seed[3] = {s0, seed1_, s2};
    for (const auto& d : o.duplicates)
      for (std::uint32_t& s : seed)
        if (d.first == s) s = d.second;
    c_.pts.clear();
    c_.pts.reserve(m);
    o.orig.reserve(m);
    for (std::uint32_t s : seed) {
      o.orig.push_back(s);
      c_.pts.push_back(in_[s]);
    }
    for (std::uint32_t i : order) {
      if (i == seed[0] || i == seed[1] || i == seed[2]) continue;
      o.orig.push_back(i);
      c_.pts.push_back(in_[i]);
    }
    return o;
  }

 private:
  /// A counter-clockwise first triangle (s0, seed1_, s2) with the centre strictly inside
  /// (checked exactly): s0 is the point nearest the centre, seed1_ the nearest of those
  /// counter-clockwise from s0 as seen from the centre (within pi), s2 the nearest of those in
  /// the wedge clockwise from s0 and counter-clockwise from seed1_. False when there is none.
  bool centred_seeds(const Frame& f, const Point2& centre, std::uint32_t s0, std::uint32_t& s2) {
    if (in_[s0] == centre) return false;
    const double ax = f.dx(in_[s0]), ay = f.dy(in_[s0]);
    std::uint32_t s1 = none;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n_; ++i) {
      const double x = f.dx(in_[i]), y = f.dy(in_[i]), d = x * x + y * y;
      if (ax * y - ay * x > 0 && d < best) best = d, s1 = static_cast<std::uint32_t>(i);
    }
    if (s1 == none) return false;
    const double bx = f.dx(in_[s1]), by = f.dy(in_[s1]);
    s2 = none;
    best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n_; ++i) {
      const double x = f.dx(in_[i]), y = f.dy(in_[i]), d = x * x + y * y;
      if (ax * y - ay * x < 0 && bx * y - by * x > 0 && d < best) best = d, s2 = static_cast<std::uint32_t>(i);
    }
    if (s2 == none) return false;
    if (c_.orient(in_[s0], in_[s1], in_[s2]) != Sign::positive) return false;
    if (!strictly_inside(in_[s0], in_[s1], in_[s2], centre)) return false;
    seed1_ = s1;
    return true;
  }

  /// The point nearest to s0 among those not equal to it (none if all are equal). The search
  /// is repeated in a frame scaled to the distance found when that distance underflowed.
  std::uint32_t nearest_other(std::uint32_t s0, Frame f) {
    f.set_origin(in_[s0]);
    std::uint32_t s1 = none;
    for (int round = 0; round < 4; ++round) {
      double best = std::numeric_limits<double>::infinity();
      std::uint32_t found = none;
      for (std::size_t i = 0; i < n_; ++i) {
        if (in_[i] == in_[s0]) continue;
        const double d = f.squared_distance(in_[i]);
        if (found == none || d < best) best = d, found = static_cast<std::uint32_t>(i);
      }
      s1 = found;
      if (s1 == none || best > 0x1p-900) break;
      const Point2 a = in_[s0], b = in_[s1];
      f = Frame::fit(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y));
      f.set_origin(a);
    }
    return s1;
  }

  /// The third seed: among the points not collinear with s0, s1 (exactly), the one with the
  /// smallest circumcircle through s0, s1 (in floating point) for which a pole exists; sets
  /// o.pole, o.have_pole, and orders the seeds counter-clockwise (seed1_ and the result).
  /// none when all points are collinear. When no candidate of the few smallest circles holds a
  /// double strictly inside (a lattice at the spacing of its coordinates' ulp), the smallest
  /// is kept without a pole.
  std::uint32_t third_seed(const Frame& f, std::uint32_t s0, std::uint32_t s1, SweepOrder& o) {
    const double bx = f.dx(in_[s1]), by = f.dy(in_[s1]);
    constexpr double unusable = std::numeric_limits<double>::max();
    auto radius = [&](std::size_t i) {
      const double cx = f.dx(in_[i]), cy = f.dy(in_[i]);
      const double bl = bx * bx + by * by, cl = cx * cx + cy * cy, d = bx * cy - by * cx;
      if (!(std::fabs(d) > 0)) return unusable;  // collinear in floating point (or NaN)
      const double x = (cy * bl - by * cl) / (2 * d), y = (bx * cl - cx * bl) / (2 * d);
      const double r = x * x + y * y;
      return std::isfinite(r) ? r : unusable;
    };
    // The few best candidates by radius, ascending.
    constexpr std::size_t keep = 4;
    std::pair<double, std::uint32_t> cand[keep];
    std::size_t count = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double r = radius(i);
      if (!(r < unusable)) continue;
      if (count == keep && !(r < cand[keep - 1].first)) continue;
      std::size_t j = count < keep ? count++ : keep - 1;
      while (j > 0 && r < cand[j - 1].first) cand[j] = cand[j - 1], --j;
      cand[j] = {r, static_cast<std::uint32_t>(i)};
    }
    // The first valid candidate gets the search around its centroid; the others only their
    // centroid (the search costs up to (2 reach + 1)^2 exact tests, big-number ones on
    // pathological input, and the incremental fallback handles a missing pole well).
    std::uint32_t first_valid = none;
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t s2 = cand[k].second;
      if (c_.orient(in_[s0], in_[s1], in_[s2]) == Sign::zero) continue;
      const bool search = first_valid == none;
      if (first_valid == none) first_valid = s2;
      if (try_seeds(s0, s1, s2, o, search)) return ordered(s0, s1, s2);
    }
    if (first_valid == none) {
      // The float radius misjudged collinearity: decide exactly for every point.
      double best_r = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < n_; ++i) {
        if (c_.orient(in_[s0], in_[s1], in_[i]) == Sign::zero) continue;
        const double r = radius(i);
        if (first_valid == none || r < best_r) best_r = r, first_valid = static_cast<std::uint32_t>(i);
      }
      if (first_valid == none) return none;
      if (try_seeds(s0, s1, first_valid, o, true)) return ordered(s0, s1, first_valid);
    }
    o.have_pole = false;
    return ordered(s0, s1, first_valid);
  }

  /// Sets seed1_ and returns the third seed so that (s0, seed1_, third) is counter-clockwise.
  std::uint32_t ordered(std::uint32_t s0, std::uint32_t s1, std::uint32_t s2) {
    if (c_.orient(in_[s0], in_[s1], in_[s2]) == Sign::negative) std::swap(s1, s2);
    seed1_ = s1;
    return s2;
  }

  bool try_seeds(std::uint32_t s0, std::uint32_t s1, std::uint32_t s2, SweepOrder& o, bool search) {
    Point2 a = in_[s0], b = in_[s1], c = in_[s2];
    if (c_.orient(a, b, c) == Sign::negative) std::swap(b, c);
    o.have_pole = find_pole(a, b, c, o.pole, search ? 8 : 0);
    return o.have_pole;
  }

  /// Whether more than a few sites are clearly nearer the centre (f's origin) than the farthest
  /// of the seeds a, b, c: the sweep reaches them before the first triangle's corners. "Clearly":
  /// by more than a relative 2^-20, so points of one circle (cocircular up to rounding) do not
  /// count. A hint only: either choice of seeds gives the same triangles.
  bool corners_beyond_many_sites(const Frame& f, std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    constexpr std::size_t few = 64;
    const double reach = std::max({f.squared_distance(in_[a]), f.squared_distance(in_[b]), f.squared_distance(in_[c])});
    const double clearly = reach * (1 - 0x1p-20);
    std::size_t nearer = 0;
    for (std::size_t i = 0; i < n_; ++i) nearer += f.squared_distance(in_[i]) < clearly;
    return nearer > few + 2;  // two of the seeds may be among them
  }

  bool strictly_inside(const Point2& a, const Point2& b, const Point2& c, const Point2& p) {
    return c_.orient(a, b, p) == Sign::positive && c_.orient(b, c, p) == Sign::positive &&
           c_.orient(c, a, p) == Sign::positive;
  }

  /// The pole: a finite double strictly inside the counter-clockwise triangle (a, b, c), checked
  /// exactly: its centroid, else the nearest double found within `reach` ulps of the centroid (never an
  /// infinity: near DBL_MAX the steps stop at the largest finite double). False when none is
  /// found (a triangle holding no double near its centroid).
  bool find_pole(const Point2& a, const Point2& b, const Point2& c, Point2& pole, int reach) {
    pole = {a.x / 3 + b.x / 3 + c.x / 3, a.y / 3 + b.y / 3 + c.y / 3};
    if (strictly_inside(a, b, c, pole)) return true;
    if (reach == 0) return false;
    constexpr double big = std::numeric_limits<double>::max();
    std::vector<double> xs{pole.x}, ys{pole.y};
    for (int side = 0; side < 2; ++side) {
      double x = pole.x, y = pole.y;
      const double limit = side ? big : -big;
      for (int i = 0; i < reach; ++i) {
        if (x != limit) xs.push_back(x = std::nextafter(x, limit));
        if (y != limit) ys.push_back(y = std::nextafter(y, limit));
      }
    }
    for (double x : xs)
      for (double y : ys)
        if (strictly_inside(a, b, c, {x, y})) {
          pole = {x, y};
          return true;
        }
    return false;
  }

  Context& c_;
  const Point2* in_;
  std::size_t n_;
  std::uint32_t seed1_ = none;
};

/// Fewer than three distinct points, or all collinear: no triangles; the hull is the distinct
/// points in lexicographic order, which is their order along the line.
inline void degenerate_hull(const Point2* input, std::size_t n, Triangulation& out) {
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::sort(order.begin(), order.end(), [input](std::uint32_t a, std::uint32_t b) {
    if (lexicographically_less(input[a], input[b])) return true;
    if (lexicographically_less(input[b], input[a])) return false;
    return a < b;
  });
  out.vertex_of.assign(n, 0);
  for (std::size_t r = 0; r < n;) {
    std::size_t s = r + 1;
    while (s < n && input[order[s]] == input[order[r]]) ++s;
    for (std::size_t t = r; t < s; ++t) out.vertex_of[order[t]] = order[r];
    out.hull.push_back(order[r]);
    r = s;
  }
}

}  // namespace detail
}  // namespace sweepcircle
