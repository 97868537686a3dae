// SPDX-License-Identifier: MIT
// Test support: CGAL's Delaunay_triangulation_2<Epick> as plain index arrays (the reference the
// verifier and the differential tests compare against). Needs CGAL (tests registered with CGAL).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <sweepcircle/types.h>

#include "family_cases.h"  // coordinate_triangles

namespace sweepcircle_test {

/// CGAL's Delaunay triangles of `points`, counter-clockwise, 0-based input indices (for exact
/// duplicates, the index CGAL kept: the first inserted of the group, as the range insertion
/// spatially sorts, so not necessarily the smallest).
inline std::vector<std::uint32_t> cgal_delaunay(const std::vector<sweepcircle::Point2>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
  std::vector<std::pair<K::Point_2, std::uint32_t>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(K::Point_2(points[i].x, points[i].y), static_cast<std::uint32_t>(i));
  Dt dt(input.begin(), input.end());
  std::vector<std::uint32_t> triangles;
  if (dt.dimension() < 2) return triangles;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    for (int k = 0; k < 3; ++k) triangles.push_back(f->vertex(k)->info());
  return triangles;
}

}  // namespace sweepcircle_test
