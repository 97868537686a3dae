// SPDX-License-Identifier: MIT
// The C API (<sweepcircle/sweepcircle.h>): status codes and messages for bad input, empty and
// collinear input, and that what it hands out is exactly the C++ triangulation, verified.
#include <sweepcircle/sweepcircle.h>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

namespace {

using sweepcircle::Point2;
namespace ps = sweepcircle::point_sets;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<double> flat(const std::vector<Point2>& points) {
  std::vector<double> xy;
  for (const Point2& p : points) {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  return xy;
}

// RAII for the tests only, so a failing ASSERT does not leak (ASan would report it).
struct CTriangulation {
  sweepcircle_triangulation t{};
  ~CTriangulation() { sweepcircle_triangulation_free(&t); }
  std::vector<std::uint32_t> triangles() const { return copy(t.triangles, 3 * t.num_triangles); }
  std::vector<std::uint32_t> halfedges() const { return copy(t.halfedges, 3 * t.num_triangles); }
  std::vector<std::uint32_t> hull() const { return copy(t.hull, t.num_hull); }
  std::vector<std::uint32_t> vertex_of() const { return copy(t.vertex_of, t.num_points); }
  static std::vector<std::uint32_t> copy(const std::uint32_t* p, std::size_t n) {
    return n == 0 ? std::vector<std::uint32_t>{} : std::vector<std::uint32_t>(p, p + n);
  }
};

// After a failure (or a free) nothing is held; an empty success may still own storage.
void expect_empty(const sweepcircle_triangulation& t, bool owns_nothing = true) {
  EXPECT_EQ(t.num_points, 0u);
  EXPECT_EQ(t.num_triangles, 0u);
  EXPECT_EQ(t.num_hull, 0u);
  EXPECT_EQ(t.triangles, nullptr);
  EXPECT_EQ(t.halfedges, nullptr);
  EXPECT_EQ(t.hull, nullptr);
  EXPECT_EQ(t.vertex_of, nullptr);
  if (owns_nothing) {
    EXPECT_EQ(t.internal_, nullptr);
  }
}

// The C API's arrays are the C++ triangulate()'s, element for element, and both verify.
void expect_same_as_cpp(const std::vector<Point2>& points) {
  const std::vector<double> xy = flat(points);
  CTriangulation c;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), points.size(), nullptr, &c.t, &err), SWEEPCIRCLE_OK)
      << err.message;
  const sweepcircle::Triangulation cpp = sweepcircle::triangulate(points.data(), points.size());
  EXPECT_EQ(c.t.num_points, points.size());
  EXPECT_EQ(c.t.num_triangles, cpp.triangle_count());
  EXPECT_EQ(c.triangles(), cpp.triangles);
  EXPECT_EQ(c.halfedges(), cpp.halfedges);
  EXPECT_EQ(c.hull(), cpp.hull);
  EXPECT_EQ(c.vertex_of(), cpp.vertex_of);
  EXPECT_EQ(sweepcircle_verify_triangulation(xy.data(), points.size(), &c.t, &err), SWEEPCIRCLE_OK)
      << err.message;
  EXPECT_EQ(sweepcircle_verify(xy.data(), points.size(), c.t.triangles, c.t.num_triangles,
                               c.t.halfedges, &err),
            SWEEPCIRCLE_OK)
      << err.message;
}

TEST(CApi, NonFiniteCoordinateIsReportedWithItsIndex) {
  const std::vector<Point2> base = ps::generate(ps::Family::uniform, 50, 7);
  for (std::size_t bad_index : {std::size_t{0}, std::size_t{17}, std::size_t{49}}) {
    for (double bad_value : {nan, inf, -inf}) {
      for (int coordinate = 0; coordinate < 2; ++coordinate) {
        std::vector<double> xy = flat(base);
        xy[2 * bad_index + coordinate] = bad_value;
        if (bad_index == 17) xy[2 * 30] = nan;  // a later bad point: the first one is named
        sweepcircle_triangulation t;
        sweepcircle_error err;
        const int status = sweepcircle_triangulate(xy.data(), base.size(), nullptr, &t, &err);
        EXPECT_EQ(status, SWEEPCIRCLE_NON_FINITE_INPUT) << bad_index << " " << bad_value;
        EXPECT_EQ(err.status, status);
        EXPECT_EQ(err.index, bad_index);
        EXPECT_NE(std::strstr(err.message, ("point " + std::to_string(bad_index)).c_str()), nullptr)
            << err.message;
        expect_empty(t);
        sweepcircle_triangulation_free(&t);
      }
    }
  }
}

TEST(CApi, VerifierReportsNonFiniteInputToo) {
  const double xy[] = {0, 0, 1, 0, 0, nan};
  const std::uint32_t triangles[] = {0, 1, 2};
  sweepcircle_error err;
  EXPECT_EQ(sweepcircle_verify(xy, 3, triangles, 1, nullptr, &err), SWEEPCIRCLE_NON_FINITE_INPUT);
  EXPECT_EQ(err.index, 2u);
}

TEST(CApi, EmptyInputGivesAnEmptyTriangulation) {
  CTriangulation c;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate(nullptr, 0, nullptr, &c.t, &err), SWEEPCIRCLE_OK)
      << err.message;
  expect_empty(c.t, false);
  EXPECT_EQ(err.status, SWEEPCIRCLE_OK);
  EXPECT_STREQ(err.message, "");
  EXPECT_EQ(sweepcircle_verify_triangulation(nullptr, 0, &c.t, &err), SWEEPCIRCLE_OK)
      << err.message;
  EXPECT_EQ(sweepcircle_verify(nullptr, 0, nullptr, 0, nullptr, &err), SWEEPCIRCLE_OK)
      << err.message;
}

TEST(CApi, OneAndTwoPointsGiveNoTriangles) {
  for (std::size_t n : {1u, 2u}) {
    const double xy[] = {3, 4, -1, 2};
    CTriangulation c;
    sweepcircle_error err;
    ASSERT_EQ(sweepcircle_triangulate(xy, n, nullptr, &c.t, &err), SWEEPCIRCLE_OK) << err.message;
    EXPECT_EQ(c.t.num_points, n);
    EXPECT_EQ(c.t.num_triangles, 0u);
    EXPECT_EQ(c.t.num_hull, n);
    EXPECT_EQ(c.vertex_of().size(), n);
  }
}

TEST(CApi, CollinearInputGivesNoTrianglesAndTheLineInOrder) {
  const std::vector<Point2> points = ps::generate(ps::Family::collinear, 40, 3);
  const std::vector<double> xy = flat(points);
  CTriangulation c;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), points.size(), nullptr, &c.t, &err), SWEEPCIRCLE_OK)
      << err.message;
  EXPECT_EQ(c.t.num_triangles, 0u);
  EXPECT_EQ(c.t.triangles, nullptr);
  std::set<std::pair<double, double>> distinct;
  for (const Point2& p : points) distinct.insert({p.x, p.y});
  ASSERT_EQ(c.t.num_hull, distinct.size());
  // Along the line (3i, 7i) x is monotone; either direction is "in order".
  const std::vector<std::uint32_t> hull = c.hull();
  const bool increasing = points[hull[0]].x < points[hull[1]].x;
  for (std::size_t j = 1; j < hull.size(); ++j) {
    EXPECT_EQ(points[hull[j - 1]].x < points[hull[j]].x, increasing) << j;
    EXPECT_NE(points[hull[j - 1]].x, points[hull[j]].x) << j;
  }
  EXPECT_EQ(sweepcircle_verify_triangulation(xy.data(), points.size(), &c.t, &err), SWEEPCIRCLE_OK)
      << err.message;
}

TEST(CApi, SquareWithCentreIsTriangulatedAndVerified) {
  const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5};
  CTriangulation c;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate(xy, 5, nullptr, &c.t, &err), SWEEPCIRCLE_OK) << err.message;
  EXPECT_EQ(c.t.num_triangles, 4u);
  EXPECT_EQ(c.t.num_hull, 4u);
  std::size_t hull_edges = 0;
  for (std::uint32_t h : c.halfedges()) hull_edges += h == SWEEPCIRCLE_NONE;
  EXPECT_EQ(hull_edges, 4u);
  for (std::uint32_t v : c.triangles()) EXPECT_LT(v, 5u);
  // Every triangle uses the centre.
  for (std::size_t i = 0; i < 4; ++i) {
    const std::vector<std::uint32_t> tri = c.triangles();
    EXPECT_TRUE(tri[3 * i] == 4 || tri[3 * i + 1] == 4 || tri[3 * i + 2] == 4) << i;
  }
  EXPECT_EQ(sweepcircle_verify_triangulation(xy, 5, &c.t, &err), SWEEPCIRCLE_OK) << err.message;
}

TEST(CApi, MatchesTheCppTriangulationOnEveryFamily) {
  for (const auto& [family, name] : ps::family_names()) {
    SCOPED_TRACE(name);
    expect_same_as_cpp(ps::generate(family, 300, 11));
  }
}

TEST(CApi, DuplicatesMapToTheSmallestIndex) {
  const double xy[] = {0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1, 1};
  CTriangulation c;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate(xy, 6, nullptr, &c.t, &err), SWEEPCIRCLE_OK) << err.message;
  EXPECT_EQ(c.vertex_of(), (std::vector<std::uint32_t>{0, 1, 2, 1, 0, 5}));
  EXPECT_EQ(c.t.num_triangles, 2u);
}

TEST(CApi, EveryOptionGivesTheSameCanonicalTriangulation) {
  const std::vector<double> xy = flat(ps::generate(ps::Family::grid, 400, 5));
  const std::size_t n = xy.size() / 2;
  CTriangulation reference;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), n, nullptr, &reference.t, nullptr), SWEEPCIRCLE_OK);
  sweepcircle_options options;
  sweepcircle_options_default(&options);
  EXPECT_EQ(options.basin, SWEEPCIRCLE_BASIN_RATIO);
  EXPECT_EQ(options.hash_k, 0.0);
  EXPECT_EQ(options.canonical, 1);
  for (int basin : {SWEEPCIRCLE_BASIN_NONE, SWEEPCIRCLE_BASIN_ANGLE, SWEEPCIRCLE_BASIN_RATIO}) {
    for (double hash_k : {0.0, 1.0, 50.0}) {
      options.basin = basin;
      options.hash_k = hash_k;
      CTriangulation c;
      sweepcircle_error err;
      ASSERT_EQ(sweepcircle_triangulate(xy.data(), n, &options, &c.t, &err), SWEEPCIRCLE_OK)
          << err.message;
      std::multiset<std::vector<std::uint32_t>> a, b;  // same triangles, in any order/rotation
      for (const auto* tri : {&c, &reference}) {
        const std::vector<std::uint32_t> v = tri->triangles();
        for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
          std::vector<std::uint32_t> t{v[i], v[i + 1], v[i + 2]};
          std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
          (tri == &c ? a : b).insert(t);
        }
      }
      EXPECT_EQ(a, b) << "basin " << basin << " hash_k " << hash_k;
    }
  }
}

TEST(CApi, InvalidArgumentsAreRefused) {
  const double xy[] = {0, 0, 1, 0, 0, 1};
  sweepcircle_triangulation t;
  sweepcircle_error err;
  EXPECT_EQ(sweepcircle_triangulate(xy, 3, nullptr, nullptr, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_EQ(err.status, SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_GT(std::strlen(err.message), 0u);
  EXPECT_EQ(sweepcircle_triangulate(nullptr, 3, nullptr, &t, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  expect_empty(t);
  // NULL error is allowed everywhere.
  EXPECT_EQ(sweepcircle_triangulate(nullptr, 3, nullptr, &t, nullptr),
            SWEEPCIRCLE_INVALID_ARGUMENT);

  sweepcircle_options options;
  sweepcircle_options_default(&options);
  options.basin = 7;
  EXPECT_EQ(sweepcircle_triangulate(xy, 3, &options, &t, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_NE(std::strstr(err.message, "basin"), nullptr) << err.message;
  for (double k : {-1.0, nan, inf}) {
    sweepcircle_options_default(&options);
    options.hash_k = k;
    EXPECT_EQ(sweepcircle_triangulate(xy, 3, &options, &t, &err), SWEEPCIRCLE_INVALID_ARGUMENT)
        << k;
  }
  expect_empty(t);

  EXPECT_EQ(sweepcircle_verify(xy, 3, nullptr, 1, nullptr, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_EQ(sweepcircle_verify(nullptr, 3, nullptr, 0, nullptr, &err),
            SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_EQ(sweepcircle_verify_triangulation(xy, 3, nullptr, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  CTriangulation c;
  ASSERT_EQ(sweepcircle_triangulate(xy, 3, nullptr, &c.t, &err), SWEEPCIRCLE_OK);
  EXPECT_EQ(sweepcircle_verify_triangulation(xy, 2, &c.t, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
}

TEST(CApi, TooManyPointsIsRefusedBeforeReadingThem) {
  const double xy[] = {0, 0, 1, 0, 0, 1};  // far shorter than n: must not be read
  sweepcircle_triangulation t;
  sweepcircle_error err;
  const std::size_t size_max = std::numeric_limits<std::size_t>::max();
  for (std::size_t n : {std::size_t{715827883}, std::size_t{0xffffffffu}, size_max / 2, size_max}) {
    EXPECT_EQ(sweepcircle_triangulate(xy, n, nullptr, &t, &err), SWEEPCIRCLE_TOO_MANY_POINTS) << n;
    EXPECT_EQ(err.status, SWEEPCIRCLE_TOO_MANY_POINTS);
    EXPECT_EQ(err.index, std::numeric_limits<std::size_t>::max());
    expect_empty(t);
    EXPECT_EQ(sweepcircle_verify(xy, n, nullptr, 0, nullptr, &err), SWEEPCIRCLE_TOO_MANY_POINTS);
  }
}

TEST(CApi, VerifierRejectsANonDelaunayTriangulation) {
  // A convex quadrilateral split along the wrong diagonal: (0,0), (2,0), (2,1), (0,1) with
  // triangles 0-1-2 and 0-2-3 is Delaunay only because the four points are cocircular; move
  // point 3 inside the circle through 0, 1, 2 and the diagonal 0-2 becomes illegal.
  const double xy[] = {0, 0, 2, 0, 2, 1, 0.2, 0.9};
  const std::uint32_t triangles[] = {0, 1, 2, 0, 2, 3};
  const std::uint32_t halfedges[] = {SWEEPCIRCLE_NONE, SWEEPCIRCLE_NONE, 3, 2,
                                     SWEEPCIRCLE_NONE, SWEEPCIRCLE_NONE};
  sweepcircle_error err;
  EXPECT_EQ(sweepcircle_verify(xy, 4, triangles, 2, halfedges, &err), SWEEPCIRCLE_NOT_DELAUNAY);
  EXPECT_EQ(err.status, SWEEPCIRCLE_NOT_DELAUNAY);
  EXPECT_GE(err.count, 1u);
  EXPECT_NE(std::strstr(err.message, "not_delaunay"), nullptr) << err.message;
  EXPECT_EQ(sweepcircle_verify(xy, 4, triangles, 2, nullptr, &err), SWEEPCIRCLE_NOT_DELAUNAY);

  // The right diagonal passes.
  const std::uint32_t good[] = {0, 1, 3, 1, 2, 3};
  EXPECT_EQ(sweepcircle_verify(xy, 4, good, 2, nullptr, &err), SWEEPCIRCLE_OK) << err.message;
  EXPECT_EQ(err.count, 0u);
}

TEST(CApi, VerifierRejectsBrokenArrays) {
  const std::vector<Point2> points = ps::generate(ps::Family::uniform, 200, 2);
  const std::vector<double> xy = flat(points);
  CTriangulation c;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), points.size(), nullptr, &c.t, &err), SWEEPCIRCLE_OK);
  ASSERT_GT(c.t.num_triangles, 2u);
  std::vector<std::uint32_t> triangles = c.triangles();
  const std::vector<std::uint32_t> halfedges = c.halfedges();

  std::vector<std::uint32_t> bad_index = triangles;
  bad_index[4] = 1000;  // no such point
  EXPECT_EQ(sweepcircle_verify(xy.data(), points.size(), bad_index.data(), c.t.num_triangles,
                               halfedges.data(), &err),
            SWEEPCIRCLE_NOT_DELAUNAY);
  EXPECT_GE(err.count, 1u);
  EXPECT_LT(std::strlen(err.message), std::size_t{SWEEPCIRCLE_MESSAGE_SIZE});

  std::vector<std::uint32_t> clockwise = triangles;
  std::swap(clockwise[0], clockwise[1]);
  EXPECT_EQ(sweepcircle_verify(xy.data(), points.size(), clockwise.data(), c.t.num_triangles,
                               nullptr, &err),
            SWEEPCIRCLE_NOT_DELAUNAY);

  // A missing triangle (through the struct: edited arrays are what is judged).
  c.t.num_triangles -= 1;
  EXPECT_EQ(sweepcircle_verify_triangulation(xy.data(), points.size(), &c.t, &err),
            SWEEPCIRCLE_NOT_DELAUNAY);
  c.t.num_triangles += 1;
  EXPECT_EQ(sweepcircle_verify_triangulation(xy.data(), points.size(), &c.t, &err), SWEEPCIRCLE_OK)
      << err.message;
}

TEST(CApi, FreeIsIdempotentAndAcceptsNull) {
  const double xy[] = {0, 0, 1, 0, 0, 1};
  sweepcircle_triangulation t;
  ASSERT_EQ(sweepcircle_triangulate(xy, 3, nullptr, &t, nullptr), SWEEPCIRCLE_OK);
  sweepcircle_triangulation_free(&t);
  expect_empty(t);
  sweepcircle_triangulation_free(&t);
  sweepcircle_triangulation_free(nullptr);
}

TEST(CApi, StatisticsAreTheCppRunsFigures) {
  const std::vector<Point2> points = ps::generate(ps::Family::uniform, 2000, 9);
  const std::vector<double> xy = flat(points);
  sweepcircle_options options;
  sweepcircle_options_default(&options);
  EXPECT_EQ(options.algorithm, SWEEPCIRCLE_ALGORITHM_AUTOMATIC);
  EXPECT_EQ(options.collect_stats, 0);
  CTriangulation c;
  sweepcircle_error err;
  sweepcircle_stats stats;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), points.size(), &options, &c.t, &err), SWEEPCIRCLE_OK);
  EXPECT_EQ(sweepcircle_triangulation_stats(&c.t, &stats, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_STREQ(err.message, "no statistics: set options.collect_stats before sweepcircle_triangulate()");

  options.collect_stats = 1;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), points.size(), &options, &c.t, &err), SWEEPCIRCLE_OK);
  ASSERT_EQ(sweepcircle_triangulation_stats(&c.t, &stats, &err), SWEEPCIRCLE_OK) << err.message;
  sweepcircle::Options cpp_options;
  cpp_options.collect_stats = true;
  const sweepcircle::Stats cpp = sweepcircle::triangulate(points.data(), points.size(), cpp_options).stats;
  EXPECT_EQ(stats.sites, 2000u);
  EXPECT_EQ(stats.sites, cpp.sites);
  EXPECT_GT(stats.incircle_tests, 0u);
  EXPECT_EQ(stats.incircle_tests, cpp.incircle_tests);  // deterministic work counts
  EXPECT_EQ(stats.orient2d_tests, cpp.orient2d_tests);
  EXPECT_EQ(stats.flips, cpp.flips);
  EXPECT_EQ(stats.table_searches, cpp.table_searches);
  EXPECT_EQ(stats.list_searches, cpp.list_searches);
  EXPECT_EQ(stats.walk_steps, cpp.walk_steps);
  EXPECT_EQ(stats.deferred_sites, cpp.deferred_sites);
  EXPECT_EQ(stats.hash_size, cpp.hash_size);
  EXPECT_EQ(stats.switched_after_sites, cpp.switched_after_sites);
  EXPECT_EQ(std::string(stats.switch_reason), cpp.switch_reason.substr(0, SWEEPCIRCLE_REASON_SIZE - 1));
  EXPECT_EQ(stats.algorithm_used, cpp.algorithm_used == sweepcircle::Algorithm::incremental
                                      ? SWEEPCIRCLE_ALGORITHM_INCREMENTAL
                                      : SWEEPCIRCLE_ALGORITHM_SWEEP);
  if (!cpp.frontier_samples.empty()) {
    EXPECT_EQ(stats.frontier_final, cpp.frontier_samples.back().second);
    EXPECT_GE(stats.frontier_largest, stats.frontier_final);
  }
  EXPECT_GE(stats.seconds_triangulation, 0.0);

  sweepcircle_triangulation empty = SWEEPCIRCLE_TRIANGULATION_INIT;
  EXPECT_EQ(sweepcircle_triangulation_stats(&empty, &stats, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_STREQ(err.message, "t holds no result of sweepcircle_triangulate()");
  EXPECT_EQ(sweepcircle_triangulation_stats(nullptr, &stats, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_EQ(sweepcircle_triangulation_stats(&c.t, nullptr, &err), SWEEPCIRCLE_INVALID_ARGUMENT);

  // The same triangles whichever algorithm ran (as a set: each path lists them in its own order).
  const auto triangle_set = [](const std::vector<std::uint32_t>& t) {
    std::set<std::array<std::uint32_t, 3>> s;
    for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
      std::array<std::uint32_t, 3> a = {t[i], t[i + 1], t[i + 2]};
      std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
      s.insert(a);
    }
    return s;
  };
  for (int algorithm : {SWEEPCIRCLE_ALGORITHM_SWEEP, SWEEPCIRCLE_ALGORITHM_INCREMENTAL}) {
    options.algorithm = algorithm;
    CTriangulation other;
    ASSERT_EQ(sweepcircle_triangulate(xy.data(), points.size(), &options, &other.t, &err), SWEEPCIRCLE_OK);
    EXPECT_EQ(triangle_set(other.triangles()), triangle_set(c.triangles())) << "algorithm " << algorithm;
  }
  options.algorithm = 7;
  EXPECT_EQ(sweepcircle_triangulate(xy.data(), points.size(), &options, &c.t, &err), SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_STREQ(err.message, "options.algorithm = 7: not a SWEEPCIRCLE_ALGORITHM_* value");
}

TEST(CApi, VerifyNumberedTakesAndReportsOneBasedNumbers) {
  const std::vector<Point2> points = ps::generate(ps::Family::uniform, 50, 3);
  const std::vector<double> xy = flat(points);
  CTriangulation c;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), points.size(), nullptr, &c.t, nullptr), SWEEPCIRCLE_OK);
  std::vector<std::uint32_t> one_based = c.triangles();
  for (std::uint32_t& v : one_based) ++v;
  sweepcircle_error err;
  EXPECT_EQ(sweepcircle_verify_numbered(xy.data(), points.size(), one_based.data(), c.t.num_triangles, 1, &err),
            SWEEPCIRCLE_OK) << err.message;
  EXPECT_EQ(sweepcircle_verify_numbered(xy.data(), points.size(), c.triangles().data(), c.t.num_triangles, 0, &err),
            SWEEPCIRCLE_OK) << err.message;
  // Triangle 1 (1-based) made clockwise: named with 1-based numbers.
  std::swap(one_based[1], one_based[2]);
  EXPECT_EQ(sweepcircle_verify_numbered(xy.data(), points.size(), one_based.data(), c.t.num_triangles, 1, &err),
            SWEEPCIRCLE_NOT_DELAUNAY);
  const std::string m = err.message;
  EXPECT_EQ(m.find(" violation"), m.find_first_not_of("0123456789")) << m;
  EXPECT_NE(m.find("(numbered from 1)"), std::string::npos) << m;
  EXPECT_NE(m.find("clockwise_triangle involving 1"), std::string::npos) << m;
  // Number 0 does not exist when counting from 1.
  std::swap(one_based[1], one_based[2]);
  one_based[0] = 0;
  EXPECT_EQ(sweepcircle_verify_numbered(xy.data(), points.size(), one_based.data(), c.t.num_triangles, 1, &err),
            SWEEPCIRCLE_NOT_DELAUNAY);
  EXPECT_NE(std::string(err.message).find("bad_index"), std::string::npos) << err.message;
  EXPECT_EQ(sweepcircle_verify_numbered(xy.data(), points.size(), one_based.data(), c.t.num_triangles, 2, &err),
            SWEEPCIRCLE_INVALID_ARGUMENT);
}

// No exception can cross the API: seen from C++ every function is noexcept.
static_assert(noexcept(sweepcircle_triangulate(nullptr, 0, nullptr, nullptr, nullptr)));
static_assert(noexcept(sweepcircle_verify(nullptr, 0, nullptr, 0, nullptr, nullptr)));
static_assert(noexcept(sweepcircle_verify_triangulation(nullptr, 0, nullptr, nullptr)));
static_assert(noexcept(sweepcircle_triangulation_free(nullptr)));
static_assert(noexcept(sweepcircle_triangulation_stats(nullptr, nullptr, nullptr)));
static_assert(noexcept(sweepcircle_verify_numbered(nullptr, 0, nullptr, 0, 0, nullptr)));
static_assert(noexcept(sweepcircle_options_default(nullptr)));
static_assert(noexcept(sweepcircle_status_string(0)));
static_assert(noexcept(sweepcircle_version()));

TEST(CApi, StatusStringsAndVersion) {
  std::set<std::string> names;
  for (int s = SWEEPCIRCLE_OK; s <= SWEEPCIRCLE_INTERNAL_ERROR; ++s) {
    names.insert(sweepcircle_status_string(s));
  }
  EXPECT_EQ(names.size(), 7u);
  EXPECT_STREQ(sweepcircle_status_string(SWEEPCIRCLE_NON_FINITE_INPUT), "non-finite input");
  EXPECT_STREQ(sweepcircle_status_string(-1), "unknown status");
  EXPECT_STREQ(sweepcircle_version(), SWEEPCIRCLE_EXPECTED_VERSION);
  EXPECT_EQ(SWEEPCIRCLE_NONE, sweepcircle::Triangulation::none);
}

// Small integer coordinates make duplicates, collinear and cocircular subsets likely.
RC_GTEST_PROP(CApiProperty, AgreesWithCppAndVerifies, ()) {
  const auto coords = *rc::gen::container<std::vector<int>>(
      *rc::gen::inRange<std::size_t>(0, 120) * 2, rc::gen::inRange(-6, 7));
  std::vector<Point2> points;
  for (std::size_t i = 0; i + 1 < coords.size(); i += 2)
    points.push_back({double(coords[i]), double(coords[i + 1])});
  const std::vector<double> xy = flat(points);
  CTriangulation c;
  sweepcircle_error err;
  RC_ASSERT(sweepcircle_triangulate(xy.data(), points.size(), nullptr, &c.t, &err) ==
            SWEEPCIRCLE_OK);
  const sweepcircle::Triangulation cpp = sweepcircle::triangulate(points.data(), points.size());
  RC_ASSERT(c.triangles() == cpp.triangles);
  RC_ASSERT(c.halfedges() == cpp.halfedges);
  RC_ASSERT(c.hull() == cpp.hull);
  RC_ASSERT(c.vertex_of() == cpp.vertex_of);
  if (sweepcircle_verify_triangulation(xy.data(), points.size(), &c.t, &err) != SWEEPCIRCLE_OK) {
    RC_FAIL(err.message);
  }
}

}  // namespace
