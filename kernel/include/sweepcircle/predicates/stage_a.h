// SPDX-License-Identifier: MIT
// sweepcircle: stage A of AdaptiveKernel, derived from the trees of formulas.h.
//
// Each filter evaluates its predicate's tree (formula::*_tree) once on ValuePermanent, a double
// paired with its permanent: the leaves are the rounded differences d with permanent |d|, and
// every + - * combines the values as double does and the permanents as the same tree on
// absolute values (Shewchuk 1997, Section 4.3). One evaluation yields the rounded determinant
// and the permanent that the relative bound of error_bounds.h multiplies; the bound adds the
// underflow allowance of error_bounds.h, a function of the lifts (or the |z| differences). The
// sign is certain when |det| > bound (Filter::certain); otherwise the caller passes the
// permanent on to the out-of-line stages (adaptive_stages.h), whose stage-B bounds use it too.
//
// Overflow needs no guard: |each computed value| <= its computed permanent (rounding is
// monotone), and every permanent of the tree feeds the final one through + and * of
// nonnegative numbers, so if anything overflowed the final permanent is inf (or NaN, inf * 0),
// the bound is inf or NaN and `certain` is false.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "../error_bounds.h"
#include "../types.h"
#include "formulas.h"

namespace sweepcircle {
namespace detail {

/// A value of stage A: as computed in double, and the same subtree on absolute values.
struct ValuePermanent {
  double value;
  double permanent;
};

/// A leaf of a tree: a rounded difference and its magnitude (its permanent).
struct Leaf {
  double value;
  double magnitude;
};

/// The leaf of the rounded difference a - b.
inline Leaf leaf(double a, double b) noexcept {
  const double d = a - b;
  return {d, std::fabs(d)};
}

inline ValuePermanent operator+(const ValuePermanent& x, const ValuePermanent& y) noexcept {
  return {x.value + y.value, x.permanent + y.permanent};
}
inline ValuePermanent operator-(const ValuePermanent& x, const ValuePermanent& y) noexcept {
  return {x.value - y.value, x.permanent + y.permanent};
}
inline ValuePermanent operator*(const ValuePermanent& x, const ValuePermanent& y) noexcept {
  return {x.value * y.value, x.permanent * y.permanent};
}
inline ValuePermanent operator*(const Leaf& x, const ValuePermanent& y) noexcept {
  return {x.value * y.value, x.magnitude * y.permanent};
}
inline ValuePermanent operator*(const ValuePermanent& x, const Leaf& y) noexcept {
  return y * x;
}
/// |x| |y| == |x y| exactly: the permanent of a product of leaves costs no multiplication.
inline ValuePermanent operator*(const Leaf& x, const Leaf& y) noexcept {
  const double v = x.value * y.value;
  return {v, std::fabs(v)};
}

/// A lift is a sum of squares: its permanent is its value. The trees call lift unqualified, so
/// these overloads (found by argument-dependent lookup, preferred to formula::lift's templates)
/// keep the squares from being evaluated twice.
inline ValuePermanent lift(const Leaf& x, const Leaf& y) noexcept {
  const double v = formula::lift(x.value, y.value);
  return {v, v};
}
inline ValuePermanent lift(const Leaf& x, const Leaf& y, const Leaf& z) noexcept {
  const double v = formula::lift(x.value, y.value, z.value);
  return {v, v};
}

/// Stage A's result: the rounded determinant, its permanent and the bound on its error.
struct Filter {
  double det;
  double permanent;
  double bound;
  bool certain() const noexcept { return std::fabs(det) > bound; }
};

inline Filter orient2d_filter(const Point2& a, const Point2& b, const Point2& c) noexcept {
  const Leaf acx = leaf(a.x, c.x), acy = leaf(a.y, c.y);
  const Leaf bcx = leaf(b.x, c.x), bcy = leaf(b.y, c.y);
  const ValuePermanent det = formula::orient2d_tree(acx, acy, bcx, bcy);
  return {det.value, det.permanent,
          error_bounds::orient2d_a * det.permanent + error_bounds::orient2d_underflow};
}

inline Filter incircle_filter(const Point2& a, const Point2& b, const Point2& c,
                              const Point2& d) noexcept {
  const Leaf adx = leaf(a.x, d.x), ady = leaf(a.y, d.y);
  const Leaf bdx = leaf(b.x, d.x), bdy = leaf(b.y, d.y);
  const Leaf cdx = leaf(c.x, d.x), cdy = leaf(c.y, d.y);
  const ValuePermanent det = formula::incircle_tree(adx, ady, bdx, bdy, cdx, cdy);
  const double lifts = lift(adx, ady).value + lift(bdx, bdy).value + lift(cdx, cdy).value;
  return {det.value, det.permanent,
          error_bounds::incircle_a * det.permanent + error_bounds::incircle_underflow(lifts)};
}

inline Filter orient3d_filter(const Point3& a, const Point3& b, const Point3& c,
                              const Point3& d) noexcept {
  const Leaf adx = leaf(a.x, d.x), ady = leaf(a.y, d.y), adz = leaf(a.z, d.z);
  const Leaf bdx = leaf(b.x, d.x), bdy = leaf(b.y, d.y), bdz = leaf(b.z, d.z);
  const Leaf cdx = leaf(c.x, d.x), cdy = leaf(c.y, d.y), cdz = leaf(c.z, d.z);
  const ValuePermanent det = formula::orient3d_tree(adx, ady, adz, bdx, bdy, bdz, cdx, cdy, cdz);
  const double z_sum = adz.magnitude + bdz.magnitude + cdz.magnitude;
  return {det.value, det.permanent,
          error_bounds::orient3d_a * det.permanent + error_bounds::orient3d_underflow(z_sum)};
}

/// insphere's tight filter: Shewchuk's permanent, from the tree on ValuePermanent.
inline Filter insphere_permanent_filter(const Point3& a, const Point3& b, const Point3& c,
                                        const Point3& d, const Point3& e) noexcept {
  const Leaf aex = leaf(a.x, e.x), aey = leaf(a.y, e.y), aez = leaf(a.z, e.z);
  const Leaf bex = leaf(b.x, e.x), bey = leaf(b.y, e.y), bez = leaf(b.z, e.z);
  const Leaf cex = leaf(c.x, e.x), cey = leaf(c.y, e.y), cez = leaf(c.z, e.z);
  const Leaf dex = leaf(d.x, e.x), dey = leaf(d.y, e.y), dez = leaf(d.z, e.z);
  const ValuePermanent det = formula::insphere_tree(aex, aey, aez, bex, bey, bez, cex, cey, cez,
                                                    dex, dey, dez);
  const double lifts = (lift(aex, aey, aez).value + lift(bex, bey, bez).value) +
                       (lift(cex, cey, cez).value + lift(dex, dey, dez).value);
  return {det.value, det.permanent,
          error_bounds::insphere_a * det.permanent + error_bounds::insphere_underflow(lifts)};
}

inline double max4(double p, double q, double r, double s) noexcept {
  return std::max(std::max(p, q), std::max(r, s));
}

/// insphere's cheap filter, run first: the tree in double against the bound
/// insphere_a_max * mx my mz lmax (error_bounds.h), which costs a few maxima instead of the
/// permanent's 16 products and 24 sums; when it fails, insphere_adapt runs the tight filter.
/// `permanent` holds mx my mz lmax (an upper bound of P / 24, not the permanent). The lifts are
/// the tree's own (the compiler shares them).
/// Overflow: the bound is inf or NaN when mx my mz lmax overflows; otherwise an overflow inside
/// the tree can still make det infinite (a 3x3 minor with lmax < 1), so `certain` also needs a
/// finite det (an inf never turns finite again: inf * 0 and inf - inf are NaN).
inline Filter insphere_filter(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                              const Point3& e) noexcept {
  const double aex = a.x - e.x, aey = a.y - e.y, aez = a.z - e.z;
  const double bex = b.x - e.x, bey = b.y - e.y, bez = b.z - e.z;
  const double cex = c.x - e.x, cey = c.y - e.y, cez = c.z - e.z;
  const double dex = d.x - e.x, dey = d.y - e.y, dez = d.z - e.z;
  const double det =
      formula::insphere_tree(aex, aey, aez, bex, bey, bez, cex, cey, cez, dex, dey, dez);
  const double mx = max4(std::fabs(aex), std::fabs(bex), std::fabs(cex), std::fabs(dex));
  const double my = max4(std::fabs(aey), std::fabs(bey), std::fabs(cey), std::fabs(dey));
  const double mz = max4(std::fabs(aez), std::fabs(bez), std::fabs(cez), std::fabs(dez));
  const double lifts = max4(formula::lift(aex, aey, aez), formula::lift(bex, bey, bez),
                            formula::lift(cex, cey, cez), formula::lift(dex, dey, dez));
  const double q = ((mx * my) * mz) * lifts;
  const double bound = error_bounds::insphere_a_max * q + error_bounds::insphere_underflow(lifts);
  constexpr double largest = std::numeric_limits<double>::max();
  return {det, q, std::fabs(det) <= largest ? bound : std::numeric_limits<double>::infinity()};
}

inline Filter compare_distance_filter(const Point2& o, const Point2& p, const Point2& q) noexcept {
  const Leaf pox = leaf(p.x, o.x), poy = leaf(p.y, o.y);
  const Leaf qox = leaf(q.x, o.x), qoy = leaf(q.y, o.y);
  const ValuePermanent det = formula::compare_distance_tree(pox, poy, qox, qoy);
  return {det.value, det.permanent,
          error_bounds::compare_distance_a * det.permanent +
              error_bounds::compare_distance_underflow};
}

}  // namespace detail
}  // namespace sweepcircle
