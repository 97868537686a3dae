// SPDX-License-Identifier: MIT
// The exact verifier: accepts valid triangulations (hand-made and CGAL-made) and rejects each
// kind of corruption with the right ViolationKind.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include <sweepcircle/exact_number.h>
#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include "cgal_delaunay.h"
#include "sanitizer_scale.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Triangulation;
using sweepcircle::ViolationKind;
using sweepcircle::VerifyReport;
namespace ps = sweepcircle::point_sets;

constexpr std::uint32_t none = Triangulation::none;

struct Mesh {
  std::vector<Point2> points;
  std::vector<std::uint32_t> triangles;
  std::vector<std::uint32_t> halfedges;
};

// The pairing of half-edges, written independently of the verifier (an ordered map).
std::vector<std::uint32_t> pair_halfedges(const std::vector<std::uint32_t>& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edges;
  for (std::uint32_t e = 0; e < triangles.size(); ++e)
    edges[{triangles[e], triangles[Triangulation::next(e)]}] = e;
  std::vector<std::uint32_t> halfedges(triangles.size(), none);
  for (std::uint32_t e = 0; e < triangles.size(); ++e) {
    const auto it = edges.find({triangles[Triangulation::next(e)], triangles[e]});
    if (it != edges.end()) halfedges[e] = it->second;
  }
  return halfedges;
}

Mesh cgal_mesh(std::vector<Point2> points) {
  Mesh m;
  m.triangles = sweepcircle_test::cgal_delaunay(points);
  m.points = std::move(points);
  m.halfedges = pair_halfedges(m.triangles);
  return m;
}

VerifyReport check(const Mesh& m, bool with_halfedges = true) {
  return sweepcircle::verify(m.points.data(), m.points.size(), m.triangles.data(), m.triangles.size() / 3,
                             with_halfedges ? m.halfedges.data() : nullptr);
}

bool has(const VerifyReport& r, ViolationKind k) { return r.count(k) > 0; }

// Only the given kinds were reported.
::testing::AssertionResult only(const VerifyReport& r, std::vector<ViolationKind> kinds) {
  for (std::size_t k = 0; k < r.counts.size(); ++k) {
    const auto kind = static_cast<ViolationKind>(k);
    const bool expected = std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
    if (expected != (r.counts[k] > 0))
      return ::testing::AssertionFailure() << (expected ? "missing " : "unexpected ") << sweepcircle::violation_name(kind)
                                           << "\n" << r.summary();
  }
  return ::testing::AssertionSuccess();
}

// An interior edge (both sides present) whose flip gives two counter-clockwise triangles.
std::uint32_t flippable_edge(const Mesh& m) {
  for (std::uint32_t e = 0; e < m.halfedges.size(); ++e) {
    const std::uint32_t t = m.halfedges[e];
    if (t == none) continue;
    const Point2 &a = m.points[m.triangles[e]], &b = m.points[m.triangles[Triangulation::next(e)]];
    const Point2 &c = m.points[m.triangles[Triangulation::prev(e)]], &d = m.points[m.triangles[Triangulation::prev(t)]];
    if (sweepcircle::orient2d(c, a, d) == sweepcircle::Sign::positive &&
        sweepcircle::orient2d(d, b, c) == sweepcircle::Sign::positive &&
        sweepcircle::incircle(a, b, c, d) == sweepcircle::Sign::negative)
      return e;
  }
  return none;
}

// Replaces the two triangles of interior edge e (a, b, c) and (b, a, d) by (c, a, d) and
// (d, b, c), and re-pairs the half-edges.
void flip(Mesh& m, std::uint32_t e) {
  const std::uint32_t t = m.halfedges[e];
  const std::uint32_t a = m.triangles[e], b = m.triangles[Triangulation::next(e)];
  const std::uint32_t c = m.triangles[Triangulation::prev(e)], d = m.triangles[Triangulation::prev(t)];
  const std::uint32_t te = e / 3 * 3, tt = t / 3 * 3;
  m.triangles[te] = c, m.triangles[te + 1] = a, m.triangles[te + 2] = d;
  m.triangles[tt] = d, m.triangles[tt + 1] = b, m.triangles[tt + 2] = c;
  m.halfedges = pair_halfedges(m.triangles);
}

std::size_t triangle_with_boundary_edges(const Mesh& m, int count) {
  for (std::size_t t = 0; t < m.triangles.size() / 3; ++t) {
    int b = 0;
    for (int k = 0; k < 3; ++k) b += m.halfedges[3 * t + k] == none;
    if (b == count) return t;
  }
  return none;
}

void remove_triangle(Mesh& m, std::size_t t) {
  m.triangles.erase(m.triangles.begin() + 3 * t, m.triangles.begin() + 3 * t + 3);
  m.halfedges = pair_halfedges(m.triangles);
}

// ---- valid input --------------------------------------------------------------------------

TEST(VerifyAccepts, EmptyAndTinyInputs) {
  EXPECT_TRUE(sweepcircle::verify(nullptr, 0, nullptr, 0).ok());
  const std::vector<Point2> one = {{1, 2}}, two = {{1, 2}, {3, 4}}, same = {{1, 2}, {1, 2}, {1, 2}};
  EXPECT_TRUE(sweepcircle::verify(one.data(), one.size(), nullptr, 0).ok());
  EXPECT_TRUE(sweepcircle::verify(two.data(), two.size(), nullptr, 0).ok());
  EXPECT_TRUE(sweepcircle::verify(same.data(), same.size(), nullptr, 0).ok());
}

TEST(VerifyAccepts, CollinearPointsWithoutTriangles) {
  const std::vector<Point2> line = {{0, 0}, {3, 7}, {-3, -7}, {6, 14}, {3, 7}};
  const VerifyReport r = sweepcircle::verify(line.data(), line.size(), nullptr, 0);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(r.summary(), "ok\n");
}

TEST(VerifyAccepts, HandMadeTriangulations) {
  // One triangle; a square with either diagonal (cocircular: incircle is zero, both are
  // Delaunay); a square with its centre; points on a hull edge.
  Mesh tri{{{0, 0}, {1, 0}, {0, 1}}, {0, 1, 2}, {}};
  Mesh square1{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 1, 2, 0, 2, 3}, {}};
  Mesh square2{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 1, 3, 1, 2, 3}, {}};
  Mesh centre{{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}}, {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}, {}};
  Mesh on_edge{{{0, 0}, {1, 0}, {2, 0}, {1, 5}}, {0, 1, 3, 1, 2, 3}, {}};
  for (Mesh* m : {&tri, &square1, &square2, &centre, &on_edge}) {
    m->halfedges = pair_halfedges(m->triangles);
    EXPECT_TRUE(check(*m).ok()) << check(*m).summary();
    EXPECT_TRUE(check(*m, false).ok()) << check(*m, false).summary();
  }
}

TEST(VerifyAccepts, DuplicatesNeedOnlyOneVertex) {
  Mesh m{{{0, 0}, {1, 0}, {0, 1}, {1, 0}, {0, 0}}, {0, 1, 2}, {}};
  m.halfedges = pair_halfedges(m.triangles);
  EXPECT_TRUE(check(m).ok()) << check(m).summary();
  m.triangles = {4, 3, 2};  // any index of a duplicate group will do
  EXPECT_TRUE(check(m, false).ok()) << check(m, false).summary();
}

struct FamilyCase {
  ps::Family family;
  std::size_t n;
  double tilt, scale, offset;
};

class VerifyAcceptsCgal : public ::testing::TestWithParam<FamilyCase> {};

TEST_P(VerifyAcceptsCgal, Family) {
  const FamilyCase c = GetParam();
  const Mesh m = cgal_mesh(ps::transformed(ps::generate(c.family, c.n, 7, c.tilt), c.scale, c.offset, c.offset));
  const VerifyReport with = check(m), without = check(m, false);
  EXPECT_TRUE(with.ok()) << with.summary();
  EXPECT_TRUE(without.ok()) << without.summary();
}

const std::size_t n_small = sweepcircle_test::scaled(3000);

INSTANTIATE_TEST_SUITE_P(
    Families, VerifyAcceptsCgal,
    ::testing::Values(FamilyCase{ps::Family::uniform, n_small, 0, 1, 0}, FamilyCase{ps::Family::gaussian, n_small, 0, 1, 0},
                      FamilyCase{ps::Family::clusters, n_small, 0, 1, 0}, FamilyCase{ps::Family::grid, n_small, 0, 1, 0},
                      FamilyCase{ps::Family::grid, n_small, 10, 1, 0}, FamilyCase{ps::Family::grid, n_small, 45, 1, 0},
                      FamilyCase{ps::Family::circle, 500, 0, 1, 0}, FamilyCase{ps::Family::cocircular, 972, 0, 1, 0},
                      FamilyCase{ps::Family::boundary, n_small, 0, 1, 0}, FamilyCase{ps::Family::duplicates, n_small, 0, 1, 0},
                      FamilyCase{ps::Family::nearly_collinear, 300, 0, 1, 0},
                      FamilyCase{ps::Family::uniform, n_small, 0, 0x1p-1000, 0},     // products underflow
                      FamilyCase{ps::Family::uniform, n_small, 0, 0x1p-1060, 0},     // subnormal coordinates
                      FamilyCase{ps::Family::uniform, n_small, 0, 1e300, 0},         // products overflow
                      FamilyCase{ps::Family::grid, n_small, 0, 1, 1e15}));           // large offsets

// ---- each corruption, its kind -------------------------------------------------------------

class VerifyRejects : public ::testing::Test {
 protected:
  void SetUp() override {
    m = cgal_mesh(ps::generate(ps::Family::uniform, 300, 3));
    ASSERT_TRUE(check(m).ok()) << check(m).summary();
  }
  Mesh m;
};

TEST_F(VerifyRejects, FlippedOrientation) {
  std::swap(m.triangles[3 * 5 + 1], m.triangles[3 * 5 + 2]);
  const VerifyReport r = check(m, false);
  EXPECT_TRUE(has(r, ViolationKind::clockwise_triangle)) << r.summary();
  EXPECT_EQ(r.count(ViolationKind::clockwise_triangle), 1u);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations[0].kind, ViolationKind::clockwise_triangle);
  EXPECT_EQ(r.violations[0].indices, std::vector<std::size_t>{5});
}

TEST_F(VerifyRejects, DegenerateTriangle) {
  // A zero-area triangle across three collinear points, and one repeating a vertex.
  Mesh flat{{{0, 0}, {1, 0}, {2, 0}, {1, 1}}, {0, 1, 3, 1, 2, 3, 0, 2, 1}, {}};
  VerifyReport r = check(flat, false);
  EXPECT_TRUE(has(r, ViolationKind::degenerate_triangle)) << r.summary();
  m.triangles.insert(m.triangles.end(), {0, 0, 1});
  r = check(m, false);
  EXPECT_TRUE(has(r, ViolationKind::degenerate_triangle)) << r.summary();
}

TEST_F(VerifyRejects, MissingPoint) {
  m.points.push_back({0.5, 0.5});  // inside the hull, in no triangle
  const VerifyReport r = check(m);
  EXPECT_TRUE(only(r, {ViolationKind::missing_vertex}));
  EXPECT_EQ(r.violations[0].indices, std::vector<std::size_t>{m.points.size() - 1});
}

TEST_F(VerifyRejects, PointOutsideTheBoundary) {
  m.points.push_back({5, 5});
  EXPECT_TRUE(only(check(m), {ViolationKind::missing_vertex, ViolationKind::point_outside}));
}

TEST_F(VerifyRejects, OverlappingExtraTriangle) {
  m.triangles.insert(m.triangles.end(), {m.triangles[6], m.triangles[7], m.triangles[8]});  // a copy
  VerifyReport r = check(m, false);
  EXPECT_TRUE(has(r, ViolationKind::edge_overused)) << r.summary();
  // An extra triangle overlapping others without repeating one: the fan of an interior vertex
  // covered again by one big triangle on three of its neighbours.
  m.triangles.resize(m.triangles.size() - 3);
  const std::size_t t = triangle_with_boundary_edges(m, 0);
  const std::uint32_t e = m.halfedges[3 * t];
  m.triangles.insert(m.triangles.end(), {m.triangles[3 * t], m.triangles[Triangulation::prev(e)], m.triangles[3 * t + 1]});
  r = check(m, false);
  EXPECT_TRUE(has(r, ViolationKind::edge_overused)) << r.summary();
}

// "hole: triangle (a, b, c) is missing", naming the removed triangle's vertices counter-clockwise
// (any rotation).
::testing::AssertionResult names_missing_triangle(const VerifyReport& r, ViolationKind kind,
                                                  const std::uint32_t* t) {
  for (const auto& v : r.violations) {
    if (v.kind != kind) continue;
    for (int k = 0; k < 3; ++k) {
      const std::string text = "hole: triangle (" + std::to_string(t[k]) + ", " + std::to_string(t[(k + 1) % 3]) +
                               ", " + std::to_string(t[(k + 2) % 3]) + ") is missing";
      if (v.message.rfind(text, 0) == 0) return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure() << "no hole message for triangle (" << t[0] << ", " << t[1] << ", " << t[2]
                                       << ")\n" << r.summary();
}

TEST_F(VerifyRejects, HoleFromRemovedInteriorTriangle) {
  const std::size_t victim = triangle_with_boundary_edges(m, 0);
  const std::uint32_t removed[3] = {m.triangles[3 * victim], m.triangles[3 * victim + 1], m.triangles[3 * victim + 2]};
  remove_triangle(m, victim);
  EXPECT_TRUE(only(check(m), {ViolationKind::boundary_not_closed}));
  EXPECT_TRUE(only(check(m, false), {ViolationKind::boundary_not_closed}));
  EXPECT_TRUE(names_missing_triangle(check(m), ViolationKind::boundary_not_closed, removed));
}

TEST_F(VerifyRejects, HoleOfTwoAdjacentInteriorTriangles) {
  // Two interior triangles sharing an edge leave a quadrilateral hole, named by its corners.
  const std::size_t t = triangle_with_boundary_edges(m, 0);
  std::size_t u = none;
  for (int k = 0; k < 3 && u == none; ++k) {
    const std::size_t c = m.halfedges[3 * t + k] / 3;
    bool interior = true;
    for (int j = 0; j < 3; ++j) interior &= m.halfedges[3 * c + j] != none;
    if (interior) u = c;
  }
  ASSERT_NE(u, none);
  remove_triangle(m, std::max(t, u));
  remove_triangle(m, std::min(t, u));
  const VerifyReport r = check(m);
  EXPECT_TRUE(only(r, {ViolationKind::boundary_not_closed}));
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations[0].message.rfind("hole: the triangles leave out the polygon of vertices", 0), 0u) << r.summary();
  EXPECT_EQ(r.violations[0].indices.size(), 4u);
}

TEST(VerifyRejectsHoles, MissingHullTriangleIsNamed) {
  // Issue 15.6: the square around a centre vertex 4, triangle (0, 1, 4) removed, was reported as
  // "the boundary turns right at vertex 4".
  const std::vector<Point2> p = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  const std::vector<std::uint32_t> triangles = {1, 2, 4, 2, 3, 4, 3, 0, 4};
  const VerifyReport r = sweepcircle::verify(p.data(), p.size(), triangles.data(), 3);
  const std::uint32_t removed[3] = {0, 1, 4};
  EXPECT_TRUE(names_missing_triangle(r, ViolationKind::boundary_not_convex, removed));
  EXPECT_NE(r.summary().find("hole: triangle (0, 1, 4) is missing, the boundary turns right at vertex 4 (0 -> 4 -> 1)"),
            std::string::npos)
      << r.summary();
}

TEST_F(VerifyRejects, NonConvexBoundaryFromRemovedHullTriangle) {
  // A hull triangle with one hull edge whose third vertex is interior: removing it dents the
  // boundary (a right turn); the count and areas stay consistent.
  std::size_t victim = none;
  for (std::size_t t = 0; t < m.triangles.size() / 3 && victim == none; ++t) {
    for (int k = 0; k < 3; ++k) {
      if (m.halfedges[3 * t + k] != none || m.halfedges[3 * t + (k + 1) % 3] == none || m.halfedges[3 * t + (k + 2) % 3] == none)
        continue;
      const std::uint32_t apex = m.triangles[3 * t + (k + 2) % 3];
      bool apex_on_hull = false;
      for (std::size_t e = 0; e < m.triangles.size(); ++e) apex_on_hull |= m.halfedges[e] == none && m.triangles[e] == apex;
      if (!apex_on_hull) victim = t;
    }
  }
  ASSERT_NE(victim, none);
  const std::uint32_t removed[3] = {m.triangles[3 * victim], m.triangles[3 * victim + 1], m.triangles[3 * victim + 2]};
  remove_triangle(m, victim);
  const VerifyReport r = check(m);
  EXPECT_TRUE(only(r, {ViolationKind::boundary_not_convex}));
  EXPECT_TRUE(names_missing_triangle(r, ViolationKind::boundary_not_convex, removed));
}

TEST_F(VerifyRejects, BrokenHalfedges) {
  const std::uint32_t e = flippable_edge(m), t = m.halfedges[e];
  Mesh swapped = m;  // point two half-edges at the wrong twins
  const std::uint32_t f = m.halfedges[Triangulation::next(e)] == none ? Triangulation::prev(e) : Triangulation::next(e);
  std::swap(swapped.halfedges[e], swapped.halfedges[f]);
  EXPECT_TRUE(only(check(swapped), {ViolationKind::halfedge_mismatch}));
  Mesh asymmetric = m;
  asymmetric.halfedges[e] = none;
  EXPECT_TRUE(only(check(asymmetric), {ViolationKind::halfedge_mismatch}));
  Mesh out_of_range = m;
  out_of_range.halfedges[t] = static_cast<std::uint32_t>(m.halfedges.size() + 7);
  const VerifyReport r = check(out_of_range);
  EXPECT_TRUE(only(r, {ViolationKind::halfedge_mismatch}));
  EXPECT_EQ(r.violations[0].indices, std::vector<std::size_t>{t});
  Mesh hull_paired = m;  // two hull half-edges claimed as twins
  std::vector<std::uint32_t> hull;
  for (std::uint32_t h = 0; h < m.halfedges.size(); ++h)
    if (m.halfedges[h] == none) hull.push_back(h);
  hull_paired.halfedges[hull[0]] = hull[1];
  hull_paired.halfedges[hull[1]] = hull[0];
  EXPECT_TRUE(only(check(hull_paired), {ViolationKind::halfedge_mismatch}));
}

TEST_F(VerifyRejects, NonDelaunayEdgeFromOneFlip) {
  const std::uint32_t e = flippable_edge(m);
  ASSERT_NE(e, none);
  flip(m, e);
  const VerifyReport r = check(m);
  EXPECT_TRUE(only(r, {ViolationKind::not_delaunay}));
  EXPECT_EQ(r.count(ViolationKind::not_delaunay), 1u);
}

TEST_F(VerifyRejects, OutOfRangeIndex) {
  m.triangles[4] = static_cast<std::uint32_t>(m.points.size());
  const VerifyReport r = check(m);
  EXPECT_TRUE(has(r, ViolationKind::bad_index)) << r.summary();
  EXPECT_EQ(r.violations[0].indices, std::vector<std::size_t>{1});
}

TEST_F(VerifyRejects, DuplicateCoordinatesUsedTwice) {
  // Point 0 copied to a new index, and one triangle switched to the copy.
  m.points.push_back(m.points[m.triangles[0]]);
  m.triangles[0] = static_cast<std::uint32_t>(m.points.size() - 1);
  EXPECT_TRUE(has(check(m, false), ViolationKind::duplicate_vertex)) << check(m, false).summary();
}

TEST_F(VerifyRejects, NonFinitePoint) {
  m.points.push_back({std::numeric_limits<double>::quiet_NaN(), 0});
  m.points.push_back({0, std::numeric_limits<double>::infinity()});
  const VerifyReport r = check(m);
  EXPECT_TRUE(only(r, {ViolationKind::non_finite_point}));
  EXPECT_EQ(r.count(ViolationKind::non_finite_point), 2u);
}

TEST_F(VerifyRejects, WrongTriangleCountFromADoubleCover) {
  // Two copies of the whole triangulation, the second on new indices at the same coordinates:
  // each copy is a valid cover, but together they overlap.
  Mesh twice = m;
  const auto n = static_cast<std::uint32_t>(m.points.size());
  twice.points.insert(twice.points.end(), m.points.begin(), m.points.end());
  for (std::uint32_t v : m.triangles) twice.triangles.push_back(v + n);
  const VerifyReport r = check(twice, false);
  EXPECT_TRUE(has(r, ViolationKind::duplicate_vertex)) << r.summary();
  EXPECT_TRUE(has(r, ViolationKind::boundary_not_closed)) << r.summary();
}

TEST(VerifyRejectsCollinear, TrianglesOnCollinearInput) {
  const std::vector<Point2> line = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  const std::vector<std::uint32_t> triangles = {0, 1, 2, 1, 3, 2};
  const VerifyReport r = sweepcircle::verify(line.data(), line.size(), triangles.data(), 2);
  EXPECT_TRUE(has(r, ViolationKind::degenerate_triangle)) << r.summary();
  EXPECT_EQ(r.count(ViolationKind::degenerate_triangle), 2u);
}

TEST(VerifyRejectsCollinear, NoTrianglesOnNonCollinearInput) {
  const std::vector<Point2> p = {{0, 0}, {1, 1}, {2, 2}, {3, 3.0000000000000004}};
  const VerifyReport r = sweepcircle::verify(p.data(), p.size(), nullptr, 0);
  EXPECT_TRUE(only(r, {ViolationKind::not_collinear}));
}

TEST(VerifyReport, CapsDetailsButCountsAll) {
  Mesh m = cgal_mesh(ps::generate(ps::Family::uniform, 200, 5));
  for (std::size_t t = 0; t < m.triangles.size() / 3; ++t) std::swap(m.triangles[3 * t], m.triangles[3 * t + 1]);
  const VerifyReport r = check(m, false);
  const std::size_t T = m.triangles.size() / 3;
  EXPECT_EQ(r.count(ViolationKind::clockwise_triangle), T);
  EXPECT_EQ(static_cast<std::size_t>(std::count_if(r.violations.begin(), r.violations.end(), [](const auto& v) {
              return v.kind == ViolationKind::clockwise_triangle;
            })),
            VerifyReport::max_reported);
  EXPECT_NE(r.summary().find("clockwise_triangle: ... and " + std::to_string(T - VerifyReport::max_reported) + " more"),
            std::string::npos)
      << r.summary();
  EXPECT_STREQ(sweepcircle::violation_name(ViolationKind::not_delaunay), "not_delaunay");
}

// ---- the Triangulation overload: hull and vertex_of ----------------------------------------

Triangulation as_triangulation(const Mesh& m) {
  Triangulation t;
  t.triangles = m.triangles;
  t.halfedges = m.halfedges;
  // CGAL keeps one index per duplicate group; renumber to the smallest, as triangulate() does.
  std::map<std::pair<double, double>, std::uint32_t> first;
  for (std::uint32_t i = 0; i < m.points.size(); ++i) first.emplace(std::make_pair(m.points[i].x, m.points[i].y), i);
  for (std::uint32_t i = 0; i < m.points.size(); ++i) t.vertex_of.push_back(first[{m.points[i].x, m.points[i].y}]);
  for (std::uint32_t& v : t.triangles) v = t.vertex_of[v];
  std::map<std::uint32_t, std::uint32_t> hull_next;
  for (std::uint32_t e = 0; e < t.halfedges.size(); ++e)
    if (t.halfedges[e] == none) hull_next[t.triangles[e]] = t.triangles[Triangulation::next(e)];
  std::uint32_t v = hull_next.begin()->first;
  do {
    t.hull.push_back(v);
    v = hull_next[v];
  } while (v != t.hull.front());
  return t;
}

TEST(VerifyTriangulation, HullAndVertexOf) {
  Mesh m = cgal_mesh(ps::generate(ps::Family::duplicates, 400, 2));
  Triangulation t = as_triangulation(m);
  EXPECT_TRUE(sweepcircle::verify(m.points.data(), m.points.size(), t).ok());
  std::rotate(t.hull.begin(), t.hull.begin() + 2, t.hull.end());
  EXPECT_TRUE(sweepcircle::verify(m.points.data(), m.points.size(), t).ok());

  Triangulation reversed = t;
  std::reverse(reversed.hull.begin(), reversed.hull.end());
  EXPECT_TRUE(only(sweepcircle::verify(m.points.data(), m.points.size(), reversed), {ViolationKind::hull_mismatch}));
  Triangulation short_hull = t;
  short_hull.hull.pop_back();
  EXPECT_TRUE(only(sweepcircle::verify(m.points.data(), m.points.size(), short_hull), {ViolationKind::hull_mismatch}));

  std::size_t dup = 0;  // an index that is a duplicate of a smaller one
  while (t.vertex_of[dup] == dup) ++dup;
  Triangulation self = t;
  self.vertex_of[dup] = static_cast<std::uint32_t>(dup);
  EXPECT_TRUE(only(sweepcircle::verify(m.points.data(), m.points.size(), self), {ViolationKind::vertex_of_mismatch}));
  Triangulation uses_duplicate = t;
  *std::find(uses_duplicate.triangles.begin(), uses_duplicate.triangles.end(), t.vertex_of[dup]) =
      static_cast<std::uint32_t>(dup);
  EXPECT_TRUE(has(sweepcircle::verify(m.points.data(), m.points.size(), uses_duplicate), ViolationKind::vertex_of_mismatch));

  Triangulation no_halfedges = t;
  no_halfedges.halfedges.clear();
  EXPECT_TRUE(only(sweepcircle::verify(m.points.data(), m.points.size(), no_halfedges), {ViolationKind::halfedge_mismatch}));
}

TEST(VerifyTriangulation, CollinearHullInLexicographicOrder) {
  // Issue 13.5: triangulation.h documents the lexicographic order; the reverse is refused.
  const std::vector<Point2> p = {{2, 4}, {0, 0}, {1, 2}, {2, 4}, {-1, -2}};
  Triangulation t;
  t.vertex_of = {0, 1, 2, 0, 4};
  t.hull = {4, 1, 2, 0};
  EXPECT_TRUE(sweepcircle::verify(p.data(), p.size(), t).ok()) << sweepcircle::verify(p.data(), p.size(), t).summary();
  std::reverse(t.hull.begin(), t.hull.end());
  const VerifyReport reversed = sweepcircle::verify(p.data(), p.size(), t);
  EXPECT_TRUE(only(reversed, {ViolationKind::hull_mismatch}));
  EXPECT_NE(reversed.summary().find("lexicographic (x, then y) order: it is that order reversed"), std::string::npos)
      << reversed.summary();
  // A vertical line: lexicographic means by y.
  const std::vector<Point2> v = {{3, 1}, {3, -5}, {3, 0}};
  Triangulation u;
  u.vertex_of = {0, 1, 2};
  u.hull = {1, 2, 0};
  EXPECT_TRUE(sweepcircle::verify(v.data(), v.size(), u).ok());
  u.hull = {0, 2, 1};
  EXPECT_TRUE(only(sweepcircle::verify(v.data(), v.size(), u), {ViolationKind::hull_mismatch}));
  // What triangulate() gives passes.
  const Triangulation mine = sweepcircle::triangulate(p.data(), p.size());
  EXPECT_TRUE(sweepcircle::verify(p.data(), p.size(), mine).ok()) << sweepcircle::verify(p.data(), p.size(), mine).summary();
  t.hull = {4, 2, 1, 0};
  EXPECT_TRUE(only(sweepcircle::verify(p.data(), p.size(), t), {ViolationKind::hull_mismatch}));
  t.hull = {4, 1, 2, 3};  // 3 is a duplicate of 0
  EXPECT_TRUE(only(sweepcircle::verify(p.data(), p.size(), t), {ViolationKind::hull_mismatch}));
}

// ---- index width --------------------------------------------------------------------------

// Issue 16.5: n >= 2^32 used to be truncated to 32-bit indices. The size is fake: the verifier
// must refuse it before reading a point or allocating per point.
TEST(VerifyIndexWidth, RefusesMoreThan32BitIndicesWithoutReadingThePoints) {
  const std::vector<Point2> p = {{0, 0}, {1, 0}, {0, 1}};
  const std::vector<std::uint32_t> triangles = {0, 1, 2};
  for (const std::size_t n : {std::size_t(1) << 32, (std::size_t(1) << 32) + 7, std::numeric_limits<std::size_t>::max()}) {
    for (const std::size_t T : {std::size_t(1), std::size_t(0)}) {
      const VerifyReport r = sweepcircle::verify(p.data(), n, T ? triangles.data() : nullptr, T);
      EXPECT_TRUE(only(r, {ViolationKind::bad_index}));
      EXPECT_EQ(r.count(ViolationKind::bad_index), 1u);
      EXPECT_NE(r.summary().find("n = " + std::to_string(n) + " points: 32-bit triangle indices name at most 4294967295"),
                std::string::npos)
          << r.summary();
    }
    Triangulation t;
    t.triangles = triangles;
    t.halfedges = {none, none, none};
    t.hull = {0, 1, 2};
    t.vertex_of = {0, 1, 2};
    EXPECT_TRUE(only(sweepcircle::verify(p.data(), n, t), {ViolationKind::bad_index}));
  }
  // The limit is the largest n whose indices are all uint32_t values other than none.
  EXPECT_TRUE(sweepcircle::verify(p.data(), p.size(), triangles.data(), 1).ok());
  EXPECT_EQ(sweepcircle::verify_detail::max_points, std::size_t(0xffffffffu));
}

// ---- the exact area sum against an exact rational oracle ----------------------------------

TEST(VerifyExactSum, AgreesWithRationalArithmetic) {
  using Q = sweepcircle::DefaultExactRational;
  const double values[] = {0x1p-1074, -0x1p-1074, 0x1.fffffffffffffp1023, -0x1.fffffffffffffp1023, 1, -1, 0.1, 3,
                           1e-300, 1e300, 0x1.0000000000001p0, -0x1p-1022, 7e-320, 0};
  std::uint64_t state = 12345;
  const auto pick = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return values[(state >> 33) % (sizeof values / sizeof values[0])];
  };
  for (int round = 0; round < 300; ++round) {
    sweepcircle::verify_detail::ExactProductSum sum;
    Q exact = 0;
    const int terms = 1 + round % 9;
    for (int k = 0; k < terms; ++k) {
      const double a = pick(), b = pick();
      const bool negate = (state >> 20) & 1;
      sum.add_product(a, b, negate);
      const Q p = sweepcircle::detail::exact_rational<Q>(a) * sweepcircle::detail::exact_rational<Q>(b);
      exact += negate ? Q(-p) : p;
    }
    ASSERT_EQ(sum.sign(), exact.sign()) << "round " << round;
  }
  sweepcircle::verify_detail::ExactProductSum cancel;
  cancel.add_product(0x1p-1074, 0x1p-1074, false);
  cancel.add_product(0x1.fffffffffffffp1023, 0x1.fffffffffffffp1023, false);
  cancel.add_product(0x1.fffffffffffffp1023, 0x1.fffffffffffffp1023, true);
  EXPECT_EQ(cancel.sign(), 1);
  cancel.add_product(0x1p-1074, -0x1p-1074, false);
  EXPECT_EQ(cancel.sign(), 0);
  cancel.add_product(0.1, 0.1, true);
  EXPECT_EQ(cancel.sign(), -1);
}

// ---- each layer alone: the corruption it catches, the layers before it passing ------------

namespace vd = sweepcircle::verify_detail;

enum Layer { points_layer, indices_layer, orientation_layer, pairing_layer, boundary_layer, convexity_layer,
             area_layer, delaunay_layer, layer_count };
const char* const layer_names[layer_count] = {"points", "indices", "orientation", "pairing",
                                              "boundary", "convexity", "area", "Delaunay"};

// Runs the layers in order, each into its own report (the pairing derived from the triangles,
// compared with m.halfedges when with_halfedges).
std::array<VerifyReport, layer_count> layer_reports(const Mesh& m, bool with_halfedges = true) {
  std::array<VerifyReport, layer_count> r;
  const vd::Input in{m.points.data(), m.points.size(), m.triangles.data(), m.triangles.size() / 3};
  vd::State st;
  const auto run = [&](Layer layer, auto&& check) {
    vd::Collector out(r[layer]);
    check(out);
  };
  run(points_layer, [&](vd::Collector& out) { vd::check_points(in, out, st); });
  run(indices_layer, [&](vd::Collector& out) { vd::check_indices(in, out, st); });
  run(orientation_layer, [&](vd::Collector& out) { vd::check_orientation(in, out, st); });
  run(pairing_layer, [&](vd::Collector& out) { vd::derive_pairing(in, out, st, with_halfedges ? m.halfedges.data() : nullptr); });
  run(boundary_layer, [&](vd::Collector& out) { vd::check_boundary(in, out, st); });
  run(convexity_layer, [&](vd::Collector& out) { vd::check_convexity(in, out, st, true); });
  run(area_layer, [&](vd::Collector& out) { vd::check_area(in, out, st); });
  run(delaunay_layer, [&](vd::Collector& out) { vd::check_delaunay(in, out, st); });
  return r;
}

// `layer` reports `kind`, and the layers before it report nothing but the kinds in `earlier`.
::testing::AssertionResult caught_by(const std::array<VerifyReport, layer_count>& r, Layer layer, ViolationKind kind,
                                     std::vector<ViolationKind> earlier = {}) {
  for (int l = 0; l < layer; ++l) {
    for (const auto& v : r[l].violations) {
      if (std::find(earlier.begin(), earlier.end(), v.kind) == earlier.end())
        return ::testing::AssertionFailure() << "the " << layer_names[l] << " layer already reports "
                                             << sweepcircle::violation_name(v.kind) << ": " << v.message;
    }
  }
  if (r[layer].count(kind) == 0)
    return ::testing::AssertionFailure() << "the " << layer_names[layer] << " layer misses "
                                         << sweepcircle::violation_name(kind) << "\n" << r[layer].summary();
  return ::testing::AssertionSuccess();
}

class VerifyLayers : public VerifyRejects {};

TEST_F(VerifyLayers, ValidMeshPassesEveryLayer) {
  const auto r = layer_reports(m);
  for (int l = 0; l < layer_count; ++l) EXPECT_TRUE(r[l].ok()) << layer_names[l] << ": " << r[l].summary();
  const vd::Input in{m.points.data(), m.points.size(), m.triangles.data(), m.triangles.size() / 3};
  EXPECT_TRUE(vd::given_pairing_is_consistent(in, m.halfedges.data()));
}

TEST(VerifyLayersPoints, EqualPointsGroupAtTheirFirstIndexByHashOrBySort) {
  // -0 and +0 are one coordinate; NaN is never equal; repeats anywhere in the input.
  std::vector<Point2> p = ps::generate(ps::Family::duplicates, 400, 7);
  p.push_back({0.5, -0.0});  // (the family's points are integers)
  p.push_back({0.5, 0.0});
  p.push_back({std::numeric_limits<double>::quiet_NaN(), 1});
  p.push_back({std::numeric_limits<double>::quiet_NaN(), 1});
  std::vector<std::uint32_t> expected(p.size());
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    expected[i] = i;
    for (std::uint32_t j = 0; j < i; ++j) {
      if (p[j] == p[i]) {
        expected[i] = j;
        break;
      }
    }
  }
  EXPECT_EQ(vd::first_of_equal_points(p.data(), p.size(), 8 * p.size()), expected);
  EXPECT_EQ(vd::first_of_equal_points(p.data(), p.size(), 0), expected);  // the sort decides at the first collision
  EXPECT_EQ(expected[p.size() - 3], p.size() - 4);  // the two zeros are one point
  Mesh nan = cgal_mesh(ps::generate(ps::Family::uniform, 50, 1));
  nan.points.push_back({std::numeric_limits<double>::infinity(), 0});
  EXPECT_TRUE(caught_by(layer_reports(nan), points_layer, ViolationKind::non_finite_point));
}

TEST_F(VerifyLayers, IndicesCatchBadIndexRepeatedVertexMissingAndDuplicatedPoints) {
  Mesh bad = m;
  bad.triangles[4] = static_cast<std::uint32_t>(m.points.size());
  EXPECT_TRUE(caught_by(layer_reports(bad, false), indices_layer, ViolationKind::bad_index));
  Mesh repeated = m;
  repeated.triangles[4] = repeated.triangles[3];
  EXPECT_TRUE(caught_by(layer_reports(repeated, false), indices_layer, ViolationKind::degenerate_triangle));
  Mesh missing = m;
  missing.points.push_back({0.5, 0.5});
  EXPECT_TRUE(caught_by(layer_reports(missing), indices_layer, ViolationKind::missing_vertex));
  Mesh twice = m;
  twice.points.push_back(m.points[m.triangles[0]]);
  twice.triangles[0] = static_cast<std::uint32_t>(twice.points.size() - 1);
  EXPECT_TRUE(caught_by(layer_reports(twice, false), indices_layer, ViolationKind::duplicate_vertex));
}

TEST_F(VerifyLayers, OrientationCatchesClockwiseAndFlatTriangles) {
  Mesh flipped = m;
  std::swap(flipped.triangles[3 * 5 + 1], flipped.triangles[3 * 5 + 2]);
  EXPECT_TRUE(caught_by(layer_reports(flipped, false), orientation_layer, ViolationKind::clockwise_triangle));
  const Mesh flat{{{0, 0}, {1, 0}, {2, 0}, {1, 1}}, {0, 1, 3, 1, 2, 3, 0, 2, 1}, {}};
  EXPECT_TRUE(caught_by(layer_reports(flat, false), orientation_layer, ViolationKind::degenerate_triangle));
}

TEST_F(VerifyLayers, PairingCatchesOverusedEdgesAndWrongHalfedges) {
  Mesh copy = m;
  copy.triangles.insert(copy.triangles.end(), {m.triangles[6], m.triangles[7], m.triangles[8]});
  EXPECT_TRUE(caught_by(layer_reports(copy, false), pairing_layer, ViolationKind::edge_overused));
  Mesh swapped = m;
  const std::uint32_t e = flippable_edge(m);
  const std::uint32_t f = m.halfedges[Triangulation::next(e)] == none ? Triangulation::prev(e) : Triangulation::next(e);
  std::swap(swapped.halfedges[e], swapped.halfedges[f]);
  EXPECT_TRUE(caught_by(layer_reports(swapped), pairing_layer, ViolationKind::halfedge_mismatch));
  const vd::Input in{swapped.points.data(), swapped.points.size(), swapped.triangles.data(), swapped.triangles.size() / 3};
  EXPECT_FALSE(vd::given_pairing_is_consistent(in, swapped.halfedges.data()));
  Mesh unpaired = m;  // consistent (symmetric, reversed), but not the triangles' pairing
  const std::uint32_t t = unpaired.halfedges[e];
  unpaired.halfedges[e] = unpaired.halfedges[t] = none;
  EXPECT_TRUE(vd::given_pairing_is_consistent(in, unpaired.halfedges.data()));
  EXPECT_TRUE(caught_by(layer_reports(unpaired), pairing_layer, ViolationKind::halfedge_mismatch));
  EXPECT_TRUE(only(check(unpaired), {ViolationKind::halfedge_mismatch}));  // the quick way hands over to the diagnosis
}

TEST_F(VerifyLayers, BoundaryCatchesHoles) {
  remove_triangle(m, triangle_with_boundary_edges(m, 0));
  EXPECT_TRUE(caught_by(layer_reports(m), boundary_layer, ViolationKind::boundary_not_closed));
}

TEST_F(VerifyLayers, ConvexityCatchesDentsCountsAndOutsidePoints) {
  const std::vector<Point2> p = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  const Mesh dented{p, {1, 2, 4, 2, 3, 4, 3, 0, 4}, pair_halfedges({1, 2, 4, 2, 3, 4, 3, 0, 4})};
  EXPECT_TRUE(caught_by(layer_reports(dented), convexity_layer, ViolationKind::boundary_not_convex));
  Mesh outside = m;
  outside.points.push_back({5, 5});
  EXPECT_TRUE(caught_by(layer_reports(outside), convexity_layer, ViolationKind::point_outside,
                        {ViolationKind::missing_vertex}));
  // The count alone: the layer given one triangle fewer than the cycle and vertices need.
  const vd::Input in{m.points.data(), m.points.size(), m.triangles.data(), m.triangles.size() / 3};
  vd::State st;
  VerifyReport r;
  vd::Collector out(r);
  vd::check_points(in, out, st);
  vd::check_indices(in, out, st);
  vd::check_orientation(in, out, st);
  vd::derive_pairing(in, out, st, m.halfedges.data());
  vd::check_boundary(in, out, st);
  ASSERT_TRUE(r.ok()) << r.summary();
  vd::check_convexity({in.points, in.n, in.tri, in.triangle_count - 1}, out, st, true);
  EXPECT_TRUE(only(r, {ViolationKind::wrong_triangle_count}));
}

TEST_F(VerifyLayers, AreaCatchesTrianglesCoveredTwice) {
  Mesh copy = m;
  copy.triangles.insert(copy.triangles.end(), {m.triangles[6], m.triangles[7], m.triangles[8]});
  EXPECT_TRUE(caught_by(layer_reports(copy, false), area_layer, ViolationKind::area_mismatch,
                        {ViolationKind::edge_overused, ViolationKind::wrong_triangle_count}));
}

TEST_F(VerifyLayers, DelaunayCatchesAFlippedEdge) {
  const std::uint32_t e = flippable_edge(m);
  ASSERT_NE(e, none);
  flip(m, e);
  EXPECT_TRUE(caught_by(layer_reports(m), delaunay_layer, ViolationKind::not_delaunay));
}

// ---- arbitrary arrays: never a crash; any single change to a valid result is caught --------

RC_GTEST_PROP(VerifyProperty, ArbitraryArraysNeverCrash, ()) {
  const auto coords = *rc::gen::container<std::vector<std::pair<int, int>>>(
      rc::gen::pair(rc::gen::inRange(0, 6), rc::gen::inRange(0, 6)));
  std::vector<Point2> p;
  for (const auto& [x, y] : coords) p.push_back({double(x), double(y)});
  const auto n = static_cast<std::uint32_t>(p.size());
  const auto triangles = *rc::gen::container<std::vector<std::uint32_t>>(rc::gen::inRange<std::uint32_t>(0, n + 2));
  const std::size_t T = triangles.size() / 3;
  std::vector<std::uint32_t> halfedges = *rc::gen::container<std::vector<std::uint32_t>>(
      3 * T, rc::gen::oneOf(rc::gen::just(none), rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(3 * T + 2))));
  const VerifyReport a = sweepcircle::verify(p.data(), p.size(), triangles.data(), T, halfedges.data());
  const VerifyReport b = sweepcircle::verify(p.data(), p.size(), triangles.data(), T);
  RC_ASSERT(a.summary().size() > 0);
  RC_ASSERT(b.summary().size() > 0);
  Triangulation t;  // arbitrary sizes too
  t.triangles = triangles;
  t.triangles.resize(triangles.size() + *rc::gen::inRange(0, 3), 0);
  t.halfedges = *rc::gen::container<std::vector<std::uint32_t>>(rc::gen::inRange<std::uint32_t>(0, n + 2));
  t.hull = *rc::gen::container<std::vector<std::uint32_t>>(rc::gen::inRange<std::uint32_t>(0, n + 2));
  t.vertex_of = *rc::gen::container<std::vector<std::uint32_t>>(rc::gen::inRange<std::uint32_t>(0, n + 2));
  RC_ASSERT(sweepcircle::verify(p.data(), p.size(), t).summary().size() > 0);
}

RC_GTEST_PROP(VerifyProperty, AnyChangedIndexIsCaught, ()) {
  static const Mesh m = cgal_mesh(ps::generate(ps::Family::grid, 100, 4, 30));
  Mesh c = m;
  const std::size_t e = *rc::gen::inRange<std::size_t>(0, m.triangles.size());
  const auto v = *rc::gen::distinctFrom(rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(m.points.size() + 1)),
                                        m.triangles[e]);
  c.triangles[e] = v;
  RC_ASSERT(!check(c, false).ok());
  RC_ASSERT(!check(c, true).ok());
}

RC_GTEST_PROP(VerifyProperty, AnyChangedHalfedgeIsCaught, ()) {
  static const Mesh m = cgal_mesh(ps::generate(ps::Family::uniform, 100, 4));
  Mesh c = m;
  const std::size_t e = *rc::gen::inRange<std::size_t>(0, m.halfedges.size());
  c.halfedges[e] = *rc::gen::distinctFrom(
      rc::gen::oneOf(rc::gen::just(none), rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(m.halfedges.size() + 1))),
      m.halfedges[e]);
  RC_ASSERT(only(check(c), {ViolationKind::halfedge_mismatch}));
}

// The quick way (a consistent pairing given) accepts exactly what the diagnosis accepts: any
// single changed index, removed or repeated triangle, with the halfedges re-paired to match.
RC_GTEST_PROP(VerifyProperty, QuickWayAcceptsOnlyWhatTheDiagnosisAccepts, ()) {
  static const Mesh m = cgal_mesh(ps::generate(ps::Family::grid, 100, 4, 30));
  Mesh c = m;
  const std::size_t T = m.triangles.size() / 3;
  const std::size_t t = *rc::gen::inRange<std::size_t>(0, T);
  switch (*rc::gen::inRange(0, 3)) {
    case 0:
      c.triangles[3 * t + *rc::gen::inRange(0, 3)] = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(m.points.size()));
      break;
    case 1: c.triangles.erase(c.triangles.begin() + 3 * t, c.triangles.begin() + 3 * t + 3); break;
    default: c.triangles.insert(c.triangles.end(), {m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]});
  }
  c.halfedges = pair_halfedges(c.triangles);
  const VerifyReport quick = check(c, true), diagnosis = check(c, false);
  RC_ASSERT(quick.ok() == diagnosis.ok());
  RC_ASSERT(!quick.ok() || c.triangles == m.triangles);
}

// ---- a larger input (its cost beside triangulate(): bench/verify) --------------------------

TEST(VerifyLarge, CgalTriangulationPassesBothWays) {
  const Mesh m = cgal_mesh(ps::generate(ps::Family::uniform, sweepcircle_test::scaled(50000), 11));
  EXPECT_TRUE(check(m).ok()) << check(m).summary();
  EXPECT_TRUE(check(m, false).ok()) << check(m, false).summary();
}

}  // namespace
