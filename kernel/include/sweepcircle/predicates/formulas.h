// SPDX-License-Identifier: MIT
// sweepcircle: the one description of each predicate's determinant.
//
// Each predicate is a polynomial in the differences of its coordinates from those of its last
// point. Its expression tree is written once here, generic over the number type, in two layers:
// `*_tree` takes the differences, and the point-level function of the same name computes them
// and calls the tree. Every kernel and every stage is an instantiation:
//   FloatKernel               the point-level functions in double (rounded);
//   ExactKernel<Number>       the point-level functions in an exact Number (exact_kernel.h);
//   AdaptiveKernel, stage A   the trees on ValuePermanent (predicates/stage_a.h): the rounded
//                             determinant and its permanent (the same tree on the absolute values
//                             of the differences), the input of the error bounds in error_bounds.h;
//   integer stage             the point-level functions on integers that carry their bound, on
//                             a common grid (predicates/integer_stage.h);
//   stages B, C, D            the trees on exact products of doubles, on first-order (value,
//                             tail) pairs and on exact differences (predicates/expansion_stages.h).
// Number types whose operators return expression templates (Boost.Multiprecision's by default)
// must have them turned off: a node that is an expression would refer to the tree's locals once
// the tree returns (ExactKernel turns them off: exact_number.h, without_expression_templates).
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
// Every node takes the type its operation returns (`auto`), so one tree serves number types
// that stay one type (double, an exact Number) and number types that grow with each operation:
// stage A's leaves are a separate type whose products know that |x| |y| == |x y|
// (predicates/stage_a.h), stage B's products of doubles are two-component expansions and a
// product of expansions is a longer one (predicates/expansion_stages.h), and the integer
// stage's types carry a bound on their magnitude that picks each node's width
// (predicates/integer_stage.h). `lift` is called unqualified, so a leaf type may bring its own
// (found by argument-dependent lookup) when a sum of squares has a cheaper form.

/// The squared length of a difference vector (the "lift" of the paraboloid construction).
template <class L>
auto lift(const L& x, const L& y) {
  return x * x + y * y;
}
template <class L>
auto lift(const L& x, const L& y, const L& z) {
  return x * x + y * y + z * z;
}

/// orient2d of the differences ac = a - c, bc = b - c.
template <class L>
auto orient2d_tree(const L& acx, const L& acy, const L& bcx, const L& bcy) {
  return acx * bcy - acy * bcx;
}

/// incircle of the differences ad = a - d, bd = b - d, cd = c - d.
template <class L>
auto incircle_tree(const L& adx, const L& ady, const L& bdx, const L& bdy, const L& cdx,
                   const L& cdy) {
  const auto alift = lift(adx, ady), blift = lift(bdx, bdy), clift = lift(cdx, cdy);
  return alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
         clift * (adx * bdy - bdx * ady);
}

/// orient3d of the differences ad = a - d, bd = b - d, cd = c - d.
template <class L>
auto orient3d_tree(const L& adx, const L& ady, const L& adz, const L& bdx, const L& bdy,
                   const L& bdz, const L& cdx, const L& cdy, const L& cdz) {
  return adz * (bdx * cdy - cdx * bdy) + bdz * (cdx * ady - adx * cdy) +
         cdz * (adx * bdy - bdx * ady);
}

/// insphere of the differences ae = a - e, ..., de = d - e.
template <class L>
auto insphere_tree(const L& aex, const L& aey, const L& aez, const L& bex, const L& bey,
                   const L& bez, const L& cex, const L& cey, const L& cez, const L& dex,
                   const L& dey, const L& dez) {
  const auto ab = aex * bey - bex * aey;
  const auto bc = bex * cey - cex * bey;
  const auto cd = cex * dey - dex * cey;
  const auto da = dex * aey - aex * dey;
  const auto ac = aex * cey - cex * aey;
  const auto bd = bex * dey - dex * bey;
  const auto abc = aez * bc - bez * ac + cez * ab;
  const auto bcd = bez * cd - cez * bd + dez * bc;
  const auto cda = cez * da + dez * ac + aez * cd;
  const auto dab = dez * ab + aez * bd + bez * da;
  const auto alift = lift(aex, aey, aez), blift = lift(bex, bey, bez);
  const auto clift = lift(cex, cey, cez), dlift = lift(dex, dey, dez);
  return (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
}

/// compare_distance of the differences po = p - o, qo = q - o.
template <class L>
auto compare_distance_tree(const L& pox, const L& poy, const L& qox, const L& qoy) {
  return lift(pox, poy) - lift(qox, qoy);
}

// ---- the predicates on coordinates ----------------------------------------------------------

template <class T>
auto orient2d(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy) {
  const auto acx = ax - cx, acy = ay - cy, bcx = bx - cx, bcy = by - cy;
  return orient2d_tree(acx, acy, bcx, bcy);
}

template <class T>
auto incircle(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy,
              const T& dx, const T& dy) {
  const auto adx = ax - dx, ady = ay - dy, bdx = bx - dx, bdy = by - dy, cdx = cx - dx,
             cdy = cy - dy;
  return incircle_tree(adx, ady, bdx, bdy, cdx, cdy);
}

template <class T>
auto orient3d(const T& ax, const T& ay, const T& az, const T& bx, const T& by, const T& bz,
              const T& cx, const T& cy, const T& cz, const T& dx, const T& dy, const T& dz) {
  const auto adx = ax - dx, ady = ay - dy, adz = az - dz;
  const auto bdx = bx - dx, bdy = by - dy, bdz = bz - dz;
  const auto cdx = cx - dx, cdy = cy - dy, cdz = cz - dz;
  return orient3d_tree(adx, ady, adz, bdx, bdy, bdz, cdx, cdy, cdz);
}

template <class T>
auto insphere(const T& ax, const T& ay, const T& az, const T& bx, const T& by, const T& bz,
              const T& cx, const T& cy, const T& cz, const T& dx, const T& dy, const T& dz,
              const T& ex, const T& ey, const T& ez) {
  const auto aex = ax - ex, aey = ay - ey, aez = az - ez;
  const auto bex = bx - ex, bey = by - ey, bez = bz - ez;
  const auto cex = cx - ex, cey = cy - ey, cez = cz - ez;
  const auto dex = dx - ex, dey = dy - ey, dez = dz - ez;
  return insphere_tree(aex, aey, aez, bex, bey, bez, cex, cey, cez, dex, dey, dez);
}

template <class T>
auto compare_distance(const T& ox, const T& oy, const T& px, const T& py, const T& qx, const T& qy) {
  const auto pox = px - ox, poy = py - oy, qox = qx - ox, qoy = qy - oy;
  return compare_distance_tree(pox, poy, qox, qoy);
}

}  // namespace formula
}  // namespace sweepcircle
