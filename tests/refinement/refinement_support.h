// SPDX-License-Identifier: MIT
// Test support for refine(): triangulate_constrained + refine + every check in one call.
//  * verify_constrained (exact): a CDT of its vertices and subsegments;
//  * check_quality: every triangle meets the bounds or is reported;
//  * conformity, independent of the library: every input segment in the domain is joined end to end by a path
//    of marked edges through vertices exactly on it or Steiner points within the documented
//    deviation (a few ulps of its largest coordinate) of its line and inside its extent.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <sweepcircle/refinement.h>

namespace sweepcircle_test {

using sweepcircle::Point2;
using sweepcircle::Segment;

/// Whether w is within `ulps` ulps (of the segment's largest coordinate) of the line a-b and
/// inside the segment's bounding box widened by as much. long double: no overflow at 1e300,
/// no underflow at 1e-300.
inline bool near_segment(const Point2& a, const Point2& b, const Point2& w, double ulps = 4) {
  using L = long double;
  const L big = std::max({std::abs(L(a.x)), std::abs(L(a.y)), std::abs(L(b.x)), std::abs(L(b.y))});
  const L slack = ulps * std::numeric_limits<double>::epsilon() * big;
  const L dx = L(b.x) - a.x, dy = L(b.y) - a.y;
  const L distance = std::abs(dx * (L(w.y) - a.y) - dy * (L(w.x) - a.x)) / std::sqrt(dx * dx + dy * dy);
  const bool in_box = std::min<L>(a.x, b.x) - slack <= w.x && w.x <= std::max<L>(a.x, b.x) + slack &&
                      std::min<L>(a.y, b.y) - slack <= w.y && w.y <= std::max<L>(a.y, b.y) + slack;
  return distance <= slack && in_box;
}

/// Per input segment, whether it is conformed (see above).
inline std::vector<bool> conformed(const sweepcircle::ConstrainedTriangulation& r, const std::vector<Segment>& s) {
  const std::size_t n = r.vertex_of.size(), N = r.vertices.size();
  std::vector<std::vector<std::uint32_t>> adjacent(N);
  for (std::size_t e = 0; e < r.triangles.size(); ++e) {
    if (r.segment_of[e] == sweepcircle::ConstrainedTriangulation::none) continue;
    const std::uint32_t u = r.triangles[e], w = r.triangles[sweepcircle::ConstrainedTriangulation::next(std::uint32_t(e))];
    adjacent[u].push_back(w);
    adjacent[w].push_back(u);
  }
  std::vector<bool> out(s.size(), true);
  std::vector<std::size_t> seen(N, std::size_t(-1));
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::uint32_t a = r.vertex_of[s[k].a], b = r.vertex_of[s[k].b];
    if (a == b) continue;
    const Point2 &pa = r.vertices[a], &pb = r.vertices[b];
    const auto on = [&](std::uint32_t v) {
      if (v >= n) return near_segment(pa, pb, r.vertices[v]);
      return sweepcircle::orient2d(pa, pb, r.vertices[v]) == sweepcircle::Sign::zero && near_segment(pa, pb, r.vertices[v], 0);
    };
    std::vector<std::uint32_t> queue{a};
    seen[a] = k;
    bool reached = false;
    for (std::size_t i = 0; i < queue.size() && !reached; ++i)
      for (const std::uint32_t w : adjacent[queue[i]]) {
        if (seen[w] == k || !on(w)) continue;
        seen[w] = k;
        queue.push_back(w);
        reached = reached || w == b;
      }
    out[k] = reached;
  }
  return out;
}

/// Empty when every segment conformed in `before` (the CDT: in an eaten domain a segment can
/// lie outside it) is conformed in `after`, else the first failures.
inline std::string conformity(const sweepcircle::ConstrainedTriangulation& before,
                              const sweepcircle::ConstrainedTriangulation& after, const std::vector<Segment>& s) {
  const std::vector<bool> b = conformed(before, s), a = conformed(after, s);
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (b[k] && !a[k] && out.size() < 2000) out += "segment " + std::to_string(k) + " is no longer conformed\n";
  return out;
}

struct Refined {
  sweepcircle::ConstrainedTriangulation mesh;
  sweepcircle::RefineStats stats;
  std::string verify, quality, conform;  ///< empty when each check passes
  std::size_t segments_in_domain = 0;    ///< segments conformed by the CDT (all checked after)
};

inline Refined refine_checked(const std::vector<Point2>& p, const std::vector<Segment>& s,
                              const sweepcircle::ConstrainedOptions& domain, const sweepcircle::RefineOptions& quality) {
  Refined out;
  out.mesh = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), domain);
  const sweepcircle::ConstrainedTriangulation before = out.mesh;
  out.stats = sweepcircle::refine(out.mesh, s.data(), s.size(), domain, quality);
  const sweepcircle::ConstrainedVerifyReport v = sweepcircle::verify_constrained(out.mesh, s.data(), s.size(), domain);
  out.verify = v.ok() ? "" : v.summary();
  out.quality = sweepcircle::check_quality(out.mesh, domain, quality, out.stats);
  out.conform = conformity(before, out.mesh, s);
  const std::vector<bool> in_domain = conformed(before, s);
  out.segments_in_domain = static_cast<std::size_t>(std::count(in_domain.begin(), in_domain.end(), true));
  return out;
}

/// A closed polygon's points and segments appended (the segments join consecutive points).
inline void add_loop(std::vector<Point2>& p, std::vector<Segment>& s, const std::vector<Point2>& loop) {
  const std::uint32_t first = static_cast<std::uint32_t>(p.size());
  for (std::size_t i = 0; i < loop.size(); ++i) {
    p.push_back(loop[i]);
    s.push_back({first + std::uint32_t(i), first + std::uint32_t((i + 1) % loop.size())});
  }
}

inline std::vector<Point2> circle(double cx, double cy, double radius, int sides) {
  std::vector<Point2> out;
  for (int i = 0; i < sides; ++i) {
    const double t = 2 * 3.141592653589793 * i / sides;
    out.push_back({cx + radius * std::cos(t), cy + radius * std::sin(t)});
  }
  return out;
}

}  // namespace sweepcircle_test
