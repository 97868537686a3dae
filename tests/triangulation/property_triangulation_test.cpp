// SPDX-License-Identifier: MIT
// RapidCheck properties of triangulate(), each result checked by the exact verifier (which also
// checks hull and vertex_of): valid on lattice sets full of degeneracies and on sets at any
// scale; the same triangles for every input order; the same triangles (by index) after exact
// scalings by powers of two and exact translations, which change no predicate's sign and no
// lexicographic order; duplicates change nothing; the exact kernel agrees.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include <sweepcircle/triangulation.h>

#include "family_cases.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Triangulation;

// Triangles as index triples rotated to their smallest index first.
std::set<std::array<std::uint32_t, 3>> index_triangles(const Triangulation& t) {
  std::set<std::array<std::uint32_t, 3>> s;
  for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3) {
    std::array<std::uint32_t, 3> a = {t.triangles[i], t.triangles[i + 1], t.triangles[i + 2]};
    std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
    s.insert(a);
  }
  return s;
}

// triangulate() and verify(); fails the property with the verifier's report.
template <class Kernel = sweepcircle::AdaptiveKernel>
Triangulation checked(const std::vector<Point2>& p) {
  Triangulation t = sweepcircle::triangulate<Kernel>(p.data(), p.size());
  const sweepcircle::VerifyReport r = sweepcircle::verify(p.data(), p.size(), t);
  if (!r.ok()) RC_FAIL(r.summary());
  return t;
}

// Up to about 400 points with integer coordinates in [0, side]: duplicates, collinear runs, cocircular sets.
rc::Gen<std::vector<Point2>> lattice_points() {
  return rc::gen::scale(4, rc::gen::mapcat(rc::gen::inRange(1, 40), [](int side) {
    return rc::gen::map(rc::gen::container<std::vector<std::pair<int, int>>>(
                            rc::gen::pair(rc::gen::inRange(0, side + 1), rc::gen::inRange(0, side + 1))),
                        [](const std::vector<std::pair<int, int>>& c) {
                          std::vector<Point2> p;
                          for (const auto& [x, y] : c) p.push_back({double(x), double(y)});
                          return p;
                        });
  }));
}

// Random 53-bit doubles in [1, 2) times 2^e, one e per set anywhere in the double range (so
// the coordinates can be subnormal or near DBL_MAX), with random signs.
rc::Gen<std::vector<Point2>> scaled_points() {
  return rc::gen::scale(4, rc::gen::mapcat(rc::gen::inRange(-1074, 1023), [](int e) {
    return rc::gen::map(rc::gen::container<std::vector<std::pair<std::uint64_t, std::uint64_t>>>(
                            rc::gen::pair(rc::gen::arbitrary<std::uint64_t>(), rc::gen::arbitrary<std::uint64_t>())),
                        [e](const std::vector<std::pair<std::uint64_t, std::uint64_t>>& bits) {
                          const auto coordinate = [e](std::uint64_t b) {
                            const double unit = 1 + static_cast<double>(b >> 12) * 0x1p-52;  // [1, 2)
                            const double v = std::ldexp(unit, e);  // rounds when subnormal
                            return (b & 1) ? -v : v;
                          };
                          std::vector<Point2> p;
                          for (const auto& [a, b] : bits) p.push_back({coordinate(a), coordinate(b)});
                          return p;
                        });
  }));
}

RC_GTEST_PROP(TriangulateProperty, ValidOnLatticeSets, ()) { checked(*lattice_points()); }

RC_GTEST_PROP(TriangulateProperty, ValidAtEveryScale, ()) { checked(*scaled_points()); }

RC_GTEST_PROP(TriangulateProperty, InputOrderDoesNotMatter, ()) {
  const std::vector<Point2> p = *rc::gen::oneOf(lattice_points(), scaled_points());
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const std::vector<Point2> q = sweepcircle_test::shuffled(p, seed);
  RC_ASSERT(sweepcircle_test::coordinate_triangles(p, checked(p).triangles) ==
            sweepcircle_test::coordinate_triangles(q, checked(q).triangles));
}

RC_GTEST_PROP(TriangulateProperty, ExactPowerOfTwoScalingKeepsTheTriangles, ()) {
  const std::vector<Point2> p = *lattice_points();  // coordinates below 2^6
  const int k = *rc::gen::inRange(-1068, 1017);     // keeps every coordinate exact and finite
  std::vector<Point2> q;
  for (const Point2& v : p) q.push_back({std::ldexp(v.x, k), std::ldexp(v.y, k)});
  RC_ASSERT(index_triangles(checked(p)) == index_triangles(checked(q)));
}

RC_GTEST_PROP(TriangulateProperty, ExactTranslationKeepsTheTriangles, ()) {
  const std::vector<Point2> p = *lattice_points();
  // Integer offsets below 2^46: integer coordinates stay exact.
  const double dx = static_cast<double>(*rc::gen::inRange<std::int64_t>(-(std::int64_t(1) << 46), std::int64_t(1) << 46));
  const double dy = static_cast<double>(*rc::gen::inRange<std::int64_t>(-(std::int64_t(1) << 46), std::int64_t(1) << 46));
  std::vector<Point2> q;
  for (const Point2& v : p) q.push_back({v.x + dx, v.y + dy});
  RC_ASSERT(index_triangles(checked(p)) == index_triangles(checked(q)));
}

RC_GTEST_PROP(TriangulateProperty, DuplicatesChangeNothing, ()) {
  const std::vector<Point2> p = *rc::gen::nonEmpty(lattice_points());
  std::vector<Point2> q = p;
  const auto copies = *rc::gen::container<std::vector<std::size_t>>(rc::gen::inRange<std::size_t>(0, p.size()));
  for (std::size_t i : copies) q.push_back(p[i]);
  const Triangulation t = checked(q);
  RC_ASSERT(sweepcircle_test::coordinate_triangles(p, checked(p).triangles) ==
            sweepcircle_test::coordinate_triangles(q, t.triangles));
  for (std::size_t k = 0; k < copies.size(); ++k) RC_ASSERT(t.vertex_of[p.size() + k] == t.vertex_of[copies[k]]);
}

RC_GTEST_PROP(TriangulateProperty, ExactKernelAgrees, ()) {
  const std::vector<Point2> p = *rc::gen::resize(40, rc::gen::oneOf(lattice_points(), scaled_points()));
  RC_ASSERT(index_triangles(checked(p)) == index_triangles(checked<sweepcircle::ExactKernel<>>(p)));
}

}  // namespace
