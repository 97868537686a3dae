// SPDX-License-Identifier: MIT
// sweepcircle: the expansion stages B, C, D of AdaptiveKernel, derived from formulas.h.
//
// Shewchuk's ladder (1997, Section 4.3) after stage A, each rung ending in the same exit test:
//   B  the exact determinant of the rounded differences, as an expansion, estimated, against
//      bound B; exact outright when every difference was exact (all tails zero);
//   C  B's estimate plus the determinant's first-order part in the differences' tails, in
//      double, against bound C;
//   D  the determinant of the exact differences (two-component expansions), exactly.
// Each rung is formulas.h's tree on a number type of its own:
//   B  Rounded leaves: a product of two is its exact two-component expansion (TwoProduct), the
//      difference of two such products a four-component one (Shewchuk's Two_Two_Diff), and a
//      product with an expansion scales it; a lift times an expansion is taken as Shewchuk
//      takes it, (e x) x + (e y) y, a scaling by each coordinate instead of a product of
//      expansions (LiftOf);
//   C  FirstOrder leaves (difference, tail): the tree's value and its derivative along the
//      tails (forward-mode differentiation), which is term by term Shewchuk's stage-C sum in his
//      order of evaluation, so his bounds C (error_bounds.h) hold (the test
//      StageC.FirstOrderTreeIsShewchuksSum checks the sums bit for bit);
//   D  expansion::Expansion<2> leaves (expansion::difference), the operators of expansion.h.
// Every expansion is exact only while nothing overflows or underflows: callers run these stages
// only inside safe_exponent_range (adaptive_stages.h).
#pragma once

#include <cmath>

#include "../error_bounds.h"
#include "../expansion.h"
#include "../types.h"
#include "formulas.h"

namespace sweepcircle {
namespace detail {

/// The certain-sign exit test every stage ends with.
inline bool decided(double det, double bound) noexcept { return det >= bound || -det >= bound; }

/// Sign of an expansion with or without zero elimination: its largest nonzero component.
inline Sign top_sign(const double* e, int n) noexcept {
  for (int i = n - 1; i >= 0; --i)
    if (e[i] != 0) return sign_of(e[i]);
  return Sign::zero;
}

template <int N>
Sign exact_sign(const expansion::Expansion<N>& e) noexcept {
  return top_sign(e.c, e.size);
}

// ---- stage B's number types --------------------------------------------------------------------

/// A rounded difference, whose products stage B takes exactly.
struct Rounded {
  double v;
};

/// The exact product hi + lo of two doubles (no zero elimination).
struct TwoProduct {
  double hi, lo;
};

inline TwoProduct operator*(const Rounded& x, const Rounded& y) noexcept {
  TwoProduct p;
  expansion::two_product(x.v, y.v, p.hi, p.lo);
  return p;
}

/// A 2x2 minor of rounded values: four components, without zero elimination.
inline expansion::Expansion<4> operator-(const TwoProduct& l, const TwoProduct& r) noexcept {
  expansion::Expansion<4> m;
  expansion::two_two_diff(l.hi, l.lo, r.hi, r.lo, m.c);
  m.size = 4;
  return m;
}

template <int N>
expansion::Expansion<2 * N> operator*(const Rounded& x, const expansion::Expansion<N>& e) noexcept {
  return e * x.v;
}
template <int N>
expansion::Expansion<2 * N> operator*(const expansion::Expansion<N>& e, const Rounded& x) noexcept {
  return e * x.v;
}

/// A lift of rounded differences, x^2 + y^2 (+ z^2), kept as its coordinates: multiplied with an
/// expansion e it is (e x) x + (e y) y (+ (e z) z), Shewchuk's form.
template <int D>
struct LiftOf {
  double x[D];
};
inline LiftOf<2> lift(const Rounded& x, const Rounded& y) noexcept { return {{x.v, y.v}}; }
inline LiftOf<3> lift(const Rounded& x, const Rounded& y, const Rounded& z) noexcept {
  return {{x.v, y.v, z.v}};
}
template <int N>
expansion::Expansion<8 * N> operator*(const LiftOf<2>& l, const expansion::Expansion<N>& e) noexcept {
  return (e * l.x[0]) * l.x[0] + (e * l.x[1]) * l.x[1];
}
template <int N>
expansion::Expansion<12 * N> operator*(const LiftOf<3>& l,
                                       const expansion::Expansion<N>& e) noexcept {
  return ((e * l.x[0]) * l.x[0] + (e * l.x[1]) * l.x[1]) + (e * l.x[2]) * l.x[2];
}

// ---- stage C's number type ---------------------------------------------------------------------

/// A value and its first-order part in the differences' tails: (v + t) op (w + u) to first
/// order, each part rounded as Shewchuk's stage C rounds it.
struct FirstOrder {
  double value, tail;
};
inline FirstOrder operator+(const FirstOrder& a, const FirstOrder& b) noexcept {
  return {a.value + b.value, a.tail + b.tail};
}
inline FirstOrder operator-(const FirstOrder& a, const FirstOrder& b) noexcept {
  return {a.value - b.value, a.tail - b.tail};
}
inline FirstOrder operator*(const FirstOrder& a, const FirstOrder& b) noexcept {
  return {a.value * b.value, a.value * b.tail + a.tail * b.value};
}

/// The leaves of every stage for the difference p - q: rounded, with its tail, exact.
inline Rounded rounded(double p, double q) noexcept { return {p - q}; }
inline FirstOrder first_order(double p, double q) noexcept {
  const double d = p - q;
  return {d, expansion::two_diff_tail(p, q, d)};
}

/// Stage C's exit: B's estimate `det` plus the first-order part, against bound C.
inline bool stage_c(double det, double first_order_part, double bound_c, double permanent,
                    Sign& out) noexcept {
  const double bound = bound_c * permanent + error_bounds::result * std::fabs(det);
  det += first_order_part;
  if (!decided(det, bound)) return false;
  out = sign_of(det);
  return true;
}

// ---- the stages of each predicate --------------------------------------------------------------
//
// Each takes stage A's permanent and requires safe_exponent_range<degree> of the coordinates.

/// Stage D of orient2d: the determinant of the exact differences.
inline Sign orient2d_expansion_exact(const Point2& a, const Point2& b, const Point2& c) noexcept {
  using expansion::difference;
  return exact_sign(formula::orient2d_tree(difference(a.x, c.x), difference(a.y, c.y),
                                           difference(b.x, c.x), difference(b.y, c.y)));
}

inline Sign orient2d_expansion(const Point2& a, const Point2& b, const Point2& c,
                               double permanent) noexcept {
  const auto B = formula::orient2d_tree(rounded(a.x, c.x), rounded(a.y, c.y), rounded(b.x, c.x),
                                        rounded(b.y, c.y));
  const double det = B.estimate();
  if (decided(det, error_bounds::orient2d_b * permanent)) return sign_of(det);
  const FirstOrder acx = first_order(a.x, c.x), acy = first_order(a.y, c.y);
  const FirstOrder bcx = first_order(b.x, c.x), bcy = first_order(b.y, c.y);
  if (acx.tail == 0 && acy.tail == 0 && bcx.tail == 0 && bcy.tail == 0) return exact_sign(B);
  Sign s;
  if (stage_c(det, formula::orient2d_tree(acx, acy, bcx, bcy).tail, error_bounds::orient2d_c,
              permanent, s))
    return s;
  return orient2d_expansion_exact(a, b, c);
}

/// Stage D of incircle.
SWEEPCIRCLE_NOINLINE inline Sign incircle_expansion_exact(const Point2& a, const Point2& b,
                                                          const Point2& c,
                                                          const Point2& d) noexcept {
  using expansion::difference;
  return exact_sign(formula::incircle_tree(difference(a.x, d.x), difference(a.y, d.y),
                                           difference(b.x, d.x), difference(b.y, d.y),
                                           difference(c.x, d.x), difference(c.y, d.y)));
}

inline Sign incircle_expansion(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                               double permanent) noexcept {
  const auto B = formula::incircle_tree(rounded(a.x, d.x), rounded(a.y, d.y), rounded(b.x, d.x),
                                        rounded(b.y, d.y), rounded(c.x, d.x), rounded(c.y, d.y));
  const double det = B.estimate();
  if (decided(det, error_bounds::incircle_b * permanent)) return sign_of(det);
  const FirstOrder adx = first_order(a.x, d.x), ady = first_order(a.y, d.y);
  const FirstOrder bdx = first_order(b.x, d.x), bdy = first_order(b.y, d.y);
  const FirstOrder cdx = first_order(c.x, d.x), cdy = first_order(c.y, d.y);
  if (adx.tail == 0 && ady.tail == 0 && bdx.tail == 0 && bdy.tail == 0 && cdx.tail == 0 &&
      cdy.tail == 0)
    return exact_sign(B);
  Sign s;
  if (stage_c(det, formula::incircle_tree(adx, ady, bdx, bdy, cdx, cdy).tail,
              error_bounds::incircle_c, permanent, s))
    return s;
  return incircle_expansion_exact(a, b, c, d);
}

/// Stage D of orient3d.
SWEEPCIRCLE_NOINLINE inline Sign orient3d_expansion_exact(const Point3& a, const Point3& b,
                                                          const Point3& c,
                                                          const Point3& d) noexcept {
  using expansion::difference;
  return exact_sign(formula::orient3d_tree(
      difference(a.x, d.x), difference(a.y, d.y), difference(a.z, d.z), difference(b.x, d.x),
      difference(b.y, d.y), difference(b.z, d.z), difference(c.x, d.x), difference(c.y, d.y),
      difference(c.z, d.z)));
}

inline Sign orient3d_expansion(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                               double permanent) noexcept {
  const auto B = formula::orient3d_tree(rounded(a.x, d.x), rounded(a.y, d.y), rounded(a.z, d.z),
                                        rounded(b.x, d.x), rounded(b.y, d.y), rounded(b.z, d.z),
                                        rounded(c.x, d.x), rounded(c.y, d.y), rounded(c.z, d.z));
  const double det = B.estimate();
  if (decided(det, error_bounds::orient3d_b * permanent)) return sign_of(det);
  const FirstOrder adx = first_order(a.x, d.x), ady = first_order(a.y, d.y),
                   adz = first_order(a.z, d.z);
  const FirstOrder bdx = first_order(b.x, d.x), bdy = first_order(b.y, d.y),
                   bdz = first_order(b.z, d.z);
  const FirstOrder cdx = first_order(c.x, d.x), cdy = first_order(c.y, d.y),
                   cdz = first_order(c.z, d.z);
  if (adx.tail == 0 && ady.tail == 0 && adz.tail == 0 && bdx.tail == 0 && bdy.tail == 0 &&
      bdz.tail == 0 && cdx.tail == 0 && cdy.tail == 0 && cdz.tail == 0)
    return exact_sign(B);
  Sign s;
  if (stage_c(det, formula::orient3d_tree(adx, ady, adz, bdx, bdy, bdz, cdx, cdy, cdz).tail,
              error_bounds::orient3d_c, permanent, s))
    return s;
  return orient3d_expansion_exact(a, b, c, d);
}

/// Stage B of insphere (its exact value when the differences are exact); false when neither
/// decides, leaving `out` unset (the big-number stage follows).
inline bool insphere_stage_b(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                             const Point3& e, double permanent, Sign& out) noexcept {
  const auto B = formula::insphere_tree(
      rounded(a.x, e.x), rounded(a.y, e.y), rounded(a.z, e.z), rounded(b.x, e.x),
      rounded(b.y, e.y), rounded(b.z, e.z), rounded(c.x, e.x), rounded(c.y, e.y),
      rounded(c.z, e.z), rounded(d.x, e.x), rounded(d.y, e.y), rounded(d.z, e.z));
  const double det = B.estimate();
  if (decided(det, error_bounds::insphere_b * permanent)) {
    out = sign_of(det);
    return true;
  }
  for (const Point3* p : {&a, &b, &c, &d})
    if (first_order(p->x, e.x).tail != 0 || first_order(p->y, e.y).tail != 0 ||
        first_order(p->z, e.z).tail != 0)
      return false;
  out = exact_sign(B);
  return true;
}

/// compare_distance as one exact expansion (it is cheap: no stages B and C).
inline Sign compare_distance_expansion(const Point2& o, const Point2& p, const Point2& q) noexcept {
  using expansion::difference;
  return exact_sign(formula::compare_distance_tree(difference(p.x, o.x), difference(p.y, o.y),
                                                   difference(q.x, o.x), difference(q.y, o.y)));
}

}  // namespace detail
}  // namespace sweepcircle
