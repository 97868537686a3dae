// SPDX-License-Identifier: MIT
// sweepcircle: the exact verifier's definitions (included at the end of verify.h).
//
// Every geometric decision is an exact predicate of the kernel (orient2d, incircle) or an exact
// comparison of doubles; the area check sums exact products in a fixed-point accumulator that
// spans the whole double range.
//
// The checks are layers, each a function that reports only what it checks and leaves in State
// what the later ones read: points (finite; groups of equal points) -> indices (in range, no
// repeated vertex, every distinct point a vertex once) -> orientation -> pairing (the given
// halfedges, or the pairing derived from the triangles) -> boundary (one closed cycle) ->
// convexity (convex, once round; 2m - b - 2 triangles; points inside) -> area -> Delaunay.
// verify_arrays runs them; when the given pairing is consistent it skips what the later layers
// prove (see there). Cost: O(n + E) expected for a valid result with its halfedges (the
// duplicate groups hash, with a sort as the worst case); O(E log d) for deriving the pairing of
// E half-edges (d = largest vertex degree) and O(n log b) for the containment test otherwise.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>


namespace sweepcircle {

inline const char* violation_name(ViolationKind kind) noexcept {
  switch (kind) {
    case ViolationKind::bad_index: return "bad_index";
    case ViolationKind::missing_vertex: return "missing_vertex";
    case ViolationKind::degenerate_triangle: return "degenerate_triangle";
    case ViolationKind::clockwise_triangle: return "clockwise_triangle";
    case ViolationKind::halfedge_mismatch: return "halfedge_mismatch";
    case ViolationKind::edge_overused: return "edge_overused";
    case ViolationKind::boundary_not_closed: return "boundary_not_closed";
    case ViolationKind::boundary_not_convex: return "boundary_not_convex";
    case ViolationKind::wrong_triangle_count: return "wrong_triangle_count";
    case ViolationKind::area_mismatch: return "area_mismatch";
    case ViolationKind::not_delaunay: return "not_delaunay";
    case ViolationKind::not_collinear: return "not_collinear";
    case ViolationKind::non_finite_point: return "non_finite_point";
    case ViolationKind::duplicate_vertex: return "duplicate_vertex";
    case ViolationKind::point_outside: return "point_outside";
    case ViolationKind::hull_mismatch: return "hull_mismatch";
    case ViolationKind::vertex_of_mismatch: return "vertex_of_mismatch";
  }
  return "unknown";
}

inline std::string VerifyReport::summary() const {
  if (ok()) return "ok\n";
  std::string s;
  std::vector<std::size_t> shown(counts.size(), 0);
  for (const Violation& v : violations) {
    s += violation_name(v.kind);
    s += ": ";
    s += v.message;
    s += '\n';
    const auto k = static_cast<std::size_t>(v.kind);
    if (k < shown.size()) ++shown[k];
  }
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] > shown[k]) {
      s += violation_name(static_cast<ViolationKind>(k));
      s += ": ... and " + std::to_string(counts[k] - shown[k]) + " more\n";
    }
  }
  return s;
}

inline std::size_t VerifyReport::count(ViolationKind kind) const noexcept {
  const auto k = static_cast<std::size_t>(kind);
  return k < counts.size() ? counts[k] : 0;
}

namespace verify_detail {

constexpr std::size_t kind_count = static_cast<std::size_t>(ViolationKind::vertex_of_mismatch) + 1;
constexpr std::uint32_t none = Triangulation::none;
/// The most points the verifier takes: every index 0 .. 2^32 - 2 is a uint32_t other than none.
constexpr std::size_t max_points = 0xffffffffu;

inline std::string point_text(const Point2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", p.x, p.y);
  return buf;
}

inline std::string num(std::size_t v) { return std::to_string(v); }

/// Adds violations to a report, keeping at most max_reported details per kind but counting all.
class Collector {
 public:
  explicit Collector(VerifyReport& report) : report_(report) {
    if (report_.counts.size() < kind_count) report_.counts.resize(kind_count, 0);
  }
  /// Whether a detail of this kind would still be stored (so messages are built only then).
  bool wants(ViolationKind kind) const {
    return report_.counts[static_cast<std::size_t>(kind)] < VerifyReport::max_reported;
  }
  void add(ViolationKind kind, const std::string& message, std::vector<std::size_t> indices) {
    if (wants(kind)) report_.violations.push_back({kind, message, std::move(indices)});
    ++report_.counts[static_cast<std::size_t>(kind)];
  }
  /// Counts one violation; `make` (returning {message, indices}) runs only if it is stored.
  template <class Make>
  void add_lazy(ViolationKind kind, Make&& make) {
    if (wants(kind)) {
      auto [message, indices] = make();
      report_.violations.push_back({kind, std::move(message), std::move(indices)});
    }
    ++report_.counts[static_cast<std::size_t>(kind)];
  }

 private:
  VerifyReport& report_;
};

/// The exact sum of products of doubles: a fixed-point accumulator of 32-bit limbs (held in
/// int64 for carry headroom) covering every bit a product of two finite doubles can have,
/// 2^-2148 (subnormal times subnormal) up to 2^2048, plus room for 2^60 terms.
class ExactProductSum {
 public:
  /// Adds (negate ? -a*b : a*b) exactly.
  void add_product(double a, double b, bool negate) {
    const Parts da = parts(a), db = parts(b);
    if (da.mantissa == 0 || db.mantissa == 0) return;
    const bool negative = negate != ((da.mantissa < 0) != (db.mantissa < 0));
    const std::uint64_t ma = static_cast<std::uint64_t>(da.mantissa < 0 ? -da.mantissa : da.mantissa);
    const std::uint64_t mb = static_cast<std::uint64_t>(db.mantissa < 0 ? -db.mantissa : db.mantissa);
    // ma, mb < 2^53: split at bit 32 so each partial product fits 64 bits.
    const std::uint64_t ah = ma >> 32, al = ma & low32, bh = mb >> 32, bl = mb & low32;
    const int e = da.exponent + db.exponent;
    add_u64(al * bl, e, negative);
    add_u64(ah * bl, e + 32, negative);
    add_u64(al * bh, e + 32, negative);
    add_u64(ah * bh, e + 64, negative);
    if (++pending_ >= normalize_every) normalize();
  }
  /// Sign of the sum: -1, 0 or 1.
  int sign() {
    normalize();
    for (std::size_t i = limbs_.size(); i-- > 0;) {
      if (limbs_[i] != 0) return i + 1 == limbs_.size() ? (limbs_[i] > 0 ? 1 : -1) : 1;
    }
    return 0;
  }

 private:
  static constexpr std::uint64_t low32 = 0xffffffffu;

  struct Parts {
    std::int64_t mantissa;  // |mantissa| < 2^53
    int exponent;           // value = mantissa * 2^exponent, exponent in [-1074, 971]
  };
  // The IEEE-754 fields, read directly (frexp is much slower).
  static Parts parts(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const int field = static_cast<int>((bits >> 52) & 0x7ff);
    std::int64_t m = static_cast<std::int64_t>(bits & ((std::uint64_t(1) << 52) - 1));
    if (field != 0) m |= std::int64_t(1) << 52;
    return {(bits >> 63) != 0 ? -m : m, field == 0 ? -1074 : field - 1075};
  }
  static constexpr int base = -2176;  // multiple of 32 below the least product exponent, -2148
  static constexpr std::size_t limb_count = (2048 + 64 + 2176) / 32 + 4;
  // 4 partial products add at most 12 terms below 2^32 to one limb; 2^20 products keep every
  // limb far below 2^63 between normalizations.
  static constexpr unsigned normalize_every = 1u << 20;

  void add_u64(std::uint64_t v, int exponent, bool negative) {
    if (v == 0) return;
    const int offset = exponent - base;  // >= 0
    const std::size_t limb = static_cast<std::size_t>(offset / 32);
    const int shift = offset % 32;
    const std::uint64_t w0 = (v & low32) << shift, w1 = (v >> 32) << shift;  // each < 2^64
    const std::int64_t parts[3] = {static_cast<std::int64_t>(w0 & low32),
                                   static_cast<std::int64_t>((w0 >> 32) + (w1 & low32)),
                                   static_cast<std::int64_t>(w1 >> 32)};
    for (int k = 0; k < 3; ++k) limbs_[limb + k] += negative ? -parts[k] : parts[k];
  }
  void normalize() {
    for (std::size_t i = 0; i + 1 < limbs_.size(); ++i) {
      const std::int64_t carry = limbs_[i] >= 0 ? limbs_[i] >> 32 : -((-limbs_[i] + 0xffffffffLL) >> 32);
      limbs_[i] -= carry * (std::int64_t(1) << 32);
      limbs_[i + 1] += carry;
    }
    pending_ = 0;
  }

  std::array<std::int64_t, limb_count> limbs_{};
  unsigned pending_ = 0;
};

inline bool is_finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/// A hint to load a point into the cache (the layers gather points by input index).
inline void prefetch(const Point2* p) {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// The finite indices sorted by coordinates (x, then y), ties by index: the order of a
/// degenerate result's hull, and the fallback of the duplicate grouping.
inline std::vector<std::uint32_t> lexicographic_order(const Point2* points, std::size_t n) {
  std::vector<std::uint32_t> order;
  order.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (is_finite(points[i])) order.push_back(static_cast<std::uint32_t>(i));
  std::sort(order.begin(), order.end(), [points](std::uint32_t a, std::uint32_t b) {
    const Point2 &p = points[a], &q = points[b];
    return lexicographically_less(p, q) || (p == q && a < b);
  });
  return order;
}

/// rep[i]: the smallest index with exactly the coordinates of point i (i itself for a non-finite
/// point). A hash table of the exact coordinates finds each group's first index in expected
/// O(n); should the collisions exceed `probe_budget` (check_points allows 8n: an input built to
/// collide), the coordinate sort decides instead, so no input makes it worse than O(n log n).
inline std::vector<std::uint32_t> first_of_equal_points(const Point2* points, std::size_t n,
                                                        std::size_t probe_budget) {
  std::vector<std::uint32_t> rep(n);
  for (std::size_t i = 0; i < n; ++i) rep[i] = static_cast<std::uint32_t>(i);
  const auto bits = [](double v) {
    if (v == 0) v = 0;  // -0 == +0: one key
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  const auto mix = [](std::uint64_t h) {  // a bijective 64-bit finalizer: every bit moves all
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    return h ^ (h >> 33);
  };
  std::size_t size = 16;
  while (size < 2 * n) size *= 2;
  const std::size_t mask = size - 1;
  std::vector<std::uint32_t> slot(size, none);
  std::size_t probes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = points[i];
    if (!is_finite(p)) continue;
    for (std::size_t h = mix(bits(p.x) + mix(bits(p.y))) & mask;; h = (h + 1) & mask) {
      const std::uint32_t j = slot[h];
      if (j == none) {
        slot[h] = static_cast<std::uint32_t>(i);
        break;
      }
      if (points[j] == p) {
        rep[i] = j;  // j was the first of its coordinates (it took a slot), and j < i
        break;
      }
      if (++probes > probe_budget) {
        const std::vector<std::uint32_t> order = lexicographic_order(points, n);
        for (std::size_t k = 1; k < order.size(); ++k)
          rep[order[k]] = points[order[k]] == points[order[k - 1]] ? rep[order[k - 1]] : order[k];
        return rep;
      }
    }
  }
  return rep;
}

enum TriangleState : unsigned char {
  tri_ok,       // valid, counter-clockwise
  tri_flat,     // valid indices, three distinct vertices, but zero area or clockwise
  tri_excluded  // bad index, non-finite vertex or a repeated vertex: left out of the topology
};

/// The arrays under test.
struct Input {
  const Point2* points;
  std::size_t n;
  const std::uint32_t* tri;     ///< 3 * triangle_count vertex indices
  std::size_t triangle_count;
  std::size_t halfedge_count() const { return 3 * triangle_count; }
  /// Half-edge e runs from tri[e] to dest(e).
  std::uint32_t dest(std::size_t e) const { return tri[Triangulation::next(static_cast<std::uint32_t>(e))]; }
  std::string triangle_text(std::size_t t) const {
    return "triangle " + num(t) + " (" + num(tri[3 * t]) + ", " + num(tri[3 * t + 1]) + ", " + num(tri[3 * t + 2]) + ")";
  }
};

/// What each layer finds and the later layers (and the Triangulation overload) read.
struct State {
  std::vector<std::uint32_t> rep;         ///< points: the first index of each coordinate pair
  std::size_t non_finite_points = 0;      ///< points: how many have a NaN or infinite coordinate
  std::vector<unsigned char> triangle;    ///< indices, orientation: a TriangleState per triangle
  std::vector<unsigned char> used;        ///< indices: point i is a vertex of some triangle
  std::size_t vertex_count = 0;           ///< indices: distinct vertex indices
  const std::uint32_t* twin = nullptr;    ///< pairing: the half-edge pairing the later layers use
  std::vector<std::uint32_t> derived;     ///< pairing: the pairing derived from the triangles
  std::vector<unsigned char> overused;    ///< pairing: per half-edge, on an edge used > twice
                                          ///< or twice the same way (empty: none is)
  std::vector<std::uint32_t> boundary;    ///< boundary: the cycle's vertices, if it is one cycle
  bool boundary_is_one_cycle = false;

  bool active(std::size_t e) const { return triangle[e / 3] != tri_excluded && (overused.empty() || !overused[e]); }
  /// A boundary half-edge: in the topology, on no overused edge, and without a twin.
  bool unpaired(std::size_t e) const { return active(e) && twin[e] == none; }
};

// ---- the layers, in order; each reports only what it checks --------------------------------

/// Points: finite coordinates; the groups of exactly equal points.
inline void check_points(const Input& in, Collector& out, State& st) {
  st.non_finite_points = 0;
  for (std::size_t i = 0; i < in.n; ++i) {
    if (!is_finite(in.points[i])) {
      ++st.non_finite_points;
      out.add_lazy(ViolationKind::non_finite_point, [&] {
        return std::make_pair("point " + num(i) + " " + point_text(in.points[i]) + " is not finite",
                              std::vector<std::size_t>{i});
      });
    }
  }
  st.rep = first_of_equal_points(in.points, in.n, 8 * in.n + 64);
}

/// Indices: every index names a point; no triangle repeats a vertex; every point that is not an
/// exact duplicate of another is a vertex, and only one index of each coordinate pair is.
inline void check_indices(const Input& in, Collector& out, State& st) {
  const std::size_t T = in.triangle_count, n = in.n;
  st.triangle.assign(T, tri_ok);
  st.used.assign(n, 0);
  for (std::size_t t = 0; t < T; ++t) {
    const std::uint32_t a = in.tri[3 * t], b = in.tri[3 * t + 1], c = in.tri[3 * t + 2];
    if (a >= n || b >= n || c >= n) {
      st.triangle[t] = tri_excluded;
      out.add_lazy(ViolationKind::bad_index, [&] {
        return std::make_pair(in.triangle_text(t) + " names a point index >= n = " + num(n),
                              std::vector<std::size_t>{t});
      });
      continue;
    }
    st.used[a] = st.used[b] = st.used[c] = 1;
    if (st.non_finite_points > 0 &&
        (!is_finite(in.points[a]) || !is_finite(in.points[b]) || !is_finite(in.points[c]))) {
      st.triangle[t] = tri_excluded;  // reported by check_points
    } else if (a == b || b == c || c == a) {
      st.triangle[t] = tri_excluded;
      out.add_lazy(ViolationKind::degenerate_triangle, [&] {
        return std::make_pair(in.triangle_text(t) + " repeats a vertex", std::vector<std::size_t>{t});
      });
    }
  }
  // Vertex indices per coordinate pair, counted at the group's first index.
  std::vector<std::uint32_t> users(n, 0);
  for (std::size_t i = 0; i < n; ++i) users[st.rep[i]] += st.used[i];
  st.vertex_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (st.rep[i] != i) continue;
    if (!is_finite(in.points[i])) {
      st.vertex_count += st.used[i];
      continue;
    }
    st.vertex_count += users[i];
    if (users[i] == 0) {
      out.add_lazy(ViolationKind::missing_vertex, [&] {
        return std::make_pair("point " + num(i) + " " + point_text(in.points[i]) + " is no vertex",
                              std::vector<std::size_t>{i});
      });
    } else if (users[i] > 1) {
      out.add_lazy(ViolationKind::duplicate_vertex, [&] {
        std::vector<std::size_t> group;
        for (std::size_t j = i; j < n; ++j)
          if (st.rep[j] == i && st.used[j]) group.push_back(j);
        std::string m = "points";
        for (std::size_t u : group) m += " " + num(u);
        return std::make_pair(m + " have the same coordinates " + point_text(in.points[i]) + " and are all vertices",
                              group);
      });
    }
  }
}

/// Orientation: every triangle left in the topology turns counter-clockwise, strictly.
inline void check_orientation(const Input& in, Collector& out, State& st) {
  constexpr std::size_t ahead = 8;  // triangles: their points are requested early (see check_delaunay)
  for (std::size_t t = 0; t < in.triangle_count; ++t) {
    if (t + ahead < in.triangle_count && st.triangle[t + ahead] != tri_excluded)
      for (int k = 0; k < 3; ++k) prefetch(in.points + in.tri[3 * (t + ahead) + k]);
    if (st.triangle[t] == tri_excluded) continue;
    const Sign o = orient2d(in.points[in.tri[3 * t]], in.points[in.tri[3 * t + 1]], in.points[in.tri[3 * t + 2]]);
    if (o == Sign::positive) continue;
    st.triangle[t] = tri_flat;
    const ViolationKind kind = o == Sign::zero ? ViolationKind::degenerate_triangle : ViolationKind::clockwise_triangle;
    out.add_lazy(kind, [&] {
      return std::make_pair(in.triangle_text(t) + (o == Sign::zero ? " has zero area" : " is clockwise"),
                            std::vector<std::size_t>{t});
    });
  }
}

/// Pairing, the quick form: whether the given halfedges pair every half-edge with one running
/// between the same two vertices the other way (or none), both ways. Reports nothing; see
/// verify_arrays for why, with the later layers passing, this is the triangles' own pairing.
inline bool given_pairing_is_consistent(const Input& in, const std::uint32_t* halfedges) {
  const std::size_t E = in.halfedge_count();
  for (std::size_t e = 0; e < E; ++e) {
    const std::uint32_t h = halfedges[e];
    if (h == none) continue;
    if (h >= E || halfedges[h] != e || in.tri[h] != in.dest(e) || in.dest(h) != in.tri[e]) return false;
  }
  return true;
}

/// Pairing: derives the pairing from the triangles (no edge used more than twice, or twice the
/// same way) and, if halfedges are given, reports where they differ from it.
inline void derive_pairing(const Input& in, Collector& out, State& st, const std::uint32_t* halfedges) {
  const std::size_t n = in.n, E = in.halfedge_count();
  const std::uint32_t* tri = in.tri;
  // Bucket the active half-edges by origin (counting sort) as keys dest << 32 | e, each bucket
  // sorted, so the reverse of a -> b is a binary search in contiguous memory.
  std::vector<std::uint32_t> start(n + 1, 0);
  for (std::size_t e = 0; e < E; ++e)
    if (st.triangle[e / 3] != tri_excluded) ++start[tri[e] + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<std::uint64_t> bucket(start[n]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < E; ++e)
      if (st.triangle[e / 3] != tri_excluded) bucket[fill[tri[e]]++] = std::uint64_t(in.dest(e)) << 32 | e;
  }
  for (std::size_t i = 0; i < n; ++i) std::sort(bucket.begin() + start[i], bucket.begin() + start[i + 1]);
  const auto key_dest = [](std::uint64_t key) { return static_cast<std::uint32_t>(key >> 32); };
  const auto key_edge = [](std::uint64_t key) { return static_cast<std::uint32_t>(key); };
  std::vector<std::uint32_t>& twin = st.derived;
  twin.assign(E, none);
  st.overused.assign(E, 0);
  std::vector<unsigned char>& overused = st.overused;
  // Each undirected edge is settled from its smaller endpoint a (a -> b, b > a, and the reverse
  // found by search); the groups b -> a left untouched afterwards have no reverse.
  for (std::size_t a = 0; a < n; ++a) {
    for (std::uint32_t k = start[a]; k < start[a + 1];) {
      const std::uint32_t b = key_dest(bucket[k]);
      std::uint32_t end = k + 1;
      while (end < start[a + 1] && key_dest(bucket[end]) == b) ++end;
      const std::size_t forward = end - k;
      std::uint32_t rlo = 0, rhi = 0;  // the range of b -> a, searched only when b > a
      if (b > a) {
        rlo = static_cast<std::uint32_t>(
            std::lower_bound(bucket.begin() + start[b], bucket.begin() + start[b + 1], std::uint64_t(a) << 32) -
            bucket.begin());
        rhi = rlo;
        while (rhi < start[b + 1] && key_dest(bucket[rhi]) == a) ++rhi;
      } else if (forward == 1 && (overused[key_edge(bucket[k])] || twin[key_edge(bucket[k])] != none)) {
        k = end;
        continue;  // settled from the other side
      } else if (forward >= 2 && overused[key_edge(bucket[k])]) {
        k = end;
        continue;
      }
      const std::size_t backward = rhi - rlo;
      if (forward >= 2 || backward >= 2) {
        for (std::uint32_t j = k; j < end; ++j) overused[key_edge(bucket[j])] = 1;
        for (std::uint32_t j = rlo; j < rhi; ++j) overused[key_edge(bucket[j])] = 1;
        out.add_lazy(ViolationKind::edge_overused, [&] {
          std::vector<std::size_t> ts;
          for (std::uint32_t j = k; j < end; ++j) ts.push_back(key_edge(bucket[j]) / 3);
          for (std::uint32_t j = rlo; j < rhi; ++j) ts.push_back(key_edge(bucket[j]) / 3);
          std::string m = "edge (" + num(a) + ", " + num(b) + ") is used " + num(forward) + " times from " +
                          num(a) + " and " + num(backward) + " times from " + num(b) + ", by triangles";
          for (std::size_t t : ts) m += " " + num(t);
          return std::make_pair(m, ts);
        });
      } else if (backward == 1) {
        twin[key_edge(bucket[k])] = key_edge(bucket[rlo]);
        twin[key_edge(bucket[rlo])] = key_edge(bucket[k]);
      }
      k = end;
    }
  }
  st.twin = twin.data();
  if (halfedges == nullptr) return;

  // The given halfedges must be exactly the pairing of the triangles.
  for (std::size_t e = 0; e < E; ++e) {
    const std::uint32_t h = halfedges[e];
    if (st.triangle[e / 3] == tri_excluded) {
      if (h != none && h >= E) {
        out.add_lazy(ViolationKind::halfedge_mismatch, [&] {
          return std::make_pair("halfedges[" + num(e) + "] = " + num(h) + " is out of range",
                                std::vector<std::size_t>{e});
        });
      }
      continue;
    }
    if (overused[e] || h == twin[e]) continue;
    out.add_lazy(ViolationKind::halfedge_mismatch, [&] {
      std::string m = "halfedges[" + num(e) + "] = " + (h == none ? std::string("none") : num(h));
      if (h != none && h >= E) {
        m += " is out of range";
      } else if (h != none && halfedges[h] != e) {
        m += ", but halfedges[" + num(h) + "] = " + (halfedges[h] == none ? std::string("none") : num(halfedges[h]));
      } else if (h != none && (tri[h] != in.dest(e) || in.dest(h) != tri[e])) {
        m += " does not join the same vertices reversed (" + num(tri[e]) + " -> " + num(in.dest(e)) + ")";
      } else {
        m += ", but the triangles pair it with " + (twin[e] == none ? std::string("none") : num(twin[e]));
      }
      return std::make_pair(m, std::vector<std::size_t>{e});
    });
  }
}

/// Boundary: the unpaired half-edges form one closed cycle (else: where it is pinched, the holes
/// the triangles leave, or how many cycles and chains there are).
inline void check_boundary(const Input& in, Collector& out, State& st) {
  const std::size_t n = in.n, E = in.halfedge_count();
  std::vector<std::uint32_t> boundary_to(n, none);  // where the boundary edge out of a vertex goes
  std::vector<unsigned char> has_boundary_in(n, 0);
  std::size_t boundary_edges = 0;
  bool pinched = false;
  for (std::size_t e = 0; e < E; ++e) {
    if (!st.unpaired(e)) continue;
    ++boundary_edges;
    const std::uint32_t a = in.tri[e], b = in.dest(e);
    if (boundary_to[a] != none || has_boundary_in[b]) {
      pinched = true;
      const std::uint32_t v = boundary_to[a] != none ? a : b;
      out.add_lazy(ViolationKind::boundary_not_closed, [&] {
        return std::make_pair("the boundary passes twice through vertex " + num(v), std::vector<std::size_t>{v});
      });
      continue;
    }
    boundary_to[a] = b;
    has_boundary_in[b] = 1;
  }
  st.boundary.clear();
  st.boundary_is_one_cycle = false;
  if (boundary_edges == 0) {
    out.add(ViolationKind::boundary_not_closed, "no unpaired half-edges: the triangles have no boundary", {});
    return;
  }
  if (pinched) return;
  // Every vertex has at most one boundary edge out and in: the boundary is disjoint cycles and
  // open chains. Walk the chains from their starts first, then count the cycles.
  std::size_t cycles = 0, chains = 0;
  std::vector<unsigned char> seen(n, 0);  // per vertex: its boundary edge out was walked
  const auto after = [&](std::uint32_t v) { return boundary_to[v]; };  // one load per step
  for (std::size_t a = 0; a < n; ++a) {
    if (boundary_to[a] == none || has_boundary_in[a]) continue;
    ++chains;
    for (std::uint32_t v = static_cast<std::uint32_t>(a); boundary_to[v] != none && !seen[v]; v = after(v)) seen[v] = 1;
  }
  std::vector<std::vector<std::uint32_t>> holes;  // clockwise cycles: missing area inside
  for (std::size_t a = 0; a < n; ++a) {
    if (boundary_to[a] == none || seen[a]) continue;
    ++cycles;
    std::vector<std::uint32_t> c;
    for (std::uint32_t v = static_cast<std::uint32_t>(a); boundary_to[v] != none && !seen[v]; v = after(v)) {
      seen[v] = 1;
      c.push_back(v);
    }
    if (cycles == 1) st.boundary = c;  // kept: the whole boundary if it is the only cycle
    // Orientation of the cycle: the turn at its lexicographically smallest vertex (exact for a
    // simple polygon; a hole left by missing triangles is one).
    std::size_t low = 0;
    for (std::size_t k = 1; k < c.size(); ++k)
      if (lexicographically_less(in.points[c[k]], in.points[c[low]])) low = k;
    const std::size_t m = c.size();
    if (m >= 3 &&
        orient2d(in.points[c[(low + m - 1) % m]], in.points[c[low]], in.points[c[(low + 1) % m]]) == Sign::negative)
      holes.push_back(std::move(c));
  }
  if (cycles == 1 && chains == 0) {
    st.boundary_is_one_cycle = true;
    return;
  }
  st.boundary.clear();
  if (chains == 0 && !holes.empty() && holes.size() + 1 == cycles) {
    // One outer cycle and clockwise inner ones: holes in the triangulation.
    for (const std::vector<std::uint32_t>& h : holes) {
      out.add_lazy(ViolationKind::boundary_not_closed, [&] {
        std::string m;
        if (h.size() == 3) {
          m = "hole: triangle (" + num(h[0]) + ", " + num(h[2]) + ", " + num(h[1]) + ") is missing";
        } else {
          m = "hole: the triangles leave out the polygon of vertices";
          for (auto it = h.rbegin(); it != h.rend(); ++it) m += " " + num(*it);
        }
        return std::make_pair(m, std::vector<std::size_t>(h.rbegin(), h.rend()));
      });
    }
  } else {
    out.add(ViolationKind::boundary_not_closed,
            "the unpaired half-edges form " + num(cycles) + " closed cycle(s) and " + num(chains) +
                " open chain(s), not one closed cycle",
            {});
  }
}

/// Convexity (on one boundary cycle): no right turn, no turning back, once round; then the
/// triangle count 2m - b - 2 and, when `every_point` (else the caller has proved it), every
/// distinct point inside or on the boundary.
inline void check_convexity(const Input& in, Collector& out, const State& st, bool every_point) {
  if (!st.boundary_is_one_cycle) return;
  const std::vector<std::uint32_t>& cycle = st.boundary;
  const Point2* points = in.points;
  const std::size_t b = cycle.size();
  // The lexicographic order of consecutive vertices changes direction exactly twice when the
  // cycle goes around once, not several times.
  bool convex = true;
  std::size_t direction_changes = 0;
  for (std::size_t i = 0; i < b; ++i) {
    if (i + 16 < b) prefetch(points + cycle[i + 16]);  // the cycle's vertices are anywhere in memory
    const Point2 &p = points[cycle[(i + b - 1) % b]], &q = points[cycle[i]], &r = points[cycle[(i + 1) % b]];
    const Sign o = orient2d(p, q, r);
    const bool up_in = lexicographically_less(p, q), up_out = lexicographically_less(q, r);
    direction_changes += up_in != up_out;
    if (o == Sign::negative || (o == Sign::zero && up_in != up_out)) {
      convex = false;
      const std::uint32_t u = cycle[(i + b - 1) % b], v = cycle[i], w = cycle[(i + 1) % b];
      out.add_lazy(ViolationKind::boundary_not_convex, [&] {
        const std::string turn = " (" + num(u) + " -> " + num(v) + " -> " + num(w) + ")";
        // A right turn u -> v -> w leaves the counter-clockwise triangle (u, w, v) uncovered:
        // usually a missing triangle (or more than one) of the hull's triangulation.
        if (o == Sign::negative)
          return std::make_pair("hole: triangle (" + num(u) + ", " + num(w) + ", " + num(v) +
                                    ") is missing, the boundary turns right at vertex " + num(v) + turn,
                                std::vector<std::size_t>{u, w, v});
        return std::make_pair("the boundary turns back at vertex " + num(v) + turn, std::vector<std::size_t>{v});
      });
    }
  }
  if (convex && direction_changes != 2) {
    convex = false;
    out.add(ViolationKind::boundary_not_convex,
            "the boundary turns left everywhere but winds around " + num(direction_changes / 2) + " times", {});
  }

  const std::size_t T = in.triangle_count, m = st.vertex_count;
  if (m >= 2 && T + b + 2 != 2 * m) {
    out.add(ViolationKind::wrong_triangle_count,
            "there are " + num(T) + " triangles, but " + num(m) + " vertices with " + num(b) +
                " on the boundary need 2m - b - 2 = " +
                (2 * m >= b + 2 ? num(2 * m - b - 2) : std::string("a negative number")),
            {});
  }
  if (!convex || !every_point) return;

  // Locate each distinct point in the fan of the strictly convex polygon (collinear boundary
  // vertices dropped) around its first vertex.
  std::vector<Point2> s;
  for (std::size_t i = 0; i < b; ++i) {
    const Point2 &p = points[cycle[(i + b - 1) % b]], &q = points[cycle[i]], &r = points[cycle[(i + 1) % b]];
    if (orient2d(p, q, r) != Sign::zero) s.push_back(q);
  }
  if (s.size() < 3) return;
  const Point2& o = s[0];
  for (std::size_t i = 0; i < in.n; ++i) {
    if (st.rep[i] != i || !is_finite(points[i])) continue;
    const Point2& p = points[i];
    bool inside = orient2d(o, s[1], p) != Sign::negative && orient2d(o, s.back(), p) != Sign::positive;
    if (inside) {
      std::size_t lo = 1, hi = s.size() - 1;  // find the wedge: o, s[lo], s[lo + 1]
      while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        if (orient2d(o, s[mid], p) != Sign::negative) lo = mid; else hi = mid;
      }
      inside = orient2d(s[lo], s[lo + 1], p) != Sign::negative;
    }
    if (!inside) {
      out.add_lazy(ViolationKind::point_outside, [&] {
        return std::make_pair("point " + num(i) + " " + point_text(p) + " lies outside the boundary",
                              std::vector<std::size_t>{i});
      });
    }
  }
}

/// Area (on one boundary cycle): the triangles' areas add up exactly to the boundary polygon's.
/// Twice a polygon's area is the sum of cross(p, q) = px*qy - py*qx over its directed edges. A
/// twinned pair p -> q, q -> p adds the same two exact products with opposite signs, and the
/// unpaired half-edges are the cycle's own edges (check_boundary found one cycle), so what is
/// left is the sum over the overused half-edges: it must be exactly zero.
inline void check_area(const Input& in, Collector& out, const State& st) {
  if (!st.boundary_is_one_cycle || st.overused.empty()) return;
  const std::size_t E = in.halfedge_count();
  ExactProductSum sum;
  for (std::size_t e = 0; e < E; ++e) {
    if (st.triangle[e / 3] == tri_excluded || !st.overused[e]) continue;
    const Point2 &p = in.points[in.tri[e]], &q = in.points[in.dest(e)];
    sum.add_product(p.x, q.y, false);
    sum.add_product(p.y, q.x, true);
  }
  if (sum.sign() == 0) return;
  double triangles = 0, polygon = 0;  // only for the message
  for (std::size_t e = 0; e < E; ++e) {
    if (st.triangle[e / 3] == tri_excluded) continue;
    const Point2 &p = in.points[in.tri[e]], &q = in.points[in.dest(e)];
    triangles += p.x * q.y - p.y * q.x;
  }
  const std::vector<std::uint32_t>& cycle = st.boundary;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const Point2 &p = in.points[cycle[i]], &q = in.points[cycle[(i + 1) % cycle.size()]];
    polygon += p.x * q.y - p.y * q.x;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "the triangles' areas add up to about %.17g, the boundary polygon's is about %.17g",
                triangles / 2, polygon / 2);
  out.add(ViolationKind::area_mismatch, buf, {});
}

/// Delaunay: for each interior edge of two counter-clockwise triangles (a, b, c) and (b, a, d),
/// d is not strictly inside the circle through a, b, c.
inline void check_delaunay(const Input& in, Collector& out, const State& st) {
  const std::size_t E = in.halfedge_count();
  // The vertices are input indices in any order, so the points are gathered from anywhere in
  // memory: the points of the triangles a few ahead are requested early.
  constexpr std::size_t ahead = 3 * 16;
  for (std::size_t e = 0; e < E; ++e) {
    if (e % 3 == 0 && e + ahead + 2 < E) {
      for (std::size_t k = e + ahead; k < e + ahead + 3; ++k) {
        prefetch(in.points + in.tri[k]);
        const std::uint32_t t = st.twin[k];
        if (t != none && t > k) prefetch(in.points + in.tri[Triangulation::prev(t)]);
      }
    }
    const std::uint32_t t = st.twin[e];
    if (t == none || t < e || st.triangle[e / 3] != tri_ok || st.triangle[t / 3] != tri_ok) continue;
    const std::uint32_t a = in.tri[e], b = in.dest(e), c = in.tri[Triangulation::prev(static_cast<std::uint32_t>(e))],
                        d = in.tri[Triangulation::prev(t)];
    if (incircle(in.points[a], in.points[b], in.points[c], in.points[d]) == Sign::positive) {
      out.add_lazy(ViolationKind::not_delaunay, [&] {
        return std::make_pair("edge (" + num(a) + ", " + num(b) + ") of triangles " + num(e / 3) + " and " + num(t / 3) +
                                  ": point " + num(d) + " is inside the circle through " + num(a) + ", " + num(b) +
                                  ", " + num(c),
                              std::vector<std::size_t>{e / 3, t / 3});
      });
    }
  }
}

/// All layers. Two ways through the pairing:
///  - quick: the earlier layers found nothing and the given halfedges are consistent (each pairs
///    a half-edge with one joining the same vertices reversed). Then the triangles, all strictly
///    counter-clockwise, have as the sum of their boundaries (interior pairs cancel) the unpaired
///    half-edges; if those form one convex cycle going round once, the number of triangles over
///    any point off the edges equals that cycle's winding number: one inside, none outside. So
///    the triangles tile the convex polygon once: no edge can be used twice the same way or
///    lack its twin (two triangles would overlap, or one would stick out), every vertex lies in
///    the polygon, and so does every other point (an exact duplicate of a vertex). The derived
///    pairing would be the given one, and the containment test is skipped.
///  - diagnosis: otherwise, or when a later layer fails on the quick way (its report is then
///    dropped and the layers re-run), the pairing is derived from the triangles, compared with
///    the given one, and every distinct point is located.
inline VerifyReport verify_arrays(const Input& in, const std::uint32_t* halfedges, State& st) {
  VerifyReport report;
  Collector out(report);
  // Triangle indices are 32-bit and the duplicate groups store indices as such: more points
  // than 32-bit indices can name would alias. Refused before anything is read or allocated.
  if (in.n > max_points) {
    out.add(ViolationKind::bad_index,
            "n = " + num(in.n) + " points: 32-bit triangle indices name at most " + num(max_points) +
                ", so this input cannot be verified",
            {});
    return report;
  }
  check_points(in, out, st);
  if (in.triangle_count == 0) {
    // No triangles is right exactly when the distinct points are all collinear.
    const std::size_t n = in.n;
    std::uint32_t a = none, b = none;
    for (std::size_t i = 0; i < n && b == none; ++i) {
      if (st.rep[i] != i || !is_finite(in.points[i])) continue;
      if (a == none) a = static_cast<std::uint32_t>(i);
      else b = static_cast<std::uint32_t>(i);
    }
    for (std::size_t c = 0; c < n && b != none; ++c) {
      if (st.rep[c] != c || !is_finite(in.points[c])) continue;
      if (orient2d(in.points[a], in.points[b], in.points[c]) != Sign::zero) {
        out.add(ViolationKind::not_collinear,
                "no triangles, but points " + num(a) + ", " + num(b) + ", " + num(c) + " are not collinear",
                {a, b, static_cast<std::size_t>(c)});
        break;
      }
    }
    return report;
  }
  if (in.halfedge_count() > 0xffffffffu) {  // half-edge ids are 32-bit
    out.add(ViolationKind::bad_index, num(in.triangle_count) + " triangles: more half-edges than 32-bit ids can name", {});
    return report;
  }
  check_indices(in, out, st);
  check_orientation(in, out, st);
  if (halfedges != nullptr && report.ok() && given_pairing_is_consistent(in, halfedges)) {
    st.twin = halfedges;
    st.overused.clear();
    check_boundary(in, out, st);
    check_convexity(in, out, st, false);
    check_area(in, out, st);
    check_delaunay(in, out, st);
    if (report.ok()) return report;
    report = VerifyReport{};  // nothing was found before the pairing: start the diagnosis clean
    report.counts.assign(kind_count, 0);
  }
  derive_pairing(in, out, st, halfedges);
  check_boundary(in, out, st);
  check_convexity(in, out, st, true);
  check_area(in, out, st);
  check_delaunay(in, out, st);
  return report;
}

}  // namespace verify_detail

inline VerifyReport verify(const Point2* points, std::size_t n, const std::uint32_t* triangles,
                           std::size_t triangle_count, const std::uint32_t* halfedges) {
  verify_detail::State st;
  return verify_detail::verify_arrays({points, n, triangles, triangle_count}, halfedges, st);
}

inline VerifyReport verify(const Point2* points, std::size_t n, const Triangulation& t) {
  using verify_detail::num;
  VerifyReport extra;
  verify_detail::Collector out(extra);
  if (t.triangles.size() % 3 != 0) {
    out.add(ViolationKind::bad_index,
            "triangles has " + num(t.triangles.size()) + " entries, not a multiple of 3", {});
  }
  const std::size_t T = t.triangles.size() / 3;
  const std::uint32_t* halfedges = t.halfedges.data();
  if (t.halfedges.size() != 3 * T) {
    out.add(ViolationKind::halfedge_mismatch,
            "halfedges has " + num(t.halfedges.size()) + " entries, triangles " + num(3 * T), {});
    halfedges = nullptr;
  }
  verify_detail::State details;
  VerifyReport report = verify_detail::verify_arrays({points, n, t.triangles.data(), T}, halfedges, details);
  if (n > verify_detail::max_points) return report;  // refused: nothing else was looked at
  verify_detail::Collector more(report);
  for (const Violation& v : extra.violations) more.add(v.kind, v.message, v.indices);

  // vertex_of: the smallest index with the same coordinates; triangles use only such vertices.
  const std::vector<std::uint32_t>& rep = details.rep;
  if (t.vertex_of.size() != n) {
    more.add(ViolationKind::vertex_of_mismatch,
             "vertex_of has " + num(t.vertex_of.size()) + " entries, not n = " + num(n), {});
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      if (t.vertex_of[i] != rep[i]) {
        more.add_lazy(ViolationKind::vertex_of_mismatch, [&] {
          return std::make_pair("vertex_of[" + num(i) + "] = " + num(t.vertex_of[i]) + ", expected " + num(rep[i]),
                                std::vector<std::size_t>{i});
        });
      }
    }
  }
  for (std::size_t e = 0; e < 3 * T; ++e) {
    const std::uint32_t v = t.triangles[e];
    if (v < n && rep[v] != v) {
      more.add_lazy(ViolationKind::vertex_of_mismatch, [&] {
        return std::make_pair("triangle " + num(e / 3) + " uses point " + num(v) + ", a duplicate of point " +
                                  num(rep[v]),
                              std::vector<std::size_t>{e / 3});
      });
    }
  }

  // hull: the boundary cycle (any rotation); with no triangles, the distinct points in
  // lexicographic order (x, then y), as triangulation.h documents.
  const std::vector<std::uint32_t>& hull = t.hull;
  if (T > 0) {
    if (details.boundary_is_one_cycle) {
      const std::vector<std::uint32_t>& cycle = details.boundary;
      bool same = hull.size() == cycle.size();
      if (same && !cycle.empty()) {
        const auto at = std::find(cycle.begin(), cycle.end(), hull[0]);
        same = at != cycle.end();
        const std::size_t shift = static_cast<std::size_t>(at - cycle.begin());
        for (std::size_t i = 0; same && i < hull.size(); ++i) same = hull[i] == cycle[(shift + i) % cycle.size()];
      }
      if (!same) {
        more.add(ViolationKind::hull_mismatch,
                 "hull has " + num(hull.size()) + " vertices and is not the boundary cycle of " +
                     num(cycle.size()) + " vertices (counter-clockwise)",
                 {});
      }
    }
  } else {
    std::vector<std::uint32_t> line;
    for (std::uint32_t i : verify_detail::lexicographic_order(points, n))
      if (rep[i] == i) line.push_back(i);
    if (hull != line) {
      const bool reversed = hull.size() == line.size() && std::equal(hull.begin(), hull.end(), line.rbegin());
      more.add(ViolationKind::hull_mismatch,
               "no triangles, and hull (" + num(hull.size()) + " entries) is not the " + num(line.size()) +
                   " distinct points in lexicographic (x, then y) order" +
                   (reversed ? std::string(": it is that order reversed") : std::string()),
               {});
    }
  }
  return report;
}

}  // namespace sweepcircle
