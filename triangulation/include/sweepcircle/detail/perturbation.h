// SPDX-License-Identifier: MIT
// sweepcircle: the canonical tie-break for cocircular points (symbolic perturbation).
//
// Conceptually each point p is lifted to x^2 + y^2 + eps^(rank p), the rank growing with the
// lexicographic (x, then y) order, so the lexicographically largest point carries the dominant
// infinitesimal (Alliez, Devillers, Snoeyink, "Removing degeneracies by perturbing the problem or
// the world", 2000). The perturbed in-circle determinant of (a, b, c, d), expanded in the
// infinitesimals, has the coefficient orient2d(triangle abc with that point replaced by d) for
// a, b, c and -orient2d(a, b, c) < 0 for d. Its sign is the sign of the first non-zero
// coefficient, taken from the largest point down. It depends on coordinates only (never on
// indices or input order), so the triangulation is canonical; CGAL's Delaunay_triangulation_2
// breaks its ties the same way.
#pragma once

#include <sweepcircle/kernel.h>

namespace sweepcircle {
namespace detail {

/// The sign of the perturbed in-circle test for counter-clockwise a, b, c and query d, meant
/// for the case where the exact incircle(a, b, c, d) is zero. Never zero for distinct points.
template <class Kernel>
Sign perturbed_incircle(const Kernel& kernel, const Point2& a, const Point2& b, const Point2& c,
                        const Point2& d) {
  const Point2* p[4] = {&a, &b, &c, &d};
  // Insertion sort of four pointers by lexicographic order of the points.
  for (int i = 1; i < 4; ++i)
    for (int j = i; j > 0 && lexicographically_less(*p[j], *p[j - 1]); --j) {
      const Point2* t = p[j];
      p[j] = p[j - 1];
      p[j - 1] = t;
    }
  for (int i = 3; i >= 0; --i) {
    if (p[i] == &d) return Sign::negative;  // d's own infinitesimal: d is lifted up, outside
    const Point2& u = p[i] == &a ? d : a;
    const Point2& v = p[i] == &b ? d : b;
    const Point2& w = p[i] == &c ? d : c;
    const Sign s = kernel.orient2d(u, v, w);
    if (s != Sign::zero) return s;
  }
  return Sign::negative;  // not reached: d is one of the four
}

}  // namespace detail
}  // namespace sweepcircle
