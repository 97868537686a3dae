// SPDX-License-Identifier: MIT
// sweepcircle: the one description of each predicate's determinant.
//
// Every kernel evaluates the same expression trees: FloatKernel in double (rounded),
// ExactKernel in an exact number type, AdaptiveKernel's fast stage in double together with the
// matching permanent (the same tree with every value replaced by its absolute value), which is
// what the error bounds in error_bounds.h multiply. Keeping the trees here keeps the kernels from
// drifting apart.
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

template <class T>
T orient2d(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy) {
  const T acx = ax - cx, bcx = bx - cx, acy = ay - cy, bcy = by - cy;
  return acx * bcy - acy * bcx;
}

template <class T>
T incircle(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy,
           const T& dx, const T& dy) {
  const T adx = ax - dx, bdx = bx - dx, cdx = cx - dx;
  const T ady = ay - dy, bdy = by - dy, cdy = cy - dy;
  const T alift = adx * adx + ady * ady;
  const T blift = bdx * bdx + bdy * bdy;
  const T clift = cdx * cdx + cdy * cdy;
  return alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
         clift * (adx * bdy - bdx * ady);
}

template <class T>
T orient3d(const T& ax, const T& ay, const T& az, const T& bx, const T& by, const T& bz,
           const T& cx, const T& cy, const T& cz, const T& dx, const T& dy, const T& dz) {
  const T adx = ax - dx, bdx = bx - dx, cdx = cx - dx;
  const T ady = ay - dy, bdy = by - dy, cdy = cy - dy;
  const T adz = az - dz, bdz = bz - dz, cdz = cz - dz;
  return adz * (bdx * cdy - cdx * bdy) + bdz * (cdx * ady - adx * cdy) +
         cdz * (adx * bdy - bdx * ady);
}

template <class T>
T insphere(const T& ax, const T& ay, const T& az, const T& bx, const T& by, const T& bz,
           const T& cx, const T& cy, const T& cz, const T& dx, const T& dy, const T& dz,
           const T& ex, const T& ey, const T& ez) {
  const T aex = ax - ex, bex = bx - ex, cex = cx - ex, dex = dx - ex;
  const T aey = ay - ey, bey = by - ey, cey = cy - ey, dey = dy - ey;
  const T aez = az - ez, bez = bz - ez, cez = cz - ez, dez = dz - ez;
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
  const T alift = aex * aex + aey * aey + aez * aez;
  const T blift = bex * bex + bey * bey + bez * bez;
  const T clift = cex * cex + cey * cey + cez * cez;
  const T dlift = dex * dex + dey * dey + dez * dez;
  return (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
}

template <class T>
T compare_distance(const T& ox, const T& oy, const T& px, const T& py, const T& qx, const T& qy) {
  const T pox = px - ox, poy = py - oy, qox = qx - ox, qoy = qy - oy;
  return (pox * pox + poy * poy) - (qox * qox + qoy * qoy);
}

}  // namespace formula
}  // namespace sweepcircle
