// SPDX-License-Identifier: MIT
// Fuzz target: refine() (quality meshing) on constrained triangulations of hostile planar
// straight-line graphs.
//
// Aborts (printing the input in hex) when, for a graph triangulate_constrained accepts (crossing
// segments: split):
//   - refine() throws;
//   - verify_constrained() rejects the refined mesh (a constrained Delaunay triangulation of its
//     vertices and subsegments, every input segment covered);
//   - check_quality() finds a triangle that misses a bound and is not reported;
//   - the input vertices moved, the vertex count is not the input's plus the Steiner points
//     counted, the budget was exceeded, or a triangle is reported for the budget that was not
//     reached;
//   - refining the same mesh again gives a different mesh (small inputs): refine is deterministic.
//
// Input: a planar straight-line graph as pslg_input.h decodes it, then the options: the angle
// bound (0-34 degrees, 20 when the input is exhausted: up to ~33 refinement terminates, above it
// only the budget stops), a flags byte (off-centres, protected boundary, the domain rule, an
// area bound), the area bound as a fraction of the bounding box's area, then up to three hole
// seeds and up to three region seeds (each at the centroid of three input points).
#include <sweepcircle/constrained.h>
#include <sweepcircle/refinement.h>

#include <algorithm>
#include <cmath>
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

// Keeps every input well under a second under ASan (a few ms on average).
constexpr std::size_t steiner_budget = 200;
// Inputs up to this many points are refined twice (determinism).
constexpr std::size_t twice_limit = 16;

[[noreturn]] void fail(const char* what) { sweepcircle::fuzz::fail_with_input("refine", what); }

bool same_mesh(const sweepcircle::ConstrainedTriangulation& a, const sweepcircle::ConstrainedTriangulation& b) {
  return a.triangles == b.triangles && a.halfedges == b.halfedges && a.segment_of == b.segment_of &&
         a.region == b.region && a.vertices.size() == b.vertices.size() &&
         std::equal(a.vertices.begin(), a.vertices.end(), b.vertices.begin(),
                    [](const Point2& p, const Point2& q) { return p.x == q.x && p.y == q.y; });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sweepcircle::fuzz::CurrentInput::set(data, size);
  ByteReader in(data, size);
  const sweepcircle::fuzz::Pslg g = sweepcircle::fuzz::read_pslg(in);
  if (g.points.empty() || !g.finite) return 0;
  const std::vector<Point2>& p = g.points;
  const std::vector<Segment>& s = g.segments;

  sweepcircle::RefineOptions q;
  q.min_angle_degrees = (in.u8() + 20) % 35;  // exhausted input: 20 degrees
  const std::uint8_t flags = in.u8();
  q.off_centres = (flags & 1) == 0;
  q.protect_boundary = (flags & 2) != 0;
  q.max_steiner = steiner_budget;
  sweepcircle::ConstrainedOptions o;
  o.domain = static_cast<sweepcircle::DomainRule>((flags >> 2) % 3);
  if (flags & 16) {
    double x0 = p[0].x, x1 = p[0].x, y0 = p[0].y, y1 = p[0].y;
    for (const Point2& v : p) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
      y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    }
    // May overflow to inf (no bound) or underflow to 0 (no bound): both are defined options.
    q.max_area = (x1 - x0) * (y1 - y0) / (1 + in.u8() % 64);
  }
  // Hole and region seeds at centroids of three input points (inside a triangle, on a segment or
  // a vertex, outside every triangle: each is defined); a region's area bound as a fraction of
  // the global one.
  const auto centroid = [&] {
    const Point2 &a = p[in.u8() % p.size()], &b = p[in.u8() % p.size()], &c = p[in.u8() % p.size()];
    return Point2{a.x / 3 + b.x / 3 + c.x / 3, a.y / 3 + b.y / 3 + c.y / 3};
  };
  for (int k = in.u8() % 4; k > 0; --k) o.holes.push_back(centroid());
  for (int k = in.u8() % 4; k > 0; --k) {
    const Point2 at = centroid();
    o.regions.push_back({at, double(k), q.max_area / (1 + in.u8() % 4)});
  }

  sweepcircle::ConstrainedTriangulation r;
  try {
    r = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), o);
  } catch (const sweepcircle::SegmentCrossingError&) {
    o.crossings = sweepcircle::CrossingPolicy::split;
    try {
      r = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), o);
    } catch (const sweepcircle::SegmentError&) {
      return 0;  // a split it cannot do (the constrained target checks these)
    }
  } catch (const sweepcircle::InvalidInputError&) {
    return 0;
  }
  const sweepcircle::ConstrainedTriangulation before = r;

  sweepcircle::RefineStats stats;
  try {
    stats = sweepcircle::refine(r, s.data(), s.size(), o, q);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  const auto v = sweepcircle::verify_constrained(r, s.data(), s.size(), o);
  if (!v.ok()) {
    std::fprintf(stderr, "%s", v.summary().c_str());
    fail("verify_constrained rejects the refined mesh");
  }
  const std::string quality = sweepcircle::check_quality(r, o, q, stats);
  if (!quality.empty()) {
    std::fprintf(stderr, "%s", quality.c_str());
    fail("check_quality: a triangle misses a bound and is not reported");
  }
  if (r.vertices.size() != before.vertices.size() + stats.steiner_points())
    fail("the vertex count is not the input's plus the Steiner points");
  if (!std::equal(before.vertices.begin(), before.vertices.end(), r.vertices.begin(),
                  [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }))
    fail("refine moved a vertex of its input mesh");
  if (stats.steiner_points() > steiner_budget) fail("more Steiner points than the budget");
  if (!stats.budget_reached)
    for (const sweepcircle::ReportedTriangle& t : stats.reported)
      if (t.reason == sweepcircle::UnfixableReason::budget_reached) fail("reported for a budget not reached");

  if (p.size() <= twice_limit) {
    sweepcircle::ConstrainedTriangulation again = before;
    sweepcircle::refine(again, s.data(), s.size(), o, q);
    if (!same_mesh(again, r)) fail("refining the same mesh twice gives different meshes");
  }
  return 0;
}
