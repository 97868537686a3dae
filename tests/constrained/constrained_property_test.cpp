// SPDX-License-Identifier: MIT
// RapidCheck properties of triangulate_constrained, each result checked by verify_constrained:
// on lattice sets (duplicates, collinear runs, cocircular sets, points on segments, overlaps)
// with random non-crossing segments: the same triangles for every order of points and segments
// and direction of segments; splitting a segment at an input vertex on it changes nothing;
// adding a segment that is already an edge changes nothing; no segments gives triangulate()'s
// triangles; the exact kernel agrees.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <sweepcircle/constrained.h>

#include "constrained_support.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Segment;
using namespace sweepcircle_test;

struct Input {
  std::vector<Point2> points;
  std::vector<Segment> segments;
};

// Up to about 200 lattice points in [0, side]^2 and up to 60 random non-crossing segments.
rc::Gen<Input> lattice_input() {
  return rc::gen::scale(2, rc::gen::mapcat(rc::gen::inRange(2, 24), [](int side) {
    return rc::gen::map(
        rc::gen::pair(rc::gen::container<std::vector<std::pair<int, int>>>(
                          rc::gen::pair(rc::gen::inRange(0, side + 1), rc::gen::inRange(0, side + 1))),
                      rc::gen::arbitrary<std::uint64_t>()),
        [](const std::pair<std::vector<std::pair<int, int>>, std::uint64_t>& c) {
          Input in;
          for (const auto& [x, y] : c.first) in.points.push_back({double(x), double(y)});
          std::mt19937_64 rng(c.second);
          in.segments = random_noncrossing(in.points, in.points.size() / 3 + 1, rng);
          return in;
        });
  }));
}

sweepcircle::ConstrainedTriangulation run(const Input& in) {
  std::string failure;
  auto r = checked_cdt(in.points, in.segments, failure);
  if (!failure.empty()) RC_FAIL(failure);
  return r;
}

RC_GTEST_PROP(ConstrainedProperty, ValidAndOrderAndDirectionInvariant, ()) {
  const Input in = *lattice_input();
  const auto r = run(in);
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> perm(in.points.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  Input out;
  out.points.resize(in.points.size());
  for (std::size_t i = 0; i < perm.size(); ++i) out.points[perm[i]] = in.points[i];
  for (const Segment& s : in.segments)
    out.segments.push_back(rng() % 2 ? Segment{perm[s.b], perm[s.a]} : Segment{perm[s.a], perm[s.b]});
  std::shuffle(out.segments.begin(), out.segments.end(), rng);
  RC_ASSERT(triangles_of(run(out)) == triangles_of(r));
}

RC_GTEST_PROP(ConstrainedProperty, SplittingAtAVertexOnTheSegmentChangesNothing, ()) {
  const Input in = *lattice_input();
  RC_PRE(!in.segments.empty());
  const auto r = run(in);
  Input split = in;
  bool done = false;
  for (std::size_t k = 0; k < split.segments.size() && !done; ++k) {
    const Segment s = split.segments[k];
    const Point2 &a = in.points[s.a], &b = in.points[s.b];
    for (std::uint32_t c = 0; c < in.points.size() && !done; ++c) {
      const Point2& p = in.points[c];
      if (p == a || p == b || sweepcircle::orient2d(a, b, p) != sweepcircle::Sign::zero) continue;
      if (std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
          p.y <= std::max(a.y, b.y)) {
        split.segments[k] = {s.a, c};
        split.segments.push_back({c, s.b});
        done = true;
      }
    }
  }
  RC_PRE(done);
  RC_ASSERT(triangles_of(run(split)) == triangles_of(r));
}

RC_GTEST_PROP(ConstrainedProperty, AddingAnExistingEdgeChangesNothing, ()) {
  const Input in = *lattice_input();
  const auto r = run(in);
  RC_PRE(!r.triangles.empty());
  const std::size_t e = *rc::gen::inRange<std::size_t>(0, r.triangles.size());
  Input more = in;
  more.segments.push_back({r.triangles[e], r.triangles[sweepcircle::ConstrainedTriangulation::next(
                                               static_cast<std::uint32_t>(e))]});
  RC_ASSERT(triangles_of(run(more)) == triangles_of(r));
}

RC_GTEST_PROP(ConstrainedProperty, NoSegmentsIsTriangulate, ()) {
  Input in = *lattice_input();
  in.segments.clear();
  const auto r = run(in);
  const sweepcircle::Triangulation t = sweepcircle::triangulate(in.points.data(), in.points.size());
  RC_ASSERT(r.triangles == t.triangles);
  RC_ASSERT(r.halfedges == t.halfedges);
  RC_ASSERT(r.vertex_of == t.vertex_of);
}

RC_GTEST_PROP(ConstrainedProperty, ExactKernelAgrees, ()) {
  const Input in = *lattice_input();
  const auto r = run(in);
  std::string failure;
  const auto x = checked_cdt<sweepcircle::ExactKernel<>>(in.points, in.segments, failure);
  RC_ASSERT(failure.empty());
  RC_ASSERT(triangles_of(x) == triangles_of(r));
}

// Many segments among random points: long cavities, slits, every path of the insertion.
TEST(ConstrainedRandom, ManySegmentsAmongUniformPoints) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Point2> p(600);
    for (Point2& q : p) q = {u(rng), u(rng)};
    const std::vector<Segment> s = random_noncrossing(p, 900, rng);
    std::string failure;
    const auto r = checked_cdt(p, s, failure);
    ASSERT_EQ(failure, "") << "seed " << seed;
    std::vector<Segment> rev;
    for (auto it = s.rbegin(); it != s.rend(); ++it) rev.push_back({it->b, it->a});
    const auto r2 = checked_cdt(p, rev, failure);
    ASSERT_EQ(failure, "") << "seed " << seed;
    EXPECT_EQ(triangles_of(r), triangles_of(r2)) << "seed " << seed;
  }
}

}  // namespace
