// SPDX-License-Identifier: MIT
// Test support for the constrained triangulation: an independent exact crossing oracle, random
// non-crossing segment sets, and triangulate_constrained + verify_constrained in one call.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <sweepcircle/constrained.h>

#include "family_cases.h"  // coordinate_triangles

namespace sweepcircle_test {

using sweepcircle::Point2;
using sweepcircle::Segment;

/// Whether the interiors of segments p0-p1 and q0-q1 cross properly (at one point interior to
/// both; touching, an endpoint on the other and collinear overlaps are not crossings).
inline bool properly_cross(const Point2& p0, const Point2& p1, const Point2& q0, const Point2& q1) {
  using sweepcircle::orient2d;
  const int a = static_cast<int>(orient2d(p0, p1, q0)), b = static_cast<int>(orient2d(p0, p1, q1));
  const int c = static_cast<int>(orient2d(q0, q1, p0)), d = static_cast<int>(orient2d(q0, q1, p1));
  return a * b < 0 && c * d < 0;
}

/// The pairs of segments that cross, by brute force (small inputs).
inline std::vector<std::pair<std::size_t, std::size_t>> crossing_pairs(const std::vector<Point2>& p,
                                                                       const std::vector<Segment>& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (properly_cross(p[s[i].a], p[s[i].b], p[s[j].a], p[s[j].b])) out.emplace_back(i, j);
  return out;
}

/// Up to `tries` random segments between the points, each kept only if it crosses none kept so
/// far (so the set has no crossings, but has shared ends, overlaps and points on segments).
inline std::vector<Segment> random_noncrossing(const std::vector<Point2>& p, std::size_t tries, std::mt19937_64& rng) {
  std::vector<Segment> s;
  if (p.size() < 2) return s;
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(p.size() - 1));
  for (std::size_t k = 0; k < tries; ++k) {
    const Segment c{pick(rng), pick(rng)};
    bool ok = true;
    for (const Segment& t : s)
      if (properly_cross(p[c.a], p[c.b], p[t.a], p[t.b])) { ok = false; break; }
    if (ok) s.push_back(c);
  }
  return s;
}

/// triangulate_constrained and verify_constrained; the report's summary in `failure` if invalid.
template <class Kernel = sweepcircle::AdaptiveKernel>
sweepcircle::ConstrainedTriangulation checked_cdt(const std::vector<Point2>& p, const std::vector<Segment>& s,
                                                  std::string& failure,
                                                  const sweepcircle::ConstrainedOptions& o = {}) {
  sweepcircle::ConstrainedTriangulation r =
      sweepcircle::triangulate_constrained<Kernel>(p.data(), p.size(), s.data(), s.size(), o);
  const sweepcircle::ConstrainedVerifyReport v = sweepcircle::verify_constrained(r, s.data(), s.size(), o);
  failure = v.ok() ? std::string() : v.summary();
  return r;
}

inline std::set<CoordinateTriangle> triangles_of(const sweepcircle::ConstrainedTriangulation& r) {
  return coordinate_triangles(r.vertices, r.triangles);
}

}  // namespace sweepcircle_test
