// SPDX-License-Identifier: MIT
// Test support: the point-set families of issue 3 as named cases (every distribution, the
// paper's Table 2 tilts, degenerate sets, tiny/subnormal/huge coordinates, large offsets), and
// triangles compared by coordinates.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/types.h>

namespace sweepcircle_test {

struct FamilyCase {
  std::string name;  // a valid GoogleTest parameter name
  std::vector<sweepcircle::Point2> points;
};

/// The tilts of the paper's Table 2 (degrees).
inline const std::vector<double>& table2_tilts() {
  static const std::vector<double> tilts = {0, 10, 20, 30, 40, 45, 50, 60, 70, 80, 89.5};
  return tilts;
}

/// Every family at about n points (circle-like and collinear sets smaller, as they are costly
/// for any Delaunay code and no more telling when large).
inline std::vector<FamilyCase> family_cases(std::size_t n, std::uint64_t seed = 1) {
  namespace ps = sweepcircle::point_sets;
  using ps::Family;
  std::vector<FamilyCase> c;
  const auto add = [&](std::string name, std::vector<sweepcircle::Point2> p) { c.push_back({std::move(name), std::move(p)}); };
  add("uniform", ps::generate(Family::uniform, n, seed));
  add("gaussian", ps::generate(Family::gaussian, n, seed));
  add("clusters", ps::generate(Family::clusters, n, seed));
  add("boundary", ps::generate(Family::boundary, n, seed));
  for (double tilt : table2_tilts())
    add("grid_tilt_" + std::to_string(static_cast<int>(tilt * 10)), ps::generate(Family::grid, n, seed, tilt));
  add("circle", ps::generate(Family::circle, std::min<std::size_t>(n, 2000), seed));
  add("cocircular", ps::generate(Family::cocircular, 972, seed));
  add("cocircular_with_repeats", ps::generate(Family::cocircular, 3 * 972, seed));
  add("collinear", ps::generate(Family::collinear, n, seed));
  add("nearly_collinear", ps::generate(Family::nearly_collinear, std::min<std::size_t>(n, 2000), seed));
  add("duplicates", ps::generate(Family::duplicates, n, seed));
  // Coordinates across the double range: products underflow, subnormal coordinates (an exact
  // integer grid times 2^-1070), overflowing products, a huge exact grid, large offsets.
  add("uniform_tiny", ps::transformed(ps::generate(Family::uniform, n, seed), 0x1p-1000));
  add("uniform_subnormal", ps::transformed(ps::generate(Family::uniform, n, seed), 0x1p-1040));
  add("grid_subnormal", ps::transformed(ps::generate(Family::grid, std::min<std::size_t>(n, 400), seed), 0x1p-1070));
  add("uniform_huge", ps::transformed(ps::generate(Family::uniform, n, seed), 1e300));
  add("grid_huge", ps::transformed(ps::generate(Family::grid, n, seed), 0x1p1000));
  add("cocircular_huge", ps::transformed(ps::generate(Family::cocircular, 972, seed), 0x1p900));
  add("grid_offset_1e15", ps::transformed(ps::generate(Family::grid, n, seed), 1, 1e15, 1e15));
  add("duplicates_offset_1e15", ps::transformed(ps::generate(Family::duplicates, n, seed), 1, 1e15, -1e15));
  add("uniform_offset_1e15", ps::transformed(ps::generate(Family::uniform, n, seed), 1, 1e15, 1e15));  // snapped to 1/8
  return c;
}

/// `points` in a shuffled order, with perm[i] the original index of new point i.
inline std::vector<sweepcircle::Point2> shuffled(const std::vector<sweepcircle::Point2>& points, std::uint64_t seed,
                                                 std::vector<std::uint32_t>* perm = nullptr) {
  std::vector<std::uint32_t> p(points.size());
  for (std::uint32_t i = 0; i < p.size(); ++i) p[i] = i;
  std::mt19937_64 rng(seed);
  sweepcircle::point_sets::shuffle(p, rng);
  std::vector<sweepcircle::Point2> out;
  out.reserve(points.size());
  for (std::uint32_t i : p) out.push_back(points[i]);
  if (perm) *perm = std::move(p);
  return out;
}

/// A triangle as coordinates, rotated so its lexicographically smallest vertex comes first
/// (orientation kept): the same triangle from two programs compares equal whatever indices and
/// rotation they chose (-0.0 equals 0.0).
using CoordinateTriangle = std::array<std::pair<double, double>, 3>;

inline std::set<CoordinateTriangle> coordinate_triangles(const std::vector<sweepcircle::Point2>& points,
                                                        const std::vector<std::uint32_t>& triangles) {
  std::set<CoordinateTriangle> out;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    CoordinateTriangle c;
    for (int k = 0; k < 3; ++k) {
      const sweepcircle::Point2& p = points[triangles[t + k]];
      c[k] = {p.x, p.y};
    }
    const auto smallest = std::min_element(c.begin(), c.end()) - c.begin();
    std::rotate(c.begin(), c.begin() + smallest, c.end());
    out.insert(c);
  }
  return out;
}

/// How many triangles of `a` are not in `b` (for messages).
inline std::size_t missing_from(const std::set<CoordinateTriangle>& a, const std::set<CoordinateTriangle>& b) {
  std::size_t k = 0;
  for (const auto& t : a) k += b.count(t) == 0;
  return k;
}

}  // namespace sweepcircle_test
