// SPDX-License-Identifier: MIT
// sweepcircle: the fixed-width integer stage of every predicate, derived from formulas.h.
//
// When the coordinates of one call have close binary exponents (the common case of
// near-degenerate input: points of one region, integers, the classroom grid), they are all
// integers on the common grid 2^E of the smallest one: c = X 2^E with |X| < 2^bits. The
// determinants are homogeneous, so sign(det(c)) == sign(det(X)), and det(X) is evaluated
// exactly in fixed-width integers, which is much faster than expansions.
//
// The evaluation is formulas.h's point-level function on Bounded<B> leaves: an integer that
// carries, in its type, a bound on its magnitude (|v| < 2^B). Each + - * returns the bound of
// its result (a product adds the bounds, a sum takes the larger plus one, the difference of two
// nonnegative values -- sums of squares, lift() below -- the larger), and the bound picks the
// storage: int64 up to 63 bits, __int128 up to 127, WideInt<words> beyond. So the width
// bookkeeping is the compiler's, node by node: for instance incircle on 61-bit integers has
// differences below 2^62 (int64), lifts and minors below 2^125 (__int128), lift * minor below
// 2^250 and the sum of three below 2^252 (four words). The grid's bits per predicate are chosen
// so that the widest node fits the fewest words:
//   orient2d, compare_distance 62 -> 127 bits (__int128)
//   incircle                   61 -> 252 bits (4 words)
//   orient3d                   62 -> 192 bits (4 words; the products of z and a minor 3)
//   insphere                   60 -> 312 bits (5 words)
// and, when the grid's integers are short (integer input, lattice points), a narrow grid with
// every node within an __int128: incircle 29 bits, orient3d 40, insphere 23.
// See to_common_grid for when the stage applies (close exponents, or short mantissas such as
// integers of any spread below 2^bits).
#pragma once

#include <cstdint>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

#include "../types.h"
#include "formulas.h"

namespace sweepcircle {
namespace detail {

__extension__ typedef __int128 int128_t;
__extension__ typedef unsigned __int128 uint128_t;

/// to_common_grid's test on the bits of each value (its comment), for any finite values.
/// `span`: every |X[i]| < 2^span (when accepted).
template <int Bits, int N>
inline bool to_common_grid_by_bits(const double (&v)[N], std::int64_t (&X)[N],
                                   int& span) noexcept {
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
  span = hi - lo;
  if (span > Bits) return false;  // (all zero: hi = -big < lo, every X = 0 below)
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
inline bool to_common_grid_by_scaling(const double (&v)[N], std::int64_t (&X)[N],
                                      int& span) noexcept {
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
  if (k < 0 || k > 1023) return to_common_grid_by_bits<Bits>(v, X, span);
  span = Bits;  // the integers are scaled up to the top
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
/// `span`: every |X[i]| < 2^span (when accepted; at most Bits).
template <int Bits, int N>
inline bool to_common_grid(const double (&v)[N], std::int64_t (&X)[N], int& span) noexcept {
  // Measured (bench/kernel): scaling takes a quarter less time on orient2d's near-degenerate
  // and degenerate calls (six values), and more on incircle's (eight) -- fewer instructions but
  // a longer chain of dependent ones, which the caller waits for.
  if constexpr (N <= 6)
    return to_common_grid_by_scaling<Bits>(v, X, span);
  else
    return to_common_grid_by_bits<Bits>(v, X, span);
}

// ---- integers wider than __int128 --------------------------------------------------------------

/// A signed integer of 64 Words bits, two's complement, little-endian words.
template <int Words>
struct WideInt {
  static_assert(Words >= 2, "narrower values are int64 or __int128");
  std::uint64_t w[Words];
};

/// The words of v sign-extended to Words (v: int64, __int128 or a narrower WideInt).
template <int Words>
inline WideInt<Words> widen(std::int64_t v) noexcept {
  WideInt<Words> r;
  r.w[0] = static_cast<std::uint64_t>(v);
  for (int i = 1; i < Words; ++i) r.w[i] = static_cast<std::uint64_t>(v >> 63);
  return r;
}
template <int Words>
inline WideInt<Words> widen(int128_t v) noexcept {
  WideInt<Words> r;
  r.w[0] = static_cast<std::uint64_t>(v);
  r.w[1] = static_cast<std::uint64_t>(v >> 64);
  for (int i = 2; i < Words; ++i) r.w[i] = static_cast<std::uint64_t>(v >> 127);
  return r;
}
template <int Words, int From>
inline WideInt<Words> widen(const WideInt<From>& v) noexcept {
  static_assert(From <= Words, "widening only");
  WideInt<Words> r;
  for (int i = 0; i < From; ++i) r.w[i] = v.w[i];
  const std::uint64_t fill = 0 - (v.w[From - 1] >> 63);
  for (int i = From; i < Words; ++i) r.w[i] = fill;
  return r;
}

template <int Words>
inline WideInt<Words> operator+(const WideInt<Words>& a, const WideInt<Words>& b) noexcept {
  WideInt<Words> r;
  std::uint64_t carry = 0;
  for (int i = 0; i < Words; ++i) {
    const uint128_t t = static_cast<uint128_t>(a.w[i]) + b.w[i] + carry;
    r.w[i] = static_cast<std::uint64_t>(t);
    carry = static_cast<std::uint64_t>(t >> 64);
  }
  return r;
}

template <int Words>
inline WideInt<Words> operator-(const WideInt<Words>& a, const WideInt<Words>& b) noexcept {
  WideInt<Words> r;
  std::uint64_t borrow = 0;
  for (int i = 0; i < Words; ++i) {
    const uint128_t t = static_cast<uint128_t>(a.w[i]) - b.w[i] - borrow;
    r.w[i] = static_cast<std::uint64_t>(t);
    borrow = static_cast<std::uint64_t>(t >> 64) & 1;
  }
  return r;
}

/// The two's complement words of an int64, an __int128 or a WideInt, and how many there are.
template <class X>
inline constexpr int words_in = sizeof(X) / 8;
inline void words_of(std::int64_t v, std::uint64_t* w) noexcept { w[0] = static_cast<std::uint64_t>(v); }
inline void words_of(int128_t v, std::uint64_t* w) noexcept {
  w[0] = static_cast<std::uint64_t>(v);
  w[1] = static_cast<std::uint64_t>(static_cast<uint128_t>(v) >> 64);
}
template <int N>
inline void words_of(const WideInt<N>& v, std::uint64_t* w) noexcept {
  for (int i = 0; i < N; ++i) w[i] = v.w[i];
}

/// x y in Words words (x, y: int64, __int128 or WideInt; NX, NY: the operand is known to be
/// nonnegative, a lift). The product of the operands' words read as unsigned, less
/// 2^(64 na) y when x < 0 and 2^(64 nb) x when y < 0, is x y modulo 2^(64 (na + nb)); it is
/// kept to Words words, which the caller's bound says hold it (two's complement, sign-extended
/// when Words > na + nb). No negation of the operands or the result: the corrections touch only
/// the top words.
template <int Words, bool NX = false, bool NY = false, class X, class Y>
inline WideInt<Words> wide_product(const X& x, const Y& y) noexcept {
  constexpr int na = words_in<X>, nb = words_in<Y>, n = na + nb < Words ? na + nb : Words;
  std::uint64_t a[na], b[nb];
  words_of(x, a);
  words_of(y, b);
  WideInt<Words> r;
  for (int i = 0; i < Words; ++i) r.w[i] = 0;
  for (int i = 0; i < na; ++i) {
    std::uint64_t carry = 0;
    for (int j = 0; j < nb && i + j < n; ++j) {
      const uint128_t t = static_cast<uint128_t>(a[i]) * b[j] + r.w[i + j] + carry;
      r.w[i + j] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    if (i + nb < n) r.w[i + nb] = carry;
  }
  auto subtract_at = [&r](int at, const std::uint64_t* v, int nv, std::uint64_t mask) {
    std::uint64_t borrow = 0;
    for (int j = 0; at + j < n; ++j) {
      const std::uint64_t vj = j < nv ? v[j] & mask : 0;
      const uint128_t t = static_cast<uint128_t>(r.w[at + j]) - vj - borrow;
      r.w[at + j] = static_cast<std::uint64_t>(t);
      borrow = static_cast<std::uint64_t>(t >> 64) & 1;
    }
  };
  if constexpr (!NX) subtract_at(na, b, nb, 0 - (a[na - 1] >> 63));
  if constexpr (!NY) subtract_at(nb, a, na, 0 - (b[nb - 1] >> 63));
  const std::uint64_t fill = 0 - (r.w[n - 1] >> 63);
  for (int i = n; i < Words; ++i) r.w[i] = fill;
  return r;
}

inline Sign sign_of_integer(std::int64_t v) noexcept {
  return v > 0 ? Sign::positive : (v < 0 ? Sign::negative : Sign::zero);
}
inline Sign sign_of_integer(int128_t v) noexcept {
  return v > 0 ? Sign::positive : (v < 0 ? Sign::negative : Sign::zero);
}
template <int Words>
inline Sign sign_of_integer(const WideInt<Words>& v) noexcept {
  if (v.w[Words - 1] >> 63) return Sign::negative;
  std::uint64_t any = 0;
  for (int i = 0; i < Words; ++i) any |= v.w[i];
  return any != 0 ? Sign::positive : Sign::zero;
}

// ---- integers that know their bound ------------------------------------------------------------

/// The storage of a signed value below 2^Bits in magnitude.
template <int Bits>
using bounded_storage_t =
    std::conditional_t<(Bits <= 63), std::int64_t,
                       std::conditional_t<(Bits <= 127), int128_t, WideInt<(Bits + 64) / 64>>>;

/// An integer v with |v| < 2^Bits (and v >= 0 when Nonnegative), in the narrowest storage.
template <int Bits, bool Nonnegative = false>
struct Bounded {
  static_assert(Bits >= 1 && Bits <= 64 * 8 - 1, "the integer stage's widths");
  using storage = bounded_storage_t<Bits>;
  storage v;
};

/// v in the storage of a wider bound.
template <class To, class From>
inline To convert(const From& v) noexcept {
  if constexpr (std::is_same_v<To, From>)
    return v;
  else if constexpr (std::is_same_v<To, int128_t>)
    return static_cast<int128_t>(v);  // From is int64
  else
    return widen<sizeof(To) / 8>(v);
}

template <int A, bool NA, int B, bool NB>
inline auto operator+(const Bounded<A, NA>& x, const Bounded<B, NB>& y) noexcept {
  using R = Bounded<(A > B ? A : B) + 1, NA && NB>;
  using S = typename R::storage;
  return R{convert<S>(x.v) + convert<S>(y.v)};
}

/// |x - y| < max(2^A, 2^B) when both are nonnegative; one bit more otherwise.
template <int A, bool NA, int B, bool NB>
inline auto operator-(const Bounded<A, NA>& x, const Bounded<B, NB>& y) noexcept {
  using R = Bounded<(A > B ? A : B) + (NA && NB ? 0 : 1)>;
  using S = typename R::storage;
  return R{convert<S>(x.v) - convert<S>(y.v)};
}

template <int A, bool NA, int B, bool NB>
inline auto operator*(const Bounded<A, NA>& x, const Bounded<B, NB>& y) noexcept {
  using R = Bounded<A + B, NA && NB>;
  using S = typename R::storage;
  if constexpr (std::is_integral_v<S> || std::is_same_v<S, int128_t>)
    return R{static_cast<S>(convert<S>(x.v) * convert<S>(y.v))};
  else
    return R{wide_product<sizeof(S) / 8, NA, NB>(x.v, y.v)};
}

/// A sum of squares is nonnegative: the lift's bound is the squares' plus one bit per doubling.
template <int B, bool N>
inline Bounded<2 * B + 1, true> lift(const Bounded<B, N>& x, const Bounded<B, N>& y) noexcept {
  const auto s = x * x + y * y;
  return {convert<typename Bounded<2 * B + 1, true>::storage>(s.v)};
}
template <int B, bool N>
inline Bounded<2 * B + 2, true> lift(const Bounded<B, N>& x, const Bounded<B, N>& y,
                                     const Bounded<B, N>& z) noexcept {
  const auto s = x * x + y * y + z * z;
  return {convert<typename Bounded<2 * B + 2, true>::storage>(s.v)};
}

template <int B, bool N>
inline Sign sign_of_integer(const Bounded<B, N>& v) noexcept {
  return sign_of_integer(v.v);
}

/// evaluate(leaves...) on Bounded<Bits> leaves made from X (each built in place: a copy of X
/// into an array of leaves, stored as words and read back as pairs, stalled store forwarding).
template <int Bits, class Evaluate, std::size_t... I>
inline auto on_leaves(Evaluate evaluate, const std::int64_t* X, std::index_sequence<I...>) noexcept {
  return evaluate(Bounded<Bits>{X[I]}...);
}

/// The predicate `evaluate` (a formulas.h point-level function) on the call's values as integers
/// of the common grid of Bits bits, or false when they are not on one. When the grid spans at
/// most Narrow bits (small integer input, the lattice points of a circle), the narrower
/// instantiation runs: the same tree with every node in at most an __int128.
template <int Bits, int Narrow, int N, class Evaluate>
inline bool integer_sign(const double (&values)[N], Evaluate evaluate, Sign& out) noexcept {
  static_assert(Narrow <= Bits, "the narrow grid is the smaller");
  std::int64_t X[N];
  int span;
  if (!to_common_grid<Bits>(values, X, span)) return false;
  if (Narrow < Bits && span <= Narrow) {
    out = sign_of_integer(on_leaves<Narrow>(evaluate, X, std::make_index_sequence<N>()));
    return true;
  }
  out = sign_of_integer(on_leaves<Bits>(evaluate, X, std::make_index_sequence<N>()));
  return true;
}

/// The narrow grids: the most bits whose tree stays within 127 bits (integer_stage.h, top).
inline constexpr int incircle_narrow_bits = 29;   // 4 (b + 1) + 4 = 124
inline constexpr int orient3d_narrow_bits = 40;   // 3 (b + 1) + 3 = 126
inline constexpr int insphere_narrow_bits = 23;   // 5 (b + 1) + 7 = 127

/// The integer stage of each predicate: formulas.h's point-level function on the grid's integers,
/// or false when the exponents are too far apart.
inline bool orient2d_integer(const Point2& a, const Point2& b, const Point2& c, Sign& out) noexcept {
  return integer_sign<62, 62>({a.x, a.y, b.x, b.y, c.x, c.y},
                          [](const auto&... v) { return formula::orient2d(v...); }, out);
}

inline bool compare_distance_integer(const Point2& o, const Point2& p, const Point2& q,
                                     Sign& out) noexcept {
  return integer_sign<62, 62>({o.x, o.y, p.x, p.y, q.x, q.y},
                          [](const auto&... v) { return formula::compare_distance(v...); }, out);
}

inline bool incircle_integer(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                             Sign& out) noexcept {
  return integer_sign<61, incircle_narrow_bits>(
      {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y},
      [](const auto&... v) { return formula::incircle(v...); }, out);
}

inline bool orient3d_integer(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                             Sign& out) noexcept {
  return integer_sign<62, orient3d_narrow_bits>(
      {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z},
      [](const auto&... v) { return formula::orient3d(v...); }, out);
}

inline bool insphere_integer(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                             const Point3& e, Sign& out) noexcept {
  return integer_sign<60, insphere_narrow_bits>(
      {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z, e.x, e.y, e.z},
      [](const auto&... v) { return formula::insphere(v...); }, out);
}

}  // namespace detail
}  // namespace sweepcircle
