// SPDX-License-Identifier: MIT
// Fuzz target: verify() against a brute-force oracle on corrupted triangulations.
//
// triangulate() a small point set, corrupt its arrays (a changed index, a removed, repeated or
// reversed triangle, a flipped edge, a moved half-edge twin), then judge the arrays twice: with
// verify() (given halfedges: re-paired to match the triangles, stale, or none) and with the
// definition checked directly, quadratically, by exact predicates:
//   - every index in range; every triangle three distinct vertices, strictly counter-clockwise;
//   - of every group of points with equal coordinates exactly one index is a vertex;
//   - no two triangles' interiors meet (a separating edge line for each pair);
//   - every edge used once has every point on its closed left side (so it lies on the convex
//     hull's boundary; with disjoint interiors the triangles then tile the hull);
//   - no point strictly inside a triangle's circumcircle;
//   - with no triangles, the points are collinear;
//   - halfedges, when given, are exactly the pairing of the triangles' edges.
// Aborts (printing the input in hex and both verdicts) when verify() and the oracle disagree,
// or when verify() with halfedges derived disagrees with the oracle without the halfedges test.
//
// Input: a point set as pslg_input.h decodes it (segment bytes ignored; at most max_points
// points), then the number of corruptions, each a kind byte and its operands, then how the
// halfedges are given.
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pslg_input.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Sign;
using sweepcircle::fuzz::ByteReader;
constexpr std::uint32_t none = sweepcircle::Triangulation::none;

// The oracle is quadratic in the triangle count.
constexpr std::size_t max_points = 40;

[[noreturn]] void fail(const char* what, const std::string& detail) {
  sweepcircle::fuzz::fail_with_input("verify", what, (detail + "\n").c_str());
}

bool equal(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }

/// The pairing the triangles' edges define: e -> the half-edge joining the same vertices
/// reversed, none when there is none (or more than one: then the arrays are invalid anyway).
std::vector<std::uint32_t> true_pairing(const std::vector<std::uint32_t>& t) {
  std::vector<std::uint32_t> h(t.size(), none);
  for (std::uint32_t e = 0; e < t.size(); ++e) {
    const std::uint32_t a = t[e], b = t[sweepcircle::Triangulation::next(e)];
    std::size_t found = 0;
    for (std::uint32_t f = 0; f < t.size(); ++f)
      if (t[f] == b && t[sweepcircle::Triangulation::next(f)] == a) h[e] = f, ++found;
    if (found > 1) h[e] = none;
  }
  return h;
}

/// The definition of a Delaunay triangulation of p, checked directly. Empty when it holds,
/// else the first reason.
std::string oracle(const std::vector<Point2>& p, const std::vector<std::uint32_t>& t, const std::uint32_t* halfedges) {
  using sweepcircle::orient2d;
  const std::size_t n = p.size(), T = t.size() / 3;
  for (std::uint32_t v : t)
    if (v >= n) return "index out of range";
  for (std::size_t i = 0; i < T; ++i) {
    const std::uint32_t a = t[3 * i], b = t[3 * i + 1], c = t[3 * i + 2];
    if (a == b || b == c || c == a) return "repeated vertex";
    if (orient2d(p[a], p[b], p[c]) != Sign::positive) return "not counter-clockwise";
  }
  std::vector<char> used(n, 0);
  for (std::uint32_t v : t) used[v] = 1;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t in_group = 0;
    for (std::size_t j = 0; j < n; ++j) in_group += equal(p[i], p[j]) && used[j];
    if (T > 0 && in_group != 1) return "a group of equal points has " + std::to_string(in_group) + " vertices";
  }
  if (T == 0) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = 0; k < n; ++k)
          if (orient2d(p[i], p[j], p[k]) != Sign::zero) return "no triangles, points not collinear";
    return {};
  }
  // Interiors: triangles i and j are disjoint when one has an edge with the other on its closed
  // outer side (separating axis; both convex).
  const auto separated = [&](std::size_t i, std::size_t j) {
    for (int e = 0; e < 3; ++e) {
      const Point2& a = p[t[3 * i + e]];
      const Point2& b = p[t[3 * i + (e + 1) % 3]];
      bool outside = true;
      for (int k = 0; k < 3 && outside; ++k) outside = orient2d(a, b, p[t[3 * j + k]]) != Sign::positive;
      if (outside) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < T; ++i)
    for (std::size_t j = i + 1; j < T; ++j)
      if (!separated(i, j) && !separated(j, i)) return "two triangles overlap";
  const std::vector<std::uint32_t> pairing = true_pairing(t);
  for (std::uint32_t e = 0; e < t.size(); ++e) {
    if (pairing[e] != none) continue;
    const Point2& a = p[t[e]];
    const Point2& b = p[t[sweepcircle::Triangulation::next(e)]];
    for (const Point2& q : p)
      if (orient2d(a, b, q) == Sign::negative) return "an unpaired edge is not on the hull";
  }
  for (std::size_t i = 0; i < T; ++i)
    for (const Point2& q : p)
      if (sweepcircle::incircle(p[t[3 * i]], p[t[3 * i + 1]], p[t[3 * i + 2]], q) == Sign::positive)
        return "a point inside a circumcircle";
  if (halfedges && !std::equal(pairing.begin(), pairing.end(), halfedges)) return "halfedges are not the pairing";
  return {};
}

/// Replaces the triangles of interior edge e and its twin by the other diagonal's two.
void flip(std::vector<std::uint32_t>& t, const std::vector<std::uint32_t>& h, std::uint32_t e) {
  const std::uint32_t f = h[e];
  if (f == none || f >= t.size()) return;
  using sweepcircle::Triangulation;
  const std::uint32_t a = t[e], b = t[Triangulation::next(e)], c = t[Triangulation::prev(e)];
  const std::uint32_t d = t[Triangulation::prev(f)];
  const std::uint32_t i = e / 3, j = f / 3;
  t[3 * i] = c, t[3 * i + 1] = a, t[3 * i + 2] = d;  // (c, a, d) and (d, b, c)
  t[3 * j] = d, t[3 * j + 1] = b, t[3 * j + 2] = c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sweepcircle::fuzz::CurrentInput::set(data, size);
  ByteReader in(data, size);
  sweepcircle::fuzz::Pslg g = sweepcircle::fuzz::read_pslg(in);
  if (!g.finite) return 0;
  std::vector<Point2>& p = g.points;
  if (p.size() > max_points) p.resize(max_points);
  const auto n = static_cast<std::uint32_t>(p.size());
  const sweepcircle::Triangulation r = sweepcircle::triangulate(p.data(), p.size());
  std::vector<std::uint32_t> t = r.triangles, h = r.halfedges;

  const int corruptions = in.u8() % 4;
  for (int k = 0; k < corruptions && !t.empty(); ++k) {
    const std::uint32_t T = static_cast<std::uint32_t>(t.size() / 3);
    const std::uint32_t i = in.u8() % T, e = 3 * i + in.u8() % 3;
    switch (in.u8() % 6) {
      case 0: t[e] = in.u8() % (n + 2); break;  // any vertex, or one out of range
      case 1: t.erase(t.begin() + 3 * i, t.begin() + 3 * i + 3); break;
      case 2: t.insert(t.end(), {t[3 * i], t[3 * i + 1], t[3 * i + 2]}); break;
      case 3: std::swap(t[3 * i + 1], t[3 * i + 2]); break;  // clockwise
      case 4: if (h.size() == t.size()) flip(t, h, e); break;
      default: {  // the same triangle, another first vertex (valid; pairing changes)
        std::rotate(t.begin() + 3 * i, t.begin() + 3 * i + 1, t.begin() + 3 * i + 3);
      }
    }
  }
  const std::uint8_t how = in.u8() % 3;
  std::vector<std::uint32_t> given;
  if (how == 0) given = true_pairing(t);  // consistent with the triangles (valid or not)
  if (how == 1) {                         // stale: the original pairing, one entry moved
    given = h;
    given.resize(t.size(), none);
    if (!given.empty()) given[in.u8() % given.size()] = in.u8() % (given.size() + 1);
  }
  const std::uint32_t* hp = how == 2 ? nullptr : given.data();
  const std::size_t T = t.size() / 3;

  const sweepcircle::VerifyReport report = sweepcircle::verify(p.data(), p.size(), t.data(), T, hp);
  const std::string reason = oracle(p, t, hp);
  if (report.ok() != reason.empty())
    fail(report.ok() ? "verify accepts what the definition rejects" : "verify rejects what the definition accepts",
         "oracle: " + (reason.empty() ? std::string("ok") : reason) + "\nverify: " + report.summary());
  if (hp) {  // the triangles alone, the pairing derived
    const sweepcircle::VerifyReport derived = sweepcircle::verify(p.data(), p.size(), t.data(), T, nullptr);
    const std::string alone = oracle(p, t, nullptr);
    if (derived.ok() != alone.empty())
      fail("verify without halfedges disagrees with the definition",
           "oracle: " + (alone.empty() ? std::string("ok") : alone) + "\nverify: " + derived.summary());
  }
  return 0;
}
