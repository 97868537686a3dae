// sweepcircle: the out-of-line stages of AdaptiveKernel, after the stage-A filter failed.
//
// Ladder: (B..D) floating-point expansions, exact while every intermediate stays in the normal
// range -- guaranteed by safe_exponent_range() below; otherwise the big-number stage evaluates
// the same determinant with Boost.Multiprecision.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "../error_bounds.h"
#include "../exact_kernel.h"
#include "../types.h"

namespace sweepcircle {

/// Which stage of the adaptive ladder settled a call (reported to Counting).
enum class AdaptiveStage : int { filter = 0, expansion = 1, big_number = 2 };
inline constexpr int adaptive_stage_count = 3;

namespace detail {

/// Biased binary exponent field of a double (0 for zero and subnormals, 2047 for inf/NaN).
inline int exponent_field(double v) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return static_cast<int>((bits >> 52) & 0x7ff);
}

/// True when every value is zero or has a binary exponent in [lo, hi] (unbiased), the range in
/// which a degree-`degree` polynomial of coordinate differences neither overflows nor underflows:
/// each nonzero value is a multiple of 2^(lo - 52), so every product of `degree` differences and
/// every expansion component is a multiple of 2^(degree (lo - 52)) >= 2^-1022 (normal), and every
/// magnitude stays below 2^(degree (hi + 2) + 8) < 2^1023.
template <int Degree>
bool safe_exponent_range(std::initializer_list<double> values) noexcept {
  constexpr int lo = 52 - 1022 / Degree + 1;
  constexpr int hi = (1023 - 8) / Degree - 3;
  for (double v : values) {
    if (v == 0) continue;
    const int e = exponent_field(v) - 1023;
    if (e < lo || e > hi) return false;
  }
  return true;
}

inline void report(AdaptiveStage* stage, AdaptiveStage s) noexcept {
  if (stage) *stage = s;
}

// Until the expansion stages land, every call that leaves the filter is settled exactly by the
// big-number stage (correct for every finite input, only slower).
inline Sign orient2d_exact(const Point2& a, const Point2& b, const Point2& c,
                           AdaptiveStage* stage) noexcept {
  report(stage, AdaptiveStage::big_number);
  return ExactKernel<DefaultExactInteger>::orient2d(a, b, c);
}

inline Sign incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                           AdaptiveStage* stage) noexcept {
  report(stage, AdaptiveStage::big_number);
  return ExactKernel<DefaultExactInteger>::incircle(a, b, c, d);
}

inline Sign orient3d_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                           AdaptiveStage* stage) noexcept {
  report(stage, AdaptiveStage::big_number);
  return ExactKernel<DefaultExactInteger>::orient3d(a, b, c, d);
}

inline Sign compare_distance_exact(const Point2& o, const Point2& p, const Point2& q,
                                   AdaptiveStage* stage) noexcept {
  report(stage, AdaptiveStage::big_number);
  return ExactKernel<DefaultExactInteger>::compare_distance(o, p, q);
}

/// insphere's filter needs the range guard up front: an underflowed degree-3 minor is multiplied
/// by a lift, and no cheap allowance bounds that.
inline Sign insphere_filtered(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                              const Point3& e, AdaptiveStage* stage) noexcept {
  if (safe_exponent_range<5>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z, e.x, e.y,
                              e.z})) {
    const double aex = a.x - e.x, bex = b.x - e.x, cex = c.x - e.x, dex = d.x - e.x;
    const double aey = a.y - e.y, bey = b.y - e.y, cey = c.y - e.y, dey = d.y - e.y;
    const double aez = a.z - e.z, bez = b.z - e.z, cez = c.z - e.z, dez = d.z - e.z;
    const double aexbey = aex * bey, bexaey = bex * aey, bexcey = bex * cey, cexbey = cex * bey;
    const double cexdey = cex * dey, dexcey = dex * cey, dexaey = dex * aey, aexdey = aex * dey;
    const double aexcey = aex * cey, cexaey = cex * aey, bexdey = bex * dey, dexbey = dex * bey;
    const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
    const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;
    const double abc = aez * bc - bez * ac + cez * ab;
    const double bcd = bez * cd - cez * bd + dez * bc;
    const double cda = cez * da + dez * ac + aez * cd;
    const double dab = dez * ab + aez * bd + bez * da;
    const double alift = aex * aex + aey * aey + aez * aez;
    const double blift = bex * bex + bey * bey + bez * bez;
    const double clift = cex * cex + cey * cey + cez * cez;
    const double dlift = dex * dex + dey * dey + dez * dez;
    const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
    const double az = std::fabs(aez), bz = std::fabs(bez), cz = std::fabs(cez), dz = std::fabs(dez);
    const double pab = std::fabs(aexbey) + std::fabs(bexaey);
    const double pbc = std::fabs(bexcey) + std::fabs(cexbey);
    const double pcd = std::fabs(cexdey) + std::fabs(dexcey);
    const double pda = std::fabs(dexaey) + std::fabs(aexdey);
    const double pac = std::fabs(aexcey) + std::fabs(cexaey);
    const double pbd = std::fabs(bexdey) + std::fabs(dexbey);
    const double permanent = ((pcd * bz + pbd * cz + pbc * dz) * alift +
                              (pda * cz + pac * dz + pcd * az) * blift) +
                             ((pab * dz + pbd * az + pda * bz) * clift +
                              (pbc * az + pac * bz + pab * cz) * dlift);
    const double bound = error_bounds::insphere_a * permanent;
    if (det > bound) {
      report(stage, AdaptiveStage::filter);
      return Sign::positive;
    }
    if (-det > bound) {
      report(stage, AdaptiveStage::filter);
      return Sign::negative;
    }
  }
  report(stage, AdaptiveStage::big_number);
  return ExactKernel<DefaultExactInteger>::insphere(a, b, c, d, e);
}

}  // namespace detail
}  // namespace sweepcircle
