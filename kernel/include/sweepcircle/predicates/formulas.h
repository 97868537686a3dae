// SPDX-License-Identifier: MIT
// sweepcircle: the one description of each predicate's determinant.
//
// Each predicate is a polynomial in the differences of its coordinates from those of its last
// point. Its expression tree is written once here, generic over the number type T, in two
// layers: `*_tree` takes the differences, and the point-level function of the same name computes
// them in T and calls the tree. The kernels instantiate these templates:
//   FloatKernel               the point-level functions in double (rounded);
//   ExactKernel<Number>       the point-level functions in an exact Number (exact_kernel.h);
//   AdaptiveKernel, stage A   the trees on ValuePermanent (predicates/stage_a.h): the rounded
//                             determinant and its permanent (the same tree on the absolute values
//                             of the differences), the input of the error bounds in error_bounds.h;
//   integer stage             orient2d and compare_distance trees in __int128 on the differences
//                             of integers on a common grid (predicates/integer_stage.h).
// The other stages (integer incircle, expansion stages B to D) are still written out in their
// own arithmetic: see the top of predicates/adaptive_stages.h for why.
//
// Sign conventions (Shewchuk's, predicates.c):
//  orient2d(a,b,c)        > 0  when a, b, c turn counter-clockwise
//  incircle(a,b,c,d)      > 0  when d lies inside the circle through counter-clockwise a, b, c
//  orient3d(a,b,c,d)      > 0  when d lies below the plane through a, b, c, "below" meaning that
//                              a, b, c appear counter-clockwise when seen from above
//  insphere(a,b,c,d,e)    > 0  when e lies inside the sphere through a, b, c, d, with
//                              orient3d(a,b,c,d) > 0
//  compare_distance(o,p,q) = sign(|p-o|^2 - |q-o|^2)
#pragma once

namespace sweepcircle {
namespace formula {

// ---- the trees, over the differences --------------------------------------------------------
//
// A tree's leaves (the differences) have type L and its inner nodes type node_t<L>, which is L
// itself unless a number type says otherwise: stage A's leaves are a separate type whose
// products know that |x| |y| == |x y| (predicates/stage_a.h).

template <class L>
struct node_type {
  using type = L;
};
template <class L>
using node_t = typename node_type<L>::type;

/// The squared length of a difference vector (the "lift" of the paraboloid construction).
template <class L>
node_t<L> lift(const L& x, const L& y) {
  return x * x + y * y;
}
template <class L>
node_t<L> lift(const L& x, const L& y, const L& z) {
  return x * x + y * y + z * z;
}

/// orient2d of the differences ac = a - c, bc = b - c.
template <class L, class T = node_t<L>>
T orient2d_tree(const L& acx, const L& acy, const L& bcx, const L& bcy) {
  return acx * bcy - acy * bcx;
}

/// incircle of the differences ad = a - d, bd = b - d, cd = c - d.
template <class L, class T = node_t<L>>
T incircle_tree(const L& adx, const L& ady, const L& bdx, const L& bdy, const L& cdx,
                const L& cdy) {
  const T alift = lift(adx, ady), blift = lift(bdx, bdy), clift = lift(cdx, cdy);
  return alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
         clift * (adx * bdy - bdx * ady);
}

/// orient3d of the differences ad = a - d, bd = b - d, cd = c - d.
template <class L, class T = node_t<L>>
T orient3d_tree(const L& adx, const L& ady, const L& adz, const L& bdx, const L& bdy,
                const L& bdz, const L& cdx, const L& cdy, const L& cdz) {
  return adz * (bdx * cdy - cdx * bdy) + bdz * (cdx * ady - adx * cdy) +
         cdz * (adx * bdy - bdx * ady);
}

/// insphere of the differences ae = a - e, ..., de = d - e.
template <class L, class T = node_t<L>>
T insphere_tree(const L& aex, const L& aey, const L& aez, const L& bex, const L& bey,
                const L& bez, const L& cex, const L& cey, const L& cez, const L& dex,
                const L& dey, const L& dez) {
  const T ab = aex * bey - bex * aey;
  const T bc = bex * cey - cex * bey;
  const T cd = cex * dey - dex * cey;
  const T da = dex * aey - aex * dey;
  const T ac = aex * cey - cex * aey;
  const T bd = bex * dey - dex * bey;
  const T abc = aez * bc - bez * ac + cez * ab;
  const T bcd = bez * cd - cez * bd + dez * bc;
  const T cda = cez * da + dez * ac + aez * cd;
  const T dab = dez * ab + aez * bd + bez * da;
  const T alift = lift(aex, aey, aez), blift = lift(bex, bey, bez);
  const T clift = lift(cex, cey, cez), dlift = lift(dex, dey, dez);
  return (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
}

/// compare_distance of the differences po = p - o, qo = q - o.
template <class L, class T = node_t<L>>
T compare_distance_tree(const L& pox, const L& poy, const L& qox, const L& qoy) {
  return lift(pox, poy) - lift(qox, qoy);
}

// ---- the predicates on coordinates ----------------------------------------------------------

template <class T>
T orient2d(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy) {
  const T acx = ax - cx, acy = ay - cy, bcx = bx - cx, bcy = by - cy;
  return orient2d_tree(acx, acy, bcx, bcy);
}

template <class T>
T incircle(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy,
           const T& dx, const T& dy) {
  const T adx = ax - dx, ady = ay - dy, bdx = bx - dx, bdy = by - dy, cdx = cx - dx,
          cdy = cy - dy;
  return incircle_tree(adx, ady, bdx, bdy, cdx, cdy);
}

template <class T>
T orient3d(const T& ax, const T& ay, const T& az, const T& bx, const T& by, const T& bz,
           const T& cx, const T& cy, const T& cz, const T& dx, const T& dy, const T& dz) {
  const T adx = ax - dx, ady = ay - dy, adz = az - dz;
  const T bdx = bx - dx, bdy = by - dy, bdz = bz - dz;
  const T cdx = cx - dx, cdy = cy - dy, cdz = cz - dz;
  return orient3d_tree(adx, ady, adz, bdx, bdy, bdz, cdx, cdy, cdz);
}

template <class T>
T insphere(const T& ax, const T& ay, const T& az, const T& bx, const T& by, const T& bz,
           const T& cx, const T& cy, const T& cz, const T& dx, const T& dy, const T& dz,
           const T& ex, const T& ey, const T& ez) {
  const T aex = ax - ex, aey = ay - ey, aez = az - ez;
  const T bex = bx - ex, bey = by - ey, bez = bz - ez;
  const T cex = cx - ex, cey = cy - ey, cez = cz - ez;
  const T dex = dx - ex, dey = dy - ey, dez = dz - ez;
  return insphere_tree(aex, aey, aez, bex, bey, bez, cex, cey, cez, dex, dey, dez);
}

template <class T>
T compare_distance(const T& ox, const T& oy, const T& px, const T& py, const T& qx, const T& qy) {
  const T pox = px - ox, poy = py - oy, qox = qx - ox, qoy = qy - oy;
  return compare_distance_tree(pox, poy, qox, qoy);
}

}  // namespace formula
}  // namespace sweepcircle
