// SPDX-License-Identifier: MIT
// sweepcircle: error-free transformations and floating-point expansion arithmetic.
//
// After Shewchuk (1997), Sections 2 and 3. An expansion is a sum of doubles ("components"),
// stored in increasing order of magnitude, pairwise nonoverlapping; its value is the exact sum.
// Every routine here is exact provided no operation overflows and no product underflows -- the
// callers guarantee that with detail::safe_exponent_range (predicates/adaptive_stages.h); the
// stages that use it are predicates/expansion_stages.h.
// Round-to-nearest-even is assumed (fp_environment.h), as Shewchuk's fast_expansion_sum needs.
//
// Storage is fixed-size arrays on the stack (Expansion<N>, N the worst-case length known at
// compile time); no globals, no alloca. The *_zeroelim routines drop zero components, so the
// actual length is usually far below N. By convention a length is at least 1 (zero is {0}).
#pragma once

#include <cmath>

#include "fp_environment.h"

#if defined(__GNUC__) || defined(__clang__)
#define SWEEPCIRCLE_NOINLINE __attribute__((noinline))
#else
#define SWEEPCIRCLE_NOINLINE
#endif

namespace sweepcircle {
namespace expansion {

// ---- error-free transformations ----------------------------------------------------------------

/// x + y == a + b exactly, x = fl(a + b); requires |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& x, double& y) noexcept {
  x = a + b;
  const double bvirt = x - a;
  y = b - bvirt;
}

/// x + y == a + b exactly, x = fl(a + b) (Knuth's branch-free two-sum).
inline void two_sum(double a, double b, double& x, double& y) noexcept {
  x = a + b;
  const double bvirt = x - a;
  const double avirt = x - bvirt;
  const double bround = b - bvirt;
  const double around = a - avirt;
  y = around + bround;
}

/// x + y == a - b exactly, x = fl(a - b).
inline void two_diff(double a, double b, double& x, double& y) noexcept {
  x = a - b;
  const double bvirt = a - x;
  const double avirt = x + bvirt;
  const double bround = bvirt - b;
  const double around = a - avirt;
  y = around + bround;
}

/// The roundoff of x = fl(a - b): a - b == x + tail exactly.
inline double two_diff_tail(double a, double b, double x) noexcept {
  const double bvirt = a - x;
  const double avirt = x + bvirt;
  const double bround = bvirt - b;
  const double around = a - avirt;
  return around + bround;
}

/// Veltkamp/Dekker: a == hi + lo with hi, lo of at most 26 significant bits each.
inline void split(double a, double& hi, double& lo) noexcept {
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  const double c = splitter * a;
  const double abig = c - a;
  hi = c - abig;
  lo = a - hi;
}

/// x + y == a * b exactly, x = fl(a * b). The fused multiply-add is used only where the target
/// has it in hardware (__FMA__); a library fma emulation would be far slower than Dekker's split.
inline void two_product(double a, double b, double& x, double& y) noexcept {
  x = a * b;
#if defined(__FMA__)
  y = std::fma(a, b, -x);
#else
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  const double err1 = x - ahi * bhi;
  const double err2 = err1 - alo * bhi;
  const double err3 = err2 - ahi * blo;
  y = alo * blo - err3;
#endif
}

// ---- expansions --------------------------------------------------------------------------------

template <int N>
struct Expansion {
  static_assert(N >= 1, "an expansion has room for at least one component");
  static constexpr int capacity = N;
  double c[N];
  int size = 1;

  // Only c[0] is initialised: the rest is written before it is read (size says how much).
  Expansion() noexcept { c[0] = 0; }

  /// The approximate value (sum of the components, largest last).
  double estimate() const noexcept {
    double s = 0;
    for (int i = 0; i < size; ++i) s += c[i];
    return s;
  }
  /// With zero elimination the largest component carries the sign of the whole expansion.
  double most_significant() const noexcept { return c[size - 1]; }
};

/// The expansion x + y of an error-free transformation's result x and error y (|y| <= ulp(x)/2),
/// with a zero error dropped.
inline Expansion<2> from_error_free(double x, double y) noexcept {
  Expansion<2> e;
  if (y != 0) {
    e.c[0] = y;
    e.c[1] = x;
    e.size = 2;
  } else {
    e.c[0] = x;
    e.size = 1;
  }
  return e;
}

/// a - b as an expansion of one or two components.
inline Expansion<2> difference(double a, double b) noexcept {
  double x, y;
  two_diff(a, b, x, y);
  return from_error_free(x, y);
}

/// a * b as an expansion of one or two components.
inline Expansion<2> product(double a, double b) noexcept {
  double x, y;
  two_product(a, b, x, y);
  return from_error_free(x, y);
}

/// (a1 + a0) - (b1 + b0) for two-component expansions a1 + a0 and b1 + b0 (no zero elimination;
/// Shewchuk's Two_Two_Diff): h[0..3] in increasing magnitude.
inline void two_two_diff(double a1, double a0, double b1, double b0, double h[4]) noexcept {
  double i, j, k, l, m;
  two_diff(a0, b0, i, h[0]);
  two_sum(a1, i, j, k);
  two_diff(k, b1, l, h[1]);
  two_sum(j, l, m, h[2]);
  h[3] = m;
  // (i, k, l are consumed; m is the head)
}

namespace raw {

/// h = e + f with zero elimination (Shewchuk's fast_expansion_sum_zeroelim); h has room for
/// elen + flen components and must not alias e or f. Returns the length of h (>= 1).
inline int sum(int elen, const double* e, int flen, const double* f, double* h) noexcept {
  int ei = 0, fi = 0, hi = 0;
  double enow = e[0], fnow = f[0];
  double q, qnew, hh;
  // Take the smaller-magnitude head first.
  if ((fnow > enow) == (fnow > -enow)) {
    q = enow;
    enow = (++ei < elen) ? e[ei] : 0.0;
  } else {
    q = fnow;
    fnow = (++fi < flen) ? f[fi] : 0.0;
  }
  if (ei < elen && fi < flen) {
    if ((fnow > enow) == (fnow > -enow)) {
      fast_two_sum(enow, q, qnew, hh);
      enow = (++ei < elen) ? e[ei] : 0.0;
    } else {
      fast_two_sum(fnow, q, qnew, hh);
      fnow = (++fi < flen) ? f[fi] : 0.0;
    }
    q = qnew;
    if (hh != 0) h[hi++] = hh;
    while (ei < elen && fi < flen) {
      if ((fnow > enow) == (fnow > -enow)) {
        two_sum(q, enow, qnew, hh);
        enow = (++ei < elen) ? e[ei] : 0.0;
      } else {
        two_sum(q, fnow, qnew, hh);
        fnow = (++fi < flen) ? f[fi] : 0.0;
      }
      q = qnew;
      if (hh != 0) h[hi++] = hh;
    }
  }
  while (ei < elen) {
    two_sum(q, enow, qnew, hh);
    enow = (++ei < elen) ? e[ei] : 0.0;
    q = qnew;
    if (hh != 0) h[hi++] = hh;
  }
  while (fi < flen) {
    two_sum(q, fnow, qnew, hh);
    fnow = (++fi < flen) ? f[fi] : 0.0;
    q = qnew;
    if (hh != 0) h[hi++] = hh;
  }
  if (q != 0 || hi == 0) h[hi++] = q;
  return hi;
}

/// h = e * b with zero elimination (Shewchuk's scale_expansion_zeroelim); h has room for
/// 2 elen components and must not alias e. Returns the length of h (>= 1).
inline int scale(int elen, const double* e, double b, double* h) noexcept {
  int hi = 0;
  double q, hh;
  two_product(e[0], b, q, hh);
  if (hh != 0) h[hi++] = hh;
  for (int i = 1; i < elen; ++i) {
    double p1, p0, s;
    two_product(e[i], b, p1, p0);
    two_sum(q, p0, s, hh);
    if (hh != 0) h[hi++] = hh;
    fast_two_sum(p1, s, q, hh);
    if (hh != 0) h[hi++] = hh;
  }
  if (q != 0 || hi == 0) h[hi++] = q;
  return hi;
}

}  // namespace raw

template <int N, int M>
Expansion<N + M> operator+(const Expansion<N>& e, const Expansion<M>& f) noexcept {
  Expansion<N + M> h;
  h.size = raw::sum(e.size, e.c, f.size, f.c, h.c);
  return h;
}

template <int N>
Expansion<N> operator-(const Expansion<N>& e) noexcept {
  Expansion<N> h;
  h.size = e.size;
  for (int i = 0; i < e.size; ++i) h.c[i] = -e.c[i];
  return h;
}

template <int N, int M>
Expansion<N + M> operator-(const Expansion<N>& e, const Expansion<M>& f) noexcept {
  return e + (-f);
}

template <int N>
Expansion<2 * N> operator*(const Expansion<N>& e, double b) noexcept {
  Expansion<2 * N> h;
  h.size = raw::scale(e.size, e.c, b, h.c);
  return h;
}

/// The exact product of two expansions: sum over f's components of e scaled by each.
template <int N, int M>
Expansion<2 * N * M> operator*(const Expansion<N>& e, const Expansion<M>& f) noexcept {
  Expansion<2 * N * M> acc;
  if (f.size == 1) {
    acc.size = raw::scale(e.size, e.c, f.c[0], acc.c);
    return acc;
  }
  double spare[2 * N * M];
  double term[2 * N];
  // Ping-pong between acc.c and spare so that the last sum lands in acc.c.
  double* bufs[2] = {(f.size % 2 == 0) ? spare : acc.c, (f.size % 2 == 0) ? acc.c : spare};
  int len = raw::scale(e.size, e.c, f.c[0], bufs[0]);
  for (int j = 1; j < f.size; ++j) {
    const int tlen = raw::scale(e.size, e.c, f.c[j], term);
    len = raw::sum(len, bufs[(j - 1) % 2], tlen, term, bufs[j % 2]);
  }
  acc.size = len;
  return acc;
}

}  // namespace expansion
}  // namespace sweepcircle
