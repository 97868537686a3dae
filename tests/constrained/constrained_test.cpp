// SPDX-License-Identifier: MIT
// triangulate_constrained on small hand-made inputs, each checked by verify_constrained and by
// what the input forces (an edge present, a triangle eaten, an error naming both segments).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/counting_kernel.h>

#include "constrained_support.h"

namespace {

using sweepcircle::ConstrainedOptions;
using sweepcircle::ConstrainedTriangulation;
using sweepcircle::DomainRule;
using sweepcircle::Point2;
using sweepcircle::Segment;
using sweepcircle_test::checked_cdt;

bool has_edge(const ConstrainedTriangulation& r, std::uint32_t a, std::uint32_t b, std::uint32_t segment) {
  for (std::uint32_t e = 0; e < r.triangles.size(); ++e) {
    const std::uint32_t u = r.triangles[e], w = r.triangles[ConstrainedTriangulation::next(e)];
    if (((u == a && w == b) || (u == b && w == a)) && r.segment_of[e] == segment) return true;
  }
  return false;
}

// A flat quadrilateral whose Delaunay diagonal is 1-3: the segment 0-2 forces the other one.
TEST(Constrained, SegmentForcesNonDelaunayDiagonal) {
  const std::vector<Point2> p = {{0, 0}, {1, -0.2}, {2, 0}, {1, 0.2}};
  std::string failure;
  const auto free = checked_cdt(p, {}, failure);
  ASSERT_EQ(failure, "");
  EXPECT_FALSE(has_edge(free, 0, 2, ConstrainedTriangulation::none));
  const auto r = checked_cdt(p, {{2, 0}}, failure);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_TRUE(has_edge(r, 0, 2, 0));
  EXPECT_EQ(r.triangle_count(), 2u);
}

// A long segment across a fan of points: many crossed triangles, two large cavities.
TEST(Constrained, LongSegmentThroughManyTriangles) {
  std::vector<Point2> p = {{-1, 0}, {101, 0}};
  for (int i = 0; i <= 100; ++i) {
    p.push_back({double(i), 0.5 + (i % 7) * 0.1});
    p.push_back({double(i) + 0.5, -0.5 - (i % 5) * 0.1});
  }
  std::string failure;
  const auto r = checked_cdt(p, {{0, 1}}, failure);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_TRUE(has_edge(r, 0, 1, 0));
}

// Under reject the segments that are edges already are marked in one pass over the edges; under
// split every segment is inserted by the walk. Without crossings the two must give the same
// arrays, marks included (the least index of the segments on an edge): on a grid (duplicate
// points, collinear runs) with segments that are Delaunay edges of a subset, some repeated,
// some reversed, some of zero length, some through other vertices, some overlapping.
TEST(Constrained, EdgesMarkedInOnePassAsTheWalkMarksThem) {
  std::mt19937_64 rng(12);
  for (int round = 0; round < 20; ++round) {
    std::vector<Point2> p;
    std::uniform_int_distribution<int> cell(0, 12);
    for (int i = 0; i < 300; ++i) p.push_back({double(cell(rng)), double(cell(rng))});
    const std::vector<Point2> sub(p.begin(), p.begin() + 120);
    const sweepcircle::Triangulation t = sweepcircle::triangulate(sub.data(), sub.size());
    std::vector<Segment> s;
    for (std::uint32_t e = 0; e < t.halfedges.size(); ++e) {
      if (t.halfedges[e] != sweepcircle::Triangulation::none && t.halfedges[e] < e) continue;
      if (rng() % 3 != 0) continue;
      Segment g{t.triangles[e], t.triangles[sweepcircle::Triangulation::next(e)]};
      if (rng() % 2) std::swap(g.a, g.b);
      s.push_back(g);
      if (rng() % 5 == 0) s.push_back({g.b, g.a});
    }
    s.push_back({7, 7});
    s.push_back({static_cast<std::uint32_t>(round), static_cast<std::uint32_t>(round)});
    std::shuffle(s.begin(), s.end(), rng);
    ConstrainedOptions reject, split;
    split.crossings = sweepcircle::CrossingPolicy::split;
    std::string failure;
    const auto a = checked_cdt(p, s, failure, reject);
    ASSERT_EQ(failure, "") << "round " << round;
    const auto b = checked_cdt(p, s, failure, split);
    ASSERT_EQ(failure, "") << "round " << round;
    ASSERT_EQ(a.vertices.size(), p.size()) << "round " << round;  // no crossings: nothing added
    EXPECT_EQ(sweepcircle_test::triangles_of(a), sweepcircle_test::triangles_of(b)) << "round " << round;
    // The marks: per undirected edge, the segment on it.
    const auto marks = [](const ConstrainedTriangulation& r) {
      std::vector<std::array<std::uint32_t, 3>> m;
      for (std::uint32_t e = 0; e < r.triangles.size(); ++e) {
        const std::uint32_t u = r.triangles[e], w = r.triangles[ConstrainedTriangulation::next(e)];
        m.push_back({std::min(u, w), std::max(u, w), r.segment_of[e]});
      }
      std::sort(m.begin(), m.end());
      return m;
    };
    EXPECT_EQ(marks(a), marks(b)) << "round " << round;
    std::size_t marked = 0;
    for (const std::uint32_t g : a.segment_of) marked += g != ConstrainedTriangulation::none;
    EXPECT_GT(marked, s.size() / 2) << "round " << round;
  }
}

// Points on a segment's interior split it; the pieces carry the segment's index.
TEST(Constrained, VertexOnSegmentSplitsIt) {
  const std::vector<Point2> p = {{0, 0}, {4, 0}, {1, 0}, {3, 0}, {2, 1}, {2, -1}, {2, 0}};
  std::string failure;
  const auto r = checked_cdt(p, {{0, 1}}, failure);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_TRUE(has_edge(r, 0, 2, 0));
  EXPECT_TRUE(has_edge(r, 2, 6, 0));
  EXPECT_TRUE(has_edge(r, 6, 3, 0));
  EXPECT_TRUE(has_edge(r, 3, 1, 0));
}

// Overlapping collinear segments merge (smallest index wins); duplicates and zero-length ones.
TEST(Constrained, OverlapsDuplicatesZeroLength) {
  // 4-5 crosses the others at vertex 7: an X-junction through a vertex, not a crossing.
  const std::vector<Point2> p = {{0, 0}, {4, 0}, {1, 0}, {3, 0}, {2, 2}, {2, -2}, {0, 0}, {2, 0}};
  std::string failure;
  const std::vector<Segment> s = {{3, 6}, {2, 1}, {5, 5}, {6, 0}, {4, 5}};
  const auto r = checked_cdt(p, s, failure);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_EQ(r.vertex_of[6], 0u);
  EXPECT_TRUE(has_edge(r, 0, 2, 0));
  EXPECT_TRUE(has_edge(r, 2, 7, 0));
  EXPECT_TRUE(has_edge(r, 7, 3, 0));
  EXPECT_TRUE(has_edge(r, 3, 1, 1));
  EXPECT_TRUE(has_edge(r, 4, 7, 4));
  EXPECT_TRUE(has_edge(r, 7, 5, 4));
}

TEST(Constrained, CrossingIsRejectedNamingBoth) {
  const std::vector<Point2> p = {{0, 0}, {2, 2}, {0, 2}, {2, 0}, {5, 5}};
  const std::vector<Segment> s = {{4, 0}, {0, 1}, {2, 3}};
  try {
    sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size());
    FAIL() << "no error";
  } catch (const sweepcircle::SegmentCrossingError& e) {
    EXPECT_EQ(e.first(), 0u);  // 4-0 runs through 0-1 (overlap, merged) and crosses 2-3
    EXPECT_EQ(e.second(), 2u);
    EXPECT_NE(std::string(e.what()).find("segment 2"), std::string::npos) << e.what();
  }
}

TEST(Constrained, SegmentNamingMissingPointIsRejected) {
  const std::vector<Point2> p = {{0, 0}, {1, 0}, {0, 1}};
  const std::vector<Segment> s = {{0, 1}, {1, 3}};
  try {
    sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size());
    FAIL() << "no error";
  } catch (const sweepcircle::SegmentError& e) {  // a segment's error, not a point's
    EXPECT_EQ(e.index(), 1u);
    EXPECT_EQ(e.first(), 1u);
    EXPECT_EQ(e.second(), sweepcircle::SegmentError::none);
    EXPECT_EQ(e.point(), sweepcircle::SegmentError::none);
    EXPECT_EQ(e.problem(), "names a point that does not exist");
  }
}

// Every segment error is a SegmentError naming the segments (and the point) by number, with the
// reason apart, so a caller can number them its own way; a point's error is not one.
// More segments than 32-bit indices can name: a clear error before any segment is read (the
// pointer here holds one segment; m claims 2^32).
TEST(Constrained, MoreSegmentsThanIndicesCanNameIsRejected) {
  const std::vector<Point2> p = {{0, 0}, {1, 0}, {0, 1}};
  const Segment one{0, 1};
  const std::size_t m = std::size_t{1} << 32;
  try {
    (void)sweepcircle::triangulate_constrained(p.data(), p.size(), &one, m);
    FAIL() << "no error";
  } catch (const sweepcircle::SegmentError& e) {
    EXPECT_NE(std::string(e.what()).find("4294967296 segments"), std::string::npos) << e.what();
    EXPECT_EQ(e.problem(), "too many segments");
  }
}

TEST(Constrained, SegmentErrorsNameTheSegmentsAndPointApart) {
  const std::vector<Point2> p = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
  const std::vector<Segment> cross = {{0, 1}, {2, 3}};
  try {
    sweepcircle::triangulate_constrained(p.data(), p.size(), cross.data(), cross.size());
    FAIL() << "no error";
  } catch (const sweepcircle::SegmentError& e) {
    EXPECT_NE(dynamic_cast<const sweepcircle::SegmentCrossingError*>(&e), nullptr);
    EXPECT_EQ(e.first(), 0u);
    EXPECT_EQ(e.second(), 1u);
    EXPECT_EQ(e.problem(), "they cross");
  }
  // (0,0)-(3,1) and (0,1)-(2,0) cross at (1.2, 0.4), which rounds onto input point 4, off both.
  const std::vector<Point2> q = {{0, 0}, {3, 1}, {0, 1}, {2, 0}, {1.2, 0.4}};
  ConstrainedOptions split;
  split.crossings = sweepcircle::CrossingPolicy::split;
  try {
    sweepcircle::triangulate_constrained(q.data(), q.size(), cross.data(), cross.size(), split);
    FAIL() << "no error";
  } catch (const sweepcircle::SegmentError& e) {
    EXPECT_EQ(dynamic_cast<const sweepcircle::SegmentCrossingError*>(&e), nullptr);
    EXPECT_EQ(e.first(), 0u);
    EXPECT_EQ(e.second(), 1u);
    EXPECT_EQ(e.point(), 4u);
    EXPECT_EQ(e.problem(), "their crossing point rounds to an input point off both");
    EXPECT_EQ(std::string(e.what()),
              "triangulate_constrained: segments 0 and 1: their crossing point rounds to an input point off both "
              "(point 4)");
  }
  const std::vector<Point2> nan = {{0, 0}, {1, 0}, {0, std::nan("")}};
  try {
    sweepcircle::triangulate_constrained(nan.data(), nan.size(), nullptr, 0);
    FAIL() << "no error";
  } catch (const sweepcircle::SegmentError&) {
    FAIL() << "a point's error thrown as a segment's";
  } catch (const sweepcircle::InvalidInputError& e) {
    EXPECT_EQ(e.index(), 2u);
  }
}

// The verifier finds every hole seed left inside a kept triangle (once each, with the first such
// triangle), whatever the seeds' order; a seed on an edge or vertex is inside no triangle.
TEST(Constrained, VerifierFindsUneatenHoleSeeds) {
  const std::vector<Point2> p = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 3}, {7, 3}, {7, 7}, {3, 7}, {5, 1}};
  const std::vector<Segment> s = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  ConstrainedOptions o;
  o.domain = DomainRule::remove_exterior;
  o.holes = {{5, 5}};
  std::string failure;
  const ConstrainedTriangulation r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  ConstrainedOptions claimed = o;  // seeds the triangulation was not given
  claimed.holes = {{9, 8.6}, {5, 5}, {1, 0.5}, {0, 5}, {5, 1}, {9, 8.6}, {1, 8.8}};  // none on an edge but 3, 4
  const sweepcircle::ConstrainedVerifyReport v = sweepcircle::verify_constrained(r, s.data(), s.size(), claimed);
  EXPECT_EQ(v.count(sweepcircle::ConstrainedViolationKind::hole_not_eaten), 4u) << v.summary();
  for (const char* seed : {"hole seed 0 ", "hole seed 2 ", "hole seed 5 ", "hole seed 6 "})
    EXPECT_NE(v.summary().find(seed), std::string::npos) << seed << v.summary();
  for (const char* seed : {"hole seed 1 ", "hole seed 3 ", "hole seed 4 "})
    EXPECT_EQ(v.summary().find(seed), std::string::npos) << seed << v.summary();
}

// A square with a square hole: Triangle's -p (exterior eaten, hole seed), and even-odd depth.
TEST(Constrained, HolesAndExterior) {
  const std::vector<Point2> p = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 3}, {7, 3}, {7, 7}, {3, 7}, {-5, 5}, {5, 1}};
  const std::vector<Segment> s = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  const auto area = [&](const ConstrainedTriangulation& r) {
    double a = 0;
    for (std::size_t t = 0; t < r.triangles.size(); t += 3) {
      const Point2 &u = r.vertices[r.triangles[t]], &v = r.vertices[r.triangles[t + 1]], &w = r.vertices[r.triangles[t + 2]];
      a += ((v.x - u.x) * (w.y - u.y) - (v.y - u.y) * (w.x - u.x)) / 2;
    }
    return a;
  };
  std::string failure;
  ConstrainedOptions o;
  o.domain = DomainRule::remove_exterior;
  o.holes = {{5, 5}};
  auto r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_EQ(area(r), 100.0 - 16.0);  // exact in doubles here
  o.holes.clear();
  o.domain = DomainRule::even_odd;
  r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_EQ(area(r), 100.0 - 16.0);
  o.domain = DomainRule::convex_hull;
  o.regions = {{{5, 5}, 2.0, 0.5}, {{1, 1}, 1.0, 0}};
  r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  double inner = 0, outer = 0, rest = 0;
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    ConstrainedTriangulation one = r;
    one.triangles.assign(r.triangles.begin() + 3 * t, r.triangles.begin() + 3 * t + 3);
    (r.region[t] == 0 ? inner : r.region[t] == 1 ? outer : rest) += area(one);
  }
  EXPECT_EQ(inner, 16.0);
  EXPECT_EQ(outer, 84.0);
  EXPECT_GT(rest, 0.0);  // the exterior between the square and the point (-5, 5)
}

// CrossingPolicy::split: the crossing point exactly rounded, the pieces constrained through it.
TEST(Constrained, SplitCrossings) {
  ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  std::string failure;
  {
    const std::vector<Point2> p = {{0, 0}, {2, 2}, {0, 2}, {2, 0}};
    const auto r = checked_cdt(p, {{0, 1}, {2, 3}}, failure, o);
    ASSERT_EQ(failure, "") << failure;
    ASSERT_EQ(r.vertices.size(), 5u);
    EXPECT_EQ(r.vertices[4].x, 1.0);
    EXPECT_EQ(r.vertices[4].y, 1.0);
    EXPECT_TRUE(has_edge(r, 0, 4, 0));
    EXPECT_TRUE(has_edge(r, 4, 1, 0));
    EXPECT_TRUE(has_edge(r, 2, 4, 1));
    EXPECT_TRUE(has_edge(r, 4, 3, 1));
  }
  {
    // (0,0)-(3,1) and (0,1)-(1,0) cross at (3/4, 1/4): both coordinates exact in binary.
    // (0,0)-(1,3) and (0,1)-(1,0) cross at (1/4, 3/4). With (0,0)-(3,2) and (0,1)-(1,0):
    // (3/5, 2/5), not representable: rounded to the nearest doubles of 0.6 and 0.4.
    const std::vector<Point2> p = {{0, 0}, {3, 2}, {0, 1}, {1, 0}, {-1, -1}, {4, 3}};
    const auto r = checked_cdt(p, {{0, 1}, {2, 3}}, failure, o);
    ASSERT_EQ(failure, "") << failure;
    ASSERT_EQ(r.vertices.size(), 7u);
    EXPECT_EQ(r.vertices[6].x, 0.6);
    EXPECT_EQ(r.vertices[6].y, 0.4);
  }
}

/// `points` uniform points in the unit square and `segments` segments between random ones of
/// them (most of them crossing), from `seed`.
void random_crossings(std::uint64_t seed, std::size_t points, int segments, std::vector<Point2>& p,
                      std::vector<Segment>& s) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  p.resize(points);
  for (Point2& q : p) q = {u(rng), u(rng)};
  s.clear();
  for (int k = 0; k < segments; ++k)
    s.push_back({static_cast<std::uint32_t>(rng() % p.size()), static_cast<std::uint32_t>(rng() % p.size())});
}

// Many random segments among random points, most of them crossing: split, always valid.
TEST(Constrained, SplitManyRandomCrossings) {
  ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::vector<Point2> p;
    std::vector<Segment> s;
    random_crossings(seed, 80, 40, p, s);
    std::string failure;
    const auto r = checked_cdt(p, s, failure, o);
    ASSERT_EQ(failure, "") << "seed " << seed << "\n" << failure;
    EXPECT_GT(r.vertices.size(), p.size()) << "seed " << seed;
  }
}

// Under split a segment over the same ends as an earlier one (either direction) is that
// segment: the result is the one without it. (Inserted again, its straight walk between the
// ends would cross the earlier one's pieces, which bend at rounded crossing points.)
TEST(Constrained, SplitDuplicateSegmentChangesNothing) {
  ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::vector<Point2> p;
    std::vector<Segment> s;
    random_crossings(seed, 60, 30, p, s);
    std::vector<Segment> doubled = s;
    for (std::size_t k = 0; k < s.size(); k += 3) doubled.push_back(k % 2 ? s[k] : Segment{s[k].b, s[k].a});
    std::string failure;
    const auto once = checked_cdt(p, s, failure, o);
    ASSERT_EQ(failure, "") << "seed " << seed << "\n" << failure;
    const auto twice = checked_cdt(p, doubled, failure, o);
    ASSERT_EQ(failure, "") << "seed " << seed << "\n" << failure;
    EXPECT_EQ(twice.vertices, once.vertices) << "seed " << seed;
    EXPECT_EQ(twice.triangles, once.triangles) << "seed " << seed;
  }
}

// Crossing segments split, then the exterior (or every other region) eaten: valid. A piece may
// bend through an input vertex off its segment, and the segment's chain may be cut where it
// crossed an eaten region; the verifier still requires such a mark to lie on a simple path of
// marks between the segment's ends and the domain's boundary (seeds 56 and 119 were rejected
// when it asked for the whole chain).
TEST(Constrained, SplitThenEatenVerifies) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> u(0, 8);
    const int n = 6 + static_cast<int>(seed % 20);
    std::vector<Point2> p(static_cast<std::size_t>(n));
    for (Point2& q : p) q = {u(rng) / (seed % 3 ? 3.0 : 1.0), u(rng) / (seed % 2 ? 7.0 : 1.0)};
    std::vector<Segment> s;
    for (int k = 0; k < 3 + static_cast<int>(seed % 15); ++k)
      s.push_back({static_cast<std::uint32_t>(rng() % p.size()), static_cast<std::uint32_t>(rng() % p.size())});
    for (const auto rule : {sweepcircle::DomainRule::remove_exterior, sweepcircle::DomainRule::even_odd}) {
      ConstrainedOptions o;
      o.crossings = sweepcircle::CrossingPolicy::split;
      o.domain = rule;
      std::string failure;
      try {
        checked_cdt(p, s, failure, o);
      } catch (const sweepcircle::SegmentError&) {
        continue;  // a split it cannot do (a crossing rounding onto an input point): documented
      }
      ASSERT_EQ(failure, "") << "seed " << seed;
      ++checked;
    }
  }
  EXPECT_GT(checked, 700);
}

// Two segments meeting near the far end of both (found by the constrained fuzz target): the
// crossing rounds to (1e300, ~1.14e-300), so the piece from there to (1e300, 0) is vertical
// and passes exactly through (1e300, 1e-300), the other segment's end, off the first segment's
// line: that input vertex splits the piece. The verifier accepts it as on the piece; an edge
// at an input vertex that is on no piece's path stays a bad mark.
TEST(Constrained, SplitPieceThroughAnInputVertexOffTheSegment) {
  const double far = 0x1.7e43c8800759cp+996, tiny = 0x1.56e1fc2f8f359p-997;
  const std::vector<Point2> p = {{3, 0.5}, {far, 0}, {0x1.5538edc97cc38p-2, 0x1.0186658221d58p-4}, {far, tiny},
                                 {0, 3}, {0, 0}, {far, 1}};
  const std::vector<Segment> s = {{0, 1}, {2, 3}};
  ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  std::string failure;
  ConstrainedTriangulation r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  ASSERT_EQ(r.vertices.size(), 8u);
  EXPECT_EQ(r.vertices[7].x, far);
  EXPECT_GT(r.vertices[7].y, tiny);
  EXPECT_TRUE(has_edge(r, 3, 1, 0));  // the piece's last part, through vertex 3
  // Mark an unconstrained edge at vertex 4 (on no segment) as segment 0: rejected.
  std::uint32_t stray = ConstrainedTriangulation::none;
  for (std::uint32_t e = 0; e < r.triangles.size() && stray == ConstrainedTriangulation::none; ++e)
    if (r.segment_of[e] == ConstrainedTriangulation::none && r.triangles[e] == 4) stray = e;
  ASSERT_NE(stray, ConstrainedTriangulation::none);
  r.segment_of[stray] = 0;
  if (r.halfedges[stray] != ConstrainedTriangulation::none) r.segment_of[r.halfedges[stray]] = 0;
  const auto v = sweepcircle::verify_constrained(r, s.data(), s.size(), o);
  EXPECT_GE(v.count(sweepcircle::ConstrainedViolationKind::bad_segment_mark), 1u) << v.summary();
}

// A split cascade (found by the constrained fuzz target): four segments from ends on the line
// y = 4 a few subnormals apart (and near y = 0) cross within a rounding error of those ends.
// Each crossing rounds onto y = 4 just beyond the ends, the pieces through it cross again a
// little further out, and so on: with a snap distance of two ulps of the crossing's own
// (subnormal) coordinates the crossings crept outwards by factors of ~1.6 for thousands of
// splits. A split vertex within four ulps of its larger coordinate (4 here) of the other
// piece's line is now the crossing, so the pieces meet there: no more vertices than crossing
// pairs.
TEST(Constrained, SplitNearSubnormalEndsSettles) {
  const double dm = std::numeric_limits<double>::denorm_min();
  const std::vector<Point2> p = {{0x1.ffffffffffffbp+1, 0x1.0000000000005p+1}, {6 * dm, 4},
                                 {0x1.8000000000003p+1, 4 * dm}, {0x1.fffffffffffffp+1, 3 * dm},
                                 {-6 * dm, 0x1.3ffffffffffffp+2}, {-4 * dm, 4}};
  const std::vector<Segment> s = {{0, 1}, {2, 1}, {3, 4}, {5, 3}};
  ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  std::string failure;
  const ConstrainedTriangulation r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_GT(r.vertices.size(), p.size());
  EXPECT_LE(r.vertices.size(), p.size() + s.size() * (s.size() - 1) / 2);
}

// A second cascade (a libFuzzer timeout): nearly parallel pieces near y = 0 between ends a
// few subnormals off it crossed again further along the line after each split, x creeping
// outwards by a factor ~1.25 (3,537 vertices for 20 points). The split vertex at the end of one
// piece lies within a rounding error of the other piece's line: it is the crossing.
TEST(Constrained, SplitNearlyParallelPiecesNearSubnormalsSettle) {
  const double dm = std::numeric_limits<double>::denorm_min();
  const std::vector<Point2> p = {{0x1.8000000000006p+2, -6 * dm}, {0x1.8000000000006p+1, 0x1.0000000000005p+1},
                                 {0x1.3fffffffffffcp+2, 0x1.4000000000004p+2}, {0x1.7ffffffffffffp+2, 0x1.8000000000002p+2},
                                 {0x1.0000000000003p+1, 0x1.8000000000003p+1}, {0x1.4000000000002p+2, -6 * dm},
                                 {0x1.ffffffffffff9p-1, 0x1.7fffffffffffep+1}, {0x1.8000000000002p+1, 0x1.8000000000002p+2},
                                 {0x1.7fffffffffff9p+1, 0x1.7fffffffffffap+2}, {0x1.8000000000000p+2, 0},
                                 {0, 0}, {5 * dm, -2 * dm},
                                 {0x1.7fffffffffffap+2, -4 * dm}, {0x1.7fffffffffffep+1, 0x1.ffffffffffffcp+0},
                                 {0x1.8000000000003p+2, 6 * dm}, {-2 * dm, 0},
                                 {0x1.8000000000006p+2, 0x1.ffffffffffffbp+1}, {0x1.0000000000006p+1, 0x1.0000000000002p+2},
                                 {0x1.0000000000005p+0, 0x1p+2}, {0, 0}};
  const std::vector<Segment> s = {{0, 13}, {8, 9}, {4, 11}, {5, 19}, {12, 10}, {9, 1}, {12, 15}, {19, 10}, {3, 2},
                                  {18, 5}, {1, 17}, {8, 11}, {19, 2}, {6, 5}, {8, 5}, {5, 13}, {6, 5}};
  ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  std::string failure;
  const ConstrainedTriangulation r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_LE(r.vertices.size(), p.size() + s.size() * (s.size() - 1) / 2);
}

// A spur (found by the constrained fuzz target; reduced from 50 points and 202 segments):
// segment 9 crosses a piece 1-29 of segment 2 within a rounding error of its own start, split
// vertex 28, which segment 2's chain already passed through (28 -> 20 -> 29, a piece through
// input vertex 20 shared with segments 7 and 8). Bending 1-29 through 28 made segment 2 run
// from 28 out to 29 and back, and that piece kept segment 2's mark though 2 no longer ran
// there: the verifier found it on no path of segment 2 (here with the whole hull; in the
// fuzzer's input with the exterior eaten). A vertex the bent segment already passes through
// is no longer taken as the crossing.
TEST(Constrained, SplitNeverBendsASegmentBackThroughItsOwnPieces) {
  const std::vector<Point2> p = {
      {-0x1.acacacacacacap+173, -0x1.acacacacacacap+173}, {0x0.0000010cacacap-1022, 0x1.30bce3c1c33p+86},
      {-0x1.aed4595b89ed2p-149, -0x1.08134b2958523p-499}, {0x1.302595a78df83p+298, -0x1.e04a1553e62afp+827},
      {0x1.60844f51ce56p+442, 0x1.718999ffe4d35p+349},    {0x1.8d0ddf504c049p-783, -0x1.9c2f762cf8d54p-280},
      {0x1.3064b0412b872p+645, 0x0.07e37e43c888bp-1022},  {0x0.00000000001p-1022, -0x1.8f3594008p+48},
      {-0x1.0000001a56e1fp+1, 0x1.32aa86f85a79cp-1003},   {-0x1.0e049003061p+201, -0x1.00000c9ed9f19p+769},
      {0x1.43c8800759c3fp-129, -0x1.751cf0000007ep+989},  {-0x1.f657079745f73p-730, -0x1.7a7a7a7a7a7a7p-389},
      {-0x1.79cc01c9af57cp-933, 0x1.10001432aa86fp-249},  {-0x1.f19cc80e049p+730, -0x1.f412e4b3965c9p+707},
      {0x1.9898bf454032fp+166, 0x1.62049e3c52bbbp-419},   {0x1p+0, 0x1.1d1133d217dc4p-3},
      {0x1.f25a79f274397p+110, 0x1.ff0000020c2e8p+404},   {-0x1.1a56e1fc2f8f3p-575, 0x1.e37e43c880075p-1016},
      {0x1.008p-1019, -0x1p-575},                         {0x1.e37e43c880075p-1016, 0x1p+401},
      {0x0.1a56e1fc2f8f3p-1022, 0x1.ffp-1020},            {-0x1.13fefc62e05dbp+433, -0x1.93feedb24420ep+822},
      {0x0.001a56e1fc2f8p-1022, -0x1.93fep+822},          {0x1.43c8800759cp-129, 0x0.000000000007ep-1022},
      {0x1.fc2f3ee6edb24p+402, 0x0.0000001a53ff8p-1022}};
  const std::vector<Segment> s = {{21, 23}, {18, 5}, {10, 1}, {22, 8}, {20, 6},
                                  {11, 4},  {23, 8}, {19, 7}, {17, 16}, {3, 12}};
  for (const auto rule : {sweepcircle::DomainRule::convex_hull, sweepcircle::DomainRule::remove_exterior}) {
    ConstrainedOptions o;
    o.crossings = sweepcircle::CrossingPolicy::split;
    o.domain = rule;
    std::string failure;
    const ConstrainedTriangulation r = checked_cdt(p, s, failure, o);
    EXPECT_EQ(failure, "") << "domain rule " << static_cast<int>(rule);
    EXPECT_GT(r.vertices.size(), p.size());
  }
}

// The spur made another way (the constrained campaign's second find, reduced from 50 points
// and 202 segments to 15 and 7; the original is in fuzz/crashers/constrained/): a segment's
// piece legally runs through an input vertex; a later split of the same segment puts a new
// vertex beside it, and the straight piece from there runs back along the segment's own
// earlier pieces, through the vertex a second time. Those edges kept its mark though it no
// longer ran there, and verify_constrained rejected the result. Such a piece is now refused
// with a SegmentError naming the segment (cutting the loop out is left for later).
TEST(Constrained, SplitRefusesAPieceRunningBackAlongItsOwnSegment) {
  const std::vector<Point2> p = {
      {-0x1.acacacacacacap+173, -0x1.acacacacacacap+173}, {0x0.0000010cacacap-1022, 0x1.a33c84008p-4},
      {0x1.56e1fc2f8f359p-997, 0x0p+0},                   {0x1.fc2f8f3594008p+738, 0x0.0003ff00001a5p-1022},
      {0x0p+0, 0x1.43ffp+989},                            {-0x1.ef8f3594008p+39, 0x0.000001f0001a5p-1022},
      {0x1.0fff78b7bfdc7p+339, -0x1.6b2d745cdecfap+941},  {0x1.00112d434e154p-481, 0x1.35f5f30314eaap+903},
      {0x1.079745f737361p+600, 0x1.f456f6620695fp+692},   {-0x1.f412e4b3965c9p+707, 0x1.9898bf454032fp+166},
      {0x1.62049e3c52bbbp-419, -0x1.62c09d23b2adcp+443},  {0x1.1d1133d217dc4p-3, 0x1.f25a79f274397p+110},
      {0x1.e37e43c880075p-1016, 0x1.008p-1019},           {0x0.000000001a56ep-1022, 0x1.2f8f3593fep-515},
      {0x0.040080000006ep-1022, 0x1.cp+858}};
  const std::vector<Segment> s = {{5, 1}, {12, 4}, {1, 6}, {13, 7}, {0, 8}, {10, 11}, {3, 9}};
  for (const auto rule : {sweepcircle::DomainRule::convex_hull, sweepcircle::DomainRule::remove_exterior}) {
    ConstrainedOptions o;
    o.crossings = sweepcircle::CrossingPolicy::split;
    o.domain = rule;
    try {
      const ConstrainedTriangulation r = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), o);
      const auto v = sweepcircle::verify_constrained(r, s.data(), s.size(), o);
      ADD_FAILURE() << "domain rule " << static_cast<int>(rule) << ": no SegmentError; the verifier says\n"
                    << v.summary();
    } catch (const sweepcircle::SegmentError& e) {
      EXPECT_LT(e.first(), s.size()) << e.what();
      EXPECT_EQ(e.second(), sweepcircle::SegmentError::none) << e.what();
      EXPECT_NE(e.problem().find("pass one vertex twice"), std::string::npos) << e.what();
    }
  }
}

// With crossings split, a mark at an input vertex off its segment must lie on that segment's
// own pieces: here the pieces of segment 1 through vertex 1 relabelled as segment 0 (the mark
// the spur above left). The verifier used to accept any edge on any segment's path of marks,
// and segment 1's path runs over them.
TEST(Constrained, VerifierRejectsAMarkOnAnotherSegmentsPieces) {
  const std::vector<Point2> p = {{0, 0}, {2, 0}, {4, 0}, {0, 4}, {6, 6}, {8, 8}, {6, 8}, {8, 6}};
  const std::vector<Segment> s = {{0, 3}, {0, 2}, {4, 5}, {6, 7}};
  ConstrainedOptions o;
  o.crossings = sweepcircle::CrossingPolicy::split;
  std::string failure;
  ConstrainedTriangulation r = checked_cdt(p, s, failure, o);
  ASSERT_EQ(failure, "") << failure;
  ASSERT_EQ(r.vertices.size(), p.size() + 1);  // (7, 7)
  int relabelled = 0;
  for (std::uint32_t e = 0; e < r.triangles.size(); ++e)
    if (r.segment_of[e] == 1) r.segment_of[e] = 0, ++relabelled;
  ASSERT_GE(relabelled, 2);
  const auto v = sweepcircle::verify_constrained(r, s.data(), s.size(), o);
  EXPECT_GE(v.count(sweepcircle::ConstrainedViolationKind::bad_segment_mark), 2u) << v.summary();
}

// Seed location (hole and region seeds) must find exactly what testing every triangle against
// every seed finds (the first triangle containing the seed, closed), for seeds on vertices and
// edges, outside the hull, lined up in one column, all at one point (a zero extent), spread
// over 2^2000 (an overflowing extent) and not finite (none); on Delaunay and on constrained
// (split) meshes; by the walks alone and with their budget cut short.
TEST(Constrained, SeedLocationMatchesTestingEveryTriangle) {
  int constrained_rounds = 0;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> u(0, 12);
  for (int round = 0; round < 40; ++round) {
    std::vector<Point2> p(60);
    for (Point2& q : p) q = {double(u(rng)), double(u(rng))};
    if (round % 4 == 3) p.push_back({-0x1p1000, 0x1p1000}), p.push_back({0x1p1000, -0x1p1000});
    ConstrainedTriangulation r = sweepcircle::triangulate_constrained(p.data(), p.size(), nullptr, 0);
    std::vector<Segment> s;
    ConstrainedOptions o;
    if (round % 2 == 1) {  // constrained: some random segments, crossings split
      std::vector<Segment> t;
      for (std::uint32_t k = 0; k < 8; ++k) t.push_back({k * 7 % 60, (k * 13 + 5) % 60});
      o.crossings = sweepcircle::CrossingPolicy::split;
      try {
        r = sweepcircle::triangulate_constrained(p.data(), p.size(), t.data(), t.size(), o);
        s = t;
        ++constrained_rounds;
      } catch (const sweepcircle::SegmentError&) {
      }
    }
    {
      const auto v = sweepcircle::verify_constrained(r, s.data(), s.size(), o);
      ASSERT_TRUE(v.ok()) << "round " << round << ": " << v.summary();
    }
    std::vector<Point2> seeds;
    switch (round % 4) {
      case 0:  // on the lattice (vertices, edges) and half-way between, some outside
        for (int k = 0; k < 50; ++k) seeds.push_back({u(rng) / 2.0 - 0.5, u(rng) / 2.0 - 0.5});
        break;
      case 1:  // one column
        for (int k = 0; k < 50; ++k) seeds.push_back({6.5, k / 4.0 - 0.25});
        break;
      case 2:  // one point, repeated
        seeds.assign(20, Point2{u(rng) + 0.5, u(rng) + 0.25});
        break;
      default:  // an extent that overflows a double
        for (int k = 0; k < 30; ++k) seeds.push_back({u(rng) + 0.5, u(rng) + 0.5});
        seeds.push_back({-0x1p999, 0x1p999}), seeds.push_back({0x1p999, -0x1p999});
    }
    const double inf = std::numeric_limits<double>::infinity();
    if (round % 3 == 0) seeds.push_back({std::nan(""), 1}), seeds.push_back({2, inf}), seeds.push_back({-inf, inf});
    // The walks alone, and with their budget spent after a few steps (the rest by the scan).
    const std::vector<std::uint32_t> found = sweepcircle::constrained_detail::locate_seeds(
        sweepcircle::AdaptiveKernel{}, r.vertices, r.triangles, r.halfedges, seeds);
    const std::vector<std::uint32_t> cut_short = sweepcircle::constrained_detail::locate_seeds(
        sweepcircle::AdaptiveKernel{}, r.vertices, r.triangles, r.halfedges, seeds, 7 * (round % 5));
    ASSERT_EQ(found.size(), seeds.size());
    EXPECT_EQ(cut_short, found) << "round " << round;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      std::uint32_t expected = ConstrainedTriangulation::none;
      const bool finite = std::isfinite(seeds[i].x) && std::isfinite(seeds[i].y);
      for (std::uint32_t t = 0; finite && t < r.triangle_count() && expected == ConstrainedTriangulation::none; ++t) {
        const Point2 &a = r.vertices[r.triangles[3 * t]], &b = r.vertices[r.triangles[3 * t + 1]],
                     &c = r.vertices[r.triangles[3 * t + 2]];
        if (sweepcircle::orient2d(a, b, seeds[i]) != sweepcircle::Sign::negative &&
            sweepcircle::orient2d(b, c, seeds[i]) != sweepcircle::Sign::negative &&
            sweepcircle::orient2d(c, a, seeds[i]) != sweepcircle::Sign::negative)
          expected = t;
      }
      EXPECT_EQ(found[i], expected) << "round " << round << ", seed " << i << " (" << seeds[i].x << ", " << seeds[i].y << ")";
    }
  }
  EXPECT_GE(constrained_rounds, 5);  // the split meshes were built, not all refused
}

TEST(Constrained, VerifierCatchesAMissingSegment) {
  const std::vector<Point2> p = {{0, 0}, {1, -0.2}, {2, 0}, {1, 0.2}};
  ConstrainedTriangulation r = sweepcircle::triangulate_constrained(p.data(), p.size(), nullptr, 0);
  const std::vector<Segment> s = {{0, 2}};
  const auto v = sweepcircle::verify_constrained(r, s.data(), s.size());
  EXPECT_EQ(v.count(sweepcircle::ConstrainedViolationKind::segment_not_covered), 1u) << v.summary();
  // Marking the Delaunay diagonal as segment 0 is a mark on the wrong line.
  for (std::uint32_t e = 0; e < r.halfedges.size(); ++e)
    if (r.halfedges[e] != ConstrainedTriangulation::none) r.segment_of[e] = 0;
  const auto w = sweepcircle::verify_constrained(r, s.data(), s.size());
  EXPECT_GE(w.count(sweepcircle::ConstrainedViolationKind::bad_segment_mark), 1u) << w.summary();
}

// A star whose spokes are not Delaunay edges (a centre joined to every point of a ring whose
// radius alternates: the spokes to the outer points pass between inner ones) was quadratic:
// each spoke's insertion rotated around the centre, whose fan holds every spoke inserted
// before it (80 000 points: 12 s). Work counts, not times: the orientation tests beyond
// triangulate()'s own stay a constant per spoke as the star grows fourfold.
TEST(Constrained, StarOfNonDelaunaySpokesCostsAConstantPerSpoke) {
  double per_spoke[2] = {0, 0};
  const std::size_t sizes[2] = {2000, 8000};
  for (int i = 0; i < 2; ++i) {
    const std::size_t n = sizes[i];
    std::vector<Point2> p = {{0, 0}};
    std::vector<Segment> s;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = 6.283185307179586 * double(k) / double(n), r = 1 + 0.3 * double(k % 2);
      p.push_back({r * std::cos(a), r * std::sin(a)});
      s.push_back({0, static_cast<std::uint32_t>(k + 1)});
    }
    sweepcircle::Counting<sweepcircle::AdaptiveKernel> plain, constrained;
    (void)sweepcircle::triangulate(p.data(), p.size(), sweepcircle::Options{}, plain);
    const ConstrainedTriangulation r =
        sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), ConstrainedOptions{}, constrained);
    const auto report = sweepcircle::verify_constrained(r, s.data(), s.size());
    ASSERT_TRUE(report.ok()) << report.summary();
    for (std::uint32_t k = 0; k < n; ++k) ASSERT_TRUE(has_edge(r, 0, k + 1, k)) << "spoke " << k;
    const double extra = double(constrained.counts()[sweepcircle::Predicate::orient2d]) -
                         double(plain.counts()[sweepcircle::Predicate::orient2d]);
    per_spoke[i] = extra / double(n);
  }
  EXPECT_LT(per_spoke[0], 40.0);
  EXPECT_LT(per_spoke[1], 40.0);
  EXPECT_LT(per_spoke[1], 1.5 * per_spoke[0] + 4) << per_spoke[0] << " -> " << per_spoke[1];
}

}  // namespace
