// SPDX-License-Identifier: MIT
// Fuzz target: triangulate_constrained() on hostile planar straight-line graphs.
//
// Aborts (printing the input in hex) when
//   - it throws anything but InvalidInputError / SegmentCrossingError, or names a pair of
//     segments that does not cross (an independent brute-force exact check), or does not
//     throw when two segments cross;
//   - verify_constrained() rejects the result (the whole convex hull, and Triangle's -p with
//     the exterior eaten);
//   - the segments reversed in order and direction give a different triangle set (canonical);
//   - when segments cross, CrossingPolicy::split gives a result verify_constrained rejects
//     (the whole convex hull, and the exterior eaten), or throws anything but a SegmentError
//     naming its segments (a split it cannot do: two crossing segments, or one whose pieces
//     would pass a vertex twice).
//
// Input: a planar straight-line graph as pslg_input.h decodes it (up to 255 points and segments;
// a lattice, raw IEEE bits, or a lattice nudged by a few ulps).
#include <sweepcircle/constrained.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "pslg_input.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Segment;
using sweepcircle::fuzz::ByteReader;

[[noreturn]] void fail(const char* what) { sweepcircle::fuzz::fail_with_input("constrained", what); }

bool cross(const Point2& p0, const Point2& p1, const Point2& q0, const Point2& q1) {
  using sweepcircle::orient2d;
  const int a = static_cast<int>(orient2d(p0, p1, q0)), b = static_cast<int>(orient2d(p0, p1, q1));
  const int c = static_cast<int>(orient2d(q0, q1, p0)), d = static_cast<int>(orient2d(q0, q1, p1));
  return a * b < 0 && c * d < 0;
}

std::vector<std::array<double, 6>> triangle_set(const sweepcircle::ConstrainedTriangulation& r) {
  std::vector<std::array<double, 6>> out;
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    std::array<Point2, 3> c = {r.vertices[r.triangles[3 * t]], r.vertices[r.triangles[3 * t + 1]],
                               r.vertices[r.triangles[3 * t + 2]]};
    std::size_t k = 0;
    for (std::size_t j = 1; j < 3; ++j)
      if (sweepcircle::lexicographically_less(c[j], c[k])) k = j;
    std::rotate(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(k), c.end());
    out.push_back({c[0].x, c[0].y, c[1].x, c[1].y, c[2].x, c[2].y});
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Crossing segments under CrossingPolicy::split: a result verify_constrained accepts (the
/// pieces through the rounded crossing points cover every segment), or a SegmentError naming
/// the segments involved when the split cannot be done (documented cases), nothing else.
void check_split(const std::vector<Point2>& p, const std::vector<Segment>& s) {
  sweepcircle::ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  sweepcircle::ConstrainedTriangulation r;
  try {
    r = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), o);
  } catch (const sweepcircle::SegmentError& e) {
    const bool second_ok = e.second() < s.size() || e.second() == sweepcircle::SegmentError::none;
    if (e.first() >= s.size() || !second_ok || e.problem().empty())
      fail("split: a SegmentError that does not name its segments");
    return;
  } catch (const std::exception& e) {
    fail(e.what());
  }
  if (r.vertices.size() <= p.size()) fail("split: segments cross, yet no vertex was added");
  const auto v = sweepcircle::verify_constrained(r, s.data(), s.size(), o);
  if (!v.ok()) {
    std::fprintf(stderr, "%s", v.summary().c_str());
    fail("split: verify_constrained rejects the result");
  }
  // The same splits (the same order) with the exterior eaten: only triangles go.
  o.domain = sweepcircle::DomainRule::remove_exterior;
  const auto eaten = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), o);
  if (eaten.vertices != r.vertices) fail("split: eating the exterior changed the vertices");
  const auto w = sweepcircle::verify_constrained(eaten, s.data(), s.size(), o);
  if (!w.ok()) {
    std::fprintf(stderr, "%s", w.summary().c_str());
    fail("split: verify_constrained rejects the exterior-eaten result");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sweepcircle::fuzz::CurrentInput::set(data, size);
  ByteReader in(data, size);
  const sweepcircle::fuzz::Pslg g = sweepcircle::fuzz::read_pslg(in);
  const std::vector<Point2>& p = g.points;
  const std::vector<Segment>& s = g.segments;
  const std::size_t n = p.size(), m = s.size();
  const bool finite = g.finite;
  if (n == 0) return 0;

  // Two segments cross when their interiors meet in one point that is not an input vertex: a
  // vertex there splits both (the pieces only touch), as when two diagonals meet at a centre.
  std::vector<std::pair<std::size_t, std::size_t>> crossings;
  if (finite)
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = i + 1; j < m; ++j)
        if (cross(p[s[i].a], p[s[i].b], p[s[j].a], p[s[j].b]) &&
            !std::any_of(p.begin(), p.end(), [&](const Point2& q) {  // on both lines: the meeting point
              return sweepcircle::orient2d(p[s[i].a], p[s[i].b], q) == sweepcircle::Sign::zero &&
                     sweepcircle::orient2d(p[s[j].a], p[s[j].b], q) == sweepcircle::Sign::zero;
            }))
          crossings.emplace_back(i, j);

  sweepcircle::ConstrainedTriangulation r;
  try {
    r = sweepcircle::triangulate_constrained(p.data(), n, s.data(), m);
  } catch (const sweepcircle::SegmentCrossingError& e) {
    if (std::find(crossings.begin(), crossings.end(), std::make_pair(e.first(), e.second())) == crossings.end())
      fail("SegmentCrossingError names segments that do not cross");
    check_split(p, s);
    return 0;
  } catch (const sweepcircle::InvalidInputError&) {
    if (finite) fail("InvalidInputError for finite input with valid segments");
    return 0;
  } catch (const std::exception& e) {
    fail(e.what());
  }
  if (!finite) fail("no error for a non-finite point");
  if (!crossings.empty()) fail("crossing segments accepted");
  const auto v = sweepcircle::verify_constrained(r, s.data(), m);
  if (!v.ok()) {
    std::fprintf(stderr, "%s", v.summary().c_str());
    fail("verify_constrained rejects the result");
  }
  std::vector<Segment> rev;
  for (auto it = s.rbegin(); it != s.rend(); ++it) rev.push_back({it->b, it->a});
  if (triangle_set(sweepcircle::triangulate_constrained(p.data(), n, rev.data(), m)) != triangle_set(r))
    fail("reversed segments give different triangles");
  sweepcircle::ConstrainedOptions o;
  o.domain = sweepcircle::DomainRule::remove_exterior;
  const auto eaten = sweepcircle::triangulate_constrained(p.data(), n, s.data(), m, o);
  const auto w = sweepcircle::verify_constrained(eaten, s.data(), m, o);
  if (!w.ok()) {
    std::fprintf(stderr, "%s", w.summary().c_str());
    fail("verify_constrained rejects the exterior-eaten result");
  }
  return 0;
}
