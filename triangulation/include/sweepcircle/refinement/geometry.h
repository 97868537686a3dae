// SPDX-License-Identifier: MIT
// sweepcircle: the geometry of refinement (included by refinement.h): the one exact predicate it
// adds (encroachment), and the rounded constructions and measures, which decide nothing about
// topology (a construction only proposes a point; the mesh decides by exact predicates).
//
// Scale: every construction and measure works on differences scaled by a power of two (exact),
// so inputs near DBL_MAX and near the subnormal range neither overflow nor lose their digits.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <sweepcircle/exact_number.h>
#include <sweepcircle/kernel.h>

namespace sweepcircle {
namespace refinement_detail {

constexpr std::uint32_t none = Triangulation::none;
constexpr double degrees_per_radian = 57.29577951308232;
inline std::uint32_t next(std::uint32_t e) { return Triangulation::next(e); }
inline std::uint32_t prev(std::uint32_t e) { return Triangulation::prev(e); }

/// Whether x lies strictly inside the diametral circle of a-b (Ruppert's encroachment): the
/// sign of (a - x) . (b - x), negative inside. Exact: a floating-point filter, then integers.
inline bool encroaches(const Point2& a, const Point2& b, const Point2& x) {
  const double t1 = (a.x - x.x) * (b.x - x.x), t2 = (a.y - x.y) * (b.y - x.y);
  const double magnitude = std::abs(t1) + std::abs(t2);
  // Each difference and product is off by at most one rounding, the sum by one more: 8 eps is a
  // safe bound. Outside [1e-250, 1e300] (underflow, overflow) the filter is not trusted.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  if (std::isfinite(magnitude) && magnitude > 1e-250 && magnitude < 1e300) {
    const double d = t1 + t2;
    if (std::abs(d) > 8 * eps * magnitude) return d < 0;
  }
  // Exactly: the six doubles as integers after scaling by the smallest power of two among them
  // (a positive factor squared: the sign stays). No rationals: their gcds took seconds on
  // coordinates from 2^-1074 to 2^1023 without GMP (a timeout of fuzz/refine.cpp).
  using Z = DefaultExactInteger;
  const auto v = detail::exact_values<Z, 6>({a.x, a.y, b.x, b.y, x.x, x.y});
  const Z dot = (v[0] - v[4]) * (v[2] - v[4]) + (v[1] - v[5]) * (v[3] - v[5]);
  return dot < 0;
}

/// The lens constant of an angle bound theta (degrees): cos^2(2 theta) for 0 < theta < 45, else
/// -1 (the diametral circle).
inline double lens_constant(double theta_degrees) {
  if (!(theta_degrees > 0 && theta_degrees < 45)) return -1;
  const double c = std::cos(2 * theta_degrees / degrees_per_radian);
  return c * c;
}

/// Whether x lies strictly inside the diametral lens of a-b (Shewchuk 1997, as Triangle): the
/// angle a-x-b exceeds 180 - 2 theta, lens = lens_constant(theta): (a - x).(b - x) < 0 and
/// ((a - x).(b - x))^2 >= lens |a - x|^2 |b - x|^2. The lens is the part of the diametral circle
/// that sees a-b under more than 180 - 2 theta: far fewer segment splits (and triangles) at high
/// angle bounds than the circle, as Triangle's default.
/// lens < 0: the diametral circle (encroaches). Exact for the double `lens`: a floating-point
/// filter, then integers.
inline bool encroaches_lens(const Point2& a, const Point2& b, const Point2& x, double lens) {
  if (!encroaches(a, b, x)) return false;
  if (lens < 0) return true;
  const double ux = a.x - x.x, uy = a.y - x.y, vx = b.x - x.x, vy = b.y - x.y;
  const double d = ux * vx + uy * vy, la = ux * ux + uy * uy, lb = vx * vx + vy * vy;
  const double lhs = d * d, rhs = lens * la * lb;
  // Each of d, la, lb is within 4 eps of its magnitude (la, lb exactly so); the products add
  // two roundings more: 32 eps of lhs + rhs bounds the error while nothing under- or overflows.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  if (la > 1e-70 && lb > 1e-70 && la < 1e70 && lb < 1e70) {
    const double margin = 32 * eps * (lhs + rhs);
    if (lhs - rhs > margin) return true;
    if (rhs - lhs > margin) return false;
  }
  // Exactly, in integers as encroaches() (both sides have degree 4 in the coordinates); lens is
  // m 2^e, its power of two moved to the side where it is a left shift.
  using Z = DefaultExactInteger;
  const auto v = detail::exact_values<Z, 6>({a.x, a.y, b.x, b.y, x.x, x.y});
  const Z zux = v[0] - v[4], zuy = v[1] - v[5], zvx = v[2] - v[4], zvy = v[3] - v[5];
  const Z zd = zux * zvx + zuy * zvy;
  Z left = zd * zd, right = (zux * zux + zuy * zuy) * (zvx * zvx + zvy * zvy);
  const detail::DecomposedDouble l = detail::decompose(lens);
  right *= Z(l.mantissa);
  if (l.exponent >= 0) right <<= static_cast<unsigned>(l.exponent);
  else left <<= static_cast<unsigned>(-l.exponent);
  return left >= right;
}

/// Differences from an origin, scaled by 2^-exponent so that the largest component is in
/// [0.5, 1): the frame every construction and measure below works in.
struct ScaledFrame {
  Point2 origin;
  int exponent = 0;
  Point2 to_frame(const Point2& p) const {
    return {std::ldexp(p.x - origin.x, -exponent), std::ldexp(p.y - origin.y, -exponent)};
  }
  Point2 from_frame(const Point2& u) const {
    return {origin.x + std::ldexp(u.x, exponent), origin.y + std::ldexp(u.y, exponent)};
  }
  template <std::size_t N>
  static ScaledFrame around(const Point2& origin, const std::array<Point2, N>& others) {
    double big = 0;
    for (const Point2& p : others) big = std::max({big, std::abs(p.x - origin.x), std::abs(p.y - origin.y)});
    int e = 0;
    if (big > 0 && std::isfinite(big)) std::frexp(big, &e);
    return {origin, e};
  }
};

inline double cross(const Point2& u, const Point2& v) { return u.x * v.y - u.y * v.x; }
inline double dot(const Point2& u, const Point2& v) { return u.x * v.x + u.y * v.y; }

/// The three angles (radians) of triangle a, b, c at a, b and c.
inline std::array<double, 3> angles(const Point2& a, const Point2& b, const Point2& c) {
  const ScaledFrame f = ScaledFrame::around<2>(a, {b, c});
  const Point2 pa{0, 0}, pb = f.to_frame(b), pc = f.to_frame(c);
  const auto at = [](const Point2& o, const Point2& p, const Point2& q) {
    const Point2 u{p.x - o.x, p.y - o.y}, v{q.x - o.x, q.y - o.y};
    return std::atan2(std::abs(cross(u, v)), dot(u, v));
  };
  return {at(pa, pb, pc), at(pb, pc, pa), at(pc, pa, pb)};
}

/// What the quality bounds look at, from one set of differences: the squared sine of the
/// triangle's smallest angle (the angle between its two longest edges: sin = |cross| / (product of
/// their lengths); no trigonometry) and its area. Differences outside
/// [2^-400, 2^400] are first scaled by a power of two (ScaledFrame), so nothing over- or underflows.
struct Shape {
  double sin2_min_angle, area;
};
/// u = b - a and v = c - a, scaled by 2^-exponent when outside [2^-400, 2^400] (else exponent 0).
inline int edge_vectors(const Point2& a, const Point2& b, const Point2& c, Point2& u, Point2& v) {
  u = {b.x - a.x, b.y - a.y}, v = {c.x - a.x, c.y - a.y};
  const double big = std::max({std::abs(u.x), std::abs(u.y), std::abs(v.x), std::abs(v.y)});
  if (big > 0x1p-400 && big < 0x1p400) return 0;
  const ScaledFrame f = ScaledFrame::around<2>(a, {b, c});
  u = f.to_frame(b), v = f.to_frame(c);
  return f.exponent;
}

inline Shape shape(const Point2& a, const Point2& b, const Point2& c) {
  Point2 u, v;
  const int exponent = edge_vectors(a, b, c, u, v);
  const Point2 w{v.x - u.x, v.y - u.y};
  const double lu = dot(u, u), lv = dot(v, v), lw = dot(w, w), cr = cross(u, v);
  const double product = lu <= lv && lu <= lw ? lv * lw : lv <= lw ? lu * lw : lu * lv;
  const double half = 0.5 * std::abs(cr);
  return {product > 0 ? cr * cr / product : 0, exponent == 0 ? half : std::ldexp(half, 2 * exponent)};
}

/// The point to insert for a bad triangle (p, q, r), counter-clockwise with p-q its shortest
/// edge: Üngör's off-centre on the bisector of p-q, seen from p-q under the angle bound, when it
/// is nearer p-q than the circumcentre, else the circumcentre (as Triangle does). off_constant
/// is Triangle's 0.475 sqrt((1 + cos) / (1 - cos)) of the bound (0: circumcentres only).
inline Point2 steiner_point(const Point2& p, const Point2& q, const Point2& r, double off_constant) {
  const ScaledFrame f = ScaledFrame::around<2>(p, {q, r});
  const Point2 d = f.to_frame(q), e = f.to_frame(r);
  const double den = 2 * cross(d, e);
  const double dd = dot(d, d), ee = dot(e, e);
  // A sliver so thin that its rounded cross product vanishes (the triangle itself is exactly
  // counter-clockwise): its circumcentre is out of reach, the off-centre (when asked for) is
  // still finite and nearer; with circumcentres only the caller gets an infinite point.
  Point2 c{HUGE_VAL, HUGE_VAL};
  if (den != 0) c = {(e.y * dd - d.y * ee) / den, (d.x * ee - e.x * dd) / den};
  if (off_constant > 0) {
    const Point2 mid{0.5 * d.x, 0.5 * d.y};
    const Point2 off{mid.x - off_constant * d.y, mid.y + off_constant * d.x};
    const Point2 to_c{c.x - mid.x, c.y - mid.y}, to_off{off.x - mid.x, off.y - mid.y};
    if (dot(to_off, to_off) < dot(to_c, to_c)) c = off;
  }
  return f.from_frame(c);
}

/// The point at fraction t of the way from u to w, moved onto the line through a and b (the
/// input segment the subsegment u-w belongs to) by orthogonal projection; rounded.
inline Point2 point_along(const Point2& u, const Point2& w, double t, const Point2& a, const Point2& b) {
  const ScaledFrame f = ScaledFrame::around<3>(a, {b, u, w});
  const Point2 fu = f.to_frame(u), fw = f.to_frame(w), fb = f.to_frame(b);
  const Point2 x{fu.x + t * (fw.x - fu.x), fu.y + t * (fw.y - fu.y)};
  const double bb = dot(fb, fb);
  if (!(bb > 0)) return f.from_frame(x);
  const double s = dot(x, fb) / bb;
  // The point a + s (b - a) per coordinate, each rounded relative to its own magnitude: in the
  // frame, scaled by the larger extent, a coordinate whose extent is 2^-1000 times smaller
  // (a nearly vertical segment at subnormal x) would underflow and snap to a's.
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::isfinite(dx) && std::isfinite(dy)) return {a.x + s * dx, a.y + s * dy};
  return f.from_frame({s * fb.x, s * fb.y});
}

/// Length of u-w (no overflow, no underflow: hypot).
inline double length(const Point2& u, const Point2& w) { return std::hypot(w.x - u.x, w.y - u.y); }

}  // namespace refinement_detail
}  // namespace sweepcircle
