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
/// compare_distance: s1 = fl(dpx^2 + dpy^2) carries at most four roundings, so
/// s1 = S1(1 + t) with |t| <= (1 + eps)^4 - 1 <= 4 eps + 7 eps^2, the same for s2; the final
/// subtraction adds eps |s1 - s2| <= eps (s1 + s2). In computed values the error is at most
/// (5 eps + 24 eps^2)(s1 + s2); rounding perm = s1 + s2 and bound * perm costs two more factors
/// (1 - eps), covered by (5 + 64 eps) eps.
inline constexpr double compare_distance_a = (5.0 + 64.0 * epsilon) * epsilon;

/// Gradual underflow turns the relative error of a product into an absolute one of at most
/// half the smallest subnormal, 2^-1075 (sums and differences stay exact when they are
/// subnormal). A predicate evaluates at most a few dozen products, and an underflowed product
/// is multiplied by at most one further factor bounded by the "scale" sums below, so
/// 2^-1060 (2^15 times the per-product error) bounds all such errors with room to spare.
inline constexpr double underflow_unit = 0x1p-1060;

}  // namespace error_bounds
}  // namespace sweepcircle
