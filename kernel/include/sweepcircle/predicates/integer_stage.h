// SPDX-License-Identifier: MIT
// sweepcircle: the fixed-width integer stage of orient2d, incircle, orient3d and compare_distance.
//
// When the coordinates of one call have close binary exponents (the common case of
// near-degenerate input: points of one region, integers, the classroom grid), they are all
// integers on the common grid 2^E of the smallest one: c = X 2^E with |X| < 2^bits. The
// determinants are homogeneous, so sign(det(c)) == sign(det(X)), and det(X) is evaluated
// exactly in int64 / __int128 / a 256-bit magnitude, which is much faster than expansions.
//
// Width bookkeeping (|X| < 2^b):
//   orient2d          b = 62: differences < 2^63 (int64), products < 2^126, their difference
//                     < 2^127: formulas.h's tree in __int128 (GCC multiplies the sign-extended
//                     int64 differences with one 64x64->128 multiplication each)
//   compare_distance  b = 62: squares < 2^126, sums of two < 2^127, their difference in
//                     (-2^127, 2^127): the tree in __int128
//   incircle          b = 61: differences < 2^62, lifts and minors < 2^125 (__int128),
//                     lift * |minor| < 2^250, sums of three < 2^252 (256-bit magnitudes). Not
//                     the tree: one number type for every node would have to be 256 bits wide,
//                     and 256x256-bit products would cost several times the 128x128 ones below.
//   orient3d          b = 62: differences < 2^63, minors < 2^127 (__int128), |z| |minor| < 2^190,
//                     sums of three < 2^192 (256-bit magnitudes, as incircle)
// insphere has no integer stage: degree 5 needs about 320 bits (b = 62) and 128x256-bit
// products; its near-degenerate calls go to the expansion stage B and the big-number stage.
// See to_common_grid for when the stage applies (close exponents, or short mantissas such as
// integers of any spread below 2^b).
#pragma once

#include <cstdint>
#include <cstring>

#include "../types.h"
#include "formulas.h"

namespace sweepcircle {
namespace detail {

__extension__ typedef __int128 int128_t;
__extension__ typedef unsigned __int128 uint128_t;

/// to_common_grid's test on the bits of each value (its comment), for any finite values.
template <int Bits, int N>
inline bool to_common_grid_by_bits(const double (&v)[N], std::int64_t (&X)[N]) noexcept {
  static_assert(Bits >= 53 && Bits <= 62, "a 53-bit mantissa shifted into an int64");
  // Branch-free: zeros get low = +big and top = -big so that they bound nothing.
  constexpr int big = 1 << 20;
  std::uint64_t mant[N], neg[N];
  int low[N];
  int lo = big, hi = -big;
  for (int i = 0; i < N; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &v[i], sizeof bits);
    const std::uint64_t mag = bits & 0x7fffffffffffffffULL;
    const int f = static_cast<int>(mag >> 52);
    const std::uint64_t m =
        (mag & 0x000fffffffffffffULL) | (static_cast<std::uint64_t>(f != 0) << 52);
    const int e0 = (f != 0 ? f : 1) - 1075;
    const int tz = __builtin_ctzll(m | (1ULL << 63));  // 63 only for zero
    const bool zero = mag == 0;
    mant[i] = m >> tz;
    neg[i] = bits >> 63;
    low[i] = zero ? big : e0 + tz;
    lo = low[i] < lo ? low[i] : lo;
    const int top = zero ? -big : e0 + 53;
    hi = top > hi ? top : hi;
  }
  if (hi - lo > Bits) return false;  // (all zero: hi = -big < lo, every X = 0 below)
  for (int i = 0; i < N; ++i) {
    const std::uint64_t m = mant[i] << ((low[i] - lo) & 63);  // zeros: 0 << anything
    X[i] = static_cast<std::int64_t>((m ^ (0 - neg[i])) + neg[i]);  // conditional negation
  }
  return true;
}

/// to_common_grid by a scaling: with max |v[i]| in [2^(hi-1), 2^hi), the test is that every
/// v[i] 2^(Bits-hi) is an integer (then below 2^Bits): one multiplication by a power of two
/// (exact: no overflow, and no underflow as Bits >= hi) and a round trip through int64 per value.
/// It accepts exactly what the bit test accepts (its max(e0 + 53) is hi), and its X is the bit
/// test's times a power of two, so the signs are the same. Outside that range of hi (coordinates
/// below about 2^-960 or from 2^Bits up) the bit test decides.
template <int Bits, int N>
inline bool to_common_grid_by_scaling(const double (&v)[N], std::int64_t (&X)[N]) noexcept {
  static_assert(Bits >= 53 && Bits <= 62, "a 53-bit mantissa shifted into an int64");
  std::uint64_t top_bits = 0;  // the largest magnitude's (nonnegative doubles order as their bits)
  for (int i = 0; i < N; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &v[i], sizeof bits);
    bits &= 0x7fffffffffffffffULL;
    top_bits = bits > top_bits ? bits : top_bits;
  }
  const int field = static_cast<int>(top_bits >> 52);  // largest = m 2^(field - 1023), m in [1, 2)
  const int k = Bits + 1022 - field;                    // Bits - hi, hi = field - 1022
  if (k < 0 || k > 1023) return to_common_grid_by_bits<Bits>(v, X);
  const std::uint64_t scale_bits = static_cast<std::uint64_t>(k + 1023) << 52;
  double scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  bool integral = true;
  for (int i = 0; i < N; ++i) {
    const double y = v[i] * scale;
    X[i] = static_cast<std::int64_t>(y);
    integral &= static_cast<double>(X[i]) == y;
  }
  return integral;
}

/// X[i] = v[i] / 2^E exactly, 2^E the largest power of two dividing every v[i], when every
/// |X[i]| < 2^Bits; false otherwise (X unspecified). A double is M 2^e0 with an integer M
/// (M < 2^53; e0 = field - 1075, or -1074 for subnormals): it is below 2^(e0 + 53) and a
/// multiple of 2^(e0 + ctz(M)). So E = min(e0 + ctz M) and the test is max(e0 + 53) - E <= Bits.
/// Integers and short mantissas (the classroom grid, integer input) pass whatever their spread.
/// (to_common_grid_by_bits; to_common_grid_by_scaling gives the same answer another way.)
template <int Bits, int N>
inline bool to_common_grid(const double (&v)[N], std::int64_t (&X)[N]) noexcept {
  // Measured (bench/kernel): scaling takes a quarter less time on orient2d's near-degenerate
  // and degenerate calls (six values), and more on incircle's (eight) -- fewer instructions but
  // a longer chain of dependent ones, which the caller waits for.
  if constexpr (N <= 6)
    return to_common_grid_by_scaling<Bits>(v, X);
  else
    return to_common_grid_by_bits<Bits>(v, X);
}

template <class T>
Sign compare(const T& l, const T& r) noexcept {
  return l > r ? Sign::positive : (l < r ? Sign::negative : Sign::zero);
}

/// An unsigned 256-bit magnitude, little-endian 64-bit words.
struct U256 {
  std::uint64_t w[4];
};

inline U256 mul_128x128(uint128_t a, uint128_t b) noexcept {
  const std::uint64_t a0 = static_cast<std::uint64_t>(a), a1 = static_cast<std::uint64_t>(a >> 64);
  const std::uint64_t b0 = static_cast<std::uint64_t>(b), b1 = static_cast<std::uint64_t>(b >> 64);
  const uint128_t p00 = static_cast<uint128_t>(a0) * b0, p01 = static_cast<uint128_t>(a0) * b1;
  const uint128_t p10 = static_cast<uint128_t>(a1) * b0, p11 = static_cast<uint128_t>(a1) * b1;
  const uint128_t mid = (p00 >> 64) + static_cast<std::uint64_t>(p01) + static_cast<std::uint64_t>(p10);
  const uint128_t mid2 = (mid >> 64) + (p01 >> 64) + (p10 >> 64) + static_cast<std::uint64_t>(p11);
  return {{static_cast<std::uint64_t>(p00), static_cast<std::uint64_t>(mid),
           static_cast<std::uint64_t>(mid2),
           static_cast<std::uint64_t>((mid2 >> 64) + (p11 >> 64))}};
}

/// s += t (the callers' sums stay below 2^252: no carry out).
inline void add_to(U256& s, const U256& t) noexcept {
  std::uint64_t carry = 0;
  for (int i = 0; i < 4; ++i) {
    const uint128_t x = static_cast<uint128_t>(s.w[i]) + t.w[i] + carry;
    s.w[i] = static_cast<std::uint64_t>(x);
    carry = static_cast<std::uint64_t>(x >> 64);
  }
}

inline Sign compare(const U256& l, const U256& r) noexcept {
  for (int i = 3; i >= 0; --i)
    if (l.w[i] != r.w[i]) return l.w[i] > r.w[i] ? Sign::positive : Sign::negative;
  return Sign::zero;
}

inline int128_t wide_product(std::int64_t a, std::int64_t b) noexcept {
  return static_cast<int128_t>(a) * b;
}

/// The sign of a signed integer.
inline Sign sign_of_integer(int128_t v) noexcept {
  return v > 0 ? Sign::positive : (v < 0 ? Sign::negative : Sign::zero);
}

/// orient2d exactly in integers (formulas.h's tree in __int128), or false when the exponents are
/// too far apart.
inline bool orient2d_integer(const Point2& a, const Point2& b, const Point2& c, Sign& out) noexcept {
  std::int64_t X[6];
  if (!to_common_grid<62>({a.x, a.y, b.x, b.y, c.x, c.y}, X)) return false;
  const int128_t acx = X[0] - X[4], acy = X[1] - X[5], bcx = X[2] - X[4], bcy = X[3] - X[5];
  out = sign_of_integer(formula::orient2d_tree(acx, acy, bcx, bcy));
  return true;
}

/// compare_distance exactly in integers (formulas.h's tree in __int128), or false when the
/// exponents are too far apart.
inline bool compare_distance_integer(const Point2& o, const Point2& p, const Point2& q,
                                     Sign& out) noexcept {
  std::int64_t X[6];
  if (!to_common_grid<62>({o.x, o.y, p.x, p.y, q.x, q.y}, X)) return false;
  const int128_t pox = X[2] - X[0], poy = X[3] - X[1], qox = X[4] - X[0], qoy = X[5] - X[1];
  out = sign_of_integer(formula::compare_distance_tree(pox, poy, qox, qoy));
  return true;
}

/// The 2x2 minors of the differences of three points from a fourth: bc = bdx cdy - cdx bdy and
/// its cyclic shifts (formulas.h's incircle and orient3d trees), each below 2^127.
struct Minors {
  int128_t bc, ca, ab;
};
inline Minors minors(std::int64_t adx, std::int64_t ady, std::int64_t bdx, std::int64_t bdy,
                     std::int64_t cdx, std::int64_t cdy) noexcept {
  return {wide_product(bdx, cdy) - wide_product(cdx, bdy),
          wide_product(cdx, ady) - wide_product(adx, cdy),
          wide_product(adx, bdy) - wide_product(bdx, ady)};
}

/// sign(fa m.bc + fb m.ca + fc m.ab), the positive and the negative terms summed apart as 256-bit
/// magnitudes (every factor below 2^127, the sums below 2^252).
inline Sign sign_of_terms(int128_t fa, int128_t fb, int128_t fc, const Minors& m) noexcept {
  U256 pos{{0, 0, 0, 0}}, neg{{0, 0, 0, 0}};
  auto term = [&](int128_t f, int128_t minor) {
    if (minor == 0 || f == 0) return;
    const uint128_t mf = static_cast<uint128_t>(f < 0 ? -f : f);
    const uint128_t mm = static_cast<uint128_t>(minor < 0 ? -minor : minor);
    add_to((f < 0) != (minor < 0) ? neg : pos, mul_128x128(mf, mm));
  };
  term(fa, m.bc);
  term(fb, m.ca);
  term(fc, m.ab);
  return compare(pos, neg);
}

/// incircle exactly in integers, or false when the exponents are too far apart.
inline bool incircle_integer(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                             Sign& out) noexcept {
  std::int64_t X[8];
  if (!to_common_grid<61>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y}, X)) return false;
  const std::int64_t adx = X[0] - X[6], ady = X[1] - X[7], bdx = X[2] - X[6];
  const std::int64_t bdy = X[3] - X[7], cdx = X[4] - X[6], cdy = X[5] - X[7];
  const auto lift = [](std::int64_t x, std::int64_t y) {
    return static_cast<uint128_t>(wide_product(x, x) + wide_product(y, y));
  };
  const uint128_t alift = lift(adx, ady), blift = lift(bdx, bdy), clift = lift(cdx, cdy);
  // det = alift bc + blift ca + clift ab, the lifts nonnegative (sign_of_terms without their
  // sign tests: measured 3% fewer instructions on near-degenerate calls).
  const Minors m = minors(adx, ady, bdx, bdy, cdx, cdy);
  U256 pos{{0, 0, 0, 0}}, neg{{0, 0, 0, 0}};
  auto term = [&](uint128_t lift, int128_t minor) {
    if (minor == 0 || lift == 0) return;
    add_to(minor < 0 ? neg : pos,
           mul_128x128(lift, static_cast<uint128_t>(minor < 0 ? -minor : minor)));
  };
  term(alift, m.bc);
  term(blift, m.ca);
  term(clift, m.ab);
  out = compare(pos, neg);
  return true;
}

/// orient3d exactly in integers, or false when the exponents are too far apart.
inline bool orient3d_integer(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                             Sign& out) noexcept {
  std::int64_t X[12];
  if (!to_common_grid<62>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z}, X))
    return false;
  const std::int64_t adx = X[0] - X[9], ady = X[1] - X[10], adz = X[2] - X[11];
  const std::int64_t bdx = X[3] - X[9], bdy = X[4] - X[10], bdz = X[5] - X[11];
  const std::int64_t cdx = X[6] - X[9], cdy = X[7] - X[10], cdz = X[8] - X[11];
  // det = adz bc + bdz ca + cdz ab
  out = sign_of_terms(adz, bdz, cdz, minors(adx, ady, bdx, bdy, cdx, cdy));
  return true;
}

}  // namespace detail
}  // namespace sweepcircle
