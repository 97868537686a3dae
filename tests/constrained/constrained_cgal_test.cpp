// SPDX-License-Identifier: MIT
// Differential test against CGAL's Constrained_Delaunay_triangulation_2<Epick,
// Exact_predicates_tag>: on random inputs without cocircular ties (uniform random doubles) and
// non-crossing segments, the same triangles.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <sweepcircle/constrained.h>

#include "constrained_support.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Segment;
using namespace sweepcircle_test;

std::set<CoordinateTriangle> cgal_cdt(const std::vector<Point2>& p, const std::vector<Segment>& s) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
  std::vector<std::pair<K::Point_2, std::uint32_t>> input;
  for (std::size_t i = 0; i < p.size(); ++i) input.emplace_back(K::Point_2(p[i].x, p[i].y), static_cast<std::uint32_t>(i));
  Cdt cdt;
  cdt.insert(input.begin(), input.end());
  std::vector<Cdt::Vertex_handle> handle(p.size());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) handle[v->info()] = v;
  for (const Segment& g : s)
    if (p[g.a] != p[g.b]) cdt.insert_constraint(handle[g.a], handle[g.b]);  // CGAL crashes on zero length
  std::vector<Point2> coords;
  std::vector<std::uint32_t> tri;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    for (int k = 0; k < 3; ++k) {
      tri.push_back(static_cast<std::uint32_t>(coords.size()));
      coords.push_back({f->vertex(k)->point().x(), f->vertex(k)->point().y()});
    }
  }
  return coordinate_triangles(coords, tri);
}

TEST(ConstrainedCgal, SameTrianglesOnRandomInputs) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Point2> p(200 + 100 * seed);
    for (Point2& q : p) q = {u(rng), u(rng)};
    const std::vector<Segment> s = random_noncrossing(p, p.size(), rng);
    std::string failure;
    const auto r = checked_cdt(p, s, failure);
    ASSERT_EQ(failure, "") << "seed " << seed;
    const auto ours = triangles_of(r), theirs = cgal_cdt(p, s);
    EXPECT_EQ(ours.size(), theirs.size()) << "seed " << seed;
    EXPECT_EQ(missing_from(ours, theirs), 0u) << "seed " << seed << ", " << s.size() << " segments";
  }
}

// Short segments between near neighbours (contour-like): many small cavities.
TEST(ConstrainedCgal, SameTrianglesWithPolylines) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point2> p(3000);
  for (Point2& q : p) q = {u(rng), u(rng)};
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) { return a.x + 0.01 * a.y < b.x + 0.01 * b.y; });
  std::vector<Segment> s;
  for (std::uint32_t i = 0; i + 1 < p.size(); ++i)
    if (i % 10 != 9) s.push_back({i, i + 1});
  std::vector<Segment> ok;
  for (const Segment& g : s) {  // keep a non-crossing subset
    bool cross = false;
    for (const Segment& h : ok) cross = cross || properly_cross(p[g.a], p[g.b], p[h.a], p[h.b]);
    if (!cross) ok.push_back(g);
  }
  std::string failure;
  const auto r = checked_cdt(p, ok, failure);
  ASSERT_EQ(failure, "");
  EXPECT_EQ(triangles_of(r), cgal_cdt(p, ok));
}

}  // namespace
