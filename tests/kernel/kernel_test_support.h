// SPDX-License-Identifier: MIT
// Shared helpers of the kernel tests: input families (random, raw bit patterns, near-degenerate)
// and the check that a kernel agrees with the exact oracle on every predicate.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <sweepcircle/kernel.h>

namespace kt {

namespace sc = sweepcircle;
using Oracle = sc::ExactKernel<sc::DefaultExactRational>;

// Sanitized builds run the same checks on fewer cases (they are ~20x slower).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
inline constexpr int sanitizer_divisor = 10;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
inline constexpr int sanitizer_divisor = 10;
#else
inline constexpr int sanitizer_divisor = 1;
#endif
#else
inline constexpr int sanitizer_divisor = 1;
#endif

inline int cases(int n) { return n / sanitizer_divisor > 0 ? n / sanitizer_divisor : 1; }

inline std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << std::hexfloat << v;
  return s.str();
}
inline std::string show(const sc::Point2& p) { return "(" + show(p.x) + ", " + show(p.y) + ")"; }
inline std::string show(const sc::Point3& p) {
  return "(" + show(p.x) + ", " + show(p.y) + ", " + show(p.z) + ")";
}
template <class P, std::size_t N>
std::string show(const std::array<P, N>& ps) {
  std::string s;
  for (const P& p : ps) s += show(p) + " ";
  return s;
}

inline double from_bits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

/// Moves v by k ulps (k may be negative): the kernel's one definition.
inline double ulps(double v, int k) { return sc::detail::ulps_away(v, k); }

// ---- input families, each drawing from a seeded engine -----------------------------------------

using Rng = std::mt19937_64;

/// Uniform in [-2^e, 2^e] around an offset of similar scale, e chosen per call in [-1000, 1000].
struct ScaledBox {
  double center_x, center_y, center_z, half;
  static ScaledBox draw(Rng& rng) {
    const int e = std::uniform_int_distribution<int>(-1000, 1000)(rng);
    const double half = std::ldexp(1.0, e);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    return {u(rng) * half, u(rng) * half, u(rng) * half, half};
  }
  double coord(Rng& rng, double center) const {
    return center + std::uniform_real_distribution<double>(-1.0, 1.0)(rng) * half;
  }
};

/// Any finite double by raw bit pattern, with the interesting values over-represented.
inline double raw_double(Rng& rng) {
  static constexpr double specials[] = {0.0,
                                        -0.0,
                                        std::numeric_limits<double>::denorm_min(),
                                        -std::numeric_limits<double>::denorm_min(),
                                        std::numeric_limits<double>::min(),
                                        -std::numeric_limits<double>::min(),
                                        std::numeric_limits<double>::max(),
                                        -std::numeric_limits<double>::max(),
                                        1.0,
                                        -1.0};
  const auto pick = rng() % 16;
  if (pick < 2) return specials[rng() % (sizeof specials / sizeof specials[0])];
  if (pick < 4) {  // subnormal
    return from_bits((rng() & 0x000fffffffffffffULL) | (rng() & 0x8000000000000000ULL));
  }
  if (pick < 6) {  // within a few ulps of +-DBL_MAX or +-DBL_MIN
    const double base = (pick == 4) ? std::numeric_limits<double>::max() : std::numeric_limits<double>::min();
    const double v = ulps(base, -static_cast<int>(rng() % 4));
    return (rng() & 1) ? v : -v;
  }
  for (;;) {
    const double v = from_bits(rng());
    if (std::isfinite(v)) return v;
  }
}

/// Points on the segment p->q (rounded), each coordinate moved by up to `spread` ulps.
template <std::size_t N>
std::array<sc::Point2, N> near_line(Rng& rng, int spread) {
  const ScaledBox box = ScaledBox::draw(rng);
  const sc::Point2 p{box.coord(rng, box.center_x), box.coord(rng, box.center_y)};
  const sc::Point2 q{box.coord(rng, box.center_x), box.coord(rng, box.center_y)};
  std::uniform_int_distribution<int> k(-spread, spread);
  std::uniform_real_distribution<double> t(-1.0, 2.0);
  std::array<sc::Point2, N> out;
  for (auto& r : out) {
    const double s = t(rng);
    r = {ulps(p.x + s * (q.x - p.x), k(rng)), ulps(p.y + s * (q.y - p.y), k(rng))};
  }
  return out;
}

/// Points on a circle (rounded to doubles), each coordinate moved by up to `spread` ulps.
inline std::array<sc::Point2, 4> near_circle(Rng& rng, int spread) {
  const ScaledBox box = ScaledBox::draw(rng);
  const double cx = box.center_x, cy = box.center_y, r = box.half;
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  std::uniform_int_distribution<int> k(-spread, spread);
  std::array<double, 4> angles{angle(rng), angle(rng), angle(rng), angle(rng)};
  std::sort(angles.begin(), angles.begin() + 3);  // a, b, c counter-clockwise
  std::array<sc::Point2, 4> out;
  for (int i = 0; i < 4; ++i)
    out[i] = {ulps(cx + r * std::cos(angles[i]), k(rng)), ulps(cy + r * std::sin(angles[i]), k(rng))};
  return out;
}

/// Points on a plane through three random points (rounded), moved by up to `spread` ulps.
inline std::array<sc::Point3, 5> near_plane(Rng& rng, int spread) {
  const ScaledBox box = ScaledBox::draw(rng);
  auto pt = [&] {
    return sc::Point3{box.coord(rng, box.center_x), box.coord(rng, box.center_y),
                      box.coord(rng, box.center_z)};
  };
  const sc::Point3 o = pt(), u = pt(), v = pt();
  std::uniform_real_distribution<double> t(-1.0, 2.0);
  std::uniform_int_distribution<int> k(-spread, spread);
  std::array<sc::Point3, 5> out;
  for (auto& r : out) {
    const double s = t(rng), w = t(rng);
    r = {ulps(o.x + s * (u.x - o.x) + w * (v.x - o.x), k(rng)),
         ulps(o.y + s * (u.y - o.y) + w * (v.y - o.y), k(rng)),
         ulps(o.z + s * (u.z - o.z) + w * (v.z - o.z), k(rng))};
  }
  return out;
}

/// Points on a sphere (rounded), moved by up to `spread` ulps.
inline std::array<sc::Point3, 5> near_sphere(Rng& rng, int spread) {
  const ScaledBox box = ScaledBox::draw(rng);
  std::normal_distribution<double> g;
  std::uniform_int_distribution<int> k(-spread, spread);
  std::array<sc::Point3, 5> out;
  for (auto& r : out) {
    double x = g(rng), y = g(rng), z = g(rng);
    const double n = std::sqrt(x * x + y * y + z * z);
    x /= n, y /= n, z /= n;
    r = {ulps(box.center_x + box.half * x, k(rng)), ulps(box.center_y + box.half * y, k(rng)),
         ulps(box.center_z + box.half * z, k(rng))};
  }
  return out;
}

// ---- the agreement check ------------------------------------------------------------------------

/// K agrees with the oracle on every planar predicate over the four points (and their orders).
template <class K, class Oracle = kt::Oracle>
::testing::AssertionResult agrees_planar(const K& k, const std::array<sc::Point2, 4>& p) {
  const auto& [a, b, c, d] = p;
  auto fail = [&](const char* what, sc::Sign got, sc::Sign want) {
    return ::testing::AssertionFailure() << K::name << " " << what << " got " << static_cast<int>(got)
                                         << " want " << static_cast<int>(want) << " on " << show(p);
  };
  const sc::Point2* orders[][4] = {{&a, &b, &c, &d}, {&b, &d, &a, &c}, {&d, &c, &b, &a}};
  for (auto& o : orders) {
    const sc::Point2 &w = *o[0], &x = *o[1], &y = *o[2], &z = *o[3];
    sc::Sign got, want;
    if ((got = k.orient2d(w, x, y)) != (want = Oracle::orient2d(w, x, y))) return fail("orient2d", got, want);
    if ((got = k.incircle(w, x, y, z)) != (want = Oracle::incircle(w, x, y, z)))
      return fail("incircle", got, want);
    if ((got = k.compare_distance(w, x, y)) != (want = Oracle::compare_distance(w, x, y)))
      return fail("compare_distance", got, want);
  }
  return ::testing::AssertionSuccess();
}

/// K agrees with the oracle on orient3d and insphere over the five points (and their orders).
template <class K, class Oracle = kt::Oracle>
::testing::AssertionResult agrees_spatial(const K& k, const std::array<sc::Point3, 5>& p) {
  const auto& [a, b, c, d, e] = p;
  auto fail = [&](const char* what, sc::Sign got, sc::Sign want) {
    return ::testing::AssertionFailure() << K::name << " " << what << " got " << static_cast<int>(got)
                                         << " want " << static_cast<int>(want) << " on " << show(p);
  };
  const sc::Point3* orders[][5] = {{&a, &b, &c, &d, &e}, {&e, &c, &a, &b, &d}};
  for (auto& o : orders) {
    sc::Sign got, want;
    if ((got = k.orient3d(*o[0], *o[1], *o[2], *o[3])) !=
        (want = Oracle::orient3d(*o[0], *o[1], *o[2], *o[3])))
      return fail("orient3d", got, want);
    if ((got = k.insphere(*o[0], *o[1], *o[2], *o[3], *o[4])) !=
        (want = Oracle::insphere(*o[0], *o[1], *o[2], *o[3], *o[4])))
      return fail("insphere", got, want);
  }
  return ::testing::AssertionSuccess();
}

}  // namespace kt
