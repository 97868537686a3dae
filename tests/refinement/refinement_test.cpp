// SPDX-License-Identifier: MIT
// refine(): every result is a valid CDT (verify_constrained), meets the angle and area bounds
// except the triangles it reports (check_quality), and conforms to every input segment; it
// terminates on squares, plates with holes, tiny input angles, fans, long thin domains and
// inputs scaled near 1e300 and 1e-300; -Y keeps the boundary; regions' areas; the budget.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <sweepcircle/pslg_sets.h>

#include "constrained_support.h"
#include "refinement_support.h"

namespace {

using sweepcircle::ConstrainedOptions;
using sweepcircle::DomainRule;
using sweepcircle::Point2;
using sweepcircle::RefineOptions;
using sweepcircle::Segment;
using sweepcircle::UnfixableReason;
using namespace sweepcircle_test;

#define EXPECT_REFINED(out)                        \
  do {                                             \
    EXPECT_EQ((out).verify, "") << (out).verify;   \
    EXPECT_EQ((out).quality, "") << (out).quality; \
    EXPECT_EQ((out).conform, "") << (out).conform; \
  } while (0)

ConstrainedOptions exterior_removed(std::vector<Point2> holes = {}) {
  ConstrainedOptions o;
  o.domain = DomainRule::remove_exterior;
  o.holes = std::move(holes);
  return o;
}

RefineOptions quality(double angle, double area = 0, std::size_t budget = 200000) {
  RefineOptions q;
  q.min_angle_degrees = angle;
  q.max_area = area;
  q.max_steiner = budget;
  return q;
}

struct Pslg {
  std::vector<Point2> points;
  std::vector<Segment> segments;
  std::vector<Point2> holes;
};

Pslg square(double side = 1) {
  Pslg g;
  add_loop(g.points, g.segments, {{0, 0}, {side, 0}, {side, side}, {0, side}});
  return g;
}

Pslg plate_with_holes(double scale = 1) {
  Pslg g;
  add_loop(g.points, g.segments, {{0, 0}, {10 * scale, 0}, {10 * scale, 6 * scale}, {0, 6 * scale}});
  const std::vector<Point2> centres = {{2.5 * scale, 3 * scale}, {6 * scale, 2 * scale}, {7.5 * scale, 4.2 * scale}};
  for (const Point2& c : centres) {
    add_loop(g.points, g.segments, circle(c.x, c.y, 1.1 * scale, 24));
    g.holes.push_back(c);
  }
  return g;
}

TEST(Refine, SquareMeetsAngleAndAreaWithNothingReported) {
  const Pslg g = square();
  for (const double angle : {20.0, 30.0, 33.0}) {
    const Refined out = refine_checked(g.points, g.segments, exterior_removed(), quality(angle, 0.01));
    EXPECT_REFINED(out);
    EXPECT_TRUE(out.stats.reported.empty()) << angle;
    EXPECT_FALSE(out.stats.budget_reached);
    EXPECT_GE(out.stats.min_angle, angle);
    EXPECT_LE(out.stats.max_area, 0.01);
    EXPECT_GT(out.stats.steiner_on_segments, 0u);
    EXPECT_GT(out.stats.steiner_interior, 0u);
  }
}

TEST(Refine, AxisParallelSplitPointsLieExactlyOnTheSegments) {
  const Pslg g = square(3);  // 3/2, 3/4, ... are exact: every split point is on its segment
  const Refined out = refine_checked(g.points, g.segments, exterior_removed(), quality(30, 0.05));
  EXPECT_REFINED(out);
  for (std::size_t e = 0; e < out.mesh.triangles.size(); ++e) {
    if (out.mesh.halfedges[e] != sweepcircle::ConstrainedTriangulation::none) continue;
    const Point2& v = out.mesh.vertices[out.mesh.triangles[e]];
    EXPECT_TRUE(v.x == 0 || v.x == 3 || v.y == 0 || v.y == 3) << v.x << " " << v.y;
  }
}

TEST(Refine, ConvexHullDomainStaysATriangulationOfTheHull) {
  std::vector<Point2> p = {{0, 0}, {4, 0}, {4, 1}, {0, 1}, {1, 0.5}, {3, 0.25}};
  const std::vector<Segment> s = {{4, 5}};
  const Refined out = refine_checked(p, s, ConstrainedOptions{}, quality(28, 0.05));
  EXPECT_REFINED(out);
  EXPECT_GT(out.stats.steiner_points(), 0u);
}

TEST(Refine, PlateWithHolesAt20And30Degrees) {
  const Pslg g = plate_with_holes();
  for (const double angle : {20.0, 30.0}) {
    const auto start = std::chrono::steady_clock::now();
    const Refined out = refine_checked(g.points, g.segments, exterior_removed(g.holes), quality(angle, 0.05));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    EXPECT_REFINED(out);
    EXPECT_EQ(out.segments_in_domain, g.segments.size());
    EXPECT_TRUE(out.stats.reported.empty());
    EXPECT_GE(out.stats.min_angle, angle);
    std::printf("plate at %.0f deg, area 0.05: %zu triangles, %zu Steiner (%zu on segments), %.1f ms\n%s", angle,
                out.mesh.triangle_count(), out.stats.steiner_points(), out.stats.steiner_on_segments, ms,
                out.stats.summary().c_str());
  }
}

// Angle bounds alone make meshes of Triangle's size. The reference counts are Triangle 1.6's
// (`triangle -pq<angle>`) on the same domain, written by `sweepcircle generate --dist plate -n
// 4000` (50 holes, interior points; measured 2026-12-19, tools/README.md). With diametral circles
// and a first-in first-out queue, -q33 made 93,000-109,000 triangles here, 4 times Triangle's.
TEST(Refine, AngleBoundsAloneGiveMeshesOfTrianglesSize) {
  const auto g = sweepcircle::point_sets::generate_pslg(sweepcircle::point_sets::PslgFamily::plate, 4000, 1);
  std::vector<Segment> segments;
  for (const auto& [a, b] : g.segments) segments.push_back({a, b});
  const std::pair<double, std::size_t> triangle_counts[] = {{20, 10257}, {30, 19276}, {33, 25005}};
  for (const auto& [angle, triangle_count] : triangle_counts) {
    const Refined out = refine_checked(g.points, segments, exterior_removed(g.holes), quality(angle, 0, 1000000));
    EXPECT_REFINED(out);
    EXPECT_GE(out.stats.min_angle, angle);
    EXPECT_LE(double(out.mesh.triangle_count()), 1.05 * double(triangle_count)) << angle << " degrees";
    EXPECT_GE(double(out.mesh.triangle_count()), 0.9 * double(triangle_count)) << angle << " degrees";
  }
}

TEST(Refine, TwoSegmentsAtOneDegreeTerminateAndReportTheAngle) {
  Pslg g = square(10);
  const std::uint32_t o = static_cast<std::uint32_t>(g.points.size());
  const double t = 3.141592653589793 / 180;
  g.points.push_back({1, 1});
  g.points.push_back({1 + 8 * std::cos(0.3), 1 + 8 * std::sin(0.3)});
  g.points.push_back({1 + 8 * std::cos(0.3 + t), 1 + 8 * std::sin(0.3 + t)});
  g.segments.push_back({o, o + 1});
  g.segments.push_back({o, o + 2});
  for (const double angle : {20.0, 30.0}) {
    const Refined out = refine_checked(g.points, g.segments, exterior_removed(), quality(angle));
    EXPECT_REFINED(out);
    EXPECT_FALSE(out.stats.budget_reached) << angle;
    ASSERT_FALSE(out.stats.reported.empty());
    for (const auto& r : out.stats.reported) EXPECT_EQ(r.reason, UnfixableReason::small_input_angle);
    // Only triangles at the 1-degree vertex, or between two shells around it, miss the bound.
    for (const auto& r : out.stats.reported) {
      bool at_apex = false;
      std::size_t added = 0;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = out.mesh.triangles[3 * r.triangle + k];
        at_apex |= v == o;
        added += v >= g.points.size();
      }
      EXPECT_TRUE(at_apex || added >= 2) << "triangle " << r.triangle;
    }
  }
}

TEST(Refine, FanOfSegmentsFromOneVertexTerminates) {
  Pslg g = square(10);
  const std::uint32_t o = static_cast<std::uint32_t>(g.points.size());
  g.points.push_back({0.5, 0.5});
  double a = 0.05;
  for (int k = 0; k < 12; ++k, a += 0.02 + 0.01 * k) {
    g.points.push_back({0.5 + 9 * std::cos(a), 0.5 + 9 * std::sin(a)});
    g.segments.push_back({o, o + 1 + std::uint32_t(k)});
  }
  const Refined out = refine_checked(g.points, g.segments, exterior_removed(), quality(25, 0.5));
  EXPECT_REFINED(out);
  EXPECT_FALSE(out.stats.budget_reached);
  for (const auto& r : out.stats.reported) EXPECT_EQ(r.reason, UnfixableReason::small_input_angle);
}

TEST(Refine, LongThinDomains) {
  for (const double length : {100.0, 1e4}) {
    Pslg g;
    add_loop(g.points, g.segments, {{0, 0}, {length, 0}, {length, 1}, {0, 1}});
    const Refined out = refine_checked(g.points, g.segments, exterior_removed(), quality(30));
    EXPECT_REFINED(out);
    EXPECT_TRUE(out.stats.reported.empty()) << length;
    EXPECT_GE(out.stats.min_angle, 30);
    EXPECT_GT(out.mesh.triangle_count(), std::size_t(length));  // the width sets the size
  }
}

TEST(Refine, ScaledNearOverflowAndUnderflowBehaveAsAtUnitScale) {
  const Refined unit = refine_checked(plate_with_holes().points, plate_with_holes().segments,
                                      exterior_removed(plate_with_holes().holes), quality(25));
  EXPECT_REFINED(unit);
  for (const double scale : {1e300, 1e-300, 1e290}) {
    const Pslg g = plate_with_holes(scale);
    const Refined out = refine_checked(g.points, g.segments, exterior_removed(g.holes), quality(25));
    EXPECT_REFINED(out);
    EXPECT_TRUE(out.stats.reported.empty()) << scale;
    EXPECT_FALSE(out.stats.budget_reached);
    for (const Point2& v : out.mesh.vertices) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
    // Same algorithm, the same shape: the counts are close to the unit-scale ones.
    EXPECT_NEAR(double(out.stats.steiner_points()), double(unit.stats.steiner_points()),
                0.2 * double(unit.stats.steiner_points()) + 10)
        << scale;
  }
}

TEST(Refine, ProtectedBoundaryGetsNoSteinerPoints) {
  Pslg g = plate_with_holes();
  RefineOptions q = quality(25, 0.05);
  q.protect_boundary = true;
  const Refined out = refine_checked(g.points, g.segments, exterior_removed(g.holes), q);
  EXPECT_EQ(out.verify, "") << out.verify;
  EXPECT_EQ(out.quality, "") << out.quality;
  EXPECT_EQ(out.stats.steiner_on_segments, 0u);
  EXPECT_GT(out.stats.steiner_interior, 0u);
  for (std::size_t e = 0; e < out.mesh.triangles.size(); ++e) {
    if (out.mesh.halfedges[e] == sweepcircle::ConstrainedTriangulation::none) {
      EXPECT_LT(out.mesh.triangles[e], g.points.size());
    }
  }
}

TEST(Refine, RegionSeedsBoundTheirAreas) {
  Pslg g;
  add_loop(g.points, g.segments, {{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  g.points.push_back({1, 0});
  g.points.push_back({1, 1});
  g.segments.push_back({4, 5});
  ConstrainedOptions domain = exterior_removed();
  domain.regions = {{{0.5, 0.5}, 1, 0.001}, {{1.5, 0.5}, 2, 0.1}};
  const Refined out = refine_checked(g.points, g.segments, domain, quality(20));
  EXPECT_REFINED(out);
  std::size_t left = 0, right = 0;
  for (std::size_t t = 0; t < out.mesh.triangle_count(); ++t) (out.mesh.region[t] == 0 ? left : right)++;
  EXPECT_GT(left, 10 * right);  // 100 times smaller triangles on the left
}

TEST(Refine, BudgetStopsAndReportsTheRest) {
  const Pslg g = plate_with_holes();
  const Refined out = refine_checked(g.points, g.segments, exterior_removed(g.holes), quality(30, 0.001, 50));
  EXPECT_REFINED(out);
  EXPECT_TRUE(out.stats.budget_reached);
  EXPECT_LE(out.stats.steiner_points(), 50u);
  ASSERT_FALSE(out.stats.reported.empty());
  for (const auto& r : out.stats.reported)
    EXPECT_TRUE(r.reason == UnfixableReason::budget_reached || r.reason == UnfixableReason::small_input_angle);
}

TEST(Refine, PointAHairOffASegmentTerminates) {
  // Found by the property below: point 2 is 0.02 off segment 0-1 (length 117), with segments
  // 0-2 and 2-1: a sliver region with 0.02-degree input angles.
  const std::vector<Point2> p = {{0.0676076, 12.7782}, {83.0982, 94.8711}, {59.2301, 71.2915}, {93.342, 6.65987}};
  const std::vector<Segment> s = {{0, 1}, {0, 2}, {2, 1}, {0, 3}, {3, 1}};
  ConstrainedOptions domain;
  domain.domain = DomainRule::even_odd;
  const Refined out = refine_checked(p, s, domain, quality(29, 0, 1000000));
  EXPECT_REFINED(out);
  EXPECT_FALSE(out.stats.budget_reached);
  for (const auto& r : out.stats.reported) EXPECT_EQ(r.reason, UnfixableReason::small_input_angle);
}

TEST(Refine, SliverWhoseRoundedCrossProductVanishes) {
  // Found by fuzz/refine.cpp: coordinates from 2^1003 down to subnormals; a triangle exactly
  // counter-clockwise but so thin that the cross product of its scaled edge vectors rounds to
  // zero: the circumcentre divided by zero (a UBSan float-divide-by-zero), now the off-centre.
  const double big = std::ldexp(1.0, 1003), half = std::ldexp(1.0, -511);
  const double s895 = -std::ldexp(1.0 + 0x7e * std::ldexp(1.0, -52), -895);
  const double s703 = -std::ldexp(1.0 + 0x7e * std::ldexp(1.0, -52), -703);
  const std::vector<Point2> p = {{0, 0}, {big, 0}, {big, -(1 + 0x008 * std::ldexp(1.0, -12)) * half},
                                 {0x7e * std::ldexp(1.0, -1074), -half}, {s895, s895}, {s703, s895},
                                 {s703, s703}, {s895, s703}};
  const std::vector<Segment> s = {{6, 0}, {1, 1}, {2, 2}, {3, 3}, {0, 4}, {5, 5}, {6, 6}, {7, 7}};
  RefineOptions q = quality(24, 0, 400);
  q.protect_boundary = true;
  const Refined out = refine_checked(p, s, ConstrainedOptions{}, q);
  EXPECT_REFINED(out);
  for (const Point2& v : out.mesh.vertices) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
}

TEST(Refine, BoundarySplitsNeverGrowTheDomainOverAHoleSeed) {
  // Found by fuzz/refine.cpp: a nearly vertical segment at subnormal x (7-5) bounds a hole whose
  // seed lies 1,667 subnormal units from it. Its split points snapped to x of point 7 (the frame,
  // scaled by y ~ 1e301, underflowed x), so a bent piece passed beyond the seed and the seed
  // ended inside a kept triangle. Now split points keep each coordinate's own precision and a
  // boundary segment is split only on its line or on the kept side.
  const std::vector<Point2> p = {{0, 0},
                                 {0x1.030000b7e1f00p-1017, 0x1.49d1700000000p-977},
                                 {0x1.8000000006020p+1001, 0x1.4000000000000p+1002},
                                 {0x1.8000000000000p+1001, 0x1.400000000001dp+1002},
                                 {0x1.4000000000000p+1002, 0x1.d000000000000p-1022},
                                 {0x0.07e9400000000p-1022, 0x0.07e9400000000p-1022},
                                 {0x0.07e8800000000p-1022, 0x1.07e9400000000p-1007},
                                 {0x0.0602002e49d17p-1022, 0x1.8040707060605p+1001}};
  const std::vector<Segment> s = {{4, 6}, {0, 1}, {7, 5}, {4, 2}};
  ConstrainedOptions domain;
  domain.crossings = sweepcircle::CrossingPolicy::split;  // 4-6 crosses 7-5
  domain.holes = {{0x0.07465564c345cp-1022, 0x1.002af5a040403p+1000}};
  domain.regions = {{{0x1.aaaaaaaaaaaabp+1000, 0x0.9aaaaaaaaaaabp-1022}, 3, 0}, {{0, 0}, 2, 0}, {{0, 0}, 1, 0}};
  const Refined out = refine_checked(p, s, domain, quality(20, 0, 200));
  EXPECT_REFINED(out);
}

TEST(Refine, HullSplitsDoNotGrowOverAHoleSeedOutsideTheHull) {
  // Found by fuzz/refine.cpp: a hole seed two ulps above the hull's top edge does nothing (it
  // lies outside every triangle), but a split point of that hull edge just outside it (allowed:
  // the hull stays convex) brought the seed strictly inside a kept triangle.
  const std::vector<Point2> p = {
      {0x1.0000000000001p+1, 0x1p+1}, {0x1.0000000000002p+1, 0x1.0000000000001p+1},
      {0x1.0000000000007p+0, 0x1.0000000000007p+1}, {0x1.0000000000007p+1, 0x1.0000000000007p+1},
      {0x1.0000000000007p+1, 0x1.8000000000007p+1}, {0x1.0000000000007p+1, 0x1p+1},
      {0x1.8000000000007p+2, 0x1.0000000000007p+1}, {0x1.8p+2, 0x1.8p+2},
      {0x1.ffffffffffffbp+0, 0x1.0000000000007p+1}, {0x1p+1, 0x1.0000000000001p+1}, {0x1p+1, 0x1p+1}};
  ConstrainedOptions domain;
  domain.holes = {{0x1.aaaaaaaaaaab6p+0, 0x1.0000000000002p+1}};
  domain.regions = {{{0x1.555555555555fp+0, 0x1.0000000000007p+1}, 1, 0x1.611a7b9611a81p-2}};
  RefineOptions q = quality(1, 0x1.611a7b9611a81p-2, 200);
  q.off_centres = false;
  const Refined out = refine_checked(p, {}, domain, q);
  EXPECT_REFINED(out);
}

TEST(Refine, SplitsOfAPieceBetweenCrossingPointsKeepAHoleSeedOnItEaten) {
  // Found by fuzz/refine.cpp (fuzz/crashers/refine/crash-479fcd29...; reduced from 25 points
  // and 36 segments): segment 0-2 is split at rounded crossing points, and the hole seed (4/3,
  // 4/3) rounded lies exactly on the piece between two of them, a hair off the input line
  // 2x + y = 4; the piece bounds the kept domain, the seed eats the other side. A split point
  // beyond the piece but short of the input line (allowed: the domain never reaches past the
  // input line) brought the seed strictly inside a kept triangle. Now such a point must not grow
  // over a hole seed.
  const std::vector<Point2> p = {{2, 0}, {0, 2}, {0, 4}, {0, 8}, {3, 6}, {3, 5},
                                 {5, 0}, {0, 0}, {0, 0}, {3, 3}, {8, 6}, {1, 0}};
  const std::vector<Segment> s = {{1, 5}, {3, 8}, {0, 7}, {0, 2}, {11, 4}, {0, 1}, {11, 3}, {6, 2}, {6, 0}};
  ConstrainedOptions domain;
  domain.domain = sweepcircle::DomainRule::even_odd;
  domain.crossings = sweepcircle::CrossingPolicy::split;
  domain.holes = {{4.0 / 3, 4.0 / 3}};
  const Refined out = refine_checked(p, s, domain, quality(22, 64.0 / 6, 200));
  EXPECT_REFINED(out);
}

TEST(Refine, NoBoundsAddNothing) {
  const Pslg g = plate_with_holes();
  const Refined out = refine_checked(g.points, g.segments, exterior_removed(g.holes), quality(0));
  EXPECT_REFINED(out);
  EXPECT_EQ(out.stats.steiner_points(), 0u);
}

// Random points in a box with random non-crossing segments, the whole hull as domain.
RC_GTEST_PROP(RefineProperty, ValidBoundedAndConforming, (std::uint64_t seed)) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(0, 100);
  const std::size_t n = 4 + rng() % 40;
  std::vector<Point2> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back({coord(rng), coord(rng)});
  const std::vector<Segment> s = random_noncrossing(p, rng() % 20, rng);
  ConstrainedOptions domain;
  if (rng() % 2) domain.domain = DomainRule::even_odd;
  // A point a hair off a segment between its ends' other segments (random inputs have them)
  // makes a sliver region that needs ~40k points at 29 degrees: termination is asserted on the
  // named inputs above; here the budget only bounds the time, and is respected.
  const std::size_t budget = 50000;
  const Refined out = refine_checked(p, s, domain, quality(20 + double(rng() % 12), 0, budget));
  RC_ASSERT(out.verify == "");
  RC_ASSERT(out.quality == "");
  RC_ASSERT(out.conform == "");
  RC_ASSERT(out.stats.steiner_points() <= budget);
  RC_CLASSIFY(out.stats.budget_reached, "budget reached");
}

// Encroachment (diametral circle and lens) against rationals, on every scale: the integer path
// after the filter must give the sign the rational evaluation gives (an independent oracle).
TEST(RefineGeometry, EncroachmentIsExactOnEveryScale) {
  using Q = sweepcircle::DefaultExactRational;
  const auto ex = [](double v) { return sweepcircle::detail::exact_rational<Q>(v); };
  const auto dot = [&](const Point2& a, const Point2& b, const Point2& x) {
    return (ex(a.x) - ex(x.x)) * (ex(b.x) - ex(x.x)) + (ex(a.y) - ex(x.y)) * (ex(b.y) - ex(x.y));
  };
  const auto length2 = [&](const Point2& a, const Point2& x) {
    return (ex(a.x) - ex(x.x)) * (ex(a.x) - ex(x.x)) + (ex(a.y) - ex(x.y)) * (ex(a.y) - ex(x.y));
  };
  std::mt19937_64 rng(20261220);
  const auto coordinate = [&](int e) {  // a small integer, or a random mantissa, times 2^e
    const double m = rng() % 2 ? double(int(rng() % 17) - 8) : std::ldexp(double(rng() >> 11), -53);
    return std::ldexp(m, e);
  };
  std::size_t zero = 0, inside = 0;
  for (int i = 0; i < 20000; ++i) {
    // One exponent for the triple (integer configurations: exactly on the circle often) or one
    // per coordinate (from subnormal to near overflow).
    const int common = int(rng() % 2000) - 1074;
    const auto e = [&] { return i % 2 ? common : int(rng() % 2000) - 1074; };
    Point2 a{coordinate(e()), coordinate(e())}, b{coordinate(e()), coordinate(e())};
    Point2 x{coordinate(e()), coordinate(e())};
    if (i % 4 == 0) {  // x exactly on the diametral circle (a Pythagorean triple), any scale
      const int triples[3][3] = {{5, 3, 4}, {13, 5, 12}, {25, 7, 24}};
      const int* t = triples[rng() % 3];
      const double sx = rng() % 2 ? 1 : -1, sy = rng() % 2 ? 1 : -1;
      a = {std::ldexp(-t[0], common), 0};
      b = {std::ldexp(t[0], common), 0};
      x = {std::ldexp(sx * t[1], common), std::ldexp(sy * t[2], common)};
      if (rng() % 2) std::swap(x.x, x.y), std::swap(a.x, a.y), std::swap(b.x, b.y);
    }
    const Q d = dot(a, b, x);
    zero += d == 0;
    inside += d < 0;
    ASSERT_EQ(sweepcircle::refinement_detail::encroaches(a, b, x), d < 0)
        << std::hexfloat << a.x << " " << a.y << " " << b.x << " " << b.y << " " << x.x << " " << x.y;
    for (const double theta : {20.0, 30.0, 33.0}) {
      const double lens = sweepcircle::refinement_detail::lens_constant(theta);
      const bool expected = d < 0 && d * d >= ex(lens) * length2(a, x) * length2(b, x);
      ASSERT_EQ(sweepcircle::refinement_detail::encroaches_lens(a, b, x, lens), expected)
          << theta << std::hexfloat << " " << a.x << " " << a.y << " " << b.x << " " << b.y << " " << x.x << " " << x.y;
    }
  }
  EXPECT_GT(zero, 1000u);   // on the circle: the filter cannot decide
  EXPECT_GT(inside, 1000u);
}

}  // namespace
