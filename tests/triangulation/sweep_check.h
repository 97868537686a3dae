// SPDX-License-Identifier: MIT
// A quick exact self-check of triangulate()'s output for the sweep tests, independent of the
// sweep's code (it uses only the kernel's exact predicates). The public verifier (verify.h) is
// run as well by the tests; this check adds the sweep's own contract (hull, vertex_of).
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sweepcircle/kernel.h>
#include <sweepcircle/triangulation_types.h>

namespace sweep_test {

using sweepcircle::Point2;
using sweepcircle::Sign;
using sweepcircle::Triangulation;

/// Empty string when t is a valid canonical-free Delaunay triangulation of points; else the
/// first problem found.
inline std::string check(const Point2* p, std::size_t n, const Triangulation& t) {
  constexpr std::uint32_t none = Triangulation::none;
  if (t.vertex_of.size() != n) return "vertex_of size";
  // vertex_of: the smallest index with equal coordinates.
  {
    std::map<std::pair<double, double>, std::uint32_t> first;
    for (std::size_t i = 0; i < n; ++i) {
      auto key = std::make_pair(p[i].x == 0 ? 0.0 : p[i].x, p[i].y == 0 ? 0.0 : p[i].y);
      auto it = first.emplace(key, static_cast<std::uint32_t>(i)).first;
      if (t.vertex_of[i] != it->second) return "vertex_of[" + std::to_string(i) + "] wrong";
    }
  }
  std::set<std::uint32_t> distinct(t.vertex_of.begin(), t.vertex_of.end());
  const std::size_t m = distinct.size();
  const std::size_t tc = t.triangles.size() / 3;
  if (t.triangles.size() % 3 || t.halfedges.size() != t.triangles.size()) return "array sizes";
  if (tc == 0) {
    // All collinear (or < 3 distinct): hull = distinct points in lexicographic order.
    if (t.hull.size() != m) return "degenerate hull size";
    for (std::size_t i = 1; i < t.hull.size(); ++i)
      if (!sweepcircle::lexicographically_less(p[t.hull[i - 1]], p[t.hull[i]])) return "degenerate hull order";
    for (std::size_t i = 2; i < t.hull.size(); ++i)
      if (sweepcircle::orient2d(p[t.hull[0]], p[t.hull[1]], p[t.hull[i]]) != Sign::zero)
        return "no triangles but not collinear";
    return "";
  }
  std::vector<char> used(n, 0);
  for (std::size_t e = 0; e < t.triangles.size(); ++e) {
    const std::uint32_t v = t.triangles[e];
    if (v >= n || t.vertex_of[v] != v) return "triangle uses a bad index";
    used[v] = 1;
  }
  for (std::uint32_t v : distinct)
    if (!used[v]) return "point " + std::to_string(v) + " missing";
  auto nxt = [](std::size_t e) { return e % 3 == 2 ? e - 2 : e + 1; };
  auto prv = [](std::size_t e) { return e % 3 == 0 ? e + 2 : e - 1; };
  std::size_t boundary = 0;
  for (std::size_t tr = 0; tr < tc; ++tr)
    if (sweepcircle::orient2d(p[t.triangles[3 * tr]], p[t.triangles[3 * tr + 1]], p[t.triangles[3 * tr + 2]]) !=
        Sign::positive)
      return "triangle " + std::to_string(tr) + " not counter-clockwise";
  for (std::size_t e = 0; e < t.halfedges.size(); ++e) {
    const std::uint32_t f = t.halfedges[e];
    if (f == none) {
      ++boundary;
      continue;
    }
    if (f >= t.halfedges.size() || t.halfedges[f] != e) return "halfedges not symmetric";
    if (t.triangles[f] != t.triangles[nxt(e)] || t.triangles[nxt(f)] != t.triangles[e]) return "halfedge vertices";
    // Locally Delaunay: the opposite vertex is not strictly inside.
    if (sweepcircle::incircle(p[t.triangles[e]], p[t.triangles[nxt(e)]], p[t.triangles[prv(e)]],
                              p[t.triangles[prv(f)]]) == Sign::positive)
      return "edge " + std::to_string(e) + " not locally Delaunay";
  }
  // Hull: the boundary half-edges form the cycle t.hull, convex (no right turn).
  if (t.hull.size() != boundary) return "hull size " + std::to_string(t.hull.size()) + " vs boundary " + std::to_string(boundary);
  std::map<std::uint32_t, std::uint32_t> bnext;
  for (std::size_t e = 0; e < t.halfedges.size(); ++e)
    if (t.halfedges[e] == none && !bnext.emplace(t.triangles[e], t.triangles[nxt(e)]).second) return "boundary vertex twice";
  for (std::size_t i = 0; i < t.hull.size(); ++i) {
    const std::uint32_t a = t.hull[i], b = t.hull[(i + 1) % t.hull.size()], c = t.hull[(i + 2) % t.hull.size()];
    auto it = bnext.find(a);
    if (it == bnext.end() || it->second != b) return "hull does not follow the boundary";
    if (sweepcircle::orient2d(p[a], p[b], p[c]) == Sign::negative) return "hull has a right turn";
  }
  // Euler: a triangulated convex polygon with m vertices, b on the boundary: 2m - b - 2 triangles.
  if (tc != 2 * m - boundary - 2) return "triangle count " + std::to_string(tc) + " != 2m-b-2";
  return "";
}

/// The triangles as sorted vertex triples of input indices (for order-independence checks).
inline std::vector<std::array<std::uint32_t, 3>> triangle_set(const Triangulation& t) {
  std::vector<std::array<std::uint32_t, 3>> s;
  for (std::size_t i = 0; i < t.triangles.size(); i += 3) {
    std::array<std::uint32_t, 3> a{t.triangles[i], t.triangles[i + 1], t.triangles[i + 2]};
    std::sort(a.begin(), a.end());
    s.push_back(a);
  }
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace sweep_test
