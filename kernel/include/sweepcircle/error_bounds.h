// SPDX-License-Identifier: MIT
// sweepcircle: the error bounds of the fast (stage A) filters, constexpr, each with its source.
//
// epsilon = 2^-53 is half an ulp of 1 (the unit roundoff of round-to-nearest binary64): every
// correctly rounded operation returns x(1 + d) with |d| <= epsilon while no underflow occurs.
// A stage-A filter computes the determinant det and its permanent perm (the same expression
// tree on absolute values) in double; the sign of det is certain when
//     |det| > bound * perm + underflow_allowance(...)
// The relative bounds are Shewchuk's (1997, Section 4.3 and predicates.c exactinit()), derived
// by counting the roundings along each path of the expression tree, including the rounding of
// bound * perm itself.
#pragma once

#include "fp_environment.h"  // first: it refuses pre-C++17 compilers before a hex literal is read

#include <limits>

namespace sweepcircle {
namespace error_bounds {

/// Unit roundoff, 2^-53.
inline constexpr double epsilon = std::numeric_limits<double>::epsilon() / 2;

/// orient2d: (3 + 16 eps) eps, Shewchuk's ccwerrboundA.
inline constexpr double orient2d_a = (3.0 + 16.0 * epsilon) * epsilon;
/// incircle: (10 + 96 eps) eps, Shewchuk's iccerrboundA.
inline constexpr double incircle_a = (10.0 + 96.0 * epsilon) * epsilon;
/// orient3d: (7 + 56 eps) eps, Shewchuk's o3derrboundA.
inline constexpr double orient3d_a = (7.0 + 56.0 * epsilon) * epsilon;
/// insphere: (16 + 224 eps) eps, Shewchuk's isperrboundA.
inline constexpr double insphere_a = (16.0 + 224.0 * epsilon) * epsilon;
/// insphere, the cheap first test: the same bound against Q = 24 mx my mz lmax instead of the
/// permanent P, with mx, my, mz the largest |x|, |y|, |z| differences and lmax the largest lift
/// (CGAL's semi-static filter has this shape). Q >= P: a 2x2 minor's permanent is at most
/// 2 mx my, a 3x3 minor's at most 6 mx my mz, a lift at most lmax, and there are four terms. The
/// computed P carries at most 8 roundings on any path (formulas.h's tree: product, sum, times z,
/// two sums, times a lift, two sums) and q~ = fl(fl(fl(mx my) mz) lmax) at most 6 (three in
/// the computed lift, then three products), so
///   P~ <= P (1 + eps)^8 <= 24 q (1 + eps)^8 <= 24 q~ (1 + eps)^8 / (1 - eps)^6
///      <= 24 (1 + 15 eps) q~.
/// Shewchuk's test |det| > fl(insphere_a P~) is therefore implied by |det| > fl(c q~) whenever
/// c (1 - eps) >= 24 insphere_a (1 + 15 eps) (1 + eps), about 24 (16 + 496 eps) eps;
/// c = 24 (16 + 1024 eps) eps (exactly representable) satisfies it with room to spare.
inline constexpr double insphere_a_max = (384.0 + 24576.0 * epsilon) * epsilon;
static_assert(insphere_a_max == 24 * ((16.0 + 1024.0 * epsilon) * epsilon), "exact constant");
/// compare_distance: s1 = fl(dpx^2 + dpy^2) carries at most four roundings, so
/// s1 = S1(1 + t) with |t| <= (1 + eps)^4 - 1 <= 4 eps + 7 eps^2, the same for s2; the final
/// subtraction adds eps |s1 - s2| <= eps (s1 + s2). In computed values the error is at most
/// (5 eps + 24 eps^2)(s1 + s2); rounding perm = s1 + s2 and bound * perm costs two more factors
/// (1 - eps), covered by (5 + 64 eps) eps.
inline constexpr double compare_distance_a = (5.0 + 64.0 * epsilon) * epsilon;

// ---- bounds of the adaptive stages (Shewchuk 1997, Section 4.3; predicates.c exactinit) ------
// Stage B evaluates exactly the determinant of the *rounded* differences (each difference x
// carries |x - X| <= eps |X|), and estimates it by summing its expansion; the bound covers the
// differences' roundings propagated through the degree-d polynomial (about d eps relative to
// the permanent) plus the estimate's rounding. Stage C adds the first-order terms in the
// differences' tails (each tail t with |t| <= eps |x|), computed in double; what it leaves out
// is second order, O(eps^2) times the permanent, plus the error of the correction itself,
// bounded relative to |det| by result. All of them assume no underflow or overflow, which the
// callers guarantee with detail::safe_exponent_range before running these stages.

/// Relative error of a final sum in double: (3 + 8 eps) eps, Shewchuk's resulterrbound.
inline constexpr double result = (3.0 + 8.0 * epsilon) * epsilon;
/// orient2d stage B: (2 + 12 eps) eps, ccwerrboundB. Only the two roundings of the differences
/// feeding each product (and the estimate's rounding) remain.
inline constexpr double orient2d_b = (2.0 + 12.0 * epsilon) * epsilon;
/// orient2d stage C: (9 + 64 eps) eps^2, ccwerrboundC: the products of two tails dropped by the
/// correction, plus the correction's own roundings, relative to the permanent.
inline constexpr double orient2d_c = (9.0 + 64.0 * epsilon) * epsilon * epsilon;
/// incircle stage B: (4 + 48 eps) eps, iccerrboundB (degree 4: four rounded differences per term).
inline constexpr double incircle_b = (4.0 + 48.0 * epsilon) * epsilon;
/// incircle stage C: (44 + 576 eps) eps^2, iccerrboundC.
inline constexpr double incircle_c = (44.0 + 576.0 * epsilon) * epsilon * epsilon;
/// orient3d stage B: (3 + 28 eps) eps, o3derrboundB (degree 3).
inline constexpr double orient3d_b = (3.0 + 28.0 * epsilon) * epsilon;
/// orient3d stage C: (26 + 288 eps) eps^2, o3derrboundC.
inline constexpr double orient3d_c = (26.0 + 288.0 * epsilon) * epsilon * epsilon;
/// insphere stage B: (5 + 72 eps) eps, isperrboundB (degree 5).
inline constexpr double insphere_b = (5.0 + 72.0 * epsilon) * epsilon;

/// Gradual underflow turns the relative error of a product into an absolute one of at most
/// half the smallest subnormal, eta = 2^-1075 (sums and differences stay exact when they are
/// subnormal). In stage A (predicates/stage_a.h) such an error, made at one product node of the
/// tree, reaches the determinant multiplied by the magnitudes of the factors met on the way up
/// to the root. With Z the sum of the |z| differences and L a bound on every lift (their sum,
/// or insphere_a_max's lmax; computed in double), a difference is at most sqrt(L) <= 1 + L, a
/// 2x2 minor at most L, a lift at most L, insphere's 3x3 minors at most 3 (1 + L) L; summed over
/// the product nodes of each tree (formulas.h):
///   orient2d          2 products, nothing above them:                  2 eta
///   compare_distance  4 squares, nothing above them:                   4 eta
///   orient3d          6 minor products x |z|, 3 products x 1:          (6 Z + 3) eta
///   incircle          6 minor products x lift, 6 squares x minor,
///                     3 lift products x 1:                             (12 L + 3) eta
///   insphere          24 minor products x |z| x lift, 12 products
///                     x lift, 12 squares x 3x3 minor, 4 products x 1:  (24 + 12 + 36 + 4)
///                                                                      (1 + L)^2 eta
/// so at most 76 s eta with s = 1, 1, 1 + Z, 1 + L, (1 + L)^2 respectively. The computed
/// permanent (or insphere's q~, whose four products are bounded the same way) may lose as much
/// to underflow, which the relative bound (< 1) multiplies, and the
/// computed factors carry O(eps) relative errors: a factor 4 covers both. The allowance
/// underflow_unit * s is therefore a valid bound as long as 4 * 76 eta <= underflow_unit. We use
/// 2^-1000 rather than 2^-1066 because it is a normal number (the latter is subnormal, and every
/// stage-A call would pay for arithmetic on a subnormal operand, a microcode assist of ~100
/// cycles on x86-64, measured: incircle 50 ns instead of 3). A larger allowance is still a valid
/// bound; it only sends calls whose determinant is below ~2^-1000 s to the later stages. If s or
/// anything else overflows, the bound is inf and the call goes on to the later stages.
inline constexpr double underflow_unit = 0x1p-1000;
static_assert(underflow_unit >= std::numeric_limits<double>::min(), "must not be subnormal");
static_assert(underflow_unit * 0x1p+1000 * 0x1p+75 >= 4 * 76,
              "4 * 76 eta <= underflow_unit, eta = 2^-1075 (scaled up to stay representable)");

inline constexpr double orient2d_underflow = underflow_unit;
inline constexpr double compare_distance_underflow = underflow_unit;
/// `z_sum` = |adz| + |bdz| + |cdz|.
inline double orient3d_underflow(double z_sum) noexcept { return underflow_unit * (1.0 + z_sum); }
/// `lift_sum` = the sum of the three lifts.
inline double incircle_underflow(double lift_sum) noexcept {
  return underflow_unit * (1.0 + lift_sum);
}
/// `lift_bound` >= every lift (their sum, or insphere_a_max's lmax).
inline double insphere_underflow(double lift_bound) noexcept {
  const double s = 1.0 + lift_bound;
  return underflow_unit * (s * s);
}

}  // namespace error_bounds
}  // namespace sweepcircle
